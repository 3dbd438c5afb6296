#pragma once
// Cycles and SystemC time: every module waits whole cycles of the accelerator clock.
#include <cstdint>

#include <systemc>

namespace scalempa {

class Clock {
 public:
  explicit Clock(double mhz) : period_(1000.0 / mhz, sc_core::SC_NS) {}
  const sc_core::sc_time& period() const { return period_; }
  sc_core::sc_time cycles(std::int64_t n) const { return period_ * static_cast<double>(n); }
  // The current time in cycles (rounded down; modules only ever wait whole cycles).
  std::int64_t now() const { return to_cycles(sc_core::sc_time_stamp()); }
  std::int64_t to_cycles(const sc_core::sc_time& t) const {
    return static_cast<std::int64_t>(t / period_ + 1e-6);
  }
  // Waits n cycles in the calling SC_THREAD (nothing if n <= 0).
  void wait(std::int64_t n) const {
    if (n > 0) sc_core::wait(cycles(n));
  }

 private:
  sc_core::sc_time period_;
};

}  // namespace scalempa
