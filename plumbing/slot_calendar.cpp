#include "plumbing/slot_calendar.h"

#include <algorithm>

namespace scalempa {

namespace {
constexpr std::size_t kInitialWindow = 64;  // cycles; grows by doubling when a booking needs it
}

SlotCalendar::SlotCalendar(int ports, int interleave_ways)
    : ports_(ports), ways_(interleave_ways), ring_(kInitialWindow), mask_(kInitialWindow - 1) {}

std::int64_t SlotCalendar::book(std::int64_t earliest, std::int64_t address) {
  // Cycles before full_to_ have no port left, so the search starts after them.
  std::int64_t c = std::max({earliest, base_, full_to_});
  const std::uint64_t bit =
      ways_ > 1 && address >= 0 ? std::uint64_t{1} << static_cast<unsigned>(address % ways_) : 0;
  for (;; ++c) {
    if (c >= base_ + static_cast<std::int64_t>(ring_.size())) grow(c);
    Slot& s = slot(c);
    if (s.used < ports_ && (s.bank_mask & bit) == 0) {
      ++s.used;
      s.bank_mask |= bit;
      break;
    }
  }
  while (full_to_ < base_ + static_cast<std::int64_t>(ring_.size()) &&
         slot(full_to_).used >= ports_)
    ++full_to_;
  return c;
}

void SlotCalendar::advance(std::int64_t now) {
  if (now <= base_) return;
  const std::int64_t gone = std::min<std::int64_t>(now - base_, ring_.size());
  for (std::int64_t c = base_; c < base_ + gone; ++c) slot(c) = Slot{};
  base_ = now;
  full_to_ = std::max(full_to_, base_);
}

int SlotCalendar::booked(std::int64_t cycle) const {
  if (cycle < base_ || cycle >= base_ + static_cast<std::int64_t>(ring_.size())) return 0;
  return ring_[static_cast<std::size_t>(cycle) & mask_].used;
}

void SlotCalendar::grow(std::int64_t cycle) {
  std::size_t size = ring_.size();
  while (static_cast<std::int64_t>(size) <= cycle - base_) size *= 2;
  std::vector<Slot> bigger(size);
  const std::size_t mask = size - 1;
  for (std::int64_t c = base_; c < base_ + static_cast<std::int64_t>(ring_.size()); ++c)
    bigger[static_cast<std::size_t>(c) & mask] = slot(c);
  ring_ = std::move(bigger);
  mask_ = mask;
}

}  // namespace scalempa
