#pragma once
// A task's host-time limit (planner.time_limit_s), as a value every long loop of the task can ask:
// the kernel's batches, and the obstacle grid while it is built. A default Deadline never passes.
#include <chrono>

namespace scalempa {

class Deadline {
 public:
  Deadline() = default;
  // `seconds` from now; 0 or less: none.
  explicit Deadline(double seconds) : set_(seconds > 0) {
    if (set_) {
      at_ = std::chrono::steady_clock::now() +
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                std::chrono::duration<double>(seconds));
    }
  }
  bool set() const { return set_; }
  bool passed() const { return set_ && std::chrono::steady_clock::now() >= at_; }

 private:
  bool set_ = false;
  std::chrono::steady_clock::time_point at_;
};

}  // namespace scalempa
