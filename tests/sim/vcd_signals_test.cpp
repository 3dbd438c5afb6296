// The VCD's signals: one naming scheme (<part>.<path>.<signal>, docs/user-guide/traces.md), a
// busy signal per port group of every built memory (whose ports issuing per cycle add up to the
// group's accesses), one per stage of every lane and unit and per stage the trace has, and a run
// whose cycles and report are the same with and without the VCD.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/sim/sim_fixture.h"
#include "top/report/run_report.h"

namespace scalempa::simtest {
namespace {

struct Signal {
  int width = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> changes;  // (time, value); -1 for x
  std::int64_t most() const {
    std::int64_t m = 0;
    for (const auto& c : changes) m = std::max(m, c.second);
    return m;
  }
};

// Signals by dotted name (SystemC's top scope left out).
std::map<std::string, Signal> read_vcd(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, std::string> name_of;  // id -> name
  std::map<std::string, Signal> out;
  std::vector<std::string> scopes;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string word, kind, width, id, name;
    w >> word;
    if (word == "$scope") {
      w >> kind >> name;
      scopes.push_back(name);
    } else if (word == "$upscope") {
      scopes.pop_back();
    } else if (word == "$var") {
      w >> kind >> width >> id >> name;
      std::string full;
      for (std::size_t i = 1; i < scopes.size(); ++i) full += scopes[i] + ".";
      full += name;
      EXPECT_EQ(out.count(full), 0u) << full << " declared twice";
      name_of[id] = full;
      out[full].width = std::stoi(width);
    } else if (word == "$enddefinitions") {
      break;
    }
  }
  std::int64_t time = 0;
  while (std::getline(in, line)) {
    if (line.rfind("$comment", 0) == 0) {
      while (line.find("$end") == std::string::npos && std::getline(in, line)) {
      }
      continue;
    }
    if (line.empty() || line[0] == '$') continue;
    if (line[0] == '#') {
      time = std::stoll(line.substr(1));
      continue;
    }
    std::string value, id;
    if (line[0] == 'b') {
      const std::size_t space = line.find(' ');
      value = line.substr(1, space - 1);
      id = line.substr(space + 1);
    } else {
      value = line.substr(0, 1);
      id = line.substr(1);
    }
    const std::int64_t v =
        value.find_first_not_of("01") == std::string::npos ? std::stoll(value, nullptr, 2) : -1;
    out[name_of.at(id)].changes.push_back({time, v});
  }
  return out;
}

// The integral of a signal over time, in cycles: for a port group, the accesses it issued.
std::int64_t cycles_weighted(const Signal& s, std::int64_t ns_per_cycle) {
  std::int64_t sum = 0;
  for (std::size_t i = 0; i + 1 < s.changes.size(); ++i)
    sum += s.changes[i].second * (s.changes[i + 1].first - s.changes[i].first);
  EXPECT_EQ(s.changes.back().second, 0) << "a group still busy at the end";
  return sum / ns_per_cycle;
}

std::string temp_path(const std::string& name) {
  return testing::TempDir() + "vcd_signals_" + std::to_string(getpid()) + "_" + name;
}

std::string basename_of(const std::string& name) {
  return name.substr(name.rfind('.') + 1);
}

std::string report_text(const RunConfig& config, const Workload& workload, const SimRunResult& r) {
  ReportOptions options;
  options.include_wall_time = false;
  return run_report(config, workload, r, options).dump(1);
}

// One run with the VCD (and the trace, if given) and one without either: the same report.
SimRunResult run_with_vcd(const RunConfig& config, const Workload& workload, const std::string& vcd,
                          TraceRecorder* trace) {
  SimOptions options;
  options.vcd_path = vcd;
  const SimRunResult with = run_sim(config, workload, trace, options);
  EXPECT_FALSE(with.deadlock) << with.deadlock_report;
  const SimRunResult without = run_sim(config, workload);
  EXPECT_EQ(with.total_cycles, without.total_cycles);
  EXPECT_EQ(report_text(config, workload, with), report_text(config, workload, without))
      << "the VCD moved the schedule";
  return with;
}

TEST_F(SimTest, VcdNamesEverySignalInOneSchemeWithEveryStageAndPortGroup) {
  const RunConfig config = load_config("drone", {}, 1);
  const Workload workload = make_workload(config);
  const std::string path = temp_path("signals.vcd");
  TraceRecorder trace(true, TraceWindow{});
  const SimRunResult sim = run_with_vcd(config, workload, path, &trace);
  const std::map<std::string, Signal> vcd = read_vcd(path);
  ASSERT_FALSE(vcd.empty());
  const auto ns_per_cycle = static_cast<std::int64_t>(1000 / config.architecture.clock_mhz);

  std::set<std::string> parts = {"sampling",        "neighbor_search", "grid_search_engine",
                                 "collision_check", "tree_refinement", "accelerator"};
  for (const MemoryStats& m : sim.memories) parts.insert(basename_of(m.name));
  const std::regex scheme(R"(([a-z_]+)(\.[A-Za-z0-9_+-]+)+\.(busy|occupancy))");
  for (const auto& [name, s] : vcd) {
    if (name == "accelerator.tree_size") continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(name, m, scheme)) << name;
    EXPECT_EQ(parts.count(m[1]), 1u) << name << ": no such part";
    for (const auto& c : s.changes) EXPECT_GE(c.second, 0) << name << " shows x at " << c.first;
  }
  EXPECT_EQ(vcd.count("accelerator.tree_size"), 1u);
  EXPECT_EQ(vcd.count("accelerator.cc_requests.occupancy"), 1u);
  EXPECT_EQ(vcd.count("collision_check.cc_check_points.occupancy"), 1u);

