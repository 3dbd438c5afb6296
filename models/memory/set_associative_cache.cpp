#include "models/memory/set_associative_cache.h"

#include <algorithm>
#include <stdexcept>

namespace scalempa {

SetAssociativeCache::SetAssociativeCache(std::int64_t bytes, int ways, int line_bytes)
    : sets_(0), ways_(ways), line_bytes_(line_bytes) {
  if (ways < 1 || line_bytes < 1 || bytes < static_cast<std::int64_t>(ways) * line_bytes ||
      bytes % (static_cast<std::int64_t>(ways) * line_bytes) != 0)
    throw std::invalid_argument("cache: bytes must be a whole number of sets of ways x lines");
  sets_ = bytes / (static_cast<std::int64_t>(ways) * line_bytes);
  lines_.assign(static_cast<std::size_t>(sets_ * ways_), Line{});
}

void SetAssociativeCache::clear() {
  std::fill(lines_.begin(), lines_.end(), Line{});
}

SetAssociativeCache::Outcome SetAssociativeCache::access(std::int64_t byte_address, bool write) {
  const std::int64_t line = byte_address / line_bytes_;
  const std::int64_t set = line % sets_;
  const std::int64_t tag = line / sets_;
  Line* first = &lines_[static_cast<std::size_t>(set * ways_)];
  Line* victim = first;
  ++clock_;
  for (Line* l = first; l != first + ways_; ++l) {
    if (l->tag == tag) {
      l->used = clock_;
      l->dirty = l->dirty || write;
      ++stats_.hits;
      return {true, false};
    }
    // An invalid line first, else the least recently used.
    if (victim->tag >= 0 && (l->tag < 0 || l->used < victim->used)) victim = l;
  }
  ++stats_.misses;
  const bool writeback = victim->tag >= 0 && victim->dirty;
  if (writeback) ++stats_.writebacks;
  *victim = {tag, clock_, write};
  return {false, writeback};
}

}  // namespace scalempa
