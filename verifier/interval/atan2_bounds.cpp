#include "verifier/interval/atan2_bounds.hpp"

#include <cfenv>
#include <cmath>
#include <stdexcept>

#include "verifier/interval/mpfr_thread_caches.hpp"

namespace certimesh::verifier {

namespace {

// MPFR is integer-based, but its double conversions are not documented as independent
// of the FPU mode; run every MPFR call here in round-to-nearest and restore.
class NearestScope {
 public:
  NearestScope() : saved_(std::fegetround()) {
    if (saved_ != FE_TONEAREST) std::fesetround(FE_TONEAREST);
  }
  ~NearestScope() {
    if (saved_ != FE_TONEAREST) std::fesetround(saved_);
  }
  NearestScope(const NearestScope&) = delete;
  NearestScope& operator=(const NearestScope&) = delete;

 private:
  int saved_;
};

struct Bits {
  mpfr_prec_t v;
};

// An mpfr_t owned by a scope: Mp(Bits{p}) is a p-bit variable, Mp(d) holds the double d
// exactly (53 bits).
class Mp {
 public:
  explicit Mp(Bits prec) { mpfr_init2(v_, prec.v); }
  explicit Mp(double d) {
    mpfr_init2(v_, 53);
    mpfr_set_d(v_, d, MPFR_RNDN);  // exact
  }
  ~Mp() { mpfr_clear(v_); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
  operator mpfr_ptr() { return v_; }
  operator mpfr_srcptr() const { return v_; }

 private:
  mpfr_t v_;
};

// mpfr_atan2u fills the calling thread's MPFR caches (π, the arctangent tables, the mpz_t
// pool); a proof's worker thread must free them when it ends.
double atan2_deg_rounded_nolock(mpfr_srcptr y, mpfr_srcptr x, mpfr_rnd_t rnd) {
  free_mpfr_caches_at_thread_exit();
  Mp r(Bits{53});
  mpfr_atan2u(r, y, x, 360, rnd);
  return mpfr_get_d(r, rnd);
}

}  // namespace

AngleRangeDeg atan2_bounds(mpfr_srcptr y0, mpfr_srcptr y1, mpfr_srcptr x0, mpfr_srcptr x1) {
  AngleRangeDeg out;
  if (mpfr_nan_p(y0) || mpfr_nan_p(y1) || mpfr_nan_p(x0) || mpfr_nan_p(x1)) return out;
  if (mpfr_sgn(y0) <= 0) return out;
  NearestScope nearest;
  // min θ at x = x1 (θ decreases in x); there θ increases in y iff x1 > 0.
  mpfr_srcptr ylo = mpfr_sgn(x1) > 0 ? y0 : y1;
  // max θ at x = x0; there θ increases in y iff x0 > 0.
  mpfr_srcptr yhi = mpfr_sgn(x0) > 0 ? y1 : y0;
  out.lo_deg = atan2_deg_rounded_nolock(ylo, x1, MPFR_RNDD);
  out.hi_deg = atan2_deg_rounded_nolock(yhi, x0, MPFR_RNDU);
  out.ok = true;
  return out;
}

AngleRangeDeg atan2_bounds(double y0, double y1, double x0, double x1) {
  if (std::isnan(y0) || std::isnan(y1) || std::isnan(x0) || std::isnan(x1) || !(y0 > 0)) return AngleRangeDeg{};
  NearestScope nearest;
  Mp a(y0), b(y1), c(x0), d(x1);
  return atan2_bounds(a, b, c, d);
}

AngleRangeDeg atan2_bounds(const Interval& y, const Interval& x) {
  return atan2_bounds(y.lower(), y.upper(), x.lower(), x.upper());
}
AngleRangeDeg atan2_bounds(const IntervalFast& y, const IntervalFast& x) {
  return atan2_bounds(y.lower(), y.upper(), x.lower(), x.upper());
}
AngleRangeDeg atan2_bounds(const MpfrInterval& y, const MpfrInterval& x) {
  return atan2_bounds(y.lower_mpfr(), y.upper_mpfr(), x.lower_mpfr(), x.upper_mpfr());
}

double atan2_deg_rounded(mpfr_srcptr y, mpfr_srcptr x, mpfr_rnd_t rnd) {
  NearestScope nearest;
  return atan2_deg_rounded_nolock(y, x, rnd);
}
double atan2_deg_rounded(double y, double x, mpfr_rnd_t rnd) {
  NearestScope nearest;
  Mp a(y), b(x);
  return atan2_deg_rounded_nolock(a, b, rnd);
}

double atan2_deg_mpfr(mpfr_srcptr y, mpfr_srcptr x, mpfr_prec_t bits) {
  NearestScope nearest;
  free_mpfr_caches_at_thread_exit();
  Mp r(Bits{bits});
  mpfr_atan2u(r, y, x, 360, MPFR_RNDN);
  return mpfr_get_d(r, MPFR_RNDN);
}
double atan2_deg_mpfr(double y, double x, mpfr_prec_t bits) {
  NearestScope nearest;
  Mp a(y), b(x);
  return atan2_deg_mpfr(a, b, bits);
}

DoubleEnclosure cot_deg_enclosure(double deg) {
  if (!(deg > 0 && deg < 180)) throw std::domain_error("cot_deg_enclosure: degrees must be in (0, 180)");
  if (deg == 90) return {0.0, 0.0};
  NearestScope nearest;
  free_mpfr_caches_at_thread_exit();  // mpfr_tanu caches per thread
  Mp d(deg), tlo(Bits{128}), thi(Bits{128}), clo(Bits{128}), chi(Bits{128});
  mpfr_tanu(tlo, d, 360, MPFR_RNDD);
  mpfr_tanu(thi, d, 360, MPFR_RNDU);
  // tan has one sign on [tlo, thi] (deg != 90, MPFR has no underflow), and 1/t is
  // decreasing there: cot ∈ [1/thi, 1/tlo].
  mpfr_ui_div(clo, 1, thi, MPFR_RNDD);
  mpfr_ui_div(chi, 1, tlo, MPFR_RNDU);
  return {mpfr_get_d(clo, MPFR_RNDD), mpfr_get_d(chi, MPFR_RNDU)};
}

DoubleEnclosure cos_deg_enclosure(double deg) {
  if (!std::isfinite(deg)) throw std::domain_error("cos_deg_enclosure: non-finite degrees");
  NearestScope nearest;
  free_mpfr_caches_at_thread_exit();  // mpfr_cosu caches per thread
  Mp d(deg), lo(Bits{53}), hi(Bits{53});
  mpfr_cosu(lo, d, 360, MPFR_RNDD);
  mpfr_cosu(hi, d, 360, MPFR_RNDU);
  return {mpfr_get_d(lo, MPFR_RNDD), mpfr_get_d(hi, MPFR_RNDU)};
}

}  // namespace certimesh::verifier
