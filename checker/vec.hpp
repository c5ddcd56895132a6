// 3-vectors over the checker's number types (Ball, Dual<N>, integers) and the thesis's
// angle formulas: the dihedral angle at edge ab of abcd as atan2(y, x) with (3.1)
//   u = b − a, v = c − a, w = d − a:  y = √(u·u)·[u, v, w],  x = (u·u)(v·w) − (u·v)(u·w).
#pragma once
#include <array>

#include "checker/ball.hpp"

namespace certimesh::check {

template <class T>
struct V3 {
  T x, y, z;
};
template <class T> V3<T> operator-(const V3<T>& a, const V3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> V3<T> cross(const V3<T>& a, const V3<T>& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
template <class T> V3<T> scale(const T& s, const V3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

template <class T>
struct Args {
  T y, x;
};
template <class T>
Args<T> dihedral_args(const V3<T>& a, const V3<T>& b, const V3<T>& c, const V3<T>& d) {
  const V3<T> u = b - a, v = c - a, w = d - a;
  const T uu = dot(u, u);
  return {sqrt_nonneg(uu) * dot(u, cross(v, w)), uu * dot(v, w) - dot(u, v) * dot(u, w)};
}

// The six edges (i, j) of a tetrahedron with the other two vertices (k, l): FORMAT.md.
inline constexpr int kTetEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};

}  // namespace certimesh::check
