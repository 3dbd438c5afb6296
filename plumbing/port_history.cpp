#include "plumbing/port_history.h"

namespace scalempa {

void PortHistory::booked(std::size_t group, std::int64_t cycle, std::int64_t now) {
  auto& p = pending_[group];
  ++p[cycle];
  auto& d = done_[group];
  while (!p.empty() && p.begin()->first < now) {
    d.push_back(*p.begin());
    p.erase(p.begin());
  }
}

std::vector<std::vector<std::pair<std::int64_t, int>>> PortHistory::changes() const {
  std::vector<std::vector<std::pair<std::int64_t, int>>> out(done_.size());
  for (std::size_t g = 0; g < done_.size(); ++g) {
    std::vector<std::pair<std::int64_t, int>> busy = done_[g];
    busy.insert(busy.end(), pending_[g].begin(), pending_[g].end());
    int shown = 0;
    std::int64_t last = -2;
    for (const auto& [cycle, n] : busy) {
      if (shown != 0 && cycle > last + 1) out[g].push_back({last + 1, shown = 0});  // idle gap
      if (n != shown) out[g].push_back({cycle, shown = n});
      last = cycle;
    }
    if (shown != 0) out[g].push_back({last + 1, 0});
  }
  return out;
}

}  // namespace scalempa
