#pragma once
// The separating-axis test of models/geometry/sat.h on a fixed-point datapath of `bits`-wide
// words, made conservative: it may call a pair that does not collide "overlapping", never a pair
// that collides "separated". (The paper's 16-bit datapath.)
//
// Formats (models/fixed/fixed_format.h): box centres in a word for the coordinate range;
// rotation entries in a word for [-1.5, 1.5]; every other length (the centres' difference, its
// coordinates in A's frame, half extents, projected radii) in a word for 12 x the largest half
// extent plus four centre ulps, which the test's first step keeps them within. Inputs are
// rounded to nearest, half extents up. A dot product accumulates exact products (a wide
// accumulator) and rounds once.
//
// The test. First the world axes: if a coordinate of the centres' difference exceeds both
// boxes' summed half extents (plus its rounding), the boxes are apart along it. Otherwise the
// 15 axes of Ericson's formulation, each with both sides' worst-case rounding error added to
// the radius side: a margin bound derived in fixed_sat.cpp from the formats and the magnitudes
// involved. Margin::kPerPair (the datapath's) takes those magnitudes from the pair (its largest
// |d_k| and half extent); kWorstCase from the ranges alone, the same for every pair. Either way
// a "separated" answer holds for the unrounded boxes.
#include "models/fixed/fixed_format.h"
#include "models/geometry/obb.h"

namespace scalempa {

class FixedSat {
 public:
  // `coordinate_range`: the largest |coordinate| of any box centre; `max_half_extent`: the
  // largest half extent of any box. std::invalid_argument if either is not positive.
  enum class Margin { kPerPair, kWorstCase };
  FixedSat(int bits, double coordinate_range, double max_half_extent,
           Margin rule = Margin::kPerPair);

  // False only if the boxes surely do not overlap. std::invalid_argument for a box outside the
  // ranges given.
  bool overlap(const Obb& a, const Obb& b) const;
  bool in_range(const Obb& box) const;

  int bits() const { return center_.bits(); }
  // The worst-case margin (a pair's own is at most this).
  double margin() const { return length_.to_double(margin_); }

 private:
  // The rounding bound for pairs whose |d_k| are at most dk and half extents at most H.
  double margin_bound(double dk, double H) const;

  FixedFormat center_, unit_, length_;
  double coordinate_range_, max_half_extent_;
  Margin rule_;
  std::int64_t margin_ = 0;  // in length_: the worst case
};

}  // namespace scalempa
