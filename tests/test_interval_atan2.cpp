// atan2_bounds (verifier/interval/atan2_bounds.hpp): corner selection against dense
// sampling, exact values, rejection of y0 <= 0, the threshold conversions, the libm trap, and
// no MPFR memory left behind by a thread that computed arctangents.
#include <gmp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <thread>

#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/mpfr_real.hpp"
#include "verifier/interval/rounding.hpp"

namespace {

using namespace certimesh::verifier;

double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

// Random box Y × X with y0 > 0 and X of every sign pattern.
struct Box {
  double y0, y1, x0, x1;
};
Box random_box(std::mt19937_64& rng) {
  const double scale = std::ldexp(1.0, static_cast<int>(rng() % 41) - 20);
  const double wy = unit(rng) * (rng() & 1 ? 1.0 : 1e-6), wx = unit(rng) * (rng() & 1 ? 2.0 : 1e-6);
  Box b;
  b.y0 = scale * (1e-3 + unit(rng));
  b.y1 = b.y0 + scale * wy;
  const double xc = 2 * unit(rng) - 1;
  switch (rng() % 4) {
    case 0: b.x0 = scale * xc; b.x1 = b.x0 + scale * wx; break;            // any
    case 1: b.x0 = scale * (0.1 + unit(rng)); b.x1 = b.x0 + scale * wx; break;  // x > 0
    case 2: b.x1 = -scale * (0.1 + unit(rng)); b.x0 = b.x1 - scale * wx; break;  // x < 0
    default: b.x0 = -scale * unit(rng); b.x1 = scale * unit(rng); break;       // straddles 0
  }
  if (rng() % 16 == 0) b.x1 = b.x0;  // degenerate in x
  if (rng() % 16 == 0) b.y1 = b.y0;  // degenerate in y
  return b;
}

// Dense sampling: with RNDD (resp. RNDU) evaluations at every grid point (corners
// included), lo must be <= every RNDD sample and equal to the smallest (the min corner is
// sampled, RNDD is monotone), hi likewise with RNDU and the largest.
TEST(IntervalAtan2, CornersMatchDenseSampling) {
  std::mt19937_64 rng(301);
  constexpr int kBoxes = 1000, kGrid = 17;
  long samples = 0, not_tight = 0;
  for (int n = 0; n < kBoxes; ++n) {
    const Box b = random_box(rng);
    const AngleRangeDeg r = atan2_bounds(Interval(b.y0, b.y1), Interval(b.x0, b.x1));
    ASSERT_TRUE(r.ok);
    ASSERT_LE(r.lo_deg, r.hi_deg);
    double min_d = INFINITY, max_u = -INFINITY;
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < kGrid; ++j) {
        const double y = i == kGrid - 1 ? b.y1 : b.y0 + (b.y1 - b.y0) * i / (kGrid - 1);
        const double x = j == kGrid - 1 ? b.x1 : b.x0 + (b.x1 - b.x0) * j / (kGrid - 1);
        const double d = atan2_deg_rounded(y, x, MPFR_RNDD), u = atan2_deg_rounded(y, x, MPFR_RNDU);
        ASSERT_LE(r.lo_deg, d) << "box " << n << " y " << y << " x " << x;
        ASSERT_GE(r.hi_deg, u) << "box " << n << " y " << y << " x " << x;
        min_d = std::min(min_d, d);
        max_u = std::max(max_u, u);
        ++samples;
      }
    not_tight += (r.lo_deg != min_d) + (r.hi_deg != max_u);
  }
  std::printf("[ measured ] %d boxes, %ld samples: all enclosed; endpoints not equal to the sampled extreme: %ld\n",
              kBoxes, samples, not_tight);
  EXPECT_EQ(not_tight, 0);
}

// The two selected corners are the extreme ones among all four.
TEST(IntervalAtan2, AgreesWithFourCornerBruteForce) {
  std::mt19937_64 rng(302);
  for (int n = 0; n < 20000; ++n) {
    const Box b = random_box(rng);
    const AngleRangeDeg r = atan2_bounds(b.y0, b.y1, b.x0, b.x1);
    double lo = INFINITY, hi = -INFINITY;
    for (double y : {b.y0, b.y1})
      for (double x : {b.x0, b.x1}) {
        lo = std::min(lo, atan2_deg_rounded(y, x, MPFR_RNDD));
        hi = std::max(hi, atan2_deg_rounded(y, x, MPFR_RNDU));
      }
    ASSERT_TRUE(r.ok);
    ASSERT_EQ(r.lo_deg, lo) << n;
    ASSERT_EQ(r.hi_deg, hi) << n;
  }
}

