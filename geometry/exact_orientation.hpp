// orient3d_sign(a, b, c, d): the exact sign of the determinant [b−a, c−a, d−a] for double
// inputs — +1 if abcd is positively oriented, −1 if negatively, 0 if exactly coplanar.
//
// Guarantee: the returned sign is that of the exact real determinant of the given doubles.
// A floating-point evaluation decides when its magnitude exceeds the error bound of
// Shewchuk's orient3d (stage A: (7 + 56ε)ε times the permanent); otherwise the determinant
// is evaluated exactly in rational arithmetic (every double is a rational).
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

inline int orient3d_sign(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  const double t1 = vy * wz, t2 = vz * wy, t3 = vx * wz, t4 = vz * wx, t5 = vx * wy, t6 = vy * wx;
  const double det = ux * (t1 - t2) - uy * (t3 - t4) + uz * (t5 - t6);
  const double permanent = std::fabs(ux) * (std::fabs(t1) + std::fabs(t2)) + std::fabs(uy) * (std::fabs(t3) + std::fabs(t4)) +
                           std::fabs(uz) * (std::fabs(t5) + std::fabs(t6));
  constexpr double eps = 0x1p-53;
  // The differences b−a etc. are themselves rounded; bound them together with the products
  // generously (the exact path is cheap when it is rare).
  const double bound = (16 + 256 * eps) * eps * permanent;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return orient3d_exact(a, b, c, d);
}

}  // namespace certimesh
