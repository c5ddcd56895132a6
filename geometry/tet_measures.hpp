// Tetrahedron measures, generic over the number type (double, intervals, MPFR).
// One implementation; the proof engine instantiates the same templates the mesher uses.
//
// Angles are returned as atan2 arguments (y, x) with angle = atan2(y, x) ∈ [0, π], so that
// interval backends can bound the angle from enclosures of y and x with correctly rounded
// atan2 (MPFR) — libm's atan2 is never used in a proof. `angle_deg(...)` is the double
// convenience for the mesher and the quality reports.
#pragma once
#include <array>
#include <cmath>

#include "geometry/vec3.hpp"

namespace certimesh {

template <class T>
struct Atan2Args {
  T y;  // sine-like argument
  T x;  // cosine-like argument
};

// Dihedral angle at edge ab of tetrahedron abcd, by formula (3.1) of the thesis:
//   θ = cot⁻¹( (√(u·u)(v·w) − (u·v)(u·w)/√(u·u)) / [u,v,w] ),  u = b−a, v = c−a, w = d−a,
// scaled by √(u·u) > 0 (which leaves the angle unchanged) to
//   θ = atan2( √(u·u)·[u,v,w],  (u·u)(v·w) − (u·v)(u·w) ).
// y > 0 exactly when abcd is positively oriented; for a negatively oriented tetrahedron
// the caller takes |y| (the angle is then the same, measured on the mirror image).
template <class T>
Atan2Args<T> dihedral_args(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& d) {
  using std::sqrt;
  const Vec3<T> u = b - a, v = c - a, w = d - a;
  const T uu = dot(u, u);
  return {sqrt(uu) * triple(u, v, w), uu * dot(v, w) - dot(u, v) * dot(u, w)};
}

// Plane angle ∠bac of triangle abc, by formula (3.2):
//   φ = cot⁻¹( (u·v) / ‖u × v‖ ),  u = b−a, v = c−a,  i.e.  φ = atan2(‖u×v‖, u·v),
// with the cross product written out component by component as in the thesis.
template <class T>
Atan2Args<T> plane_args(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) {
  using std::sqrt;
  const Vec3<T> u = b - a, v = c - a;
  const T cx = u.y * v.z - u.z * v.y, cy = u.z * v.x - u.x * v.z, cz = u.x * v.y - u.y * v.x;
  return {sqrt(cx * cx + cy * cy + cz * cz), dot(u, v)};
}

// Six times the signed volume: [b−a, c−a, d−a]. Positive for positively oriented abcd.
template <class T>
T orient6(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& d) {
  return triple(b - a, c - a, d - a);
}

template <class T>
T signed_volume(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& d) {
  return orient6(a, b, c, d) / T(6);
}

// Circumradius of abcd: R = ‖ |u|²(v×w) + |v|²(w×u) + |w|²(u×v) ‖ / (2 |[u,v,w]|).
template <class T>
T circumradius(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& d) {
  using std::sqrt;
  using std::abs;
  const Vec3<T> u = b - a, v = c - a, w = d - a;
  const Vec3<T> n = dot(u, u) * cross(v, w) + dot(v, v) * cross(w, u) + dot(w, w) * cross(u, v);
  return sqrt(dot(n, n)) / (T(2) * abs(triple(u, v, w)));
}

// Radius-edge ratio: circumradius over the shortest edge.
template <class T>
T radius_edge_ratio(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& d) {
  using std::sqrt;
  using std::min;
  const std::array<Vec3<T>, 4> p{a, b, c, d};
  T shortest2 = dot(p[1] - p[0], p[1] - p[0]);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) shortest2 = min(shortest2, dot(p[j] - p[i], p[j] - p[i]));
  return circumradius(a, b, c, d) / sqrt(shortest2);
}

// The six edges of a tetrahedron as (i, j, k, l): dihedral angle at edge ij, k and l the
// other two vertices. Used by every caller that walks all six dihedral angles.
inline constexpr std::array<std::array<int, 4>, 6> kTetEdges{{
    {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}}};
// The four faces (i, j, k) with the opposite vertex l; each face is listed so that
// (i, j, k) seen from outside a positively oriented tetrahedron is counter-clockwise.
inline constexpr std::array<std::array<int, 4>, 4> kTetFaces{{
    {1, 2, 3, 0}, {0, 3, 2, 1}, {0, 1, 3, 2}, {0, 2, 1, 3}}};

// --- double conveniences for the mesher and quality reports (not for proofs) ---
inline constexpr double kPi = 3.14159265358979323846;
inline double rad2deg(double r) { return r * (180.0 / kPi); }

inline double dihedral_deg(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
  const auto g = dihedral_args(a, b, c, d);
  return rad2deg(std::atan2(std::fabs(g.y), g.x));
}
inline double plane_deg(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const auto g = plane_args(a, b, c);
  return rad2deg(std::atan2(g.y, g.x));
}

}  // namespace certimesh
