// The Collision Check Module alone, with real Obstacle OBB and Obstacle Hash-grid Memories: the
// test plays Neighbor Search (it writes extensions and reads the neighbourhood jobs of free
// ones), Tree Refinement (it writes motion requests, reads the responses and the drops). Every
// verdict must be CollisionChecker::motion_free's for the same motion: the module cuts a motion
// into the same check points with the same swept margin, and only the order and time differ.
#include <map>
#include <string>
#include <vector>

#include "models/geometry/sat.h"
#include "models/planning/checker/brute_force_checker.h"
#include "models/planning/checker/grid_checker.h"
#include "modules/collision_check/collision_check_module.h"
#include "tests/sim/module_harness.h"

namespace scalempa::simtest {
namespace {

struct CheckBench {
  CheckBench(ModuleHarness& h, const std::string& variant)
      : module(builtin_variants().collision_check.find(variant).make("collision_check", h.ctx)),
        extensions(h.fifo<Extension>("extensions")),
        requests(h.fifo<MotionRequest>("requests")),
        responses(h.fifo<MotionResponse>("responses")),
        jobs(h.fifo<SearchJob>("jobs")),
        refinement(h.fifo<RefineMessage>("refinement")) {
    module->extensions(extensions);
    module->requests(requests);
    module->responses(responses);
    module->search_jobs(jobs);
    module->refinement(refinement);
    h.bind_memories(*module);
    h.start_task({module.get()});
  }
  std::unique_ptr<CollisionCheckIf> module;
  BoundedFifo<Extension>& extensions;
  BoundedFifo<MotionRequest>& requests;
  BoundedFifo<MotionResponse>& responses;
  BoundedFifo<SearchJob>& jobs;
  BoundedFifo<RefineMessage>& refinement;
};

// Motions out of the task's start (a tree's root): one stride along the first axis direction the
// software checker finds free, one into the nearest obstacle's centre, and the longest free part
// of that one (in twentieths), which ends next to the obstacle, so the obstacle grid has
// candidates for it.
struct Motions {
  Config start, free_end, colliding_end, grazing_end;
};

Motions motions_of(const ModuleHarness& h) {
  const Task& t = h.task.task;
  BruteForceChecker checker(h.workload.robot, t.obstacles, h.config.planner.resolution(),
                            h.config.planner.swept_margin);
  PlanStats unused;
  Motions m{t.start, t.start, t.start, t.start};
  bool found = false;
  for (int axis = 0; axis < t.start.size() && !found; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Config to = t.start;
      to[axis] += sign * h.config.planner.stride;
      if (checker.motion_free(t.start, to, unused)) {
        m.free_end = to;
        found = true;
        break;
      }
    }
  }
  EXPECT_TRUE(found) << "no free stride out of the start";
  double best = -1;
  for (const Obb& o : t.obstacles) {
    const double d = (Config(o.center) - t.start).norm();
    if (best < 0 || d < best) {
      best = d;
      m.colliding_end = o.center;
    }
  }
  EXPECT_FALSE(checker.motion_free(t.start, m.colliding_end, unused));
  for (int k = 19; k > 0; --k) {
    m.grazing_end = t.start + (k / 20.0) * (m.colliding_end - t.start);
    if (checker.motion_free(t.start, m.grazing_end, unused)) break;
  }
  EXPECT_TRUE(checker.motion_free(t.start, m.grazing_end, unused));
  return m;
}

Candidate extension(int index, const Config& x_new) {
  Candidate c;
  c.index = index;
  c.nearest = 0;  // the root: the task's start
  c.x_new = x_new;
  return c;
}

TEST_F(SimTest, CollisionCheckModuleRoutesExtensionsAndAnswersRequestsAsMotionFree) {
  for (const std::string variant : {"grid", "brute"}) {
    SCOPED_TRACE(variant);
    fresh_context();
    ModuleHarness h(load_config("drone", {}, 1));
    const Motions m = motions_of(h);
    CheckBench b(h, variant);
    // The brute variant links no obstacle grid, so none was built for it.
    EXPECT_EQ(h.has_memory("obstacle_hash_grid_memory"), variant == "grid");
    std::map<int, bool> verdict;
    SearchJob job;
    RefineMessage dropped;
    EXPECT_TRUE(h.run([&] {
      b.extensions.write({extension(0, m.free_end), {}});
      b.extensions.write({extension(1, m.colliding_end), {}});
      b.requests.write({m.start, m.colliding_end, 7});
      b.requests.write({m.start, m.free_end, 8});
      b.requests.write({m.free_end, m.start, 9});
      b.requests.write({m.start, m.grazing_end, 10});
      job = b.jobs.read();
      dropped = b.refinement.read();
      for (int i = 0; i < 4; ++i) {
        const MotionResponse r = b.responses.read();
        EXPECT_EQ(verdict.count(r.tag), 0u) << "tag " << r.tag << " answered twice";
        verdict[r.tag] = r.free;
      }
      h.ctx.clock.wait(10000);  // anything more it sends arrives by now
    }));
    EXPECT_EQ(job.kind, SearchJob::kNeighborhood);
    EXPECT_EQ(job.candidate.index, 0);
    EXPECT_TRUE(job.candidate.alive);
    EXPECT_TRUE(same_configs({job.candidate.x_new}, {m.free_end}));
    EXPECT_EQ(dropped.kind, RefineMessage::kDropped);
    EXPECT_EQ(dropped.candidate.index, 1);
    EXPECT_FALSE(dropped.candidate.alive);
    PlanStats unused;
    BruteForceChecker checker(h.workload.robot, h.task.task.obstacles,
                              h.config.planner.resolution(), h.config.planner.swept_margin);
    const std::map<int, bool> want = {{7, checker.motion_free(m.start, m.colliding_end, unused)},
                                      {8, checker.motion_free(m.start, m.free_end, unused)},
                                      {9, checker.motion_free(m.free_end, m.start, unused)},
                                      {10, checker.motion_free(m.start, m.grazing_end, unused)}};
    EXPECT_EQ(verdict, want);
    EXPECT_EQ(b.jobs.size() + b.refinement.size() + b.responses.size(), 0);
    EXPECT_EQ(h.task.stats.motions_checked, 6);
  }
}

// On a free motion every candidate of every check point is tested, in the module as in the
// software checker, so the SAT work is the same; the obstacle grid (T3) leaves fewer candidates
// than brute force. The motion ends next to an obstacle, so the grid has some.
TEST_F(SimTest, CollisionCheckModuleDoesTheSoftwareCheckersSatWorkOnAFreeMotion) {
  std::int64_t sat_tests[2] = {0, 0};
  const std::string variants[2] = {"grid", "brute"};
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(variants[k]);
    fresh_context();
    ModuleHarness h(load_config("drone", {}, 1));
    const Motions m = motions_of(h);
    CheckBench b(h, variants[k]);
    bool free = false;
    EXPECT_TRUE(h.run([&] {
      b.requests.write({m.start, m.grazing_end, 0});
      free = b.responses.read().free;
    }));
    EXPECT_TRUE(free);
    PlanStats want;
    const std::vector<Obb>& obstacles = h.task.task.obstacles;
    if (k == 0) {
      GridChecker(h.workload.robot, obstacles, h.config.planner)
          .motion_free(m.start, m.grazing_end, want);
    } else {
      BruteForceChecker(h.workload.robot, obstacles, h.config.planner.resolution(),
                        h.config.planner.swept_margin)
          .motion_free(m.start, m.grazing_end, want);
    }
    EXPECT_EQ(h.task.stats.check_points, want.check_points);
    EXPECT_EQ(h.task.stats.sat_tests, want.sat_tests);
    EXPECT_GT(want.sat_tests, 0);
    sat_tests[k] = h.task.stats.sat_tests;
  }
  EXPECT_LT(sat_tests[0], sat_tests[1]);
}

