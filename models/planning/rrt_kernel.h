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
// plus refine_iterations samples (planner.termination: first_solution only), at max_iterations,
// when the caller reports a full memory (or a node would exceed planner.tree_capacity, the
// Exploration Tree Memory), or when the task has run planner.time_limit_s of host time (the one
// condition that depends on the host: a task that ends `time_limit` is not reproducible, and its
// report says so).
//
// Iterations are samples drawn from the stream, whatever became of them (filtered, dropped as
// duplicates or colliding, committed); a re-executed front draws none. The last batch draws only
// what max_iterations leaves, so a task that is not ended early draws exactly max_iterations
// samples, the same first max_iterations samples of its stream for every N and D (the stream
// does not depend on N). That is planner.termination: budget, where nothing else ends a task but
// a full memory or the time limit: designs with different N, D or re-execution then do the same
// work on the same samples and differ only in how they schedule it and in the tree it builds.
//
// Speculative batches (Sec. III-B2; D = planner.speculation_depth). A batch k has a front,
// begin_batch (r_near and the index's level from the tree size) and steps 1-4 and set_near, and
// a back, steps 5 (choose_parent, rewires) and 6. The order that defines the plan is:
//   for k = 0, 1, ...: front(k), then back(k - D + 1) if k - D + 1 >= 0;
//   once finished() stops new fronts, the backs of the batches still in flight, oldest first
//   (none after a full memory: those batches are discarded, their samples stay counted).
// So front(k) sees the tree as committed through batch k - D: the nodes below
// BatchView::visible, the tree size when it began (positions never change, so that is all a
// front reads). back(j) runs on the tree as committed through j - 1, with current costs; a
// node's cost is its parent's cost at commit plus the edge, and apply_rewires re-validates each
// rewire. D = 1 is the barrier: every batch sees every earlier commit. finished() counts the
// samples of every batch begun, and a first solution is stamped with that count, so neither
// depends on when a front's samples are actually drawn.
#include <deque>
#include <functional>
#include <optional>
#include <unordered_set>
#include <vector>

#include "models/fixed/config_words.h"
#include "models/planning/exploration_tree.h"
#include "models/planning/plan_stats.h"
#include "models/planning/planner.h"
#include "models/planning/sample_stream.h"
#include "models/util/deadline.h"

namespace scalempa {

struct Candidate {
  std::int64_t batch = 0;  // the batch that drew it
  int index = 0;           // position in the batch (commit order)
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

// What a batch's front sees, fixed by begin_batch.
struct BatchView {
  std::int64_t batch = 0;
  int visible = 1;    // nodes 0 .. visible - 1: the tree as committed through batch - D
  double radius = 0;  // r_near for a tree of `visible` nodes
};

// One possible parent of x_new, in choose_parent's order.
struct ParentOption {
  double cost = 0;  // cost-to-come of x_new through it
  int id = -1;
  bool known_free = false;  // x_nearest: its motion was checked in step 4
};

class RrtKernel {
 public:
  RrtKernel(const PlannerConfig& config, const Robot& robot, const Task& task, int batch_size,
            PlanStats& stats);

  const ExplorationTree& tree() const { return tree_; }
  // The task as planned: with a fixed datapath its start and goal are rounded to configuration
  // words (models/fixed/config_words.h), as every sample and x_new is.
  const Task& task() const { return task_; }
  int batch_size() const { return batch_size_; }
  int speculation_depth() const { return depth_; }
  // No new batch may begin (the ones in flight may still commit, unless memory_full()).
  bool finished() const;
  bool memory_full() const { return memory_full_; }
  void report_memory_full() { memory_full_ = true; }
  // The task's time limit, set when the kernel was made: the grids built for the task stop at it
  // too, and then report it here (the task ends `time_limit`).
  const Deadline& deadline() const { return deadline_; }
  void report_time_limit() { timed_out_ = true; }