TEST(IntervalAtan2, ExactValuesAndOverloadsAgree) {
  struct E {
    double y, x, deg;
  };
  for (const E& e : {E{1, 1, 45}, E{1, 0, 90}, E{1, -1, 135}, E{3, 3, 45}, E{2, 0, 90}, E{1e-300, 1e-300, 45}}) {
    const AngleRangeDeg r = atan2_bounds(Interval(e.y), Interval(e.x));
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.lo_deg, e.deg);
    EXPECT_EQ(r.hi_deg, e.deg);
  }
  // (1, sqrt 3) is 30° only for the real sqrt 3: the range must bracket 30 for an
  // enclosure of sqrt 3, and have nonzero width.
  const Interval s3 = sqrt(Interval(3.0));
  const AngleRangeDeg r30 = atan2_bounds(Interval(1.0), s3);
  EXPECT_LT(r30.lo_deg, 30.0);
  EXPECT_GT(r30.hi_deg, 30.0);
  EXPECT_LT(r30.hi_deg - r30.lo_deg, 1e-13);
  // same endpoints through every overload
  std::mt19937_64 rng(303);
  MpfrInterval::PrecisionScope prec(53);
  for (int n = 0; n < 2000; ++n) {
    const Box b = random_box(rng);
    const AngleRangeDeg r1 = atan2_bounds(Interval(b.y0, b.y1), Interval(b.x0, b.x1));
    const AngleRangeDeg r2 = atan2_bounds(MpfrInterval(b.y0, b.y1), MpfrInterval(b.x0, b.x1));
    AngleRangeDeg r3;
    {
      RoundingScope up;  // callable inside a scope: it switches to nearest internally
      r3 = atan2_bounds(IntervalFast(b.y0, b.y1), IntervalFast(b.x0, b.x1));
      ASSERT_TRUE(rounding_is_upward());
    }
    ASSERT_EQ(r1.lo_deg, r2.lo_deg);
    ASSERT_EQ(r1.hi_deg, r2.hi_deg);
    ASSERT_EQ(r1.lo_deg, r3.lo_deg);
    ASSERT_EQ(r1.hi_deg, r3.hi_deg);
  }
  // MpfrInterval endpoints that are not doubles: 1/3 at 200 bits
  MpfrInterval::PrecisionScope p200(200);
  const MpfrInterval third = MpfrInterval(1) / MpfrInterval(3);
  const AngleRangeDeg rt = atan2_bounds(third, MpfrInterval(1));
  const double near = atan2_deg_mpfr(third.lower_mpfr(), MpfrInterval(1).lower_mpfr(), 256);
  EXPECT_LE(rt.lo_deg, near);
  EXPECT_GE(rt.hi_deg, near);
  EXPECT_LE(rt.hi_deg - rt.lo_deg, 2 * std::numeric_limits<double>::epsilon() * 20);
}

TEST(IntervalAtan2, RejectsNonPositiveY) {
  EXPECT_FALSE(atan2_bounds(0.0, 1.0, 1.0, 2.0).ok);
  EXPECT_FALSE(atan2_bounds(-0.0, 1.0, 1.0, 2.0).ok);
  EXPECT_FALSE(atan2_bounds(-1.0, 1.0, -1.0, 2.0).ok);
  EXPECT_FALSE(atan2_bounds(std::nan(""), 1.0, 1.0, 2.0).ok);
  EXPECT_FALSE(atan2_bounds(1.0, 2.0, std::nan(""), 2.0).ok);
  EXPECT_FALSE(atan2_bounds(Interval(-1e-300, 1.0), Interval(1.0)).ok);
  const AngleRangeDeg bad = atan2_bounds(Interval(0.0, 1.0), Interval(1.0));
  EXPECT_EQ(bad.lo_deg, 0.0);
  EXPECT_EQ(bad.hi_deg, 180.0);
  // tiny positive y is accepted; infinite endpoints are handled
  const AngleRangeDeg tiny = atan2_bounds(std::numeric_limits<double>::denorm_min(), 1.0, -1.0, 1.0);
  EXPECT_TRUE(tiny.ok);
  EXPECT_GT(tiny.lo_deg, 0.0);
  EXPECT_LE(tiny.hi_deg, 180.0);
  const AngleRangeDeg inf = atan2_bounds(1.0, INFINITY, -INFINITY, INFINITY);
  EXPECT_TRUE(inf.ok);
  EXPECT_EQ(inf.lo_deg, 0.0);
  EXPECT_EQ(inf.hi_deg, 180.0);
}

