#pragma once
// The issue slots of one port group of a memory, cycle by cycle: each of `ports` ports starts one
// access per cycle, and with interleave_ways > 1 (the memory's `banks` key: its words spread over
// that many banks) an access that carries an address also needs its bank (address % ways) to be
// free in that cycle. A request books the first cycle at or after its
// earliest issue that has both, so an access arriving between the accesses of a dependent chain
// fills the idle cycles the chain leaves instead of queueing behind it.
//
// Bookings only ever lie at or after the current simulation time, so the calendar is a ring of
// per-cycle counts over a sliding window starting at the earliest cycle still bookable: cycles
// that have passed are forgotten, and the window grows only as far as the furthest booking.
#include <cstdint>
#include <vector>

namespace scalempa {

class SlotCalendar {
 public:
  static constexpr std::int64_t kNoAddress = -1;

  SlotCalendar(int ports, int interleave_ways);

  // Books one access: the first cycle >= earliest with a free port (and its bank free, for an
  // access with an address). Returns that cycle.
  std::int64_t book(std::int64_t earliest, std::int64_t address = kNoAddress);
  // Forgets the cycles before `now`; no later booking may ask for them.
  void advance(std::int64_t now);

  int ports() const { return ports_; }
  int interleave_ways() const { return ways_; }
  // Accesses booked in `cycle` (0 for a cycle already forgotten or never booked), for tests.
  int booked(std::int64_t cycle) const;

 private:
  struct Slot {
    std::uint16_t used = 0;       // ports taken
    std::uint64_t bank_mask = 0;  // banks taken by accesses with an address
  };
  Slot& slot(std::int64_t cycle) { return ring_[static_cast<std::size_t>(cycle) & mask_]; }
  void grow(std::int64_t cycle);  // makes `cycle` part of the window

  int ports_;
  int ways_;
  std::vector<Slot> ring_;  // power-of-two size; cycle c lives at c & mask_
  std::size_t mask_;
  std::int64_t base_ = 0;     // the window: [base_, base_ + ring_.size())
  std::int64_t full_to_ = 0;  // every cycle in [base_, full_to_) has all ports taken
};

}  // namespace scalempa
