#pragma once
// The run's critical-path bookkeeping (plumbing/critical_path.h): the entries paths charge to,
// the path each SC_THREAD is working on (so a unit's work or a memory access charges the job
// in hand without every call passing it), the chain of commits behind each task's end, and the
// run's stack. The BuildContext owns one; nothing here changes the schedule.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plumbing/critical_path.h"

namespace scalempa {

// One batch's share of its task's critical path, kept for the trace window: the cycles from
// the commit it continued (`after`: the batch before it, or batch - D whose commit its front
// waited for; -1 the task's start) to its own commit's end.
struct BatchPathRecord {
  int task = 0;
  std::int64_t batch = 0;
  std::int64_t after = -1;
  bool on_chain = false;  // the task's critical path runs through this batch's commit
  std::int64_t start = 0, end = 0;
  std::vector<std::pair<int, std::int64_t>> cycles;
  std::vector<CriticalPath::Hop> hops;
};

// The commits a task's critical path ran through, by the link that led to each.
struct ChainCounts {
  std::int64_t batches = 0;           // commits on the chain
  std::int64_t after_previous = 0;    // continued the commit before it (Tree Refinement bound)
  std::int64_t after_dependence = 0;  // its front waited for the commit D batches back
};

// What a run's critical path came to, for the reports.
struct CriticalPathResult {
  std::vector<PathEntry> entries;
  std::vector<std::int64_t> stack;  // cycles per entry, over the run
  ChainCounts chain;
  std::vector<BatchPathRecord> batches;  // inside the trace window
};

class CriticalPathBook {
 public:
  // The entry for (resource, kind), made on first use; `part` (default: the resource) is what
  // its time counts towards in the latency-critical verdict.
  int entry(const std::string& resource, PathKind kind, const std::string& part = "");
  const std::vector<PathEntry>& entries() const { return entries_; }
  int replay_entry() { return entry("reexecution", PathKind::kReexecution, "tr_validate"); }
  // The name a FIFO's depth key goes by: a stage buffer per lane or unit (ns_lane0_collect)
  // under its key (ns_collect), a channel under its own name.
  static std::string fifo_key(const std::string& fifo_name);

  // The path the calling SC_THREAD is working on (null outside any PathScope).
  CriticalPath* current() const;
  CriticalPath* exchange_current(CriticalPath* path);

  // The calling thread is done with the job of `path` (it wrote it on): a job it takes next,
  // after waiting for it, continues from here (the thread was busy with this one).
  void released(const CriticalPath& path);
  const CriticalPath* last_released() const;

  // Batch `batch` of task `task` committed along `path`; `keep` keeps its record (the trace
  // window). The path continues as this batch's: its origin is now `batch`.
  void committed(int task, std::int64_t batch, CriticalPath& path, bool keep);
  // The task ended along `path`: its stack joins the run's, its chain is walked.
  void task_done(const CriticalPath& path);

  const std::vector<BatchPathRecord>& batch_records() const { return records_; }
  CriticalPathResult result() const;

 private:
  std::vector<PathEntry> entries_;
  std::map<std::pair<std::string, int>, int> index_;
  // Per SC_THREAD: the job in hand and the one it last wrote on.
  struct Thread {
    CriticalPath* current = nullptr;
    CriticalPath released;
    bool has_released = false;
  };
  Thread& thread() const;
  // An open-addressed table by process (a few dozen threads; std::unordered_map's hashing
  // showed in the host time), each thread's record allocated once so references stay valid.
  mutable std::vector<std::pair<const void*, std::unique_ptr<Thread>>> threads_;
  mutable std::size_t thread_count_ = 0;
  // The last thread looked up: consecutive calls mostly come from one (host time only).
  mutable const void* last_key_ = nullptr;
  mutable Thread* last_thread_ = nullptr;
  std::vector<std::int64_t> run_;
  ChainCounts chain_;
  // This task's commits: each batch's origin, and the stacks of the recent ones (a record's
  // share is its stack less its origin's).
  std::vector<std::int64_t> origins_;
  std::map<std::int64_t, CriticalPath> recent_;
  std::vector<BatchPathRecord> records_;
  std::size_t task_records_ = 0;  // records_ index where this task's begin
};

// Makes `path` the calling thread's job in hand for its lifetime, held by the stage `entry`
// (gaps no one else charged go there).
class PathScope {
 public:
  PathScope(CriticalPathBook& book, CriticalPath& path, int entry,
            const std::string* where = nullptr)
      : book_(book), previous_(book.exchange_current(&path)) {
    path.set_stage(entry, where);
  }
  ~PathScope() { book_.exchange_current(previous_); }
  PathScope(const PathScope&) = delete;
  PathScope& operator=(const PathScope&) = delete;

 private:
  CriticalPathBook& book_;
  CriticalPath* previous_;
};

}  // namespace scalempa
