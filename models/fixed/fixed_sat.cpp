#include "models/fixed/fixed_sat.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace scalempa {
namespace {

using Raw = std::int64_t;
using Raw3 = std::array<Raw, 3>;
using Raw33 = std::array<Raw3, 3>;

// sum_k a[k] b[k] (a in fa, b in fb) into `out`, rounded once: a wide accumulator.
Raw dot(const Raw* a, const FixedFormat& fa, const Raw* b, const FixedFormat& fb, int n,
        const FixedFormat& out) {
  __int128 p = 0;
  for (int k = 0; k < n; ++k) p += static_cast<__int128>(a[k]) * b[k];
  return out.round_from(p, fa.frac() + fb.frac());
}

}  // namespace

FixedSat::FixedSat(int bits, double coordinate_range, double max_half_extent, Margin rule)
    : center_(FixedFormat::for_range(bits, coordinate_range)),
      unit_(FixedFormat::for_range(bits, 1.5)),
      length_(FixedFormat::for_range(bits, 12 * max_half_extent + 4 * center_.ulp())),
      coordinate_range_(coordinate_range),
      max_half_extent_(max_half_extent),
      rule_(rule) {
  if (!(coordinate_range > 0) || !(max_half_extent > 0))
    throw std::invalid_argument("FixedSat: the coordinate range and half extent must be positive");
  // The worst case over all pairs: |d_k| after the world-axis step is at most both boxes'
  // rounded-up half extents summed (6 H + 6 p), the step's allowance for d_k's rounding (at most
  // c + 1.5 p) and that rounding (c + p / 2).
  const double H = max_half_extent, p = length_.ulp(), c = center_.ulp();
  margin_ = length_.to_raw(margin_bound(6 * H + 2 * c + 8 * p, H), Rounding::kUp);
}

double FixedSat::margin_bound(double dk, double H) const {
  // Worst-case rounding errors (absolute), each derived from the input errors and the number of
  // roundings; dk bounds every |d_k| (d = cb - ca, rounded or not), H every half extent of the
  // two boxes; u, p, c the unit, length and centre ulps.
  const double u = unit_.ulp(), p = length_.ulp(), c = center_.ulp();
  const double s3 = std::sqrt(3.0);
  // An entry of R = A^T B: each input entry off by u / 2, a column sums to at most sqrt(3) in
  // magnitude, one rounding.
  const double eR = s3 * u + 0.75 * u * u + 0.5 * u;
  // A coordinate of d = cb - ca: two centres off by c / 2, one rounding into the length word.
  const double ed = c + 0.5 * p;
  // t = A^T d: its entries off by sqrt(3) ed + (u / 2) sum |d| + 3 (u / 2) ed, one rounding.
  const double et = s3 * ed + 1.5 * u * dk + 1.5 * u * ed + 0.5 * p;
  // A radius sum_j e_j |R_ij| (e rounded up by at most p), one rounding.
  const double er = 3 * H * eR + s3 * p + 3 * p * eR + 0.5 * p;
  const double face_a = et + p + er;
  const double face_b = 3 * dk * eR + s3 * et + 3 * et * eR + 0.5 * p + er + p;
  const double tmax = s3 * dk;
  const double edge = 2 * (tmax * eR + et + et * eR) + 0.5 * p + 4 * (H * eR + p + p * eR) + p;
  return std::max({face_a, face_b, edge});
}

bool FixedSat::in_range(const Obb& box) const {
  return box.center.cwiseAbs().maxCoeff() <= coordinate_range_ &&
         box.half_extents.maxCoeff() <= max_half_extent_;
}

