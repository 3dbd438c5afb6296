// The hostile inputs of Fuzz.HostileCommands: YAML that explodes when its aliases are walked or
// nests past any parser's stack, JSON nested as deep, config values that multiply the work or
// the memory of a run, and --set values no config can mean (empty, not UTF-8, huge).
#include <string>
#include <vector>

#include "fuzz_harness.h"

namespace scalempa::fuzz {
namespace {

std::string repeat(const std::string& s, std::size_t n) {
  std::string o;
  o.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) o += s;
  return o;
}

// Nesting depths from harmless to far past any stack a recursive parser has.
std::size_t depth(Rng& rng) {
  static const std::vector<std::size_t> d = {20, 65, 200, 2000, 20000, 100000, 300000, 1000000};
  return rng.pick(d);
}

}  // namespace

HostileText yaml_bomb(Rng& rng) {
  HostileText b;
  const int kind = static_cast<int>(rng.below(8));
  if (kind == 0) {
    b.text = "&x [1, *x]";
    b.desc = "a sequence holding an alias of itself";
  } else if (kind == 1) {
    b.text = "&x {a: 1, b: *x}";
    b.desc = "a map holding an alias of itself";
  } else if (kind == 2) {
    b.text = "&x\n  - 1\n  - [2, *x]";
    b.desc = "a block sequence holding an alias of itself";
  } else if (kind == 3) {  // "billion laughs": `levels` levels of `width` aliases of the last
    const std::size_t levels = 2 + rng.below(11), width = 2 + rng.below(11);
    b.text = "\n  l0: &l0 [" + repeat("lol, ", width - 1) + "lol]";
    for (std::size_t l = 1; l <= levels; ++l) {
      const std::string prev = "*l" + std::to_string(l - 1);
      b.text += "\n  l" + std::to_string(l) + ": &l" + std::to_string(l) + " [" +
                repeat(prev + ", ", width - 1) + prev + "]";
    }
    b.text += "\n  all: *l" + std::to_string(levels);
    b.desc = std::to_string(levels) + " levels of " + std::to_string(width) + " aliases";
  } else if (kind == 4) {
    const std::size_t d = depth(rng);
    b.text = repeat("[", d) + repeat("]", d);
    b.desc = "flow sequences " + std::to_string(d) + " deep";
  } else if (kind == 5) {
    const std::size_t d = depth(rng);
    b.text = repeat("{a: ", d) + "1" + repeat("}", d);
    b.desc = "flow maps " + std::to_string(d) + " deep";
  } else if (kind == 6) {  // block nesting grows as depth^2 in bytes: keep it to a few MB
    static const std::vector<std::size_t> d = {20, 65, 300, 1500};
    const std::size_t n = rng.pick(d);
    for (std::size_t i = 0; i < n; ++i) b.text += "\n" + std::string(2 * (i + 1), ' ') + "- ";
    b.text += "1";
    b.desc = "block sequences " + std::to_string(n) + " deep";
  } else {  // many aliases of one small anchor: large only when expanded
    static const std::vector<std::size_t> n = {1000, 100000, 1000000};
    const std::size_t count = rng.pick(n);
    b.text = "\n  a: &a [1, 2, 3, 4, 5, 6, 7, 8]\n  b: [" + repeat("*a, ", count) + "*a]";
    b.desc = std::to_string(count + 1) + " aliases of one anchor";
  }
  return b;
}

HostileText json_bomb(Rng& rng) {
  HostileText b;
  const std::size_t d = depth(rng);
  if (rng.chance(0.5)) {
    b.text = repeat("[", d) + repeat("]", d);
    b.desc = "arrays " + std::to_string(d) + " deep";
  } else {
    b.text = repeat("{\"a\":", d) + "1" + repeat("}", d);
    b.desc = "objects " + std::to_string(d) + " deep";
  }
  return b;
}

std::vector<std::string> growth_sets(Rng& rng) {
  static const std::vector<std::vector<std::string>> sets = {
      {"planner.features.hashing=false", "planner.obstacle_grid.cell=0.001"},
      {"planner.features.hashing=false", "planner.obstacle_grid.cell=0.0001"},
      {"planner.features.hashing=true", "planner.obstacle_grid.cell=0.0001"},
      {"planner.features.hashing=true", "planner.obstacle_grid.cell=1e-7"},
      {"workload.workspace=100000", "workload.obstacles=10000", "workload.tasks=100000"},
      {"workload.obstacles=100000", "workload.tasks=1000"},
      {"workload.tasks=1000000"},
      {"workload.max_tries=1000000000", "workload.obstacles=100000"},
      {"planner.max_iterations=1000000000", "planner.termination=budget"},
      {"planner.refine_iterations=1000000000"},
      {"planner.node_grid.levels=30", "planner.node_grid.finest_cell=1e-6"},
      {"planner.node_grid.finest_cell=1e-9"},
      {"planner.collision_resolution=1e-9"},
      {"planner.stride=1e-9"},
      {"architecture.memories.exploration_tree.nodes=65536", "planner.termination=budget"},
      {"architecture.parallelism=64", "architecture.neighbor_search.lanes=64"},
  };
  std::vector<std::string> s = rng.pick(sets);
  if (rng.chance(0.4)) {  // two at once
    const auto& more = rng.pick(sets);
    s.insert(s.end(), more.begin(), more.end());
  }
  return s;
}

HostileText hostile_value(Rng& rng) {
  static const std::vector<HostileText> values = {
      {"", "empty"},
      {"\xff\xfe", "not UTF-8 (FF FE)"},
      {"\xc3", "a cut UTF-8 sequence"},
      {"2\xff", "a number then a byte outside UTF-8"},
      {"\xed\xa0\x80", "a UTF-16 surrogate in UTF-8"},
      {" ", "one space"},
      {"\t", "a tab"},
      {"1\n2", "two lines"},
      {std::string(100000, 'a'), "100,000 letters"},
      {std::string(100000, '1'), "100,000 digits"},
      {"[" + repeat("1, ", 30000) + "1]", "a list of 30,001 numbers"},
      {"\xc3\xa9t\xc3\xa9", "UTF-8 letters (ete with accents)"},
  };
  return rng.pick(values);
}

}  // namespace scalempa::fuzz
