// Positions on case segments in any number type T: X(λ) = P + (lo + λ(hi − lo))·D with
// lo, hi = a + b·α, α the exact double the mesher uses. For interval T every result
// encloses the exact real value (α is converted exactly; the arithmetic rounds outward).
#pragma once
#include "cases/enumerator.hpp"

namespace certimesh::verifier {

template <class T>
T alpha_value(const cases::AlphaAffine& v, bcc::EdgeColor color, const cases::RowSpec& row) {
  const double alpha = color == bcc::EdgeColor::Black ? row.alpha_long : row.alpha_short;
  return T(double(v.a)) + T(double(v.b)) * T(alpha);
}

// Position at parameter λ ∈ [0, 1] (λ may itself be an interval, or a Dual).
template <class T, class L>
Vec3<T> segment_point(const cases::Segment& s, const L& lambda, const cases::RowSpec& row) {
  const T lo = alpha_value<T>(s.lo, s.color, row), hi = alpha_value<T>(s.hi, s.color, row);
  const T t = lo + T(lambda) * (hi - lo);
  return {T(double(s.P.x)) + t * T(double(s.D.x)), T(double(s.P.y)) + t * T(double(s.D.y)), T(double(s.P.z)) + t * T(double(s.D.z))};
}

template <class T>
Vec3<T> segment_end(const cases::Segment& s, int end, const cases::RowSpec& row) {
  const T t = alpha_value<T>(end == 0 ? s.lo : s.hi, s.color, row);
  return {T(double(s.P.x)) + t * T(double(s.D.x)), T(double(s.P.y)) + t * T(double(s.D.y)), T(double(s.P.z)) + t * T(double(s.D.z))};
}

}  // namespace certimesh::verifier
