// Exact geometry for the checker's combinatorial checks: positions of the form
// c + e_long·α_long + e_short·α_short (c, e integers, α the certificate's exact doubles),
// held as integers scaled by 2^K (K the larger of the α's binary denominators), so that
// every comparison and every triple product is exact (GMP beyond 128 bits).
#pragma once
#include <gmpxx.h>

#include <array>
#include <cstdint>

namespace certimesh::check {

using I128 = __int128;
using XPt = std::array<I128, 3>;

// The two ends of a closed segment (a point: both ends equal).
struct XSeg {
  XPt e0, e1;
};

class Scale {
 public:
  // Throws Rejection("alpha") unless both α are dyadic with denominators ≤ 2^62 and in (0, ½].
  Scale(double alpha_long, double alpha_short);
  // a + b·α of the colour (black: α_long), scaled.
  I128 affine(int a, int b, bool black) const { return I128(a) * one_ + I128(b) * (black ? al_ : as_); }
  I128 one() const { return one_; }
  // P + t·D with t scaled (P, D integer).
  XPt point(const std::array<int64_t, 3>& P, const std::array<int64_t, 3>& D, I128 t) const {
    return {I128(P[0]) * one_ + t * D[0], I128(P[1]) * one_ + t * D[1], I128(P[2]) * one_ + t * D[2]};
  }
  XPt lattice(const std::array<int64_t, 3>& P) const { return {I128(P[0]) * one_, I128(P[1]) * one_, I128(P[2]) * one_}; }

 private:
  I128 one_ = 1, al_ = 0, as_ = 0;
};

inline XPt operator+(const XPt& a, const XPt& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline XPt operator-(const XPt& a, const XPt& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// The signed axis permutation g ∈ [0, 48) of FORMAT.md applied to a vector.
XPt signed_permutation(int g, const XPt& v);
// Is there a translation t with g(from[j]) + t = to[j] (as closed point sets) for all j?
bool congruent(int g, const XSeg* from, const XSeg* to, int n);
bool same_set(const XSeg& a, const XSeg& b);

mpz_class to_mpz(I128 v);
// Six times the signed volume of (a, b, c, d), exactly (scaled by 2^(3K)): its sign.
int orientation_sign(const XPt& a, const XPt& b, const XPt& c, const XPt& d);

}  // namespace certimesh::check
