#include "top/report/run_report.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <sstream>

#include "models/power/power_model.h"
#include "plumbing/ported_memory.h"
#include "top/report/critical_path_report.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

// A memory with a backing store: its caches' hits and misses, per port group and in total, and
// the bytes its backing channel moved (their energy at the tech table's offchip_byte).
Json cache_json(const MemoryStats& m, const ArchitectureConfig& a) {
  CacheStats total{"total"};
  Json groups = Json::array();
  const auto one = [](const CacheStats& c) {
    return Json{{"group", c.group},
                {"hits", c.hits},
                {"misses", c.misses},
                {"hit_rate", c.hit_rate()},
                {"writebacks", c.writebacks},
                {"unaddressed", c.unaddressed},
                {"backing_bytes", c.backing_bytes}};
  };
  for (const CacheStats& c : m.caches) {
    groups.push_back(one(c));
    total.hits += c.hits;
    total.misses += c.misses;
    total.writebacks += c.writebacks;
    total.unaddressed += c.unaddressed;
    total.backing_bytes += c.backing_bytes;
  }
  Json j = one(total);
  j.erase("group");
  j["offchip_pj_per_byte"] = a.tech.offchip_byte.energy_pj;
  j["groups"] = groups;
  return j;
}

double ms(std::int64_t cycles, double mhz) {
  return static_cast<double>(cycles) / (mhz * 1000.0);
}

double per_iteration(double total, std::int64_t iterations) {
  return iterations > 0 ? total / static_cast<double>(iterations) : 0.0;
}

// The `area` and `power` sections: the design that was built (every part's inventory), the
// actions the parts counted, the technology table the config names.
void add_area_and_power(const RunConfig& config, const Workload& workload, const SimRunResult& sim,
                        Json& report) {
  const ArchitectureConfig& a = config.architecture;
  const AreaResult& area = sim.area;
  RunActivity act;
  act.operations = sim.operations;
  // The memory subsystems' banks and the modules' read-only tables.
  for (const auto* group : {&sim.memories, &sim.rom_banks}) {
    for (const MemoryStats& m : *group)
      PortedMemory::add_activity(m.name, m.banks, m.caches, act.banks);
  }
  for (const FifoStats& f : sim.fifos) act.fifos.push_back({f.name, f.writes, f.reads});
  act.cycles = sim.total_cycles;
  act.clock_mhz = a.clock_mhz;
  const EnergyResult energy = evaluate_energy(area, a.tech, act);
  const auto plans = static_cast<std::int64_t>(sim.tasks.size());
  Json area_j = area_json(area, energy, plans);
  // The capacities the timed model does not enforce: say whether the workload fitted them.
  int largest_tree = 0;
  for (const SimTaskResult& t : sim.tasks) largest_tree = std::max(largest_tree, t.plan.nodes);
  std::size_t most_obstacles = 0;
  for (const Task& t : workload.tasks.tasks)
    most_obstacles = std::max(most_obstacles, t.obstacles.size());
  area_j["capacity"] = {{"exploration_tree_nodes", a.memories.exploration_tree.nodes},
                        {"largest_tree", largest_tree},
                        {"tree_fits", largest_tree <= a.memories.exploration_tree.nodes},
                        {"obstacle_obb_entries", a.memories.obstacle_obb.entries},
                        {"most_obstacles", most_obstacles},
                        {"obstacles_fit", most_obstacles <= static_cast<std::size_t>(
                                                                a.memories.obstacle_obb.entries)}};
  report["area"] = area_j;
  report["power"] = power_json(energy, plans);
  report["power"]["actions"] = sim.actions;
}

}  // namespace

