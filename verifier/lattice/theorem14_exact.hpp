// Exact arithmetic for Theorem 14's p-dependent predicates.
//
// The box endpoints of Theorem 14 live in Q(√6) (σ = (2+√6)/4), and every predicate the
// connectivity proof needs -- "p is strictly on the inner side of a facet plane", "lattice
// point q is strictly outside the circumsphere of (p, a, b, c)", "p is strictly outside the
// lattice sphere s" -- is, for integer a, b, c, q and a fixed orientation, the sign of a
// SEPARABLE quadratic in p with integer coefficients:
//     D(p) = C + Σ_i (M·p_i² + N_i·p_i)
// (the |p|² term comes with one common coefficient M). Its exact range over a box is the
// sum of three univariate ranges, so "D > 0 on the half-open box" is decided exactly, with
// no subdivision and no rounding, by comparing numbers of Q(√6); an infimum that is only
// approached on an open face is recognised as such (strict inequality still holds).
#pragma once
#include <array>
#include <string>

#include "geometry/lattices.hpp"

namespace certimesh::verifier::lattice {

using certimesh::lattice::i128;

// Decimal digits of an __int128 (exact).
std::string i128_str(i128 v);

// Checked __int128 arithmetic: every product and sum of Theorem 14's exact predicates goes
// through these, so an overflow throws std::overflow_error instead of wrapping (a wrapped
// intermediate product would pass a guard on the result).
[[noreturn]] void throw_i128_overflow(const char* op);
inline i128 cadd(i128 a, i128 b) {
  i128 r;
  if (__builtin_add_overflow(a, b, &r)) throw_i128_overflow("+");
  return r;
}
inline i128 csub(i128 a, i128 b) {
  i128 r;
  if (__builtin_sub_overflow(a, b, &r)) throw_i128_overflow("-");
  return r;
}
inline i128 cmul(i128 a, i128 b) {
  i128 r;
  if (__builtin_mul_overflow(a, b, &r)) throw_i128_overflow("*");
  return r;
}
inline i128 cmul(i128 a, i128 b, i128 c) { return cmul(cmul(a, b), c); }

// (a + b√6) / d, d > 0, kept reduced.
struct Q6 {
  i128 a = 0, b = 0, d = 1;
  static Q6 rational(i128 n, i128 den = 1);
  static Q6 make(i128 a, i128 b, i128 d);
  friend Q6 operator+(const Q6& x, const Q6& y);
  friend Q6 operator-(const Q6& x, const Q6& y);
  friend Q6 operator*(const Q6& x, const Q6& y);
  friend Q6 operator-(const Q6& x);
  int sign() const;
  friend int cmp(const Q6& x, const Q6& y) { return (x - y).sign(); }
  friend bool operator==(const Q6& x, const Q6& y) { return cmp(x, y) == 0; }
  long double approx() const;       // display and search windows only (never a proof)
  void enclose(double& lo, double& hi) const;  // outward-rounded double enclosure (MPFR, 128 bits)
  std::string str() const;          // "(2+√6)/4", "3/2", ...
};

// One coordinate range of the box: [lo, hi] with either end possibly open.
struct AxisRange {
  Q6 lo, hi;
  bool lo_open = false, hi_open = false;
};
using Box3 = std::array<AxisRange, 3>;

// D(p) = C + Σ_i (M·p_i² + N_i·p_i).
struct SepQuad {
  i128 M = 0;
  std::array<i128, 3> N{};
  i128 C = 0;
  SepQuad operator-() const { return {-M, {-N[0], -N[1], -N[2]}, -C}; }
};

Q6 eval(const SepQuad& q, const std::array<Q6, 3>& p);
double eval_double(const SepQuad& q, const std::array<double, 3>& p);  // tests only

// Exact decision of "D(p) > 0 for every p of the (half-open) box".
struct Positivity {
  bool strictly_positive = false;
  Q6 infimum;                  // min of D over the closed box = inf over the half-open box
  std::array<Q6, 3> argmin{};  // a minimiser in the closed box
  bool argmin_in_box = true;   // false: every minimiser lies on an open face (a limit point)
};
Positivity strictly_positive(const SepQuad& q, const Box3& box);

// A point of the half-open box with D(p) < 0 (or D(p) <= 0 when `allow_zero`) near the
// minimiser, moved inside across open faces by a dyadic step; exact. Returns false if none
// was found (D > 0 on the box, or the step search failed).
bool violating_point(const SepQuad& q, const Box3& box, bool allow_zero, std::array<Q6, 3>& p);

}  // namespace certimesh::verifier::lattice
