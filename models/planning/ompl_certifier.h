#pragma once
// Certifying a task: OMPL's RRTConnect (geometric, OMPL's default range and nearest neighbours)
// on the same space, bounds, sampler and validity checker as the "ompl" planner
// (make_ompl_space_information), used by `gen-tasks --certify` to keep only tasks with a known
// path (as MPNet's data sets).
//
// Determinism: the budget is an iteration cap first. RRTConnect draws one uniform sample per
// iteration, and the solve stops after `max_iterations` of them; OMPL's RNGs are seeded from
// `seed` as the ompl planner seeds them, so on any machine a task gets the same answer and the
// same path, as long as the time cap `time_limit_s` (a safety net, meant to be generous) does not
// end the solve first. Only then can a (much) slower host drop a task a faster one keeps. The cap
// counts the CPU time of the solving thread, not wall time, so a busy host (other processes on
// the same cores) does not shorten it.
#include <cstdint>
#include <optional>
#include <vector>

#include "models/robot/robot.h"
#include "models/workload/task_set.h"

namespace scalempa {

struct CertifyOptions {
  double resolution = 0.25;  // motion check spacing (as PlannerConfig::resolution())
  bool swept_margin = true;  // as PlannerConfig::swept_margin
  std::int64_t max_iterations = 20000;
  double time_limit_s = 60;  // CPU seconds of the solving thread; 0: none
  std::uint64_t seed = 1;
};

// The RRTConnect path from task.start to task.goal, shortcut greedily (from each kept state of
// the raw path straight on to the furthest later one before the first it cannot reach by a free
// motion; deterministic, no random shortcutting), or nullopt if no path was found within the
// budget. options.seed seeds OMPL (gen-tasks passes the draw's own seed). `timed_out`, if
// given, says whether the time cap (rather than the iteration cap or a solution) ended the solve.
std::optional<Certificate> certify(const Robot& robot, const Task& task,
                                   const CertifyOptions& options, bool* timed_out = nullptr);

// The first motion of `path` (segment k: path[k] -> path[k+1]) that our collision checker
// (R-tree candidates, SAT) finds in collision at `resolution`, with the swept margin, or -1 if
// every segment is free; a colliding path[0] is segment 0. The path must have the robot's DOF.
int first_colliding_segment(const Robot& robot, const std::vector<Obb>& obstacles,
                            const std::vector<Config>& path, double resolution,
                            bool swept_margin = true);

}  // namespace scalempa
