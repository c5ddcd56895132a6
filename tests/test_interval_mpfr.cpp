// MpfrInterval (verifier/interval/mpfr_interval.hpp): agreement with Interval at 53 bits,
// enclosure at other precisions, domain errors, value semantics, tet_measures instantiation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/mpfr_real.hpp"
#include "verifier/interval/oracle.hpp"
#include "verifier/interval/rounding.hpp"

namespace {

using namespace certimesh;
using namespace certimesh::verifier;
using interval_check::random_double;

template <class A, class B>
::testing::AssertionResult same(const A& a, const B& b) {
  if (a.lower() == b.lower() && a.upper() == b.upper()) return ::testing::AssertionSuccess();
  char buf[200];
  std::snprintf(buf, sizeof buf, "[%a, %a] vs [%a, %a]", a.lower(), a.upper(), b.lower(), b.upper());
  return ::testing::AssertionFailure() << buf;
}

// At 53 bits MpfrInterval computes the same optimal formulas with the same directed
// roundings as Interval, so on random intervals (narrow exponent range: no double
// subnormals/overflow) every endpoint must be bit-identical.
TEST(IntervalMpfr, Equals53BitIntervalOnRandomOperands) {
  MpfrInterval::PrecisionScope prec(53);
  std::mt19937_64 rng(201);
  long checked = 0;
  for (int i = 0; i < 50'000; ++i) {
    double a0 = random_double(rng, false), a1 = random_double(rng, false);
    double b0 = random_double(rng, false), b1 = random_double(rng, false);
    if (i % 3 == 0) a1 = a0;  // point operands too
    if (i % 5 == 0) b1 = b0;
    if (a0 > a1) std::swap(a0, a1);
    if (b0 > b1) std::swap(b0, b1);
    const Interval x(a0, a1), y(b0, b1);
    const MpfrInterval mx(a0, a1), my(b0, b1);
    ASSERT_TRUE(same(x + y, mx + my));
    ASSERT_TRUE(same(x - y, mx - my));
    ASSERT_TRUE(same(x * y, mx * my)) << a0 << " " << a1 << " " << b0 << " " << b1;
    ASSERT_TRUE(same(-x, -mx));
    ASSERT_TRUE(same(abs(x), abs(mx)));
    ASSERT_TRUE(same(min(x, y), min(mx, my)));
    ASSERT_TRUE(same(max(x, y), max(mx, my)));
    ASSERT_TRUE(same(square(x), square(mx)));
    if (!zero_in(y)) {
      ASSERT_TRUE(same(x / y, mx / my));
    }
    const Interval ax = abs(x);
    const MpfrInterval amx = abs(mx);
    ASSERT_TRUE(same(sqrt(ax), sqrt(amx)));
    checked += 10;
  }
  std::printf("[ measured ] %ld MpfrInterval(53) results bit-identical to Interval\n", checked);
}

// At any precision p, a single operation's result must contain the result at 2048 bits
// (p-bit numbers are 2048-bit numbers, so RNDD_p <= RNDD_2048 and RNDU_2048 <= RNDU_p).
TEST(IntervalMpfr, EnclosesHigherPrecisionAtEveryPrecision) {
  std::mt19937_64 rng(202);
  for (mpfr_prec_t p : {2, 11, 24, 53, 64, 113, 200, 256, 300, 1000}) {
    for (int i = 0; i < 3000; ++i) {
      const double a = random_double(rng, false), b0 = random_double(rng, false), b = b0 == 0 ? 7.0 : b0;
      MpfrInterval lo_res[5], hi_res[5];
      {
        MpfrInterval::PrecisionScope prec(2048);
        const MpfrInterval x(a), y(b);
        hi_res[0] = x + y, hi_res[1] = x - y, hi_res[2] = x * y, hi_res[3] = x / y, hi_res[4] = sqrt(abs(x));
      }
      {
        MpfrInterval::PrecisionScope prec(p);
        const MpfrInterval x(a), y(b);  // rounded outward when p < 53
        lo_res[0] = x + y, lo_res[1] = x - y, lo_res[2] = x * y, lo_res[3] = x / y, lo_res[4] = sqrt(abs(x));
      }
      for (int k = 0; k < 5; ++k) {
        ASSERT_TRUE(subset(hi_res[k], lo_res[k])) << "precision " << p << " op " << k << " " << lo_res[k] << " "
                                                  << hi_res[k];
        ASSERT_EQ(lo_res[k].precision(), p);
      }
    }
  }
  MpfrInterval::PrecisionScope prec(256);
  const MpfrInterval t = MpfrInterval(1) / MpfrInterval(3);
  EXPECT_FALSE(t.is_point());
  EXPECT_LT(t.lower(), t.upper());  // outward to double
  EXPECT_EQ(t.lower(), interval_check::mpfr_rounded(interval_check::Op::Div, 1, 3, MPFR_RNDD));
  mpfr_t w;
  mpfr_init2(w, 256);
  mpfr_sub(w, t.upper_mpfr(), t.lower_mpfr(), MPFR_RNDU);
  EXPECT_LE(mpfr_get_d(w, MPFR_RNDU), std::ldexp(1.0, -256));
  mpfr_clear(w);
  const MpfrInterval prod = MpfrInterval(0.1) * MpfrInterval(0.3);  // 106-bit exact product
  EXPECT_TRUE(prod.is_point());
}

TEST(IntervalMpfr, DomainErrorsThrow) {
  MpfrInterval::PrecisionScope prec(64);
  const MpfrInterval one(1);
  EXPECT_THROW(one / MpfrInterval(-1.0, 1.0), std::domain_error);
  EXPECT_THROW(one / MpfrInterval(0.0, 1.0), std::domain_error);
  EXPECT_THROW(one / MpfrInterval(-1.0, -0.0), std::domain_error);
  EXPECT_THROW(one / MpfrInterval(0), std::domain_error);
  EXPECT_NO_THROW(one / MpfrInterval(1e-300, 1.0));
  EXPECT_THROW(sqrt(MpfrInterval(-1e-300, 1.0)), std::domain_error);
  const MpfrInterval s = sqrt(MpfrInterval(-0.0, 4.0));
  EXPECT_EQ(s.lower(), 0.0);
  EXPECT_FALSE(std::signbit(s.lower()));
  EXPECT_EQ(s.upper(), 2.0);
  EXPECT_THROW(MpfrInterval(std::nan("")), std::domain_error);
  EXPECT_THROW(MpfrInterval(std::numeric_limits<double>::infinity()), std::domain_error);
  EXPECT_THROW(MpfrInterval(2.0, 1.0), std::domain_error);
  EXPECT_THROW(MpfrInterval::set_default_precision(0), std::invalid_argument);
  // division results for each sign case against Interval
  MpfrInterval::PrecisionScope p53(53);
  for (auto [a0, a1] : {std::pair{-3.0, -1.0}, std::pair{-3.0, 5.0}, std::pair{1.0, 5.0}, std::pair{0.0, 2.0}})
    for (auto [b0, b1] : {std::pair{-7.0, -3.0}, std::pair{3.0, 7.0}}) {
      EXPECT_TRUE(same(Interval(a0, a1) / Interval(b0, b1), MpfrInterval(a0, a1) / MpfrInterval(b0, b1)));
    }
}

TEST(IntervalMpfr, ValueSemanticsAndPrecision) {
  EXPECT_EQ(MpfrInterval::default_precision(), 53);  // initial default
  {
    MpfrInterval::PrecisionScope prec(1000);  // heap-allocated significands
    MpfrInterval a = MpfrInterval(1) / MpfrInterval(3);
    MpfrInterval b = a;  // copy
    EXPECT_TRUE(same(a, b));
    b += MpfrInterval(1);
    EXPECT_FALSE(same(a, b));
    EXPECT_EQ(a.precision(), 1000);
    MpfrInterval c = std::move(b);
    EXPECT_EQ(c.precision(), 1000);
    EXPECT_GT(c.lower(), 1.3);
    b = c;  // assign into moved-from
    EXPECT_TRUE(same(b, c));
    MpfrInterval& self = c;
    c = self;
    EXPECT_TRUE(same(b, c));
    MpfrInterval::PrecisionScope inner(20);
    MpfrInterval small(0.1);  // rounded outward at 20 bits
    EXPECT_LT(small.lower(), 0.1);
    EXPECT_GT(small.upper(), 0.1);
    small = a;  // takes a's precision
    EXPECT_EQ(small.precision(), 1000);
    MpfrInterval mixed = a + small;  // result at the current default (20 bits)
    EXPECT_EQ(mixed.precision(), 20);
    EXPECT_TRUE(mixed.contains(2.0 / 3.0));
    std::vector<MpfrInterval> v(100, a);  // vector growth moves
    for (int i = 0; i < 1000; ++i) v.push_back(MpfrInterval(i));
    EXPECT_EQ(v[1099].lower(), 999.0);
    EXPECT_TRUE(same(v[0], a));
  }
  EXPECT_EQ(MpfrInterval::default_precision(), 53);
  // exact construction from integers and doubles
  MpfrInterval::PrecisionScope prec(64);
  const MpfrInterval big(static_cast<long>((1L << 62) + 1));
  EXPECT_TRUE(big.is_point());
  EXPECT_TRUE(MpfrInterval(0x1.fffffffffffffp-1).is_point());
  EXPECT_TRUE(MpfrInterval(std::numeric_limits<double>::denorm_min()).is_point());
  // the default precision is per thread
  mpfr_prec_t other = 0;
  std::thread t([&] { other = MpfrInterval::default_precision(); });
  t.join();
  EXPECT_EQ(other, 53);
}

// The measures template must instantiate and enclose the exact values.
TEST(IntervalMpfr, InstantiatesTetMeasures) {
  const Vec3d a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.0) / 2, 0), d(0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0));
  for (mpfr_prec_t p : {53, 128, 256}) {
    MpfrInterval::PrecisionScope prec(p);
    MpfrReal::set_default_precision(512);
    using VI = Vec3<MpfrInterval>;
    using VR = Vec3<MpfrReal>;
    const VI A(a), B(b), C(c), D(d);
    const VR Ar(a), Br(b), Cr(c), Dr(d);
    const auto da = dihedral_args(A, B, C, D);
    const auto pa = plane_args(A, B, C);
    const MpfrInterval o = orient6(A, B, C, D), r = circumradius(A, B, C, D), q = radius_edge_ratio(A, B, C, D);
    const MpfrInterval vol = signed_volume(A, B, C, D);
    const auto dr = dihedral_args(Ar, Br, Cr, Dr);
    const auto pr = plane_args(Ar, Br, Cr);
    EXPECT_TRUE(da.y.contains(dr.y.get()));
    EXPECT_TRUE(da.x.contains(dr.x.get()));
    EXPECT_TRUE(pa.y.contains(pr.y.get()));
    EXPECT_TRUE(pa.x.contains(pr.x.get()));
    EXPECT_TRUE(o.contains(orient6(Ar, Br, Cr, Dr).get()));
    EXPECT_TRUE(r.contains(circumradius(Ar, Br, Cr, Dr).get()));
    EXPECT_TRUE(q.contains(radius_edge_ratio(Ar, Br, Cr, Dr).get()));
    EXPECT_TRUE(vol.certainly_positive());
    // nearly regular: dihedral ≈ acos(1/3) = 70.528779...°, plane angle ≈ 60°
    const AngleRangeDeg ang = atan2_bounds(da.y, da.x), pang = atan2_bounds(pa.y, pa.x);
    ASSERT_TRUE(ang.ok && pang.ok);
    EXPECT_NEAR(ang.lo_deg, 70.52877936550931, 1e-6);
    EXPECT_LE(ang.lo_deg, atan2_deg_mpfr(dr.y.get(), dr.x.get(), 256));
    EXPECT_GE(ang.hi_deg, atan2_deg_mpfr(dr.y.get(), dr.x.get(), 256));
    EXPECT_NEAR(pang.lo_deg, 60.0, 1e-6);
    // the width shrinks with the precision (edge bd: |d-b| is irrational, so is y)
    const auto db = dihedral_args(B, D, A, C);
    const auto dbr = dihedral_args(Br, Dr, Ar, Cr);
    EXPECT_TRUE(db.y.contains(dbr.y.get()));
    EXPECT_TRUE(db.x.contains(dbr.x.get()));
    mpfr_t w;
    mpfr_init2(w, 64);
    mpfr_sub(w, db.y.upper_mpfr(), db.y.lower_mpfr(), MPFR_RNDU);
    const double width = mpfr_get_d(w, MPFR_RNDU);
    mpfr_clear(w);
    std::printf("[ measured ] precision %ld: dihedral y-argument width %.3g, angle range [%.17g, %.17g]\n",
                static_cast<long>(p), width, ang.lo_deg, ang.hi_deg);
    EXPECT_GT(width, 0.0);
    EXPECT_LT(width, std::ldexp(1.0, -static_cast<int>(p) + 8));
  }
  MpfrReal::set_default_precision(256);
}

}  // namespace
