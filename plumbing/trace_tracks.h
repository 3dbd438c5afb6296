#pragma once
// Sub-tracks for one trace thread. Trace viewers draw a thread's slices as a stack of nested
// calls, so two slices that overlap without nesting (two SC_THREADs recording on one thread
// name, such as Tree Refinement's refiners) are drawn wrong. Each slice goes to the first
// sub-track where it is disjoint from, or nested in, the slices already there.
#include <cstdint>
#include <vector>

namespace scalempa {

struct TrackSlice {
  std::int64_t start = 0, end = 0;
};

// The sub-track of each slice (0 is the thread itself). Slices are placed in order of start,
// the longer first on a tie (so it can hold the shorter), then in the order given, so the same
// slices always get the same sub-tracks.
std::vector<int> assign_tracks(const std::vector<TrackSlice>& slices);

}  // namespace scalempa