Json run_report(const RunConfig& config, const Workload& workload, const SimRunResult& sim,
                const ReportOptions& options) {
  const double mhz = config.architecture.clock_mhz;
  std::vector<PlanResult> plans;
  for (const SimTaskResult& t : sim.tasks) plans.push_back(t.plan);
  Json report = plan_report("run", "accelerator", config, workload, plans, options);

  // Budget runs (planner.termination: budget) do the same work in every design, so their
  // figures per iteration are the iso-work comparison.
  const bool budget = config.planner.budget();
  std::int64_t iterations = 0;
  for (const SimTaskResult& t : sim.tasks) iterations += t.plan.iterations;
  RealDistribution latency;
  IntDistribution batches;
  Json& tasks = report["tasks"];
  for (std::size_t i = 0; i < sim.tasks.size(); ++i) {
    const SimTaskResult& t = sim.tasks[i];
    Json& tj = tasks[i];
    Json path = tj["path"];
    tj.erase("path");
    tj["cycles"] = t.cycles;
    tj["latency_ms"] = ms(t.cycles, mhz);
    tj["batch_latency_ms"] = {{"p50", ms(t.batch_cycles.quantile(0.5), mhz)},
                              {"p99", ms(t.batch_cycles.quantile(0.99), mhz)}};
    if (budget) tj["cycles_per_iteration"] = per_iteration(t.cycles, t.plan.iterations);
    // The task's own actions, accesses and pushes, its clock and leakage over its own cycles.
    tj["energy_uj"] =
        evaluate_energy(sim.area, config.architecture.tech, t.activity).total_pj() * 1e-6;
    tj["path"] = path;
    latency.add(ms(t.cycles, mhz));
    batches.merge(t.batch_cycles);
  }
  Json& s = report["summary"];
  s["latency_ms"] = {
      {"mean", latency.mean()}, {"p50", latency.quantile(0.5)}, {"p99", latency.quantile(0.99)}};
  s["batch_latency_ms"] = {{"p50", ms(batches.quantile(0.5), mhz)},
                           {"p99", ms(batches.quantile(0.99), mhz)}};
  s["cycles"] = sim.total_cycles;
  if (sim.deadlock) s["deadlock"] = sim.deadlock_report;

  const double total = static_cast<double>(std::max<std::int64_t>(1, sim.total_cycles));
  Json fifos = Json::array();
  for (const FifoStats& f : sim.fifos) fifos.push_back(FifoStats::table().to_json(f));
  report["fifos"] = fifos;

  // Bounds: a unit class cannot finish its work faster than its busy cycles spread over all its
  // units; a memory not faster than its busiest port group's accesses spread over its ports.
  std::map<std::string, std::pair<std::int64_t, int>> by_kind;
  Json units = Json::array();
  for (const UnitStats& u : sim.units) {
    units.push_back(UnitStats::table().to_json(u));
    by_kind[u.kind].first += u.busy_cycles;
    by_kind[u.kind].second += 1;
  }
  report["units"] = units;
  Json memories = Json::array();
  Json compute = Json::object(), memory = Json::object();
  std::string binding;
  double bound = 0, compute_bound = 0, memory_bound = 0;
  for (const auto& [kind, v] : by_kind) {
    const double b = static_cast<double>(v.first) / v.second;
    compute[kind] = b;
    if (b > compute_bound) compute_bound = b;
    if (b > bound) {
      bound = b;
      binding = kind;
    }
  }
  for (const MemoryStats& m : sim.memories) {
    // Each port group (a hash memory's Grid and Linked Memory) has its own ports: the memory
    // cannot be faster than its busiest group's accesses spread over them.
    std::int64_t busiest = 0;
    for (const BankStats& b : m.banks) busiest = std::max(busiest, b.reads + b.writes);
    const double b = static_cast<double>(busiest) / m.ports;
    memories.push_back(MemoryStats::table().to_json(m));
    if (!m.caches.empty()) memories.back()["cache"] = cache_json(m, config.architecture);
    memory[m.name] = b;
    if (b > memory_bound) memory_bound = b;
    if (b > bound) {
      bound = b;
      binding = m.name;
    }
  }
  report["memories"] = memories;
  // Resources within 10% of the binding one bind with it: a balanced design (the obstacle grid's
  // ports against the cell generators that feed them) gains little from doubling only one.
  std::vector<std::pair<double, std::string>> close;
  for (const Json* group : {&compute, &memory}) {
    for (const auto& [name, b] : group->items()) {
      if (b.get<double>() >= 0.9 * bound) close.emplace_back(-b.get<double>(), name);
    }
  }
  std::sort(close.begin(), close.end());
  Json co_binding = Json::array();
  for (const auto& c : close) co_binding.push_back(c.second);
  // Beside what binds throughput, what sets the latency: the parts with a tenth of the critical
  // path or more, and the efficiency against the larger of the two bounds.
  Json path = critical_path_json(sim.critical_path);
  if (!options.batch_paths) path.erase("batches");
  const double dependence = path["dependence_bound_cycles"].get<double>();
  report["bounds"] = {{"simulated_cycles", sim.total_cycles},
                      {"compute_bound_cycles", compute_bound},
                      {"memory_bound_cycles", memory_bound},
                      {"dependence_bound_cycles", dependence},
                      {"binding_resource", binding},
                      {"co_binding", co_binding},
                      {"latency_critical", path["latency_critical"]},
                      {"schedule_efficiency", bound / total},
                      {"latency_aware_efficiency", std::max(bound, dependence) / total},
                      {"compute", compute},
                      {"memory", memory}};
  report["critical_path"] = std::move(path);
  add_area_and_power(config, workload, sim, report);
  if (budget) {
    // Over all tasks' cycles (energy) and iterations. (`s` may dangle by now: the report's
    // members moved as sections were added.)
    const double energy = report["power"]["energy_uj"].get<double>();
    Json& summary = report["summary"];
    summary["cycles_per_iteration"] = per_iteration(sim.total_cycles, iterations);
    summary["energy_uj_per_iteration"] = per_iteration(energy, iterations);
  }
  if (options.include_wall_time) {
    report["host"] = {
        {"wall_seconds", sim.wall_seconds},
        {"iterations_per_second",
         sim.wall_seconds > 0
             ? report["stats"][PlanStats::table().of(&PlanStats::iterations).json_key()]
                       .get<double>() /
                   sim.wall_seconds
             : 0.0}};
  }
  return report;
}