TEST_F(SimTest, CollisionCheckModuleBruteLinksNoObstacleGridMemory) {
  ModuleHarness h(load_config("drone", {}, 1));
  const auto names = [](const HardwarePart& p) {
    std::vector<std::string> out;
    for (const MemoryLink* l : p.memory_links()) out.push_back(l->memory());
    return out;
  };
  const auto grid = builtin_variants().collision_check.find("grid").make("grid_cc", h.ctx);
  const auto brute = builtin_variants().collision_check.find("brute").make("brute_cc", h.ctx);
  EXPECT_EQ(names(*grid),
            (std::vector<std::string>{"obstacle_obb_memory", "obstacle_hash_grid_memory"}));
  EXPECT_EQ(names(*brute), std::vector<std::string>{"obstacle_obb_memory"});
}

// One free motion on one unit of the brute variant. Its Q - 1 check points stream through the
// unit's four stages: kinematics (1 + ceil(FK multiplies / fk_multipliers)), gather (none: every
// obstacle is a candidate), load (n independent OBB reads on the memory's ports: ceil(n / ports)
// - 1 + latency) and SAT (ceil(n / sat_units) rounds of ceil(459 / sat_multipliers) cycles in
// the paper's formulation, the default, plus the pipeline). SAT is the slowest stage, so once the
// first point has reached it, it never waits: the motion is decided after kinematics + load +
// (Q - 1) x SAT.
TEST_F(SimTest, CollisionCheckModuleBruteTakesTheDocumentedTimeOnOneUnit) {
  ModuleHarness h(load_config("drone", {{"architecture.parallelism", "1"}}, 1));
  const Motions m = motions_of(h);
  const ArchitectureConfig& a = h.config.architecture;
  ASSERT_EQ(a.collision_check.units, 1);
  const std::int64_t n = static_cast<std::int64_t>(h.task.task.obstacles.size());
  const int q = CollisionChecker::check_points(m.start, m.free_end, h.config.planner.resolution());
  const std::int64_t kinematics =
      1 + ceil_div(CollisionCheckModule::kinematics_multiplies(h.workload.robot),
                   a.collision_check.fk_multipliers);
  const std::int64_t load =
      ceil_div(n, a.memories.obstacle_obb.ports) - 1 + a.memories.obstacle_obb.latency;
  ASSERT_EQ(a.collision_check.sat_formulation, "paper");
  const std::int64_t sat =
      ceil_div(n, a.collision_check.sat_units) *
          ceil_div(sat_paper_op_count().multiplies, a.collision_check.sat_multipliers) +
      a.collision_check.sat_pipeline;
  ASSERT_GT(sat, load);
  ASSERT_GT(sat, kinematics);
  CheckBench b(h, "brute");
  std::int64_t cycles = 0;
  EXPECT_TRUE(h.run([&] {
    b.extensions.write({extension(0, m.free_end), {}});
    EXPECT_EQ(b.jobs.read().kind, SearchJob::kNeighborhood);
    cycles = h.now();
  }));
  EXPECT_EQ(cycles, kinematics + load + (q - 1) * sat);
}

