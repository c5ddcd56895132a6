// Dual<T, N>: forward-mode derivatives over any number type T (here the interval types),
// so the geometry templates of geometry/tet_measures.hpp yield, unchanged, an enclosure of
// a quantity and of its N partial derivatives over a box. Enclosure guarantee: if every
// input's value and gradient enclose the true ones over the box, so do the outputs (each
// rule below is the calculus rule evaluated in T's outward-rounded arithmetic).
#pragma once
#include <array>

namespace certimesh::verifier {

template <class T, int N>
struct Dual {
  T v;
  std::array<T, N> d;
  Dual() : v(0) { d.fill(T(0)); }
  Dual(int c) : v(c) { d.fill(T(0)); }     // NOLINT: constants convert implicitly
  Dual(double c) : v(c) { d.fill(T(0)); }  // NOLINT
  Dual(const T& value, const std::array<T, N>& grad) : v(value), d(grad) {}
};

template <class T, int N> Dual<T, N> operator+(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v + b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <class T, int N> Dual<T, N> operator-(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v - b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <class T, int N> Dual<T, N> operator-(const Dual<T, N>& a) {
  Dual<T, N> r;
  r.v = -a.v;
  for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
  return r;
}
template <class T, int N> Dual<T, N> operator*(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v * b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <class T, int N> Dual<T, N> operator/(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r;
  r.v = a.v / b.v;
  const T bb = b.v * b.v;
  for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] * b.v - a.v * b.d[i]) / bb;
  return r;
}
template <class T, int N> Dual<T, N> sqrt(const Dual<T, N>& a) {
  using std::sqrt;
  Dual<T, N> r;
  r.v = sqrt(a.v);
  const T twice = T(2) * r.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] / twice;
  return r;
}

}  // namespace certimesh::verifier
