// Single resolution (planner.features.multi_resolution: false): the timed model still plans what
// the software grid planner plans, and its nearest lookups' ring expansion is time. A finer cell
// makes more queries miss and each miss probe more cells, and those probes bind: the run costs
// more cycles per iteration, at the same iteration budget.
#include <string>
#include <vector>

#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

Overrides single_resolution(const std::string& cell) {
  Overrides o = {{"planner.features.multi_resolution", "false"}};
  if (!cell.empty()) o["planner.node_grid.finest_cell"] = cell;
  return o;
}

// The drone at its default cell and at a quarter of it (where misses scan many rings), and the
// 7-DOF arm, whose empty cells are most of its lookups.
TEST_F(SimTest, SingleResolutionSimulatedPlanEqualsSoftwarePlan) {
  for (const auto& [robot, cell] : std::vector<std::pair<std::string, std::string>>{
           {"drone", ""}, {"drone", "5"}, {"baxter", ""}}) {
    SCOPED_TRACE(robot + " cell " + cell);
    fresh_context();
    const RunConfig config = load_config(robot, single_resolution(cell), robot == "drone" ? 3 : 2);
    const Workload workload = make_workload(config);
    const SimRunResult sim = run_sim(config, workload);
    ASSERT_FALSE(sim.deadlock) << sim.deadlock_report;
    const std::vector<PlanResult> sw = run_software(config, workload);
    expect_same_plans(plans_of(sim), sw);
    std::int64_t misses = 0;
    for (const PlanResult& p : sw) {
      EXPECT_GT(p.nodes, 10);
      misses += p.stats.nn_queries - p.stats.nn_hits;
    }
    EXPECT_GT(misses, 0);  // ring expansions happened
  }
}

double cycles_per_iteration(const std::string& cell) {
  fresh_context();
  Overrides o = single_resolution(cell);
  o["planner.termination"] = "budget";
  o["planner.max_iterations"] = "400";
  const RunConfig config = load_config("baxter", o, 1);
  const SimRunResult sim = run_sim(config, make_workload(config));
  EXPECT_FALSE(sim.deadlock) << sim.deadlock_report;
  std::int64_t iterations = 0;
  for (const SimTaskResult& t : sim.tasks) iterations += t.plan.iterations;
  EXPECT_EQ(iterations, 400);
  return static_cast<double>(sim.total_cycles) / static_cast<double>(iterations);
}

TEST_F(SimTest, SingleResolutionFinerCellCostsMoreCycles) {
  // 1 rad (the config's own, 10 x stride) and half of it: 2^7 times the cells.
  const double coarse = cycles_per_iteration("1.0");
  const double fine = cycles_per_iteration("0.5");
  EXPECT_GT(fine, 1.5 * coarse) << "coarse " << coarse << ", fine " << fine;
}

}  // namespace
}  // namespace scalempa::simtest
