// Positions on case segments in any number type T: X(λ) = P + (lo + λ(hi − lo))·D with
// lo, hi = a + b·α, α the exact double the mesher uses. For interval T every result
// encloses the exact real value (α is converted exactly; the arithmetic rounds outward).
//
// α may itself be a T (AlphaValues): an interval of α values, or a Dual variable, so that
// a position — and every quantity computed from it — encloses its values for every α in a
// box (verifier/alpha/). A segment end a + b·α is affine in α and λ enters as
// lo + λ(hi − lo), so a cut at t = α + s(1 − 2α) or a warp to t = s·α is exactly this
// parametrization with α free.
#pragma once
#include "cases/enumerator.hpp"

namespace certimesh::verifier {

// α_long and α_short as values of T (points, intervals or Dual variables).
template <class T>
struct AlphaValues {
  T along, ashort;
};
template <class T>
AlphaValues<T> row_alpha(const cases::RowSpec& row) {
  return {T(row.alpha_long), T(row.alpha_short)};
}

template <class T>
T alpha_value(const cases::AlphaAffine& v, bcc::EdgeColor color, const AlphaValues<T>& alpha) {
  return T(double(v.a)) + T(double(v.b)) * (color == bcc::EdgeColor::Black ? alpha.along : alpha.ashort);
}
template <class T>
T alpha_value(const cases::AlphaAffine& v, bcc::EdgeColor color, const cases::RowSpec& row) {
  return alpha_value<T>(v, color, row_alpha<T>(row));
}

// Position at parameter λ ∈ [0, 1] (λ may itself be an interval, or a Dual).
template <class T, class L>
Vec3<T> segment_point(const cases::Segment& s, const L& lambda, const AlphaValues<T>& alpha) {
  const T lo = alpha_value<T>(s.lo, s.color, alpha), hi = alpha_value<T>(s.hi, s.color, alpha);
  const T t = lo + T(lambda) * (hi - lo);
  return {T(double(s.P.x)) + t * T(double(s.D.x)), T(double(s.P.y)) + t * T(double(s.D.y)), T(double(s.P.z)) + t * T(double(s.D.z))};
}
template <class T, class L>
Vec3<T> segment_point(const cases::Segment& s, const L& lambda, const cases::RowSpec& row) {
  return segment_point<T>(s, lambda, row_alpha<T>(row));
}

template <class T>
Vec3<T> segment_end(const cases::Segment& s, int end, const AlphaValues<T>& alpha) {
  const T t = alpha_value<T>(end == 0 ? s.lo : s.hi, s.color, alpha);
  return {T(double(s.P.x)) + t * T(double(s.D.x)), T(double(s.P.y)) + t * T(double(s.D.y)), T(double(s.P.z)) + t * T(double(s.D.z))};
}
template <class T>
Vec3<T> segment_end(const cases::Segment& s, int end, const cases::RowSpec& row) {
  return segment_end<T>(s, end, row_alpha<T>(row));
}

}  // namespace certimesh::verifier
