#pragma once
// A bounded FIFO channel between pipeline stages. Blocking read and write; it keeps what Noxim's
// buffers keep: time-weighted mean and maximum occupancy, cycles writers waited on a full FIFO
// and readers on an empty one. With backpressure on (MatchLib Pacer style) a write is refused
// for a random number of cycles with a set probability: timing changes, data never does.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <systemc>

#include "models/util/rng.h"
#include "plumbing/clock.h"
#include "plumbing/critical_path_book.h"
#include "plumbing/fifo_ports.h"
#include "plumbing/timed_stats.h"

namespace scalempa {

// What the deadlock report and the statistics need from any FIFO, whatever it carries.
class FifoProbe {
 public:
  virtual ~FifoProbe() = default;
  virtual FifoStats stats() const = 0;
  virtual int size() const = 0;
  virtual int waiting_writers() const = 0;
  virtual int waiting_readers() const = 0;
  virtual int& occupancy() = 0;  // for sc_trace
};

struct BackpressureSettings {
  double probability = 0;
  int max_cycles = 1;
  std::uint64_t seed = 0;
};

template <class T>
class BoundedFifo : public sc_core::sc_prim_channel,
                    public FifoReadIf<T>,
                    public FifoWriteIf<T>,
                    public FifoProbe {
 public:
  BoundedFifo(const char* name, int depth, const Clock& clock, const BackpressureSettings& bp)
      : sc_core::sc_prim_channel(name),
        depth_(depth),
        clock_(clock),
        bp_(bp),
        rng_(bp.seed),
        ring_(static_cast<std::size_t>(depth > 0 ? depth : 1)) {}

  // The critical-path entries of a job found this FIFO full, and of its time waiting in it.
  void attach_paths(CriticalPathBook& book, int full, int queued) {
    book_ = &book;
    full_entry_ = full;
    queue_entry_ = queued;
  }

  void write(const T& value) override { put(value); }
  void write(T&& value) override { put(std::move(value)); }

  T read() override {
    stall_while([this] { return count_ == 0; }, write_event_, waiting_readers_,
                counts_.empty_stall_cycles);
    account();
    T value = std::move(ring_[head_]);
    if (CriticalPath* p = path_of(value)) {
      // A job that waited here waited for its reader to be done with the one before it; the
      // rest of its wait (the reader idle elsewhere) is this queue's.
      const std::int64_t now = clock_.now();
      if (p->at() < now && book_) {
        if (const CriticalPath* before = book_->last_released()) p->follow(*before);
      }
      p->charge(queue_entry_, now, &name_);
      // A writer waiting for room gets it from this read.
      if (waiting_writers_ > 0) freed_by_ = *p;
    }
    head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
    --count_;
    ++counts_.reads;
    occupancy_ = static_cast<int>(count_);
    // Immediate: a blocked writer resumes in this same delta cycle (it re-checks the count
    // before it waits again), which saves a delta cycle per transfer.
    read_event_.notify();
    return value;
  }

  FifoStats stats() const override {
    FifoStats s = counts_;
    s.name = name();
    s.depth = depth_;
    const sc_core::sc_time::value_type now = sc_core::sc_time_stamp().value();
    const double area = area_ + static_cast<double>(count_) * static_cast<double>(now - last_);
    s.mean_occupancy = now > 0 ? area / static_cast<double>(now) : 0.0;
    return s;
  }
  int size() const override { return static_cast<int>(count_); }
  int waiting_writers() const override { return waiting_writers_; }
  int waiting_readers() const override { return waiting_readers_; }
  int& occupancy() override { return occupancy_; }

 private:
  // Stores the value once there is room (copied or moved as written, at that moment).
  template <class U>
  void put(U&& value) {
    const std::int64_t called = clock_.now();
    if (bp_.probability > 0 && rng_.uniform() < bp_.probability) {
      const auto k =
          1 + static_cast<std::int64_t>(rng_.below(static_cast<std::uint64_t>(bp_.max_cycles)));
      counts_.backpressure_cycles += k;
      clock_.wait(k);
    }
    const bool was_full = static_cast<int>(count_) >= depth_;
    stall_while([this] { return static_cast<int>(count_) >= depth_; }, read_event_,
                waiting_writers_, counts_.full_stall_cycles);
    account();
    std::size_t tail = head_ + count_;
    if (tail >= ring_.size()) tail -= ring_.size();
    ring_[tail] = std::forward<U>(value);
    // A written job's path: the writer's time up to the call, then the time it could not get in.
    if (CriticalPath* path = path_of(ring_[tail])) {
      path->charge_stage(called);
      // A job that found the FIFO full entered when a read made room: it continues the path of
      // the job read.
      if (was_full) path->follow(freed_by_);
      path->charge(full_entry_, clock_.now(), &name_);
      if (book_) book_->released(*path);
    }
    ++count_;
    occupancy_ = static_cast<int>(count_);
    if (occupancy_ > counts_.max_occupancy) counts_.max_occupancy = occupancy_;
    ++counts_.writes;
    write_event_.notify();  // immediate, as read_event_
  }

  // Waits on `event` while `blocked()`, counted among the `waiting` (for the deadlock report)
  // and its cycles added to `stall_cycles`.
  template <class Blocked>
  void stall_while(Blocked blocked, const sc_core::sc_event& event, int& waiting,
                   std::int64_t& stall_cycles) {
    while (blocked()) {
      const std::int64_t t0 = clock_.now();
      ++waiting;
      sc_core::wait(event);
      --waiting;
      stall_cycles += clock_.now() - t0;
    }
  }

  // Integrates occupancy over time for the time-weighted mean, in the kernel's integer time
  // units (a conversion to seconds on every read and write costs more than the rest of it).
  void account() {
    const sc_core::sc_time::value_type now = sc_core::sc_time_stamp().value();
    area_ += static_cast<double>(count_) * static_cast<double>(now - last_);
    last_ = now;
  }

  int depth_;
  const Clock& clock_;
  BackpressureSettings bp_;
  Rng rng_;
  std::string name_ = name();  // for the critical path's hops
  int full_entry_ = 0, queue_entry_ = 0;
  CriticalPathBook* book_ = nullptr;
  CriticalPath freed_by_;  // the path of the last job read while a writer waited
  // The queue: a ring of `depth` slots, allocated once (a deque allocates as it grows); the
  // oldest entry at head_.
  std::vector<T> ring_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  sc_core::sc_event write_event_, read_event_;
  int occupancy_ = 0;
  int waiting_writers_ = 0;
  int waiting_readers_ = 0;
  FifoStats counts_;  // the counters; name, depth and mean occupancy are filled in by stats()
  double area_ = 0;   // occupancy x kernel time units
  sc_core::sc_time::value_type last_ = 0;
};

}  // namespace scalempa
