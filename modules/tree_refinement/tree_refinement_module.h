#pragma once
// The Tree Refinement Module and the tree-update logic. It keeps up to D batches in flight
// (architecture.tree_refinement.speculation_depth, Sec. III-B2): it starts batches 0 .. D - 1,
// and after committing batch j it starts batch j + D, then commits batch j + 1, the order the
// kernel defines (models/planning/rrt_kernel.h), so the Sampling, Neighbor Search and Collision
// Check work of later batches overlaps the commits of earlier ones. Neighbour lists arrive in
// any order and wait in a batch buffer per batch (D x N entries). A batch's back runs once the
// one before it is committed: each candidate gets its parent (the options in cost order, their
// motion checks issued together, up to the credit limit, and the first free one taken) and its
// speculative rewires (all gaining x_near checked at once); then the tree-update logic commits
// the batch in sample order: node write, insertion into every grid level, the rewires that
// survive the commit protocol with their cost propagation, and the goal connection. With
// re-execution (architecture.tree_refinement.reexecute) a batch's back first checks its front
// against the nodes committed since its view, on the validation unit, and a stale batch's
// samples go back through Sampling and the front before any candidate is refined.
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <vector>

#include "modules/tree_refinement/tree_refinement_if.h"

namespace scalempa {

class TreeRefinementModule : public TreeRefinementIf {
 public:
  // `max_in_flight`: collision checks outstanding at once (0: as many as cc_responses holds).
  TreeRefinementModule(sc_core::sc_module_name name, BuildContext& ctx, int max_in_flight = 0);

  ModuleDesign inventory() const override;
  std::vector<TunableResource> tunables() const override {
    return {{"tree_refinement.cost_units", {"tr_refine"}, ""}};
  }
  void start_task(TaskContext& task) override;
  const sc_core::sc_event& task_done() const override { return task_done_; }

 private:
  // One batch in flight: its header and the messages about its candidates, as they arrive.
  struct BatchBuffer {
    bool header = false;
    int count = 0;  // samples accepted
    int drawn = 0;  // samples drawn
    std::deque<RefineMessage> messages;
    CriticalPath header_path;
    std::int64_t start = 0;  // the cycle it was started
    std::int64_t sat_before = 0, dist_before = 0;
  };

  void input_thread();
  void control_thread();
  // Whether a batch from `batch` to kLoggedAhead later is in the trace window: the control
  // path then logs its hops, for the records and flow arrows of those batches.
  bool window_ahead(std::int64_t batch) const;
  static constexpr std::int64_t kLoggedAhead = 16;
  // Starts the next batch unless the kernel is finished; false if it did not.
  bool start_batch();
  // The back of batch `batch` (refine and commit), or, after a full memory, its discard (its
  // messages are still awaited, so no work of this task is left when the next one starts).
  void back(std::int64_t batch, bool discard);
  RefineMessage next_message(BatchBuffer& b);
  // Takes the batch's b.count messages into `candidates` and their paths into `paths` (in
  // sample order), queueing the ready ones for refinement if `refine_now`.
  void collect(BatchBuffer& b, std::vector<Candidate>& candidates, std::vector<CriticalPath>& paths,
               bool refine_now);
  // Queues `c` for a refiner; its refinement starts once both it and the tree-update logic
  // (the control path) are there.
  void queue_refine(Candidate& c, CriticalPath& path);
  // Correctness-ensured speculation: checks the batch's front against the nodes committed
  // since its view and, if stale, sends its samples through the front again. True if it did.
  bool revalidate(std::int64_t batch, std::vector<Candidate>& candidates);
  void refine(Candidate& c, CriticalPath& path);
  // The Exploration Tree Memory words of nodes `ids`, and those a commit's rewires write (the
  // parent pointers of `rewires`, then the `updated` nodes whose cost changed, each read and
  // written), for a memory with a cache to know which lines it touches.
  static std::vector<std::int64_t> node_words(const std::vector<int>& ids);
  void rewrite_words(const std::vector<int>& rewires, int updated,
                     std::vector<std::int64_t>& words);
  void commit(std::int64_t index, std::vector<Candidate>& batch);

  // Collision checks through Collision Check, at most max_in_flight_ outstanding. Results of
  // `check` are in the order of `motions`; `first_free` returns the index of the first free
  // motion (motions.size() if none), issuing ahead of it speculatively. `path` (the caller's)
  // goes with each request and continues the path of every response it had to wait for;
  // `batch`: whose motions they are, for the trace.
  std::vector<bool> check(const std::vector<std::pair<Config, Config>>& motions, CriticalPath& path,
                          std::int64_t batch);
  std::size_t first_free(const std::vector<std::pair<Config, Config>>& motions, CriticalPath& path,
                         std::int64_t batch);
  int issue(const std::pair<Config, Config>& motion, CriticalPath& path, std::int64_t batch);
  // Waits until another response has arrived (the response thread files them by tag).
  void take_response();
  void response_thread();
  // Refines the candidates back() queues, several at once; the cost unit is shared.
  void refiner_thread();
  // Waits for the responses of abandoned checks (before the task ends).
  void drain_checks();

  std::map<std::int64_t, BatchBuffer> batches_;
  std::int64_t headers_ = 0;  // batch headers received this task
  sc_core::sc_event buffered_, task_start_, task_done_;
  struct Response {
    bool free = false;
    CriticalPath path;
  };
  std::map<int, Response> responses_;
  sc_core::sc_event responded_, refine_queued_, refined_;
  std::deque<std::pair<Candidate*, CriticalPath*>> to_refine_;
  // The tree-update logic's critical path: the commits in order, and each batch start.
  CriticalPath control_path_;
  int credit_entry_ = 0, requests_full_ = 0, drain_entry_ = 0;  // critical-path entries
  int refining_ = 0;             // candidates of the batch queued or being refined
  sc_core::sc_mutex cost_unit_;  // the cost adders and comparators, one refiner at a time
  std::set<int> abandoned_;      // speculative checks issued past the parent, still outstanding
  int outstanding_ = 0;
  int next_tag_ = 0;
  int max_in_flight_;
  UnitActivity* unit_;
  UnitActivity* commit_unit_;
  UnitActivity* validate_unit_;  // with re-execution only
  // The trace's refine, tree-update and validate threads, for the VCD (the units above are only
  // part of each stage's work).
  Stage refine_stage_, update_stage_, validate_stage_;
  ActionCounter::Id cost_add_, cost_compare_, cost_update_, stale_check_ = 0;
};

}  // namespace scalempa