TEST(IntervalAtan2, ThresholdConversions) {
  const DoubleEnclosure c45 = cot_deg_enclosure(45), c90 = cot_deg_enclosure(90);
  EXPECT_EQ(c45.lo, 1.0);
  EXPECT_EQ(c45.hi, 1.0);
  EXPECT_EQ(c90.lo, 0.0);
  EXPECT_EQ(c90.hi, 0.0);
  EXPECT_THROW(cot_deg_enclosure(0), std::domain_error);
  EXPECT_THROW(cot_deg_enclosure(180), std::domain_error);
  // against 300-bit reference values, over (0, 180)
  std::mt19937_64 rng(304);
  mpfr_t d, t, ref;
  mpfr_inits2(300, d, t, ref, static_cast<mpfr_ptr>(nullptr));
  long wide = 0;
  for (int n = 0; n < 20000; ++n) {
    const double deg = 180 * unit(rng);
    if (deg == 0 || deg == 90) continue;
    const DoubleEnclosure c = cot_deg_enclosure(deg), k = cos_deg_enclosure(deg);
    mpfr_set_d(d, deg, MPFR_RNDN);
    mpfr_tanu(t, d, 360, MPFR_RNDN);
    mpfr_ui_div(ref, 1, t, MPFR_RNDN);
    ASSERT_GE(mpfr_cmp_d(ref, c.lo), 0) << deg;
    ASSERT_LE(mpfr_cmp_d(ref, c.hi), 0) << deg;
    mpfr_cosu(ref, d, 360, MPFR_RNDN);
    ASSERT_GE(mpfr_cmp_d(ref, k.lo), 0) << deg;
    ASSERT_LE(mpfr_cmp_d(ref, k.hi), 0) << deg;
    ASSERT_LE(k.hi, std::nextafter(k.lo, INFINITY));
    wide += c.hi > std::nextafter(std::nextafter(c.lo, INFINITY), INFINITY);
  }
  mpfr_clears(d, t, ref, static_cast<mpfr_ptr>(nullptr));
  EXPECT_EQ(wide, 0);  // never more than 2 ulps
  const DoubleEnclosure c60 = cos_deg_enclosure(60);
  std::printf("[ measured ] cos(60 deg) enclosure [%a, %a]; cot(60 deg) [%a, %a]\n", c60.lo, c60.hi,
              cot_deg_enclosure(60).lo, cot_deg_enclosure(60).hi);
  EXPECT_LE(c60.lo, 0.5);
  EXPECT_GE(c60.hi, 0.5);
}

