// orient3d_sign(a, b, c, d): the exact sign of the determinant [b−a, c−a, d−a] for finite
// double inputs — +1 if abcd is positively oriented, −1 if negatively, 0 if exactly coplanar.
//
// Guarantee: the returned sign is that of the exact real determinant of the given doubles,
// at every magnitude (subnormal, huge, mixed). A floating-point filter decides when it can;
// otherwise the determinant is evaluated exactly in rational arithmetic (every double is a
// rational). The filter is valid only in a stated range, and goes exact outside it:
//
//  * Range guard. Every nonzero computed difference (b−a, c−a, d−a, nine numbers) must have
//    magnitude in [2^-320, 2^320]. Then nothing underflows or overflows: a product v·w of two
//    such numbers is ≥ 2^-640 (normal); a difference s of two such products is zero or a
//    nonzero multiple of 2^-692 (both are multiples of it); u·s is ≥ 2^-1012 (normal); every
//    sum is exact or within the relative error of a normal result; every magnitude is
//    below 2^964. Without the guard, inputs scaled to 2^-356 gave wrong signs: the products
//    u·s underflow and their error is absolute, not relative to the permanent.
//  * Error bound, inside the range (round to nearest, u = 2^-53, no contraction into FMAs:
//    the build uses -ffp-contract=off). Each of the six monomials Ux·Vy·Wz of the exact
//    determinant reaches the computed det through at most 8 roundings (3 differences, the
//    product v·w, the difference s, the product u·s, two final sums), so
//    |det − D| ≤ γ8·Perm with γ8 = 8u/(1−8u) and Perm = Σ|Ux||Vy||Wz| (exact differences).
//    The computed permanent P goes through the same 8 roundings, all of magnitudes ≥ 0, so
//    Perm ≤ P/(1−u)^8. The bound itself is the rounded product fl(C·P) ≥ (1−u)·C·P (C·P ≥
//    2^-1010 or 0), so C must satisfy C·(1−u) ≥ γ8/(1−u)^8 = 8u + 128u² + O(u³):
//    C = (8 + 256u)u does, with 119u² to spare. (Shewchuk's stage-A orient3d bound is
//    (7 + 56u)u·P for his evaluation order; this one counts the differences' roundings in.)
//  * A det that is zero, within the bound, NaN or infinite (not possible inside the range,
//    but the inputs may be anything) goes exact; so does every input outside the range.
#pragma once
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>

#include "geometry/vec3.hpp"

namespace certimesh {

inline int orient3d_exact(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
  using Q = boost::multiprecision::cpp_rational;
  const Q ax(a.x), ay(a.y), az(a.z);
  const Q ux = Q(b.x) - ax, uy = Q(b.y) - ay, uz = Q(b.z) - az;
  const Q vx = Q(c.x) - ax, vy = Q(c.y) - ay, vz = Q(c.z) - az;
  const Q wx = Q(d.x) - ax, wy = Q(d.y) - ay, wz = Q(d.z) - az;
  const Q det = ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

// The filter's two pieces, for an evaluation of the same determinant in another order that
// keeps at most 8 roundings per monomial and per permanent term (TriangleBvh::side_of_plane:
// n·w with n = u × v stored): the range guard on one computed difference (a NaN fails it), and
// the bound's constant C, exact: 2^-50 + 2^-98.
inline bool orient3d_filter_in_range(double difference) {
  const double m = std::fabs(difference);
  return m == 0 || (m >= 0x1p-320 && m <= 0x1p320);
}
inline constexpr double kOrient3dFilterC = (8 + 256 * 0x1p-53) * 0x1p-53;

inline int orient3d_sign(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  // The range guard (see the top of the file); written so that a NaN fails it too.
  for (const double x : {ux, uy, uz, vx, vy, vz, wx, wy, wz})
    if (!orient3d_filter_in_range(x)) return orient3d_exact(a, b, c, d);
  const double t1 = vy * wz, t2 = vz * wy, t3 = vx * wz, t4 = vz * wx, t5 = vx * wy, t6 = vy * wx;
  const double det = ux * (t1 - t2) - uy * (t3 - t4) + uz * (t5 - t6);
  const double permanent = std::fabs(ux) * (std::fabs(t1) + std::fabs(t2)) + std::fabs(uy) * (std::fabs(t3) + std::fabs(t4)) +
                           std::fabs(uz) * (std::fabs(t5) + std::fabs(t6));
  const double bound = kOrient3dFilterC * permanent;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return orient3d_exact(a, b, c, d);
}

}  // namespace certimesh