std::string run_summary_text(const Json& report) {
  std::ostringstream o;
  const Json& s = report["summary"];
  o << std::fixed << std::setprecision(4);
  o << "accelerator on " << report["workload"]["robot"].get<std::string>() << ": "
    << s["tasks"].get<int>() << " tasks, success rate " << s["success_rate"].get<double>()
    << ", mean path cost " << s["path_cost"].get<double>() << "\n  latency: mean "
    << s["latency_ms"]["mean"].get<double>() << " ms, p50 " << s["latency_ms"]["p50"].get<double>()
    << " ms, p99 " << s["latency_ms"]["p99"].get<double>() << " ms; batch p50 "
    << s["batch_latency_ms"]["p50"].get<double>() << " ms, p99 "
    << s["batch_latency_ms"]["p99"].get<double>() << " ms\n";
  if (s.value("termination", "") == "budget") {
    o << std::setprecision(1) << "  budget: " << s["budget_iterations"].get<long long>()
      << " iterations per task; " << s["cycles_per_iteration"].get<double>()
      << " cycles per iteration, " << std::setprecision(3)
      << 1e3 * s["energy_uj_per_iteration"].get<double>() << " nJ per iteration\n";
  }
  const Json& b = report["bounds"];
  o << std::setprecision(0) << "  cycles: " << b["simulated_cycles"].get<long long>()
    << " simulated, bounds " << b["compute_bound_cycles"].get<double>() << " compute / "
    << b["memory_bound_cycles"].get<double>()
    << " memory; binding: " << b["binding_resource"].get<std::string>() << std::setprecision(3)
    << " (schedule efficiency " << b["schedule_efficiency"].get<double>() << ")";
  if (b["co_binding"].size() > 1) {
    o << "; binding with it (within 10%):";
    for (std::size_t i = 1; i < b["co_binding"].size(); ++i)
      o << " " << b["co_binding"][i].get<std::string>();
  }
  o << "\n";
  if (report.contains("critical_path")) o << critical_path_text(report["critical_path"]);
  if (report.contains("host")) {
    o << std::setprecision(2) << "  host: " << report["host"]["wall_seconds"].get<double>()
      << " s, " << std::setprecision(0) << report["host"]["iterations_per_second"].get<double>()
      << " iterations/s\n";
  }
  if (report.contains("area") && report.contains("power")) {
    const Json& a = report["area"];
    const Json& p = report["power"];
    // The word is named only when it is not the paper's 16 bits.
    const int word = a.value("word_bits", 16);
    const std::string words = word == 16 ? "" : ", " + std::to_string(word) + "-bit words";
    o << std::setprecision(4) << "  area (" << a["tech"].get<std::string>() << ", built for "
      << a["built_for_dof"].get<int>() << " DOF" << words << "): " << a["total_mm2"].get<double>()
      << " mm2, SRAM " << std::setprecision(1) << a["sram_kb"].get<double>() << " KB, "
      << a["multipliers"].get<long long>() << " multipliers, " << a["adders"].get<long long>()
      << " adders, " << a["comparators"].get<long long>() << " comparators; compute "
      << 100 * a["compute_share"].get<double>() << "% / buffers "
      << 100 * a["buffers_share"].get<double>() << "%\n";
    o << "  power: " << std::setprecision(2) << p["total_mw"].get<double>() << " mW (dynamic "
      << p["dynamic_mw"].get<double>() << ", clock " << p["clock_mw"].get<double>() << ", leakage "
      << p["leakage_mw"].get<double>() << "), " << std::setprecision(3)
      << p["energy_uj_per_plan"].get<double>() << " uJ per plan, " << std::setprecision(0)
      << p["plans_per_joule"].get<double>() << " plans/J, " << std::setprecision(1)
      << a["plans_per_second_per_mm2"].get<double>() << " plans/s/mm2\n";
    o << "    module                            area mm2   share    SRAM KB   power mW   share\n";
    for (std::size_t i = 0; i < a["modules"].size(); ++i) {
      const Json& am = a["modules"][i];
      const Json& pm = p["modules"][i];
      o << "    " << std::left << std::setw(32) << am["name"].get<std::string>() << std::right
        << std::setw(10) << std::setprecision(4) << am["mm2"].get<double>() << std::setw(7)
        << std::setprecision(2) << 100 * am["share"].get<double>() << "%" << std::setw(11)
        << std::setprecision(1) << am["sram_kb"].get<double>() << std::setw(11)
        << std::setprecision(2) << pm["mw"].get<double>() << std::setw(7)
        << 100 * pm["share"].get<double>() << "%\n";
    }
    const Json& c = a["capacity"];
    if (!c["tree_fits"].get<bool>()) {
      o << "  WARNING: a tree of " << c["largest_tree"].get<int>()
        << " nodes outgrew the Exploration Tree Memory (" << c["exploration_tree_nodes"].get<int>()
        << " nodes, architecture.memories.exploration_tree.nodes)\n";
    }
    if (!c["obstacles_fit"].get<bool>()) {
      o << "  WARNING: a task of " << c["most_obstacles"].get<long long>()
        << " obstacles outgrew the Obstacle OBB Memory (" << c["obstacle_obb_entries"].get<int>()
        << " entries, architecture.memories.obstacle_obb.entries)\n";
    }
  }
  if (s.contains("deadlock")) o << "  DEADLOCK: " << s["deadlock"].get<std::string>();
  return o.str();
}

}  // namespace scalempa
