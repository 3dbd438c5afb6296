#include "plumbing/port_history.h"

namespace scalempa {

void PortHistory::settle(Group& g, std::int64_t cycle, int n) {
  // Only changes are kept: an idle gap, or a new count of ports.
  if (g.shown != 0 && cycle > g.last + 1) g.changes.push_back({g.last + 1, g.shown = 0});
  if (n != g.shown) g.changes.push_back({cycle, g.shown = n});
  g.last = cycle;
}

void PortHistory::booked(std::size_t group, std::int64_t cycle, std::int64_t now) {
  // A window of counts from the first cycle still bookable, as the slot calendar keeps one.
  Group& g = groups_[group];
  for (; g.base < now && !g.pending.empty(); ++g.base) {
    if (g.pending.front() > 0) settle(g, g.base, g.pending.front());
    g.pending.pop_front();
  }
  if (g.pending.empty()) g.base = now;
  const auto at = static_cast<std::size_t>(cycle - g.base);
  if (at >= g.pending.size()) g.pending.resize(at + 1, 0);
  ++g.pending[at];
}

std::vector<std::vector<std::pair<std::int64_t, int>>> PortHistory::changes() const {
  std::vector<std::vector<std::pair<std::int64_t, int>>> out;
  for (Group g : groups_) {  // a copy: the pending cycles are settled as if the run went on
    for (std::size_t i = 0; i < g.pending.size(); ++i)
      if (g.pending[i] > 0) settle(g, g.base + static_cast<std::int64_t>(i), g.pending[i]);
    if (g.shown != 0) g.changes.push_back({g.last + 1, 0});
    out.push_back(std::move(g.changes));
  }
  return out;
}

}  // namespace scalempa
