#pragma once
// Busy time of one functional unit (a lane, a SAT unit, ...): busy cycles for utilisation, a
// flag for the VCD, and the compute work it did for the bound analysis.
#include <cstdint>
#include <string>

#include "plumbing/clock.h"

namespace scalempa {

class UnitActivity {
 public:
  UnitActivity(std::string name, std::string kind)
      : name_(std::move(name)), kind_(std::move(kind)) {}

  // Marks the unit busy for the next `cycles` cycles starting now and waits them out.
  void work(const Clock& clock, std::int64_t cycles) {
    if (cycles <= 0) return;
    busy_flag_ = true;
    busy_cycles_ += cycles;
    clock.wait(cycles);
    busy_flag_ = false;
  }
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
};

}  // namespace scalempa
