#pragma once
// The critical path of the schedule, as a cycle stack carried with the work. Every job (a
// sample, a check point, a motion, a batch start) carries a CriticalPath: the cycles from its
// task's start up to its own present, each charged to exactly one entry (a unit's service or
// queue, a memory port group's access or port wait, a FIFO found full, ...). A stage charges
// the time it held the job to its entries; where work waits for several jobs (the sample-order
// release, a motion's check points, a batch's commit) it continues the path of the one that
// arrived last, whose stack is the chain of events that set the time. So the stack of the last
// commit of a task sums to the task's cycles, and the stacks of the tasks to the run's; this is
// how CPI stacks are built, along the schedule's own events instead of per instruction.
//
// Batches: a path remembers the batch whose commit it descends from (`origin`), so the chain of
// commits behind a task's last one (batch k after k - 1, Tree Refinement's order, or after
// k - D, the front's dependence) can be walked back; within the trace window a path also logs
// its hops for the trace's flow arrows.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace scalempa {

// What a charged cycle was spent on.
enum class PathKind {
  kService,      // a unit or stage working on the job
  kQueue,        // the job waiting for a unit or stage busy with others
  kMemory,       // a memory access's own cycles (issue and latency, no contention)
  kPortWait,     // a memory access waiting for a port of its group
  kFifoFull,     // the job waiting to enter a full FIFO (or for a credit of it)
  kDependence,   // a batch start waiting for the commit it depends on
  kReexecution,  // a stale batch's samples going through the front again
  kCommit,       // the tree-update logic committing a batch
};
const char* to_string(PathKind kind);

struct PathEntry {
  std::string resource;  // a unit kind, a memory's port group, a FIFO
  PathKind kind = PathKind::kService;
  // The part this entry's time belongs to (a unit kind, a memory, a FIFO): the name the
  // latency-critical verdict goes by.
  std::string part;
};

class CriticalPath {
 public:
  // One step of a logged path: `entry` from `start` to `end`, at `where` (a unit, memory or FIFO
  // name; static storage of the part that charged it).
  struct Hop {
    int entry;
    std::int64_t start, end;
    const std::string* where;
  };

  // An empty stack starting at cycle `now`.
  void start(std::int64_t now, std::int64_t origin = -1) {
    cycles_.clear();
    at_ = begin_ = now;
    origin_ = origin;
    replaying_ = false;
    hops_.clear();
  }
  // Charges the cycles from the path's present to `now` (none if it is already there) to
  // `entry` (the re-execution entry instead while the path is replaying) and moves it to `now`.
  void charge(int entry, std::int64_t now, const std::string* where = nullptr) {
    if (now <= at_) return;
    const int e = replaying_ ? replay_entry_ : entry;
    add(e, now - at_);
    if (logging_) hops_.push_back({e, at_, now, where});
    at_ = now;
  }
  // The gap since the last charge goes to the stage holding the job.
  void charge_stage(std::int64_t now) { charge(stage_, now, stage_where_); }
  // The job also waited for `other` (a join): if `other` is further along, its chain set the
  // time, and this path continues it. Ties keep this one.
  void follow(const CriticalPath& other) {
    if (other.at_ > at_) {
      const int stage = stage_;
      const std::string* where = stage_where_;
      *this = other;
      stage_ = stage;
      stage_where_ = where;
    }
  }

  // The stage that holds the job: gaps nobody else charged go to its entry.
  void set_stage(int entry, const std::string* where) {
    stage_ = entry;
    stage_where_ = where;
  }
  // Its cycles from now on go to `entry` (re-execution), until stopped.
  void set_replaying(bool on, int entry) {
    replaying_ = on;
    replay_entry_ = entry;
  }
  void set_origin(std::int64_t batch) { origin_ = batch; }
  // Logs hops from now on (a batch inside the trace window), forgetting earlier ones.
  void log_hops(bool on) {
    logging_ = on;
    hops_.clear();
  }

  std::int64_t at() const { return at_; }
  // Where the stage holding the job records its trace slices (null if nowhere).
  const std::string* stage_where() const { return stage_where_; }
  std::int64_t begin() const { return begin_; }
  std::int64_t origin() const { return origin_; }
  // Cycles by entry (an entry past the end has none).
  const std::vector<std::int64_t>& cycles() const { return cycles_; }
  const std::vector<Hop>& hops() const { return hops_; }
  // Adds this path's cycles into a dense stack indexed by entry.
  void add_to(std::vector<std::int64_t>& stack) const;

 private:
  void add(int entry, std::int64_t n) {
    const auto e = static_cast<std::size_t>(entry);
    if (e >= cycles_.size()) cycles_.resize(e + 1, 0);
    cycles_[e] += n;
  }

  // Dense by entry: a design has a few dozen, and paths are copied at every fork, which a flat
  // array makes a plain copy (the charge an index).
  std::vector<std::int64_t> cycles_;
  std::int64_t at_ = 0, begin_ = 0;
  std::int64_t origin_ = -1;
  int stage_ = 0;
  const std::string* stage_where_ = nullptr;
  bool replaying_ = false;
  int replay_entry_ = 0;
  bool logging_ = false;
  std::vector<Hop> hops_;
};

// Gives a payload's path to the FIFOs it travels through (a payload type without a `path`
// member has none).
template <class T>
auto path_of_member(T& value, int) -> decltype(&value.path) {
  return &value.path;
}
template <class T>
CriticalPath* path_of_member(T&, long) {
  return nullptr;
}
template <class T>
CriticalPath* path_of(T& value) {
  return path_of_member(value, 0);
}

}  // namespace scalempa
