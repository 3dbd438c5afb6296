#pragma once
// Separating-axis test between two OBBs over all 15 candidate axes (3 face normals of each box,
// 9 edge-edge cross products), in the formulation of Gottschalk et al. (RAPID) / Ericson,
// "Real-Time Collision Detection" 4.4.1: the relative rotation and translation are computed once
// in A's frame and every axis is then a handful of scalar products.
//
// Operation counts. With every axis evaluated (no early exit) one test costs 117 multiplications
// and 96 additions/subtractions, plus 15 comparisons and 9 absolute values:
//   set-up: R = A^T B (27 mul, 18 add), t = A^T (cb - ca) (9 mul, 9 add), |R| + eps (9 add);
//   A's 3 face axes 3 mul + 3 add each; B's 3 face axes 6 mul + 5 add each;
//   9 edge axes 6 mul + 4 add each.
// The paper counts 459 and 315 for one 3D test. That count fits a formulation that forms each of
// the 15 axes explicitly (9 cross products: 54 mul) and projects both boxes' extents onto it
// with full 3-vector dot products; reusing R and t, as here, removes most of that work. The
// accelerator model takes either (architecture.collision_check.sat_formulation): the paper's,
// by default, to model the paper's hardware, or ours, what a datapath built on this one does.
// Both decide the same overlap, so the formulation changes cost, never the plan.
#include <string>

#include "models/geometry/obb.h"

namespace scalempa {

struct SatOpCount {
  int multiplies = 0;
  int additions = 0;
  int comparisons = 0;
};

struct SatResult {
  bool overlap = false;
  int axes_tested = 0;  // 1..15: how far the test got before finding a separating axis
};

// Exits at the first separating axis. Touching boxes count as overlapping.
SatResult sat_test(const Obb& a, const Obb& b);

inline bool obb_overlap(const Obb& a, const Obb& b) {
  return sat_test(a, b).overlap;
}

// Operations executed by a test that evaluated `axes_tested` axes (in the order of sat_test).
SatOpCount sat_op_count(int axes_tested);

// The cost of one full test (all 15 axes) in the formulation above ("ericson").
inline SatOpCount sat_full_op_count() {
  return sat_op_count(15);
}

// The paper's count for one full test (Sec. III-A: 459 multiplications, 315 additions), with one
// comparison per axis as here.
inline SatOpCount sat_paper_op_count() {
  return {459, 315, 15};
}

// One full test's cost in the named formulation: "paper" or "ericson" (the values
// architecture.collision_check.sat_formulation accepts); std::invalid_argument for another.
SatOpCount sat_formulation_op_count(const std::string& formulation);

}  // namespace scalempa