bool FixedSat::overlap(const Obb& a, const Obb& b) const {
  if (!in_range(a) || !in_range(b))
    throw std::invalid_argument("FixedSat: a box outside the datapath's ranges");
  Raw3 ea, eb, d;
  Raw33 A, B;  // A[k][i]: entry (k, i) of a's rotation
  for (int k = 0; k < 3; ++k) {
    ea[k] = length_.to_raw(a.half_extents[k], Rounding::kUp);
    eb[k] = length_.to_raw(b.half_extents[k], Rounding::kUp);
    const Raw dc = center_.to_raw(b.center[k]) - center_.to_raw(a.center[k]);  // exact
    d[k] = length_.to_raw(center_.to_double(dc));
    for (int i = 0; i < 3; ++i) {
      A[k][i] = unit_.to_raw(a.rotation(k, i));
      B[k][i] = unit_.to_raw(b.rotation(k, i));
    }
  }
  // World axes: |d_k| beyond both boxes' summed half extents (each box reaches at most that far
  // along any unit axis), less d_k's own rounding.
  const Raw reach = ea[0] + ea[1] + ea[2] + eb[0] + eb[1] + eb[2];
  const Raw dk_error = length_.to_raw(center_.ulp() + 0.5 * length_.ulp(), Rounding::kUp);
  for (int k = 0; k < 3; ++k)
    if (std::llabs(d[k]) - dk_error > reach) return false;
  // The margin: the worst case of the formats, or (kPerPair) the same bound for this pair's own
  // |d_k| (its largest rounded |d_k| plus d_k's rounding bounds the true and the rounded value)
  // and its own largest rounded-up half extent. The bound is affine in both, so the hardware
  // evaluates it with a few constant multiplies; the double here is grown by 1e-9 for its own
  // rounding before it is rounded up into the length word.
  Raw margin = margin_;
  if (rule_ == Margin::kPerPair) {
    Raw dmax = 0, emax = 0;
    for (int k = 0; k < 3; ++k) {
      dmax = std::max(dmax, static_cast<Raw>(std::llabs(d[k])));
      emax = std::max({emax, ea[k], eb[k]});
    }
    const double dk = length_.to_double(dmax) + center_.ulp() + 0.5 * length_.ulp();
    margin = std::min(margin, length_.to_raw(margin_bound(dk, length_.to_double(emax)) * (1 + 1e-9),
                                             Rounding::kUp));
  }

  Raw33 R, AbsR;
  Raw3 t;
  for (int i = 0; i < 3; ++i) {
    const Raw col_a[3] = {A[0][i], A[1][i], A[2][i]};
    for (int j = 0; j < 3; ++j) {
      const Raw col_b[3] = {B[0][j], B[1][j], B[2][j]};
      R[i][j] = dot(col_a, unit_, col_b, unit_, 3, unit_);
      AbsR[i][j] = std::llabs(R[i][j]);
    }
    t[i] = dot(col_a, unit_, d.data(), length_, 3, length_);
  }
  auto radius = [&](const Raw3& e, Raw r0, Raw r1, Raw r2) {
    const Raw r[3] = {r0, r1, r2};
    return dot(e.data(), length_, r, unit_, 3, length_);
  };
  auto separated = [&](Raw lhs, Raw rhs) { return std::llabs(lhs) > rhs + margin; };
  for (int i = 0; i < 3; ++i)
    if (separated(t[i], ea[i] + radius(eb, AbsR[i][0], AbsR[i][1], AbsR[i][2]))) return false;
  for (int j = 0; j < 3; ++j) {
    const Raw col[3] = {R[0][j], R[1][j], R[2][j]};
    const Raw tj = dot(t.data(), length_, col, unit_, 3, length_);
    if (separated(tj, eb[j] + radius(ea, AbsR[0][j], AbsR[1][j], AbsR[2][j]))) return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const Raw ra_e[2] = {ea[i1], ea[i2]}, ra_r[2] = {AbsR[i2][j], AbsR[i1][j]};
      const Raw rb_e[2] = {eb[j1], eb[j2]}, rb_r[2] = {AbsR[i][j2], AbsR[i][j1]};
      const Raw ra = dot(ra_e, length_, ra_r, unit_, 2, length_);
      const Raw rb = dot(rb_e, length_, rb_r, unit_, 2, length_);
      const Raw td[2] = {t[i2], -t[i1]}, rd[2] = {R[i1][j], R[i2][j]};
      const Raw dd = dot(td, length_, rd, unit_, 2, length_);
      if (separated(dd, ra + rb)) return false;
    }
  }
  return true;
}

}  // namespace scalempa
