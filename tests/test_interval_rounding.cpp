// Interval / IntervalFast (verifier/interval/rounding.hpp) against MPFR's correctly rounded
// RNDD / RNDU results, per operation, plus the directed-rounding and barrier traps.
#include <gtest/gtest.h>

#include <cfenv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "verifier/interval/oracle.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/interval/self_test.hpp"

namespace {

using namespace certimesh::verifier;
using namespace certimesh::verifier::interval_check;
namespace bi = boost::numeric::interval_lib;

using ExactNoRounding = boost::numeric::interval<double, bi::policies<bi::rounded_arith_exact<double>, bi::checking_strict<double>>>;
using StockBoost = boost::numeric::interval<double, bi::policies<bi::save_state<bi::rounded_arith_std<double>>, bi::checking_strict<double>>>;

void report(const char* what, const CheckResult& r) {
  std::printf("[ measured ] %s: %ld checks, %ld mismatches%s%s\n", what, r.checked, r.mismatches,
              r.mismatches ? "; first: " : "", r.first_mismatch.c_str());
}

TEST(IntervalRounding, PointOpsEqualMpfrNarrowRange) {
  std::mt19937_64 rng(101);
  const CheckResult r = check_point_ops<Interval>(rng, 60'000, false);
  report("Interval point ops, |exponent| <= 60", r);
  EXPECT_EQ(r.checked, 300'000);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

TEST(IntervalRounding, PointOpsEqualMpfrFullRangeSubnormalsOverflow) {
  std::mt19937_64 rng(102);
  const CheckResult r = check_point_ops<Interval>(rng, 40'000, true);
  report("Interval point ops, full double range", r);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

TEST(IntervalRounding, FastPointOpsEqualMpfr) {
  std::mt19937_64 rng(103);
  CheckResult r = check_point_ops<IntervalFast>(rng, 40'000, false);
  report("IntervalFast point ops, narrow", r);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
  r = check_point_ops<IntervalFast>(rng, 40'000, true);
  report("IntervalFast point ops, full range", r);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

TEST(IntervalRounding, IntervalOperandsEncloseCorners) {
  std::mt19937_64 rng(104);
  CheckResult r = check_interval_ops<Interval>(rng, 20'000, false);
  report("Interval interval ops, narrow", r);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
  r = check_interval_ops<Interval>(rng, 20'000, true);
  report("Interval interval ops, full range", r);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
  r = check_interval_ops<IntervalFast>(rng, 20'000, true);
  report("IntervalFast interval ops, full range", r);
  EXPECT_EQ(r.mismatches, 0) << r.first_mismatch;
}

// The oracle must reject interval types that do not round outward; the stock Boost policy
// is measured (its miscompilation depends on inlining context, so it is not asserted).
TEST(IntervalRounding, OracleCatchesBrokenPolicies) {
  std::mt19937_64 rng(105);
  const CheckResult exact = check_point_ops<ExactNoRounding>(rng, 20'000, false);
  report("rounded_arith_exact (no rounding) point ops", exact);
  EXPECT_GT(exact.mismatches, exact.checked / 2);
  const CheckResult stock = check_point_ops<StockBoost>(rng, 20'000, false);
  report("stock save_state<rounded_arith_std<double>> point ops", stock);
  const StockBoost s2 = sqrt(StockBoost(2.0));
  std::printf("[ measured ] stock policy: sqrt(2) width %g, 1/3 width %g\n", s2.upper() - s2.lower(),
              (StockBoost(1.0) / StockBoost(3.0)).upper() - (StockBoost(1.0) / StockBoost(3.0)).lower());
}

// Literal operands: a policy that let the compiler fold these would give zero width.
TEST(IntervalRounding, DirectedRoundingNonzeroWidths) {
  const Interval third = Interval(1.0) / Interval(3.0);
  const Interval root2 = sqrt(Interval(2.0));
  const Interval tenth = Interval(0.1) + Interval(0.2);
  const Interval prod = Interval(0.1) * Interval(3.0);
  EXPECT_LT(third.lower(), third.upper());
  EXPECT_EQ(std::nextafter(third.lower(), 1.0), third.upper());  // exactly one ulp
  EXPECT_LT(root2.lower(), root2.upper());
  EXPECT_EQ(std::nextafter(root2.lower(), 2.0), root2.upper());
  EXPECT_LT(tenth.lower(), tenth.upper());
  EXPECT_LT(prod.lower(), prod.upper());
  EXPECT_EQ(third.lower(), mpfr_rounded(Op::Div, 1.0, 3.0, MPFR_RNDD));
  EXPECT_EQ(root2.upper(), mpfr_rounded(Op::Sqrt, 2.0, 0.0, MPFR_RNDU));
  // exact operations stay points
  const Interval q = Interval(1.0) / Interval(4.0), r4 = sqrt(Interval(9.0)), s = Interval(0.5) + Interval(0.25);
  EXPECT_EQ(q.lower(), 0.25);
  EXPECT_EQ(q.upper(), 0.25);
  EXPECT_EQ(r4.lower(), 3.0);
  EXPECT_EQ(r4.upper(), 3.0);
  EXPECT_EQ(s.lower(), s.upper());
  // tiny results: subnormal, and below the smallest subnormal
  const Interval sub = Interval(std::numeric_limits<double>::min()) * Interval(1.0 / 3.0);
  EXPECT_GT(sub.lower(), 0.0);
  EXPECT_LT(sub.lower(), sub.upper());
  const Interval under = Interval(std::numeric_limits<double>::denorm_min()) * Interval(0.25);
  EXPECT_EQ(under.lower(), 0.0);
  EXPECT_EQ(under.upper(), std::numeric_limits<double>::denorm_min());
  // overflow: the upper endpoint goes to +inf, the lower stays finite
  const Interval big = Interval(std::numeric_limits<double>::max()) * Interval(2.0);
  EXPECT_EQ(big.lower(), std::numeric_limits<double>::max());
  EXPECT_TRUE(std::isinf(big.upper()));
}

TEST(IntervalRounding, FastTypeInsideScope) {
  IntervalFast third, root2;
  {
    RoundingScope up;
    EXPECT_TRUE(rounding_is_upward());
    third = IntervalFast(1.0) / IntervalFast(3.0);
    root2 = sqrt(IntervalFast(2.0));
    {
      RoundingScope nested;
      EXPECT_TRUE(rounding_is_upward());
    }
    EXPECT_TRUE(rounding_is_upward());
  }
  EXPECT_FALSE(rounding_is_upward());
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  const Interval t = Interval(1.0) / Interval(3.0), r = sqrt(Interval(2.0));
  EXPECT_EQ(third.lower(), t.lower());
  EXPECT_EQ(third.upper(), t.upper());
  EXPECT_EQ(root2.lower(), r.lower());
  EXPECT_EQ(root2.upper(), r.upper());
  // Outside a scope the precondition is violated and the lower endpoint is wrong: documents
  // that the precondition matters (round-to-nearest gives the same value for both ends).
  const IntervalFast bad = IntervalFast(1.0) / IntervalFast(3.0);
  EXPECT_TRUE(bad.lower() > t.lower() || bad.upper() < t.upper());
}

// save_state: the result does not depend on the caller's mode, and the mode is restored.
TEST(IntervalRounding, IndependentOfCallerModeAndRestoresIt) {
  std::mt19937_64 rng(106);
  const int modes[] = {FE_TONEAREST, FE_DOWNWARD, FE_UPWARD, FE_TOWARDZERO};
  for (int i = 0; i < 2000; ++i) {
    const double a = random_double(rng, false), b0 = random_double(rng, false), b = b0 == 0 ? 3.0 : b0;
    const Interval ref[] = {Interval(a) + Interval(b), Interval(a) * Interval(b), Interval(a) / Interval(b),
                            sqrt(Interval(std::fabs(a)))};
    for (int m : modes) {
      std::fesetround(m);
      const Interval got[] = {Interval(a) + Interval(b), Interval(a) * Interval(b), Interval(a) / Interval(b),
                              sqrt(Interval(std::fabs(a)))};
      const int after = std::fegetround();
      std::fesetround(FE_TONEAREST);
      ASSERT_EQ(after, m);
      for (int k = 0; k < 4; ++k) {
        ASSERT_EQ(got[k].lower(), ref[k].lower()) << "mode " << m << " op " << k;
        ASSERT_EQ(got[k].upper(), ref[k].upper()) << "mode " << m << " op " << k;
      }
    }
  }
  EXPECT_TRUE(sse_rounding_is_nearest());
}

TEST(IntervalRounding, ConversionsAndBoostSemantics) {
  // Integers beyond 2^53 convert outward.
  const std::int64_t big = (std::int64_t{1} << 53) + 1;
  const Interval ib(big);
  EXPECT_EQ(ib.lower(), 0x1p53);
  EXPECT_EQ(ib.upper(), 0x1p53 + 2);
  const Interval small(7);
  EXPECT_EQ(small.lower(), 7.0);
  EXPECT_EQ(small.upper(), 7.0);
  {
    RoundingScope up;
    const IntervalFast fb(big);
    EXPECT_EQ(fb.lower(), 0x1p53);
    EXPECT_EQ(fb.upper(), 0x1p53 + 2);
  }
  // Documented Boost semantics kept: sqrt clamps a negative lower endpoint, sqrt of a
  // negative interval and NaN endpoints throw, division by an interval containing 0 is
  // (half-)infinite.
  const Interval s = sqrt(Interval(-1.0, 4.0));
  EXPECT_EQ(s.lower(), 0.0);
  EXPECT_EQ(s.upper(), 2.0);
  EXPECT_ANY_THROW(sqrt(Interval(-2.0, -1.0)));
  EXPECT_ANY_THROW(Interval(std::nan(""), 1.0) + Interval(1.0));
  const Interval d = Interval(1.0) / Interval(-1.0, 1.0);
  EXPECT_TRUE(std::isinf(d.lower()) && std::isinf(d.upper()));
  const Interval half = Interval(1.0) / Interval(0.0, 2.0);
  EXPECT_EQ(half.lower(), 0.5);
  EXPECT_TRUE(std::isinf(half.upper()));
}

TEST(IntervalRounding, SelfTestPassesQuickly) {
  std::string why;
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = interval_self_test(&why);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ measured ] interval_self_test: %s in %.2f ms\n", ok ? "pass" : why.c_str(), ms);
  EXPECT_TRUE(ok) << why;
  EXPECT_LT(ms, 200.0);  // budget 20 ms; generous for loaded CI machines
  // It must refuse to run in a wrong rounding mode.
  std::fesetround(FE_UPWARD);
  const bool in_upward = interval_self_test(&why);
  std::fesetround(FE_TONEAREST);
  EXPECT_FALSE(in_upward);
}

TEST(IntervalRounding, MeasuredCostPerOperation) {
  constexpr int kN = 2'000'000;
  const Interval a(0.5, 0.5 + 1e-9), c(1.0);  // acc -> about [2, 2]: stays bounded
  Interval acc(0.5);
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kN; ++i) acc = acc * a + c;
  const double ns_safe = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / (2.0 * kN);
  IntervalFast facc(0.5);
  const IntervalFast fa(a), fc(c);
  t0 = std::chrono::steady_clock::now();
  {
    RoundingScope up;
    for (int i = 0; i < kN; ++i) facc = facc * fa + fc;
  }
  const double ns_fast = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / (2.0 * kN);
  std::printf("[ measured ] Interval %.1f ns/op, IntervalFast %.1f ns/op (dependent chain of * and +)\n", ns_safe, ns_fast);
  EXPECT_EQ(acc.lower(), facc.lower());
  EXPECT_EQ(acc.upper(), facc.upper());
}

}  // namespace
