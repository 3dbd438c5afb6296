// Config values that multiply work or memory are bounded before the work starts, and check-config
// applies the same bounds as run and plan: the dense obstacle grid's cells and the cells the
// obstacle grid visits (planner.obstacle_grid.cell, planner.features.hashing), the obstacle boxes
// a generated workload holds (workload.tasks x workload.obstacles) and the collision tests of one
// start or goal search (workload.max_tries x workload.obstacles); and the task's time limit stops
// an obstacle grid while it is built. Each CLI case is a reproduction that used to run on (past
// 20 s, or past 6 GB) and must now end at once with one error line.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/grid/obstacle_grid.h"
#include "models/planning/planner.h"
#include "models/planning/planning_bounds.h"
#include "models/robot/robot_loader.h"
#include "models/util/input_error.h"
#include "models/workload/task_generator.h"
#include "tests/models/cli_harness.h"

namespace scalempa {
namespace {

using namespace cli_harness;

// Far more than the commands need once bounded; far less than they took before.
constexpr double kTimeout = 15;

// `scalempa COMMAND configs/drone.yaml [report] SETS`: one error line naming each of `keys`, exit
// 2, within kTimeout, and no report left behind.
void expect_rejected(const std::string& command, const std::vector<std::string>& sets,
                     const std::vector<std::string>& keys) {
  TempDir dir("scalempa-growth");
  std::vector<std::string> args{command, config("drone")};
  if (command == "plan") args.insert(args.end(), {"--planner", "grid"});
  if (command != "check-config") args.insert(args.end(), {"--report", dir.str("r.json")});
  for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
  const ProcResult r = scalempa(args, kTimeout);
  SCOPED_TRACE(command_line(args));
  ASSERT_FALSE(r.timed_out) << r.describe();
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(error_line_problem(r.err, command_sources(args)), "") << r.err;
  for (const std::string& k : keys)
    EXPECT_NE(r.err.find(k), std::string::npos) << k << ": " << r.err;
  EXPECT_TRUE(entries(dir.path()).empty()) << join(entries(dir.path()));
}

const std::vector<std::string> kDenseMillimetre = {
    "planner.features.hashing=false", "planner.obstacle_grid.cell=0.001", "planner.time_limit_s=5"};

// The reproduction: a dense grid of the obstacles' bounding box at 1 mm cells (about
// 4e15 cells of the 160^3 workspace); `plan` ran past 20 s and `run` past 40 s in the
// ObstacleGrid constructor, and check-config accepted it.
TEST(GrowthBounds, DenseMillimetreGridIsRejectedByEveryCommand) {
  for (const char* command : {"check-config", "plan", "run"})
    expect_rejected(command, kDenseMillimetre,
                    {"planner.obstacle_grid.cell", "planner.features.hashing", "dense grid"});
}

// The hashed grid with the same cell: one obstacle's AABB covers about 1e11 cells, which the
// grid would visit (the OBB test rejecting most) before its memory fills.
TEST(GrowthBounds, HashedGridOfTinyCellsIsRejected) {
  for (const char* command : {"check-config", "plan"})
    expect_rejected(command, {"planner.obstacle_grid.cell=0.001", "workload.tasks=2"},
                    {"planner.obstacle_grid.cell", "for the grid to visit"});
}

// The reproduction: every value within its documented range, 1e9 obstacle boxes; this
// passed 6 GB in 18 s.
TEST(GrowthBounds, WorkloadOfAThousandMillionBoxesIsRejectedByEveryCommand) {
  for (const char* command : {"check-config", "plan", "run"})
    expect_rejected(
        command, {"workload.workspace=100000", "workload.obstacles=10000", "workload.tasks=100000"},
        {"workload.tasks", "workload.obstacles", "obstacle boxes"});
}

// The bounds themselves: a config the checks accept stays accepted (the default drone, hashed and
// dense), and the per-task check is what rejects (task 0 named).
TEST(GrowthBounds, ObstacleGridBoundsAcceptTheDefaultsAndNameTheTask) {
  const Robot drone = Robot::from_spec(load_robot_spec("drone", SCALEMPA_CONFIGS), 160);
  GeneratorOptions o;
  o.obstacles = 40;
  o.tasks = 3;
  const TaskSet set = generate_tasks(drone, o);
  PlannerConfig p;
  for (bool hashing : {true, false}) {
    p.features.hashing = hashing;
    for (const Task& t : set.tasks) EXPECT_NO_THROW(check_obstacle_grid_bounds(p, drone, t));
  }
  p.features.hashing = false;
  p.obstacle_grid.cell = 0.05;  // (160 / 0.05)^3: 3e10 cells
  try {
    check_obstacle_grid_bounds(p, drone, set.tasks[0]);
    ADD_FAILURE() << "a dense grid of 3e10 cells was accepted";
  } catch (const KeyError& e) {
    EXPECT_EQ(e.key(), "planner.obstacle_grid.cell");
    EXPECT_NE(e.problem().find("task 0"), std::string::npos) << e.problem();
  }
  // With the automatic cell the dense grid's key is hashing's.
  p.obstacle_grid.cell = 0;
  const ObstacleGridExtent e = obstacle_grid_extent(
      set.tasks[0].obstacles, obstacle_cell_side(drone, set.tasks[0].obstacles, p.obstacle_grid));
  EXPECT_LE(e.bounding_cells, kMaxDenseGridCells);
  EXPECT_GT(e.bounding_cells, 1);
  EXPECT_GE(e.obstacle_cells, static_cast<double>(set.tasks[0].obstacles.size()));
}

// A start that cannot be found ends within kMaxStartGoalTests collision tests, not after
// workload.max_tries draws over every obstacle: 1e7 draws against 20,000 boxes filling a
// 10^3 workspace.
TEST(GrowthBounds, StartSearchEndsWithinItsCollisionTests) {
  const Robot drone = Robot::from_spec(load_robot_spec("drone", SCALEMPA_CONFIGS), 10);
  GeneratorOptions o;
  o.obstacles = 20000;
  o.tasks = 1;
  o.max_tries = 10000000;
  try {
    (void)generate_task(drone, o, 0);
    ADD_FAILURE() << "a start was found among 20000 boxes in a 10^3 workspace";
  } catch (const KeyError& e) {
    EXPECT_EQ(e.key(), "workload.obstacles");
    const std::string draws =
        std::to_string(static_cast<long long>(kMaxStartGoalTests / o.obstacles));
    EXPECT_NE(e.problem().find("found in " + draws + " tries"), std::string::npos) << e.problem();
    EXPECT_NE(e.problem().find("collision tests"), std::string::npos) << e.problem();
  }
}

// One axis-aligned box of 64^3 cells: built whole without a deadline, stopped (timed_out, not
// ok) with one that has passed, for the dense and the hashed store alike.
TEST(GrowthBounds, ObstacleGridStopsAtTheTaskDeadline) {
  Obb box;
  box.center = Vec3(32, 32, 32);
  box.half_extents = Vec3(31.5, 31.5, 31.5);
  box.rotation = Mat3::Identity();
  ObstacleGridConfig cfg;
  cfg.entries = 1 << 19;  // the whole box fits the hashed memory
  for (bool hashing : {false, true}) {
    SCOPED_TRACE(hashing ? "hashed" : "dense");
    const ObstacleGrid whole({box}, cfg, 1.0, hashing);
    EXPECT_TRUE(whole.ok());
    EXPECT_FALSE(whole.timed_out());
    const ObstacleGrid stopped({box}, cfg, 1.0, hashing, Deadline(1e-9));
    EXPECT_TRUE(stopped.timed_out());
    EXPECT_FALSE(stopped.ok());
  }
}

// The grid planner's task whose grid build runs into the time limit ends `time_limit` (not
// `memory_full`, and without planning).
TEST(GrowthBounds, GridPlannerEndsTimeLimitWhenItsGridTimesOut) {
  const Robot drone = Robot::from_spec(load_robot_spec("drone", SCALEMPA_CONFIGS), 160);
  Task task;
  task.id = 0;
  Obb box;
  box.center = Vec3(0, 0, 0);
  box.half_extents = Vec3(20, 20, 20);
  box.rotation = Mat3::Identity();
  task.obstacles = {box};
  task.start = Config::Constant(3, -60);
  task.goal = Config::Constant(3, 60);
  PlannerConfig p;
  p.stride = 2;
  p.features.hashing = false;
  p.obstacle_grid.cell = 0.5;  // 80^3 cells
  p.time_limit_s = 1e-9;
  const PlanResult r = make_planner("grid", p, drone)->plan(task, PlanOptions{});
  EXPECT_EQ(r.termination, "time_limit");
  EXPECT_EQ(r.iterations, 0);
}

// One long task used to be silent until it ended (a line came only per finished task): the ticker
// now says how long the current one has run, once the quiet first seconds are over. (This test
// waits for the first line, 5 s in.)
TEST(GrowthBounds, OneLongTaskPrintsProgressWhileItRuns) {
  TempDir dir("scalempa-growth");
  const std::vector<std::string> args{"plan",      config("drone"),
                                      "--planner", "ompl",
                                      "--report",  dir.str("r.json"),
                                      "--set",     "workload.tasks=1",
                                      "--set",     "planner.termination=budget",
                                      "--set",     "planner.max_iterations=10000000",
                                      "--set",     "planner.time_limit_s=5.5"};
  const ProcResult r = scalempa(args, kTimeout);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NE(r.err.find("scalempa: plan: 0/1 tasks, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" on the current one\n"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace scalempa