// The SAT formulation is cost only: the paper's 459 multiplies and 315 additions per test against
// Ericson's 117 and 96 plan the same trees with the same SAT tests, take longer (a test is
// ceil(459 / 78) = 6 cycles on the default SAT unit instead of ceil(117 / 78) = 2), count the
// difference in the sat_tests action's operations (energy), and build the SAT unit's adders and
// comparators in the test's proportion to its multipliers (area).
TEST_F(SimTest, SatFormulationChangesCyclesAreaAndEnergyNotThePlan) {
  const std::string names[2] = {"paper", "ericson"};
  SimRunResult sim[2];
  RunConfig config[2];
  for (int k = 0; k < 2; ++k) {
    fresh_context();
    config[k] = load_config("drone", {{"architecture.collision_check.sat_formulation", names[k]}});
    sim[k] = run_sim(config[k], make_workload(config[k]));
    ASSERT_FALSE(sim[k].deadlock) << sim[k].deadlock_report;
  }
  ASSERT_EQ(sim[0].tasks.size(), sim[1].tasks.size());
  std::int64_t tests = 0;
  for (std::size_t t = 0; t < sim[0].tasks.size(); ++t) {
    EXPECT_TRUE(same_configs(sim[0].tasks[t].plan.path, sim[1].tasks[t].plan.path));
    EXPECT_EQ(sim[0].tasks[t].plan.nodes, sim[1].tasks[t].plan.nodes);
    EXPECT_EQ(sim[0].tasks[t].plan.stats.sat_tests, sim[1].tasks[t].plan.stats.sat_tests);
    // A task may be bound elsewhere (a short one hardly checks); the total must gain.
    EXPECT_LE(sim[1].tasks[t].cycles, sim[0].tasks[t].cycles);
    tests += sim[0].tasks[t].plan.stats.sat_tests;
  }
  ASSERT_GT(tests, 0);
  EXPECT_LT(sim[1].total_cycles, sim[0].total_cycles);
  // Energy: everything else Collision Check does is the same work.
  const OperationCounts& paper = sim[0].operations.at("collision_check");
  const OperationCounts& ericson = sim[1].operations.at("collision_check");
  EXPECT_DOUBLE_EQ(paper.multiplies - ericson.multiplies, (459.0 - 117.0) * tests);
  EXPECT_DOUBLE_EQ(paper.additions - ericson.additions, (315.0 - 96.0) * tests);
  // Area: per SAT unit ceil(78 x 315 / 459) = 54 adders and ceil(78 x 15 / 459) = 3 comparators
  // (paper) against ceil(78 x 96 / 117) = 64 and ceil(78 x 15 / 117) = 10 (Ericson).
  const auto& cc = config[0].architecture.collision_check;
  ASSERT_EQ(cc.sat_multipliers, 78);
  const std::int64_t sat_units = static_cast<std::int64_t>(cc.units) * cc.sat_units;
  const auto count = [](const Design& d, const std::string& part) {
    for (const ModuleDesign& m : d.modules)
      for (const Part& item : m.parts)
        if (m.name == "collision_check" && item.name == part) return item.count;
    return std::int64_t{-1};
  };
  EXPECT_EQ(count(sim[0].design, "SAT adders"), sat_units * 54);
  EXPECT_EQ(count(sim[1].design, "SAT adders"), sat_units * 64);
  EXPECT_EQ(count(sim[0].design, "SAT comparators"), sat_units * 3);
  EXPECT_EQ(count(sim[1].design, "SAT comparators"), sat_units * 10);
  EXPECT_LT(sim[0].area.module("collision_check").area_um2,
            sim[1].area.module("collision_check").area_um2);
}

}  // namespace
}  // namespace scalempa::simtest
