// Every resource costs: each one bench-resources halves and doubles (top/cli/resource_list.h,
// the list it sweeps) raises the design's area, leakage or energy per access when doubled, from
// the inventory and the power model alone (no simulation), unless it declares itself free with a
// reason, and then it truly costs nothing. Multi-port macros cost area, leakage and energy per
// access by their port count; memories larger than the largest macro are tiled with their select
// logic, up to the 65,536 entries 16-bit IDs can name.
#include <cmath>
#include <sstream>
#include <string>

#include "models/util/input_error.h"
#include "tests/sim/sim_fixture.h"
#include "top/cli/resource_list.h"
#include "top/sim/design_description.h"

namespace scalempa::simtest {
namespace {

class ResourceCost : public SimTest {};

AreaResult area_of(const RunConfig& config) {
  const Workload workload = make_workload(config);
  fresh_context();
  return describe_design(config, workload).area;
}

// Energy of one read and one write of every SRAM bank: what a memory access costs.
double access_pj(const AreaResult& a) {
  double pj = 0;
  for (const ModuleArea& m : a.modules) {
    for (const BankArea& b : m.banks) pj += b.read_pj + b.write_pj;
  }
  return pj;
}

int value_at(const nlohmann::ordered_json& arch, const std::string& key) {
  const nlohmann::ordered_json* j = &arch;
  std::istringstream parts(key);
  for (std::string part; std::getline(parts, part, '.');) j = &(*j)[part];
  return j->get<int>();
}

void expect_every_resource_costs(const std::string& robot, const Overrides& base_sets) {
  const RunConfig base_config = load_config(robot, base_sets, 1);
  const nlohmann::ordered_json resolved = resolved_config_json(base_config);
  DesignDescription d;
  {
    const Workload workload = make_workload(base_config);
    fresh_context();
    d = describe_design(base_config, workload);
  }
  const std::vector<Resource> list = resources(resolved, built_parts(d));
  ASSERT_GT(list.size(), 10u);
  const AreaResult base = d.area;
  for (const Resource& r : list) {
    SCOPED_TRACE(robot + ": architecture." + r.key);
    const int v = value_at(resolved["architecture"], r.key);
    // Unbanked (0) to two banks is the first doubling of a memory's banks.
    const int from = std::max(1, v), to = 2 * from;
    Overrides sets = base_sets;
    const AreaResult* lower = &base;
    AreaResult at_from;
    if (from != v) {
      sets["architecture." + r.key] = std::to_string(from);
      at_from = area_of(load_config(robot, sets, 1));
      lower = &at_from;
    }
    sets["architecture." + r.key] = std::to_string(to);
    const AreaResult doubled = area_of(load_config(robot, sets, 1));
    if (!r.free_reason.empty()) {
      EXPECT_DOUBLE_EQ(doubled.area_um2, lower->area_um2) << "declared free: " << r.free_reason;
      EXPECT_DOUBLE_EQ(doubled.leakage_uw, lower->leakage_uw);
      EXPECT_DOUBLE_EQ(access_pj(doubled), access_pj(*lower));
      continue;
    }
    EXPECT_TRUE(doubled.area_um2 > lower->area_um2 || doubled.leakage_uw > lower->leakage_uw ||
                access_pj(doubled) > access_pj(*lower))
        << from << " -> " << to << ": area " << lower->area_um2 << " -> " << doubled.area_um2;
  }
}

TEST_F(ResourceCost, DoublingAnyResourceBenchResourcesVariesCostsOrItSaysWhyNot) {
  expect_every_resource_costs("drone", {});
  expect_every_resource_costs("viperx300", {});
}

TEST_F(ResourceCost, DoublingAnyResourceOfTheOtherVariantsCostsOrItSaysWhyNot) {
  // Box testers exist with the AABB test; the MBR-tree variants (MOPED's) have their own units.
  expect_every_resource_costs("drone", {{"planner.obstacle_grid.aabb_test", "true"}});
  expect_every_resource_costs("drone", {{"architecture", "moped"}});
}

TEST_F(ResourceCost, EveryMemorysPortsRaiseItsAreaLeakageAndAccessEnergy) {
  const std::vector<std::pair<std::string, std::string>> memories = {
      {"exploration_tree", "tree_refinement"},
      {"multires_hash_grid", "multires_hash_grid_memory"},
      {"obstacle_hash_grid", "obstacle_hash_grid_memory"},
      {"obstacle_obb", "obstacle_obb_memory"}};
  for (const auto& [memory, module] : memories) {
    double area = 0, leakage = 0, pj = 0;
    for (int ports : {1, 2, 4, 8}) {
      SCOPED_TRACE(memory + " at " + std::to_string(ports) + " ports");
      const AreaResult a = area_of(load_config(
          "drone", {{"architecture.memories." + memory + ".ports", std::to_string(ports)}}, 1));
      const ModuleArea& m = a.module(module);
      double bank_um2 = 0, bank_uw = 0, bank_pj = 0;
      for (const BankArea& b : m.banks) {
        EXPECT_EQ(b.bank.ports, ports);
        bank_um2 += b.area_um2;
        bank_uw += b.leakage_uw;
        bank_pj += b.read_pj + b.write_pj;
      }
      EXPECT_GT(bank_um2, area);
      EXPECT_GT(bank_uw, leakage);
      EXPECT_GT(bank_pj, pj);
      area = bank_um2, leakage = bank_uw, pj = bank_pj;
    }
  }
}

TEST_F(ResourceCost, MemoriesLargerThanAMacroAreTiledWithTheirSelectLogic) {
  const TechTable& tech = load_config("drone", {}, 1).architecture.tech;
  double area = 0;
  for (int nodes : {4096, 8192, 32768, 65536}) {
    SCOPED_TRACE(std::to_string(nodes) + " nodes");
    const AreaResult a = area_of(load_config(
        "drone", {{"architecture.memories.exploration_tree.nodes", std::to_string(nodes)}}, 1));
    const BankArea& b = a.module("tree_refinement").banks.at(0);
    EXPECT_EQ(b.bank.words, nodes);
    EXPECT_LE(b.macro_kb, tech.sram_macro.max_macro_kb);
    EXPECT_GE(static_cast<std::int64_t>(b.rows) * std::llround(b.macro_kb * 8192.0 / b.macro_width),
              nodes);
    EXPECT_GT(b.rows, 1);
    // Per port a rows:1 multiplexer over the word and a row decoder.
    EXPECT_EQ(b.select_gates, b.bank.ports * ((b.rows - 1) * b.bank.word_bits + b.rows));
    EXPECT_GT(b.read_pj, b.columns * b.macro.read_pj);
    EXPECT_GT(a.area_um2, area);
    area = a.area_um2;
  }
  // The hash grids and the OBB memory at the memory DSE's largest size build too.
  EXPECT_NO_THROW(
      area_of(load_config("drone",
                          {{"architecture.memories.multires_hash_grid.entries", "65536"},
                           {"architecture.memories.multires_hash_grid.linked_chunks", "65536"},
                           {"architecture.memories.obstacle_hash_grid.entries", "65536"},
                           {"architecture.memories.obstacle_hash_grid.linked_chunks", "65536"},
                           {"architecture.memories.obstacle_obb.entries", "65536"}},
                          1)));
}

TEST_F(ResourceCost, MoreEntriesThanTheirIdsCanNameIsAnErrorNamingTheKey) {
  for (const std::string key :
       {"memories.exploration_tree.nodes", "memories.obstacle_obb.entries",
        "memories.multires_hash_grid.linked_chunks", "memories.obstacle_hash_grid.linked_chunks"}) {
    SCOPED_TRACE(key);
    try {
      area_of(load_config("drone", {{"architecture." + key, "65537"}}, 1));
      ADD_FAILURE() << "65537 entries accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("architecture." + key + ": 65537 exceeds the 65536"), std::string::npos)
          << what;
    }
  }
}

}  // namespace
}  // namespace scalempa::simtest
