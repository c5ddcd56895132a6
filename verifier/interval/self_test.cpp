#include "verifier/interval/self_test.hpp"

#include <cfenv>
#include <cmath>
#include <random>

#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/oracle.hpp"
#include "verifier/interval/rounding.hpp"

namespace certimesh::verifier {

namespace {

bool fail(std::string* failure, const std::string& msg) {
  if (failure) *failure = "interval self-test: " + msg;
  return false;
}

// Kept out of line and fed with literals so that a policy that lets the compiler fold
// constants would produce zero widths here.
[[gnu::noinline]] Interval third() { return Interval(1.0) / Interval(3.0); }
[[gnu::noinline]] Interval root2() { return sqrt(Interval(2.0)); }
[[gnu::noinline]] Interval quarter() { return Interval(1.0) / Interval(4.0); }
[[gnu::noinline]] Interval root4() { return sqrt(Interval(4.0)); }

}  // namespace

bool interval_self_test(std::string* failure) {
  using namespace interval_check;
  if (std::fegetround() != FE_TONEAREST || !sse_rounding_is_nearest())
    return fail(failure, "rounding mode at entry is not round-to-nearest");
  if (sse_flushes_subnormals()) return fail(failure, "the FPU flushes subnormals to zero (FTZ/DAZ set)");
  try {
    std::mt19937_64 rng(0x5eed'1a7e'0003ULL);
    struct Run {
      const char* what;
      CheckResult r;
    };
    const Run runs[] = {
        {"Interval point ops (narrow)", check_point_ops<Interval>(rng, 160, false)},
        {"Interval point ops (full range)", check_point_ops<Interval>(rng, 40, true)},
        {"IntervalFast point ops (narrow)", check_point_ops<IntervalFast>(rng, 160, false)},
        {"IntervalFast point ops (full range)", check_point_ops<IntervalFast>(rng, 40, true)},
        {"Interval interval ops", check_interval_ops<Interval>(rng, 60, false)},
        {"IntervalFast interval ops", check_interval_ops<IntervalFast>(rng, 40, true)},
    };
    for (const Run& run : runs)
      if (run.r.mismatches != 0)
        return fail(failure, std::string(run.what) + ": " + std::to_string(run.r.mismatches) + " of " +
                                 std::to_string(run.r.checked) + " wrong, first: " + run.r.first_mismatch);
    if ((std::fegetround() != FE_TONEAREST || !sse_rounding_is_nearest())) return fail(failure, "an Interval operation did not restore the rounding mode");

    // MpfrInterval at 53 bits agrees with Interval on point operands.
    {
      MpfrInterval::PrecisionScope prec(53);
      for (int i = 0; i < 200; ++i) {
        const double a = random_double(rng, false), b0 = random_double(rng, false);
        const double b = b0 == 0 ? 1.0 : b0;
        const Interval ia(a), ib(b);
        const MpfrInterval ma(a), mb(b);
        const Interval ir[] = {ia + ib, ia - ib, ia * ib, ia / ib, sqrt(abs(ia))};
        const MpfrInterval mr[] = {ma + mb, ma - mb, ma * mb, ma / mb, sqrt(abs(ma))};
        for (int k = 0; k < 5; ++k)
          if (ir[k].lower() != mr[k].lower() || ir[k].upper() != mr[k].upper())
            return fail(failure, "MpfrInterval(53) differs from Interval for operation " + std::to_string(k) + " on " +
                                     describe(Op::Add, a, b, mr[k].lower(), mr[k].upper(), ir[k].lower(), ir[k].upper()));
      }
    }

    const Interval t = third(), r2 = root2(), q = quarter(), r4 = root4();
    if (!(t.lower() < t.upper())) return fail(failure, "1/3 has zero width (rounding not directed or folded)");
    if (!(r2.lower() < r2.upper())) return fail(failure, "sqrt(2) has zero width (rounding not directed or folded)");
    if (!(q.lower() == 0.25 && q.upper() == 0.25)) return fail(failure, "1/4 is not exact");
    if (!(r4.lower() == 2.0 && r4.upper() == 2.0)) return fail(failure, "sqrt(4) is not exact");
    bool fast_same = false;
    {
      RoundingScope up;
      const IntervalFast ft = IntervalFast(1.0) / IntervalFast(3.0);
      const IntervalFast fr = sqrt(IntervalFast(2.0));
      fast_same = ft.lower() == t.lower() && ft.upper() == t.upper() && fr.lower() == r2.lower() && fr.upper() == r2.upper();
    }
    if (!fast_same) return fail(failure, "IntervalFast 1/3 or sqrt(2) differs from Interval");
    if ((std::fegetround() != FE_TONEAREST || !sse_rounding_is_nearest())) return fail(failure, "RoundingScope did not restore the rounding mode");

    struct Exact {
      double y, x, deg;
    };
    for (const Exact& e : {Exact{1, 1, 45}, Exact{1, 0, 90}, Exact{1, -1, 135}}) {
      const AngleRangeDeg a = atan2_bounds(Interval(e.y), Interval(e.x));
      if (!a.ok || a.lo_deg != e.deg || a.hi_deg != e.deg)
        return fail(failure, "atan2_bounds(" + std::to_string(e.y) + ", " + std::to_string(e.x) + ") is not exactly " +
                                 std::to_string(e.deg));
    }
    const AngleRangeDeg a13 = atan2_bounds(Interval(1.0), Interval(3.0));
    const double near = atan2_deg_mpfr(1.0, 3.0, 128);
    if (!a13.ok || !(a13.lo_deg < a13.hi_deg) || !(a13.lo_deg <= near && near <= a13.hi_deg))
      return fail(failure, "atan2_bounds(1, 3) does not bracket the 128-bit value");
    if (atan2_bounds(Interval(0.0, 1.0), Interval(1.0)).ok) return fail(failure, "atan2_bounds accepted y0 = 0");
  } catch (const std::exception& e) {
    std::fesetround(FE_TONEAREST);
    return fail(failure, std::string("exception: ") + e.what());
  }
  if ((std::fegetround() != FE_TONEAREST || !sse_rounding_is_nearest())) return fail(failure, "rounding mode not restored at exit");
  return true;
}

}  // namespace certimesh::verifier
