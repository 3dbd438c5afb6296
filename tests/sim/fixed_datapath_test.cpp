// The fixed-point datapath (architecture.datapath.format: fixed; issue 13): the timed model
// plans exactly what the software grid planner plans with the same arithmetic (configuration
// words, distances and costs on them, the table kinematics, the conservative SAT), at the
// paper's 16 bits and at 12, on the drone and the ViperX 300; every solved path, of words from
// the rounded start to the rounded goal, re-checks collision-free with FCL in double precision
// at ten times the planner's check-point density; and the width changes what is planned.
#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "models/util/input_error.h"
#include "tests/models/fcl_path_check.h"
#include "tests/sim/sim_fixture.h"

namespace scalempa::simtest {
namespace {

Overrides fixed(int bits) {
  return {{"architecture.datapath.format", "fixed"},
          {"architecture.datapath.bits", std::to_string(bits)}};
}

using Param = std::tuple<std::string, int>;  // robot, bits
class FixedDatapathTest : public SimTest, public testing::WithParamInterface<Param> {};

TEST_P(FixedDatapathTest, SimulatedPlanEqualsSoftwarePlanAndPathsRecheckFree) {
  const auto& [robot, bits] = GetParam();
  const RunConfig config = load_config(robot, fixed(bits), 2);
  ASSERT_TRUE(config.planner.datapath.fixed());
  const Workload workload = make_workload(config);
  const std::vector<PlanResult> sw = expect_sim_plans_as_software(config, workload);
  const ConfigWords words(workload.robot, bits);
  EXPECT_GT(expect_solved_paths_free(workload.robot, workload.tasks.tasks, sw,
                                     config.planner.resolution(), 10, &words),
            0);
}

INSTANTIATE_TEST_SUITE_P(Widths, FixedDatapathTest,
                         testing::Combine(testing::Values("drone", "viperx300", "rozum", "baxter"),
                                          testing::Values(16, 12)),
                         [](const testing::TestParamInfo<Param>& i) {
                           return std::get<0>(i.param) + "_" + std::to_string(std::get<1>(i.param));
                         });

// 12-bit words call more check points colliding than double precision does, so the plan moves
// at once. 32-bit words are close to double: the first task's tree starts as double's, its first
// 50 nodes the same within a few ulps (2^-29 here), and then parts from it, since a decision
// that double precision takes at a tie (a motion a whole number of check steps long, say) can
// fall either way by an ulp.
TEST_F(SimTest, FixedDatapathWidthChangesWhatIsPlanned) {
  const RunConfig base = load_config("viperx300", {}, 1);
  const Workload w = make_workload(base);
  const PlanResult exact = run_software(base, w).front();
  const PlanResult narrow = run_software(load_config("viperx300", fixed(12), 1), w).front();
  const PlanResult wide = run_software(load_config("viperx300", fixed(32), 1), w).front();
  const auto same_prefix = [&](const PlanResult& r) {
    std::size_t n = 0;
    while (n < std::min(r.tree_q.size(), exact.tree_q.size()) &&
           r.tree_parent[n] == exact.tree_parent[n] &&
           (r.tree_q[n] - exact.tree_q[n]).cwiseAbs().maxCoeff() < 1e-6)
      ++n;
    return n;
  };
  EXPECT_LT(same_prefix(narrow), 10u);
  EXPECT_GE(same_prefix(wide), 50u);
  EXPECT_NE(wide.tree_q[1], exact.tree_q[1]);  // the words are not double's values
}

// The kinematics' sine ROMs are read once per sine and once per cosine: 2 D reads per check
// point, shared by the units that computed them; the drone reads none, float has no ROM.
TEST_F(SimTest, FixedKinematicsReadsItsSineTableTwicePerJointAndCheckPoint) {
  for (const std::string robot : {"viperx300", "drone"}) {
    const RunConfig config = load_config(robot, fixed(16), 1);
    const Workload w = make_workload(config);
    const SimRunResult sim = run_sim(config, w);
    std::int64_t points = 0, reads = 0;
    for (const SimTaskResult& t : sim.tasks) points += t.plan.stats.check_points;
    for (const MemoryStats& m : sim.rom_banks)
      for (const BankStats& b : m.banks) reads += b.reads;
    EXPECT_GT(points, 0);
    EXPECT_EQ(reads, robot == "drone" ? 0 : 2 * w.robot.dof() * points) << robot;
  }
  const RunConfig plain = load_config("viperx300", {}, 1);
  EXPECT_TRUE(run_sim(plain, make_workload(plain)).rom_banks.empty());
}

TEST_F(SimTest, OnlyAFixedDatapathTakesAnotherWidth) {
  EXPECT_THROW(load_config("drone", {{"architecture.datapath.bits", "12"}}, 1), InputError);
  EXPECT_THROW(load_config("drone", fixed(40), 1), InputError);
  EXPECT_EQ(load_config("drone", {}, 1).planner.datapath.format, "float");
}

}  // namespace
}  // namespace scalempa::simtest
