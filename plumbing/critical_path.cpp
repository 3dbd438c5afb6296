#include "plumbing/critical_path.h"

#include <algorithm>

namespace scalempa {

const char* to_string(PathKind kind) {
  switch (kind) {
    case PathKind::kService:
      return "service";
    case PathKind::kQueue:
      return "queue";
    case PathKind::kMemory:
      return "memory";
    case PathKind::kPortWait:
      return "port_wait";
    case PathKind::kFifoFull:
      return "fifo_full";
    case PathKind::kDependence:
      return "dependence";
    case PathKind::kReexecution:
      return "reexecution";
    case PathKind::kCommit:
      return "commit";
  }
  return "?";
}

void CriticalPath::add_to(std::vector<std::int64_t>& stack) const {
  if (stack.size() < cycles_.size()) stack.resize(cycles_.size(), 0);
  for (std::size_t e = 0; e < cycles_.size(); ++e) stack[e] += cycles_[e];
}

}  // namespace scalempa