  // A busy signal per port group of every built memory: its ports issuing, cycle by cycle, add
  // up to the group's accesses.
  ASSERT_GE(sim.memories.size(), 3u);
  for (const MemoryStats& m : sim.memories) {
    for (const BankStats& g : m.banks) {
      const std::string name = basename_of(m.name) + "." + g.name + ".busy";
      ASSERT_EQ(vcd.count(name), 1u) << name;
      const Signal& s = vcd.at(name);
      EXPECT_LE(s.most(), m.ports) << name;
      EXPECT_EQ(cycles_weighted(s, ns_per_cycle), g.reads + g.writes) << name;
    }
  }

  // Every stage of every lane and unit.
  for (int l = 0; l < config.architecture.neighbor_search.lanes; ++l)
    for (const char* stage : {"lookup", "collect", "distance", "steer"})
      EXPECT_EQ(vcd.count("neighbor_search.ns_lane" + std::to_string(l) + "." + stage + ".busy"),
                1u)
          << l << " " << stage;
  for (int u = 0; u < config.architecture.collision_check.units; ++u)
    for (const char* stage : {"kinematics", "cells", "collect", "collector", "load", "sat"})
      EXPECT_EQ(vcd.count("collision_check.cc_unit" + std::to_string(u) + "." + stage + ".busy"),
                1u)
          << u << " " << stage;
  for (const char* stage : {"dedup", "ns_distance0"})
    EXPECT_EQ(vcd.count(std::string("neighbor_search.") + stage + ".busy"), 1u) << stage;
  for (const char* stage : {"refine", "tree-update"})
    EXPECT_EQ(vcd.count(std::string("tree_refinement.") + stage + ".busy"), 1u) << stage;
  // Every unit of the report, under its module.
  for (const UnitStats& u : sim.units) {
    int found = 0;
    for (const char* module : {"sampling", "neighbor_search", "grid_search_engine",
                               "collision_check", "tree_refinement"})
      found += static_cast<int>(vcd.count(std::string(module) + "." + u.name + ".busy"));
    EXPECT_EQ(found, 1) << u.name;
  }
  // Every thread of the trace is a busy signal of its module, and was busy.
  std::map<int, std::string> process, thread;
  const nlohmann::ordered_json events = trace.to_json(config.architecture.clock_mhz)["traceEvents"];
  for (const auto& e : events) {
    if (e["ph"] != "M") continue;
    std::string name = e["args"]["name"];
    if (e["name"] == "process_name") process[e["pid"].get<int>()] = name;
    if (e["name"] == "thread_name") thread[e["tid"].get<int>()] = name.substr(0, name.find(" #"));
  }
  std::set<std::string> stages;
  for (const auto& e : events)
    if (e["ph"] == "X")
      stages.insert(process.at(e["pid"].get<int>()) + "." + thread.at(e["tid"].get<int>()));
  ASSERT_GE(stages.size(), 20u);
  for (const std::string& s : stages) {
    ASSERT_EQ(vcd.count(s + ".busy"), 1u) << s;
    EXPECT_GE(vcd.at(s + ".busy").most(), 1) << s << " never busy";
  }
  // Several refiners serve one stage: its signal counts them.
  EXPECT_GE(vcd.at("tree_refinement.refine.busy").most(), 2);
  std::remove(path.c_str());
}

TEST_F(SimTest, EveryMemoryPortGroupsBusySignalToggles) {
  // The ViperX 300 uses every port group (the drone's obstacles never fill an obstacle-grid
  // entry, so it never reads the Linked Memory); a short run is enough.
  const RunConfig config = load_config("viperx300", {{"planner.max_iterations", "1500"}}, 1);
  const Workload workload = make_workload(config);
  const std::string path = temp_path("ports.vcd");
  const SimRunResult sim = run_with_vcd(config, workload, path, nullptr);
  const std::map<std::string, Signal> vcd = read_vcd(path);
  const auto ns_per_cycle = static_cast<std::int64_t>(1000 / config.architecture.clock_mhz);
  int groups = 0;
  for (const MemoryStats& m : sim.memories) {
    for (const BankStats& g : m.banks) {
      ++groups;
      const std::string name = basename_of(m.name) + "." + g.name + ".busy";
      ASSERT_EQ(vcd.count(name), 1u) << name;
      const Signal& s = vcd.at(name);
      EXPECT_GE(s.changes.size(), 3u) << name << " never toggles";  // 0, busy, 0
      EXPECT_GE(s.most(), 1) << name;
      EXPECT_EQ(cycles_weighted(s, ns_per_cycle), g.reads + g.writes) << name;
    }
  }
  EXPECT_EQ(groups, 6);  // tree; node grid and linked; obstacle grid and linked; OBBs
  std::remove(path.c_str());
}

}  // namespace
}  // namespace scalempa::simtest
