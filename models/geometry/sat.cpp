#include "models/geometry/sat.h"

#include <cmath>
#include <stdexcept>

namespace scalempa {
namespace {

// Added to |R| so that near-parallel edge pairs, whose cross product is almost zero, cannot be
// declared separated by round-off. It makes the test conservative by about 1e-12 of the size.
constexpr double kParallelEps = 1e-12;

// Cost of set-up and of each axis, in sat_test's order.
constexpr SatOpCount kSetup{27 + 9, 18 + 9 + 9, 0};
constexpr SatOpCount kFaceA{3, 3, 1};
constexpr SatOpCount kFaceB{6, 5, 1};
constexpr SatOpCount kEdge{6, 4, 1};

}  // namespace

SatResult sat_test(const Obb& a, const Obb& b) {
  const Mat3& A = a.rotation;
  const Mat3& B = b.rotation;
  const Vec3& ea = a.half_extents;
  const Vec3& eb = b.half_extents;

  const Mat3 R = A.transpose() * B;  // B's axes in A's frame
  const Vec3 t = A.transpose() * (b.center - a.center);
  const Mat3 AbsR = R.cwiseAbs().array() + kParallelEps;

  int axis = 0;
  // A's face normals.
  for (int i = 0; i < 3; ++i) {
    ++axis;
    const double rb = eb[0] * AbsR(i, 0) + eb[1] * AbsR(i, 1) + eb[2] * AbsR(i, 2);
    if (std::abs(t[i]) > ea[i] + rb) return {false, axis};
  }
  // B's face normals.
  for (int j = 0; j < 3; ++j) {
    ++axis;
    const double ra = ea[0] * AbsR(0, j) + ea[1] * AbsR(1, j) + ea[2] * AbsR(2, j);
    const double tj = t[0] * R(0, j) + t[1] * R(1, j) + t[2] * R(2, j);
    if (std::abs(tj) > ra + eb[j]) return {false, axis};
  }
  // Edge cross products A_i x B_j.
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3;
    const int i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      ++axis;
      const int j1 = (j + 1) % 3;
      const int j2 = (j + 2) % 3;
      const double ra = ea[i1] * AbsR(i2, j) + ea[i2] * AbsR(i1, j);
      const double rb = eb[j1] * AbsR(i, j2) + eb[j2] * AbsR(i, j1);
      const double d = t[i2] * R(i1, j) - t[i1] * R(i2, j);
      if (std::abs(d) > ra + rb) return {false, axis};
    }
  }
  return {true, axis};
}

SatOpCount sat_op_count(int axes_tested) {
  SatOpCount c = kSetup;
  auto add = [&c](const SatOpCount& k) {
    c.multiplies += k.multiplies;
    c.additions += k.additions;
    c.comparisons += k.comparisons;
  };
  for (int axis = 1; axis <= axes_tested && axis <= 15; ++axis)
    add(axis <= 3 ? kFaceA : axis <= 6 ? kFaceB : kEdge);
  return c;
}

SatOpCount sat_formulation_op_count(const std::string& formulation) {
  if (formulation == "paper") return sat_paper_op_count();
  if (formulation == "ericson") return sat_full_op_count();
  throw std::invalid_argument("unknown SAT formulation '" + formulation + "'");
}

}  // namespace scalempa
