#pragma once
// Busy time of one functional unit (a lane, a SAT unit, ...): busy cycles for utilisation, a
// flag for the VCD, and the compute work it did for the bound analysis.
#include <cstdint>
#include <string>

#include "plumbing/clock.h"
#include "plumbing/critical_path_book.h"

namespace scalempa {

class UnitActivity {
 public:
  UnitActivity(std::string name, std::string kind)
      : name_(std::move(name)), kind_(std::move(kind)) {}

  // Charges the job in hand (CriticalPathBook::current) from now on: the time it waited before
  // this unit took it to `queue`, the unit's work to `service`.
  void attach(CriticalPathBook* book, int service, int queue) {
    book_ = book;
    service_ = service;
    queue_ = queue;
  }
  // Marks the unit busy for the next `cycles` cycles starting now and waits them out.
  void work(const Clock& clock, std::int64_t cycles) {
    if (cycles <= 0) return;
    CriticalPath* path = book_ ? book_->current() : nullptr;
    // Hops name the stage's trace thread where it has one, else this unit.
    const std::string* where = path && path->stage_where() ? path->stage_where() : &name_;
    if (path) path->charge(queue_, clock.now(), where);
    busy_flag_ = true;
    busy_cycles_ += cycles;
    clock.wait(cycles);
    busy_flag_ = false;
    if (path) path->charge(service_, clock.now(), where);
  }
  // The job in hand spent the time since its last charge on this unit's work (a unit whose
  // wait the caller does itself).
  void charge_service(std::int64_t now) const {
    if (CriticalPath* path = book_ ? book_->current() : nullptr)
      path->charge(service_, now, &name_);
  }
  int service_entry() const { return service_; }
  int queue_entry() const { return queue_; }
  // Counts busy cycles without waiting (the caller waits for a longer operation itself).
  void add_busy(std::int64_t cycles) { busy_cycles_ += cycles; }

  const std::string& name() const { return name_; }
  const std::string& kind() const { return kind_; }  // unit class for the bound analysis
  std::int64_t busy_cycles() const { return busy_cycles_; }
  bool& busy_flag() { return busy_flag_; }

 private:
  std::string name_;
  std::string kind_;
  std::int64_t busy_cycles_ = 0;
  bool busy_flag_ = false;
  CriticalPathBook* book_ = nullptr;
  int service_ = 0, queue_ = 0;
};

}  // namespace scalempa
