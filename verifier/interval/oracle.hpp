// MPFR reference results for the interval layer's checks (start-up self-test and CI tests).
//
// mpfr_rounded(op, a, b, rnd) is the IEEE binary64 result of `a op b` (or sqrt(a)) rounded
// in direction rnd: MPFR computes it correctly rounded to 53 bits with an unbounded
// exponent, and mpfr_get_d rounds that to double in the SAME direction. For directed
// rounding the two roundings compose into one (every double is a 53-bit MPFR number), so
// this is exactly what a correct FPU returns in FE_DOWNWARD / FE_UPWARD, subnormals and
// overflow included. (Not valid for MPFR_RNDN with subnormal results; not used so.)
#pragma once

#include <mpfr.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>

#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/rounding.hpp"

namespace certimesh::verifier::interval_check {

enum class Op { Add, Sub, Mul, Div, Sqrt };
const char* op_name(Op op);
double mpfr_rounded(Op op, double a, double b, mpfr_rnd_t rnd);

// Random double with uniformly random sign and mantissa. Narrow: binary exponent in
// [-60, 60]. Wide: biased exponent field uniform in [0, 2046] (subnormals included).
// About 1 in 8 values is a small integer (exact results occur).
double random_double(std::mt19937_64& rng, bool wide);

struct CheckResult {
  long checked = 0;
  long mismatches = 0;
  std::string first_mismatch;
  void add_mismatch(const std::string& what) {
    if (mismatches++ == 0) first_mismatch = what;
  }
};

std::string describe(Op op, double a, double b, double lo, double hi, double want_lo, double want_hi);

// Evaluate one operation in the interval type I (for IntervalFast, inside a RoundingScope).
template <class I>
I apply_op(Op op, const I& x, const I& y) {
  auto f = [&]() -> I {
    switch (op) {
      case Op::Add: return x + y;
      case Op::Sub: return x - y;
      case Op::Mul: return x * y;
      case Op::Div: return x / y;
      case Op::Sqrt: return sqrt(x);
    }
    return x;
  };
  if constexpr (std::is_same_v<I, IntervalFast>) {
    RoundingScope up;
    return f();
  } else {
    return f();
  }
}

// Point operands: the endpoints of I(a) op I(b) must EQUAL MPFR's RNDD / RNDU results.
template <class I>
CheckResult check_point_ops(std::mt19937_64& rng, int n, bool wide) {
  CheckResult res;
  constexpr Op kOps[] = {Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Sqrt};
  for (int i = 0; i < n; ++i) {
    for (Op op : kOps) {
      double a = random_double(rng, wide), b = random_double(rng, wide);
      if (op == Op::Sqrt) a = std::fabs(a);
      if (op == Op::Div && b == 0) b = 1.5;
      const I r = apply_op<I>(op, I(a), I(b));
      const double want_lo = mpfr_rounded(op, a, b, MPFR_RNDD), want_hi = mpfr_rounded(op, a, b, MPFR_RNDU);
      ++res.checked;
      if (!(r.lower() == want_lo && r.upper() == want_hi))
        res.add_mismatch(describe(op, a, b, r.lower(), r.upper(), want_lo, want_hi));
    }
  }
  return res;
}

// Interval operands: I([a0,a1]) op I([b0,b1]) must contain MPFR's RNDD/RNDU results of
// the operation at every corner (and, for these monotone-per-corner operations, its
// endpoints must be the extreme corner values).
template <class I>
CheckResult check_interval_ops(std::mt19937_64& rng, int n, bool wide) {
  CheckResult res;
  constexpr Op kOps[] = {Op::Add, Op::Sub, Op::Mul, Op::Div, Op::Sqrt};
  for (int i = 0; i < n; ++i) {
    for (Op op : kOps) {
      double a0 = random_double(rng, wide), a1 = random_double(rng, wide);
      double b0 = random_double(rng, wide), b1 = random_double(rng, wide);
      if (a0 > a1) std::swap(a0, a1);
      if (b0 > b1) std::swap(b0, b1);
      if (op == Op::Sqrt && a0 < 0) {
        a0 = std::fabs(a0);
        a1 = std::fabs(a1);
        if (a0 > a1) std::swap(a0, a1);
      }
      if (op == Op::Div && b0 <= 0 && b1 >= 0) {
        b0 = std::fabs(b1) + 0.5;
        b1 = std::isfinite(b0 * 2) ? b0 * 2 : b0;
      }
      const I r = apply_op<I>(op, I(a0, a1), I(b0, b1));
      double want_lo = INFINITY, want_hi = -INFINITY;
      const double as[2] = {a0, a1}, bs[2] = {b0, b1};
      for (double a : as)
        for (double b : bs) {
          want_lo = std::fmin(want_lo, mpfr_rounded(op, a, b, MPFR_RNDD));
          want_hi = std::fmax(want_hi, mpfr_rounded(op, a, b, MPFR_RNDU));
        }
      ++res.checked;
      if (!(r.lower() == want_lo && r.upper() == want_hi))
        res.add_mismatch(describe(op, a0, b0, r.lower(), r.upper(), want_lo, want_hi) + " (interval operands [" +
                         std::to_string(a0) + "," + std::to_string(a1) + "] [" + std::to_string(b0) + "," +
                         std::to_string(b1) + "])");
    }
  }
  return res;
}

}  // namespace certimesh::verifier::interval_check
