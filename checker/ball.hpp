// Ball: an Arb ball (arb_t, midpoint ± radius, rigorous) with value semantics, the number
// type every leaf test of the checker is evaluated in, and Dual<N>, its forward-mode
// derivatives. Precision: kPrec bits per operation.
//
// Multiplication has two modes (thread-local, see TightScope): Arb's own ball product
// (m1 m2 ± (|m1| r2 + |m2| r1 + r1 r2)), or the tight hull of the four endpoint products,
// rounded outward — never wider than an interval product. Both enclose the exact product;
// the tight mode is used to re-try a test that the ball product leaves undecided.
#pragma once
#include <arb.h>

#include <array>
#include <utility>

namespace certimesh::check {

inline constexpr slong kPrec = 64;

class Ball {
 public:
  Ball() { arb_init(x_); }
  Ball(double d) {  // NOLINT: exact conversion
    arb_init(x_);
    arb_set_d(x_, d);
  }
  Ball(int v) {  // NOLINT
    arb_init(x_);
    arb_set_si(x_, v);
  }
  Ball(const Ball& o) {
    arb_init(x_);
    arb_set(x_, o.x_);
  }
  Ball(Ball&& o) noexcept {
    arb_init(x_);
    arb_swap(x_, o.x_);
  }
  Ball& operator=(const Ball& o) {
    arb_set(x_, o.x_);
    return *this;
  }
  Ball& operator=(Ball&& o) noexcept {
    arb_swap(x_, o.x_);
    return *this;
  }
  ~Ball() { arb_clear(x_); }
  // The interval [lo, hi] of two doubles (lo <= hi), enclosed outward.
  static Ball interval(double lo, double hi);

  arb_ptr get() { return x_; }
  arb_srcptr get() const { return x_; }

  bool positive() const { return arb_is_positive(x_); }   // certainly > 0
  bool negative() const { return arb_is_negative(x_); }   // certainly < 0
  bool nonpositive() const { return arb_is_nonpositive(x_); }
  bool nonnegative() const { return arb_is_nonnegative(x_); }
  bool finite() const { return arb_is_finite(x_); }
  bool has_zero() const { return arb_contains_zero(x_); }
  // The ball's ends, rounded outward to doubles.
  double lower() const;
  double upper() const;

  static bool tight();  // the multiplication mode of this thread

 private:
  arb_t x_;
};

// Sets the tight multiplication mode for the current thread while alive.
class TightScope {
 public:
  TightScope();
  ~TightScope();
  TightScope(const TightScope&) = delete;
  TightScope& operator=(const TightScope&) = delete;

 private:
  bool saved_;
};

Ball operator+(const Ball& a, const Ball& b);
Ball operator-(const Ball& a, const Ball& b);
Ball operator-(const Ball& a);
Ball operator*(const Ball& a, const Ball& b);
Ball operator/(const Ball& a, const Ball& b);
Ball sqrt_nonneg(const Ball& a);  // √ of the non-negative part (the argument is ≥ 0 exactly)
Ball nonnegative_part(const Ball& a);  // the ball ∩ [0, ∞) (the argument is ≥ 0 exactly)
// Enclosures of sin and cos of an angle given in degrees (exact double).
void sin_cos_deg(double deg, Ball& s, Ball& c);
// atan2(y, x) in degrees, for a point (y, x) (balls).
Ball atan2_deg(const Ball& y, const Ball& x);
// Does the ball lie in [lo, hi] of doubles? Is every point ≥ d, ≤ d?
bool ge(const Ball& a, double d);
bool le(const Ball& a, double d);

template <int N>
struct Dual {
  Ball v;
  std::array<Ball, N> d;
  Dual() : v(0) { d.fill(Ball(0)); }
  Dual(const Ball& value) : v(value) { d.fill(Ball(0)); }  // NOLINT: a constant
  Dual(double c) : v(c) { d.fill(Ball(0)); }               // NOLINT
};
template <int N> Dual<N> operator+(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r;
  r.v = a.v + b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <int N> Dual<N> operator-(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r;
  r.v = a.v - b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <int N> Dual<N> operator*(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r;
  r.v = a.v * b.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <int N> Dual<N> operator/(const Dual<N>& a, const Dual<N>& b) {
  Dual<N> r;
  r.v = a.v / b.v;
  const Ball bb = b.v * b.v;
  for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] * b.v - a.v * b.d[i]) / bb;
  return r;
}
template <int N> Dual<N> operator-(const Dual<N>& a) {
  Dual<N> r;
  r.v = -a.v;
  for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
  return r;
}
template <int N> Dual<N> sqrt_nonneg(const Dual<N>& a) {
  Dual<N> r;
  r.v = sqrt_nonneg(a.v);
  const Ball twice = Ball(2) * r.v;
  for (int i = 0; i < N; ++i) r.d[i] = a.d[i] / twice;
  return r;
}

}  // namespace certimesh::check
