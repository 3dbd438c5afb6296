#pragma once
// The steps of one batch of RRT* with conditional parallelism (Sec. III-B), over one task. The
// software planner (RrtStarPlanner) runs them back to back; the accelerator model runs the same
// steps inside its modules, with time between them. Neither the neighbour index nor the collision
// checker is called from here: callers pass in what those found, so the model can time the
// lookups and checks it makes while both arrive at the same tree.
//
// One batch:
//   1. draw_batch: N samples from the stream. With N > 1 the sample filter rejects a sample that
//      falls in the same finest-level cell as an earlier accepted sample of the batch, or is
//      closer than min_sample_distance to one.
//   2. steer: for every accepted sample, x_nearest (found against the tree as it was at the start
//      of the batch) and x_new one stride toward x_rand. An x_new that coincides with its
//      x_nearest is dropped.
//   3. deduplicate: an x_new in the same finest-level cell as an earlier surviving x_new of the
//      batch is dropped.
//   4. the caller collision-checks x_nearest -> x_new and drops a colliding x_new.
//   5. set_near, choose_parent, propose_rewires: still against the start-of-batch tree, X_near
//      within r_near, the parent minimising cost-to-come over X_near and x_nearest whose motion
//      is free (candidates by increasing cost, ties by node id), and the speculative rewires:
//      every x_near whose cost would drop through x_new over a free motion.
//   6. commit, in sample order: add_node (the caller then inserts it into its index), then
//      apply_rewires, which skips an x_near already rewired in this batch (a conflict: the
//      earliest commits, the rest are discarded), one that is now an ancestor of x_new, or one
//      whose gain is gone; then connect_goal (within goal_tolerance, over a free motion).
// With N = 1 every step reduces to sequential RRT*. The search stops after the first solution
// plus refine_iterations samples, at max_iterations, when the caller reports a full memory, or
// when the task has run planner.time_limit_s of host time (the one condition that depends on the
// host: a task that ends `time_limit` is not reproducible, and its report says so).
#include <chrono>
#include <functional>
#include <unordered_set>
#include <vector>

#include "models/planning/exploration_tree.h"
#include "models/planning/plan_stats.h"
#include "models/planning/planner.h"
#include "models/planning/sample_stream.h"

namespace scalempa {

struct Candidate {
  int index = 0;  // position in the batch (commit order)
  Config x_rand;
  int nearest = -1;
  Config x_new;
  bool alive = true;
  int parent = -1;
  double cost = 0;
  std::vector<int> near;
  std::vector<double> near_distance;
  std::vector<int> rewires;
  int node = -1;  // tree id once committed
};

// Collision check of the motion from -> to (the caller's checker, timed or not).
using MotionCheck = std::function<bool(const Config& from, const Config& to)>;

class RrtKernel {
 public:
  RrtKernel(const PlannerConfig& config, const Robot& robot, const Task& task, int batch_size,
            PlanStats& stats);

  const ExplorationTree& tree() const { return tree_; }
  const Task& task() const { return task_; }
  int batch_size() const { return batch_size_; }
  bool finished() const;
  void report_memory_full() { memory_full_ = true; }

  // Starts a batch: fixes r_near for it from the tree size.
  void begin_batch();
  // Step 1. Returns the accepted samples; `drawn` gets how many were drawn.
  std::vector<Candidate> draw_batch(int* drawn);
  // Step 2, given the nearest node the index found.
  void steer(Candidate& c, int nearest);
  // Step 3.
  void deduplicate(std::vector<Candidate>& batch);
  // Step 5.
  double near_radius() const { return radius_; }
  void set_near(Candidate& c, std::vector<int> near);
  void choose_parent(Candidate& c, const MotionCheck& free);
  // The x_near that would gain through x_new (after choose_parent), before any collision check.
  std::vector<int> rewire_gains(const Candidate& c) const;
  void propose_rewires(Candidate& c, const MotionCheck& free);
  // Step 6.
  int add_node(Candidate& c);
  // Returns the number of nodes whose cost changed (the rewired nodes and their subtrees).
  int apply_rewires(Candidate& c);
  // True if x_new is within goal tolerance (a motion check to the goal is then needed).
  bool near_goal(const Candidate& c) const;
  void connect_goal(Candidate& c, bool motion_free);
  void end_batch(int drawn, std::int64_t sat_before, std::int64_t dist_before, bool record);

  // The result over the final tree (the best goal connection, rewiring included).
  PlanResult result(double wall_ms) const;

 private:
  bool same_filter_cell(const Config& a, const Config& b) const;

  PlannerConfig config_;
  const Robot& robot_;
  Task task_;
  int batch_size_;
  PlanStats& stats_;
  ExplorationTree tree_;
  SampleStream stream_;
  Config origin_;
  double filter_cell_;
  double radius_ = 0;
  std::vector<int> goal_nodes_;
  std::unordered_set<int> rewired_;
  std::int64_t first_solution_ = -1;
  bool memory_full_ = false;
  std::chrono::steady_clock::time_point deadline_;
  bool has_deadline_ = false;
  mutable bool timed_out_ = false;
};

}  // namespace scalempa
