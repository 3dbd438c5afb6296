#pragma once
// The VCD's busy signal per port group of a memory: how many of the group's ports issue an
// access in each cycle. It is kept only when a VCD is written (PortedMemory::trace_ports) and
// written into the VCD after the run (top/sim/vcd_changes.h), not traced live: a process waking
// in each busy cycle to show it would add timed events to the kernel's queue, and that reorders
// processes woken in the same cycle, which moves cycles. Without a VCD a memory pays one null
// test per access.
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

namespace scalempa {

// The bits a VCD signal needs to show counts up to `most` (at least one).
inline int vcd_bits(int most) {
  int bits = 1;
  while (bits < 31 && (1 << bits) <= most) ++bits;
  return bits;
}

class PortHistory {
 public:
  explicit PortHistory(std::size_t groups) : groups_(groups) {}

  // An access of `group` booked to issue in `cycle` (>= now, the present cycle). Cycles before
  // now can get no more bookings: they are final, and move out of the pending map.
  void booked(std::size_t group, std::int64_t cycle, std::int64_t now);
  // Per group, the signal's changes: (cycle, ports issuing from it on), in cycle order.
  std::vector<std::vector<std::pair<std::int64_t, int>>> changes() const;

 private:
  struct Group {
    std::int64_t base = 0;                              // the first cycle not yet final
    std::deque<int> pending;                            // accesses per cycle from base on
    std::vector<std::pair<std::int64_t, int>> changes;  // of the final cycles, in cycle order
    int shown = 0;                                      // the value after the last change
    std::int64_t last = -2;                             // the last final busy cycle
  };
  // Adds final busy cycle `cycle` with n accesses to g's changes.
  static void settle(Group& g, std::int64_t cycle, int n);
  std::vector<Group> groups_;
};

}  // namespace scalempa