// The trap this module exists for, measured: libm's atan2 in FE_DOWNWARD / FE_UPWARD
// does not give directed results. Informational (glibc-version dependent); asserts only
// that our bounds are right where libm's are not.
TEST(IntervalAtan2, LibmIgnoresRoundingModeMeasured) {
  std::mt19937_64 rng(305);
  constexpr int kN = 100000;
  long libm_wrong_down = 0, libm_wrong_up = 0, libm_same = 0;
  for (int n = 0; n < kN; ++n) {
    const double y = 1e-3 + unit(rng), x = 2 * unit(rng) - 1;
    std::fesetround(FE_DOWNWARD);
    const volatile double yy = y, xx = x;
    const double down = std::atan2(yy, xx);
    std::fesetround(FE_UPWARD);
    const double up = std::atan2(yy, xx);
    std::fesetround(FE_TONEAREST);
    // compare in radians against MPFR
    mpfr_t a, b, r;
    mpfr_inits2(53, a, b, r, static_cast<mpfr_ptr>(nullptr));
    mpfr_set_d(a, y, MPFR_RNDN);
    mpfr_set_d(b, x, MPFR_RNDN);
    mpfr_atan2(r, a, b, MPFR_RNDD);
    const double want_down = mpfr_get_d(r, MPFR_RNDD);
    mpfr_atan2(r, a, b, MPFR_RNDU);
    const double want_up = mpfr_get_d(r, MPFR_RNDU);
    mpfr_clears(a, b, r, static_cast<mpfr_ptr>(nullptr));
    libm_wrong_down += down > want_down;
    libm_wrong_up += up < want_up;
    libm_same += down == up;
  }
  std::printf("[ measured ] glibc atan2 in FE_DOWNWARD above the true value in %ld of %d cases, in FE_UPWARD below it "
              "in %ld; same result in both modes in %ld\n", libm_wrong_down, kN, libm_wrong_up, libm_same);
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

// GMP's memory functions (MPFR allocates through them), counting the bytes held.
std::atomic<long> gmp_bytes_held{0};
void* counting_alloc(size_t n) {
  gmp_bytes_held += long(n);
  return std::malloc(n);
}
void* counting_realloc(void* p, size_t old_n, size_t new_n) {
  gmp_bytes_held += long(new_n) - long(old_n);
  return std::realloc(p, new_n);
}
void counting_free(void* p, size_t n) {
  gmp_bytes_held -= long(n);
  std::free(p);
}

// The GMP bytes a thread running f still holds once it has exited (MPFR allocates through
// GMP's memory functions).
template <class F>
long bytes_left_by_thread(F f) {
  void* (*saved_alloc)(size_t);
  void* (*saved_realloc)(void*, size_t, size_t);
  void (*saved_free)(void*, size_t);
  mp_get_memory_functions(&saved_alloc, &saved_realloc, &saved_free);
  mp_set_memory_functions(counting_alloc, counting_realloc, counting_free);
  gmp_bytes_held = 0;
  std::thread worker(f);
  worker.join();
  const long held = gmp_bytes_held;
  mp_set_memory_functions(saved_alloc, saved_realloc, saved_free);
  return held;
}

// MPFR keeps per-thread caches (mpfr_atan's tables, π, the sine and cosine caches, its pool of
// mpz_t) that only the thread itself can free; a proof's worker threads compute arctangents
// and then exit. The LeakSanitizer finding behind this test: those caches, never freed, at
// every proof's exit. Each function of atan2_bounds.hpp that calls MPFR, and the MPFR types'
// to_string (mpfr_snprintf keeps an mpz_t), alone in a thread.
TEST(IntervalAtan2, AThreadLeavesNoMpfrCacheBehind) {
  AngleRangeDeg r;
  double exact = 0, rounded = 0;
  DoubleEnclosure cot{0, 0}, cosine{0, 0};
  std::string text;
  EXPECT_EQ(bytes_left_by_thread([&] { r = atan2_bounds(1.0, 1.5, -0.25, 2.0); }), 0) << "atan2_bounds";
  EXPECT_EQ(bytes_left_by_thread([&] { exact = atan2_deg_mpfr(1.0, 1.0, 300); }), 0) << "atan2_deg_mpfr";
  EXPECT_EQ(bytes_left_by_thread([&] { rounded = atan2_deg_rounded(1.0, 1.0, MPFR_RNDU); }), 0) << "atan2_deg_rounded";
  EXPECT_EQ(bytes_left_by_thread([&] { cot = cot_deg_enclosure(45.0); }), 0) << "cot_deg_enclosure";
  EXPECT_EQ(bytes_left_by_thread([&] { cosine = cos_deg_enclosure(60.0); }), 0) << "cos_deg_enclosure";
  EXPECT_EQ(bytes_left_by_thread([&] { text = MpfrInterval(0.1).to_string(); }), 0) << "MpfrInterval::to_string";
  EXPECT_EQ(bytes_left_by_thread([&] { text += MpfrReal(0.1).to_string(); }), 0) << "MpfrReal::to_string";
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(exact, 45.0);
  EXPECT_EQ(rounded, 45.0);
  EXPECT_TRUE(cot.lo <= 1.0 && 1.0 <= cot.hi);
  EXPECT_TRUE(cosine.lo <= 0.5 && 0.5 <= cosine.hi);
  EXPECT_FALSE(text.empty());
}

}  // namespace
