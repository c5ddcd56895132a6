// The shadow checker of the interval layer (verifier/interval/shadow.hpp): it accepts the
// endpoints the rounding policies compute inside and outside a RoundingScope as they should
// be used, and catches an endpoint rounded the wrong way — an IntervalFast product computed
// outside its RoundingScope, a wrong conversion — by aborting (or counting, for the test).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "verifier/interval/rounding.hpp"
#include "verifier/interval/shadow.hpp"

using namespace certimesh::verifier;

namespace {

struct CountViolations {
  CountViolations() { shadow::set_abort_on_violation(false); }
  ~CountViolations() { shadow::set_abort_on_violation(true); }
};

TEST(IntervalShadow, AcceptsCorrectEndpointsAndRejectsWrongOnes) {
  CountViolations guard;
  const uint64_t v0 = shadow::violations(), c0 = shadow::checks();
  const double one_up = std::nextafter(1.0, 2.0), third_dn = 0x1.5555555555555p-2, third_up = 0x1.5555555555556p-2;
  shadow::check(shadow::Op::Add, false, 1.0, 1e-30, 1.0);     // 1 <= 1 + 1e-30
  shadow::check(shadow::Op::Add, true, 1.0, 1e-30, one_up);   // next double >= it
  shadow::check(shadow::Op::Div, false, 1.0, 3.0, third_dn);
  shadow::check(shadow::Op::Div, true, 1.0, 3.0, third_up);
  shadow::check(shadow::Op::Mul, true, 3.0, 4.0, 12.0);       // exact: both directions
  shadow::check(shadow::Op::Mul, false, 3.0, 4.0, 12.0);
  shadow::check(shadow::Op::Sqrt, false, 2.0, 0.0, 0x1.6a09e667f3bccp+0);
  shadow::check(shadow::Op::Sub, false, 0x1p-1074, 0x1p-1073, -0x1p-1074);  // subnormals
  shadow::check_conversion((1LL << 53) + 1, false, double(1LL << 53));
  shadow::check_conversion(~0ULL, true, 0x1p64);
  EXPECT_EQ(shadow::violations(), v0);
  shadow::check(shadow::Op::Add, true, 1.0, 1e-30, 1.0);  // 1 < 1 + 1e-30: not an upper bound
  shadow::check(shadow::Op::Div, false, 1.0, 3.0, third_up);
  shadow::check(shadow::Op::Div, true, 1.0, 3.0, third_dn);
  shadow::check(shadow::Op::Sqrt, true, 2.0, 0.0, 0x1.6a09e667f3bccp+0);
  shadow::check_conversion((1LL << 53) + 1, true, double(1LL << 53));
  EXPECT_EQ(shadow::violations(), v0 + 5);
  EXPECT_EQ(shadow::checks(), c0 + 15);
  // Infinities and NaN are not checked (checking_strict and the callers handle them).
  shadow::check(shadow::Op::Add, true, std::numeric_limits<double>::infinity(), 1.0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(shadow::checks(), c0 + 15);
}

TEST(IntervalShadow, CatchesIntervalFastOutsideItsRoundingScope) {
  CountViolations guard;
  const uint64_t v0 = shadow::violations();
  // The policy's own endpoints, checked the way the shadow build checks them: correct in a
  // RoundingScope, and the lower endpoint of 0.1·3 wrong in round-to-nearest (the
  // precondition broken), where −round_nearest(−x·y) rounds up.
  OpaqueRoundedArithUp rnd;
  double lo, hi;
  {
    RoundingScope up;
    lo = rnd.mul_down(0.1, 3.0);
    hi = rnd.mul_up(0.1, 3.0);
  }
  shadow::check(shadow::Op::Mul, false, 0.1, 3.0, lo);
  shadow::check(shadow::Op::Mul, true, 0.1, 3.0, hi);
  EXPECT_EQ(shadow::violations(), v0);
  const double wrong_lo = rnd.mul_down(0.1, 3.0);  // no RoundingScope
  EXPECT_EQ(wrong_lo, 0.30000000000000004);  // > 0.1·3 = 0.3000000000000000166… (double 0.1)
  shadow::check(shadow::Op::Mul, false, 0.1, 3.0, wrong_lo);
  EXPECT_GE(shadow::violations(), v0 + 1);  // (+1 more in the shadow build: the policy checks itself)
}

TEST(IntervalShadowDeathTest, AViolationAborts) {
  EXPECT_DEATH(shadow::check(shadow::Op::Add, true, 1.0, 1e-30, 1.0), "not an enclosure");
}

}  // namespace
