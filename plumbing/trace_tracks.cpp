#include "plumbing/trace_tracks.h"

#include <algorithm>
#include <numeric>

namespace scalempa {

std::vector<int> assign_tracks(const std::vector<TrackSlice>& slices) {
  std::vector<std::size_t> order(slices.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (slices[a].start != slices[b].start) return slices[a].start < slices[b].start;
    return slices[a].end > slices[b].end;
  });
  // Per sub-track, the ends of the slices still open there, innermost last. Slices come in
  // order of start, so one that ended at or before this start can hold no later slice either.
  std::vector<std::vector<std::int64_t>> open;
  std::vector<int> track(slices.size(), 0);
  for (std::size_t i : order) {
    const TrackSlice& s = slices[i];
    std::size_t k = 0;
    for (; k < open.size(); ++k) {
      std::vector<std::int64_t>& ends = open[k];
      while (!ends.empty() && ends.back() <= s.start) ends.pop_back();
      if (ends.empty() || s.end <= ends.back()) break;  // disjoint, or nested in the innermost
    }
    if (k == open.size()) open.emplace_back();
    open[k].push_back(s.end);
    track[i] = static_cast<int>(k);
  }
  return track;
}

}  // namespace scalempa
