// Correctly rounded angle ranges from atan2 argument enclosures, in DEGREES, via MPFR.
//
// Never uses libm: glibc's atan/acos/atan2 ignore the rounding mode (measured: wrong-side
// endpoints about half the time). Every endpoint here is one call of MPFR's
// mpfr_atan2u(r, y, x, 360, MPFR_RNDD / MPFR_RNDU), correctly rounded to 53 bits in the
// stated direction, then converted to double in the same direction (exact, or a second
// rounding in the same direction, which composes into one directed rounding).
//
// atan2_bounds(Y, X), Y = [y0, y1], X = [x0, x1]:
//   * requires y0 > 0; then atan2 is smooth on the box, dθ/dx = -y/(x²+y²) < 0 and
//     dθ/dy = x/(x²+y²) has the sign of x, so
//       min θ = θ(x1, x1 > 0 ? y0 : y1),    max θ = θ(x0, x0 > 0 ? y1 : y0)
//     (two of the four corners; at x = 0 the choice of y is immaterial).
//   * returns {ok = true, lo_deg, hi_deg} with lo_deg <= θ(y, x) <= hi_deg for every
//     real (y, x) in Y × X, lo_deg rounded down and hi_deg rounded up; 0 < θ < 180.
//   * returns ok = false (and lo_deg = 0, hi_deg = 180) when y0 <= 0 or an endpoint is
//     NaN: the caller must split the box (or use the trivial range).
//   * infinite endpoints are handled (MPFR's atan2 of infinities).
// All functions here may be called in any FPU rounding mode (they switch to nearest for
// their own duration and restore the caller's mode).
#pragma once

#include <mpfr.h>

#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/rounding.hpp"

namespace certimesh::verifier {

struct AngleRangeDeg {
  bool ok = false;
  double lo_deg = 0.0;
  double hi_deg = 180.0;
};

AngleRangeDeg atan2_bounds(double y0, double y1, double x0, double x1);
AngleRangeDeg atan2_bounds(mpfr_srcptr y0, mpfr_srcptr y1, mpfr_srcptr x0, mpfr_srcptr x1);
AngleRangeDeg atan2_bounds(const Interval& y, const Interval& x);
AngleRangeDeg atan2_bounds(const IntervalFast& y, const IntervalFast& x);
AngleRangeDeg atan2_bounds(const MpfrInterval& y, const MpfrInterval& x);

// One directed-rounded evaluation: atan2(y, x) in degrees, rounded by rnd to 53 bits and
// to double in the same direction (MPFR_RNDN: nearest).
double atan2_deg_rounded(double y, double x, mpfr_rnd_t rnd);
double atan2_deg_rounded(mpfr_srcptr y, mpfr_srcptr x, mpfr_rnd_t rnd);

// Point evaluation for witnesses: atan2(y, x) in degrees computed by MPFR at `bits`
// bits (round to nearest), returned as the nearest double. Not an enclosure.
double atan2_deg_mpfr(double y, double x, mpfr_prec_t bits = 128);
double atan2_deg_mpfr(mpfr_srcptr y, mpfr_srcptr x, mpfr_prec_t bits = 128);

// Threshold conversions, done once per bound, for comparing in cot/cos space
// (θ ∈ (0°, 180°): θ >= t  <=>  cot θ <= cot t  <=>  cos θ <= cos t).
// lo <= f(deg) <= hi, both correctly rounded outward (cot: via 128-bit tanu and one
// 128-bit division, so the enclosure is at most one double ulp wider than optimal).
struct DoubleEnclosure {
  double lo;
  double hi;
};
// deg must be finite and in (0, 180); cot(90°) = [0, 0]. Throws std::domain_error.
DoubleEnclosure cot_deg_enclosure(double deg);
// Any finite deg.
DoubleEnclosure cos_deg_enclosure(double deg);

}  // namespace certimesh::verifier