  // Front. Starts the next batch (called once batch - D is committed, before any of its
  // lookups): its view, r_near from the tree size.
  const BatchView& begin_batch();
  // The view of a batch begun and not yet ended (end_batch).
  const BatchView& view(std::int64_t batch) const;
  // r_near of the latest batch begun.
  double near_radius() const { return views_.empty() ? 0.0 : views_.back().radius; }
  // Step 1 for the next batch to draw (batches draw in the order they began). Returns the
  // accepted samples; `drawn` gets how many were drawn.
  std::vector<Candidate> draw_batch(int* drawn);
  // Step 2, given the nearest node the index found (among the batch's visible nodes).
  void steer(Candidate& c, int nearest);
  // Step 3 for a whole batch, in sample order.
  void deduplicate(std::vector<Candidate>& batch);
  // Step 3 for one candidate, given the batch's candidates before it (in sample order, already
  // deduplicated; the first n of `earlier`): drops it if an earlier surviving x_new is in its
  // cell. Returns the number of earlier candidates compared.
  int deduplicate_one(const std::vector<Candidate>& earlier, std::size_t n, Candidate& c);
  void set_near(Candidate& c, std::vector<int> near);
  // Correctness-ensured speculation (planner.reexecute_stale, D > 1), at a batch's back before
  // choose_parent, with its candidates in sample order. Its front is stale if a node committed
  // since its view (ids view.visible .. size - 1) is strictly nearer a sample than its
  // x_nearest, or within the current r_near of a surviving x_new. Then the batch's view becomes
  // the tree as it is now, its candidates are its samples again (x_rand only), and it returns
  // true: the caller runs steps 2-4 and set_near on them anew, against that view. Otherwise
  // X_near is cut to the current r_near (the tree grew since the view) and it returns false.
  // With an exact neighbour index the plan is then the D = 1 plan.
  bool reexecutes() const { return reexecute_ && depth_ > 1; }
  bool revalidate(std::vector<Candidate>& batch);
  // Back. Step 5: the parent is the first option whose motion is free (choose_parent), given
  // the options in cost order (ties by id); options after x_nearest are never needed.
  std::vector<ParentOption> parent_options(const Candidate& c) const;
  void take_parent(Candidate& c, const ParentOption& parent) const;
  void choose_parent(Candidate& c, const MotionCheck& free);
  // The x_near that would gain through x_new (after choose_parent), before any collision check.
  std::vector<int> rewire_gains(const Candidate& c) const;
  void propose_rewires(Candidate& c, const MotionCheck& free);
  // Step 6. Adds x_new (cost: its parent's current cost plus the edge) and returns its id, or -1
  // if the tree is at planner.tree_capacity (the task then ends memory_full).
  int add_node(Candidate& c);
  // Returns the number of nodes whose cost changed (the rewired nodes and their subtrees).
  int apply_rewires(Candidate& c);
  // True if x_new is within goal tolerance (a motion check to the goal is then needed).
  bool near_goal(const Candidate& c) const;
  void connect_goal(Candidate& c, bool motion_free);
  // Ends the oldest batch in flight (after its back, or when it is discarded).
  void end_batch(int drawn, std::int64_t sat_before, std::int64_t dist_before, bool record);

  // The result over the final tree (the best goal connection, rewiring included).
  PlanResult result(double wall_ms) const;

 private:
  bool same_filter_cell(const Config& a, const Config& b) const;
  // q as the datapath holds it (a word in fixed mode), and the edge length a cost adds.
  Config on_words(const Config& q) const { return words_ ? words_->round(q) : q; }
  double edge(const Config& a, const Config& b) const {
    return words_ ? words_->edge(a, b) : (b - a).norm();
  }
  std::int64_t samples_begun() const;

  PlannerConfig config_;
  const Robot& robot_;
  std::optional<ConfigWords> words_;  // fixed datapath only
  Task task_;
  int batch_size_;
  PlanStats& stats_;
  ExplorationTree tree_;
  SampleStream stream_;
  Config origin_;
  double filter_cell_;
  int depth_;
  bool reexecute_;
  int capacity_;
  std::deque<BatchView> views_;  // batches begun and not yet ended, oldest first
  std::int64_t next_batch_ = 0;  // the next batch to begin
  std::int64_t next_draw_ = 0;   // the next batch to draw
  std::int64_t planned_ = 0;     // samples of every batch begun (what finished() counts)
  std::vector<int> goal_nodes_;
  std::unordered_set<int> rewired_;  // nodes rewired by batch rewired_batch_
  std::int64_t rewired_batch_ = -1;
  std::int64_t first_solution_ = -1;
  bool memory_full_ = false;
  Deadline deadline_;
  mutable bool timed_out_ = false;
};

}  // namespace scalempa
