// Vec3<T>: a 3-vector over any number type T that provides +, -, * (double, Boost
// intervals, MPFR intervals, exact integers). Nothing here rounds on its own: every
// guarantee is the number type's.
#pragma once
#include <cstdint>

namespace certimesh {

template <class T>
struct Vec3 {
  T x{}, y{}, z{};
  constexpr Vec3() = default;
  constexpr Vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  template <class U>
  constexpr explicit Vec3(const Vec3<U>& o) : x(T(o.x)), y(T(o.y)), z(T(o.z)) {}
  constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

template <class T> constexpr Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> constexpr Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> constexpr Vec3<T> operator-(const Vec3<T>& a) { return {-a.x, -a.y, -a.z}; }
template <class T, class S> constexpr Vec3<T> operator*(const S& s, const Vec3<T>& a) { return {T(s) * a.x, T(s) * a.y, T(s) * a.z}; }
template <class T> constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// [u, v, w] = u · (v × w): six times the signed volume of the tetrahedron (0, u, v, w).
template <class T> constexpr T triple(const Vec3<T>& u, const Vec3<T>& v, const Vec3<T>& w) { return dot(u, cross(v, w)); }

// a + t (b - a), the point at fraction t from a toward b.
template <class T, class S> constexpr Vec3<T> lerp(const Vec3<T>& a, const Vec3<T>& b, const S& t) {
  return {a.x + T(t) * (b.x - a.x), a.y + T(t) * (b.y - a.y), a.z + T(t) * (b.z - a.z)};
}

using Vec3d = Vec3<double>;
using Vec3i = Vec3<int64_t>;

}  // namespace certimesh
