#include "verifier/interval/mpfr_interval.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>

#include "verifier/interval/mpfr_thread_caches.hpp"

namespace certimesh::verifier {

namespace {
thread_local mpfr_prec_t g_default_prec = 53;

[[noreturn]] void domain(const char* what) { throw std::domain_error(std::string("MpfrInterval: ") + what); }

inline bool nonneg(mpfr_srcptr x) { return mpfr_sgn(x) >= 0; }  // -0 counts as 0
inline bool nonpos(mpfr_srcptr x) { return mpfr_sgn(x) <= 0; }
}  // namespace

void MpfrInterval::set_default_precision(mpfr_prec_t bits) {
  if (bits < MPFR_PREC_MIN || bits > MPFR_PREC_MAX) throw std::invalid_argument("MpfrInterval: bad precision");
  g_default_prec = bits;
}
mpfr_prec_t MpfrInterval::default_precision() { return g_default_prec; }

MpfrInterval::MpfrInterval(Uninit) : lo_(g_default_prec), hi_(g_default_prec) {}
MpfrInterval::MpfrInterval() : MpfrInterval(Uninit{}) {}

MpfrInterval::MpfrInterval(int v) : MpfrInterval(static_cast<long>(v)) {}
MpfrInterval::MpfrInterval(long v) : MpfrInterval(Uninit{}) {
  mpfr_set_si(lo_.get(), v, MPFR_RNDD);
  mpfr_set_si(hi_.get(), v, MPFR_RNDU);
}
MpfrInterval::MpfrInterval(long long v) : MpfrInterval(static_cast<long>(v)) {
  static_assert(sizeof(long) == sizeof(long long), "long long wider than long");
}
MpfrInterval::MpfrInterval(unsigned v) : MpfrInterval(static_cast<unsigned long>(v)) {}
MpfrInterval::MpfrInterval(unsigned long v) : MpfrInterval(Uninit{}) {
  mpfr_set_ui(lo_.get(), v, MPFR_RNDD);
  mpfr_set_ui(hi_.get(), v, MPFR_RNDU);
}
MpfrInterval::MpfrInterval(unsigned long long v) : MpfrInterval(static_cast<unsigned long>(v)) {
  static_assert(sizeof(unsigned long) == sizeof(unsigned long long), "unsigned long long wider than unsigned long");
}
MpfrInterval::MpfrInterval(double v) : MpfrInterval(v, v) {}
MpfrInterval::MpfrInterval(double lo, double hi) : MpfrInterval(Uninit{}) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) domain("non-finite endpoint");
  if (!(lo <= hi)) domain("lower endpoint > upper endpoint");
  mpfr_set_d(lo_.get(), lo, MPFR_RNDD);
  mpfr_set_d(hi_.get(), hi, MPFR_RNDU);
}
MpfrInterval::MpfrInterval(mpfr_srcptr lo, mpfr_srcptr hi) : MpfrInterval(Uninit{}) {
  if (!mpfr_number_p(lo) || !mpfr_number_p(hi)) domain("non-finite endpoint");
  if (mpfr_cmp(lo, hi) > 0) domain("lower endpoint > upper endpoint");
  mpfr_set(lo_.get(), lo, MPFR_RNDD);
  mpfr_set(hi_.get(), hi, MPFR_RNDU);
}

double MpfrInterval::lower() const { return mpfr_get_d(lo_.get(), MPFR_RNDD); }
double MpfrInterval::upper() const { return mpfr_get_d(hi_.get(), MPFR_RNDU); }

bool MpfrInterval::contains(double v) const {
  return mpfr_cmp_d(lo_.get(), v) <= 0 && mpfr_cmp_d(hi_.get(), v) >= 0;
}
bool MpfrInterval::contains(mpfr_srcptr v) const {
  return mpfr_lessequal_p(lo_.get(), v) && mpfr_lessequal_p(v, hi_.get());
}
bool MpfrInterval::contains_zero() const { return nonpos(lo_.get()) && nonneg(hi_.get()); }
bool MpfrInterval::certainly_positive() const { return mpfr_sgn(lo_.get()) > 0; }
bool MpfrInterval::certainly_negative() const { return mpfr_sgn(hi_.get()) < 0; }
bool MpfrInterval::is_point() const { return mpfr_equal_p(lo_.get(), hi_.get()); }

MpfrInterval& MpfrInterval::operator+=(const MpfrInterval& o) { return *this = *this + o; }
MpfrInterval& MpfrInterval::operator-=(const MpfrInterval& o) { return *this = *this - o; }
MpfrInterval& MpfrInterval::operator*=(const MpfrInterval& o) { return *this = *this * o; }
MpfrInterval& MpfrInterval::operator/=(const MpfrInterval& o) { return *this = *this / o; }

MpfrInterval operator+(const MpfrInterval& a, const MpfrInterval& b) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_add(r.lo_.get(), a.lo_.get(), b.lo_.get(), MPFR_RNDD);
  mpfr_add(r.hi_.get(), a.hi_.get(), b.hi_.get(), MPFR_RNDU);
  return r;
}

MpfrInterval operator-(const MpfrInterval& a, const MpfrInterval& b) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_sub(r.lo_.get(), a.lo_.get(), b.hi_.get(), MPFR_RNDD);
  mpfr_sub(r.hi_.get(), a.hi_.get(), b.lo_.get(), MPFR_RNDU);
  return r;
}

MpfrInterval operator-(const MpfrInterval& a) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_neg(r.lo_.get(), a.hi_.get(), MPFR_RNDD);
  mpfr_neg(r.hi_.get(), a.lo_.get(), MPFR_RNDU);
  return r;
}

// [a,b] * [c,d] by the sign of the endpoints (the same case analysis as Boost.Interval):
// one RNDD and one RNDU product except when both operands straddle 0.
MpfrInterval operator*(const MpfrInterval& x, const MpfrInterval& y) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_srcptr a = x.lo_.get(), b = x.hi_.get(), c = y.lo_.get(), d = y.hi_.get();
  mpfr_ptr lo = r.lo_.get(), hi = r.hi_.get();
  auto set = [&](mpfr_srcptr l1, mpfr_srcptr l2, mpfr_srcptr h1, mpfr_srcptr h2) {
    mpfr_mul(lo, l1, l2, MPFR_RNDD);
    mpfr_mul(hi, h1, h2, MPFR_RNDU);
  };
  if (nonneg(a)) {          // x >= 0
    if (nonneg(c)) set(a, c, b, d);
    else if (nonpos(d)) set(b, c, a, d);
    else set(b, c, b, d);
  } else if (nonpos(b)) {   // x <= 0
    if (nonneg(c)) set(a, d, b, c);
    else if (nonpos(d)) set(b, d, a, c);
    else set(a, d, a, c);
  } else {                  // a < 0 < b
    if (nonneg(c)) set(a, d, b, d);
    else if (nonpos(d)) set(b, c, a, c);
    else {
      interval_detail::MpfrNum t(MpfrInterval::default_precision());
      mpfr_mul(lo, a, d, MPFR_RNDD);
      mpfr_mul(t.get(), b, c, MPFR_RNDD);
      mpfr_min(lo, lo, t.get(), MPFR_RNDD);
      mpfr_mul(hi, a, c, MPFR_RNDU);
      mpfr_mul(t.get(), b, d, MPFR_RNDU);
      mpfr_max(hi, hi, t.get(), MPFR_RNDU);
    }
  }
  return r;
}

MpfrInterval operator/(const MpfrInterval& x, const MpfrInterval& y) {
  if (y.contains_zero()) domain("division by an interval containing 0");
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_srcptr a = x.lo_.get(), b = x.hi_.get(), c = y.lo_.get(), d = y.hi_.get();
  mpfr_ptr lo = r.lo_.get(), hi = r.hi_.get();
  if (mpfr_sgn(c) > 0) {  // y > 0: min at x = a, max at x = b
    mpfr_div(lo, a, nonneg(a) ? d : c, MPFR_RNDD);
    mpfr_div(hi, b, nonneg(b) ? c : d, MPFR_RNDU);
  } else {                // y < 0: min at x = b, max at x = a
    mpfr_div(lo, b, nonneg(b) ? d : c, MPFR_RNDD);
    mpfr_div(hi, a, nonneg(a) ? c : d, MPFR_RNDU);
  }
  return r;
}

MpfrInterval sqrt(const MpfrInterval& x) {
  if (mpfr_sgn(x.lo_.get()) < 0) domain("sqrt of an interval with negative lower endpoint");
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_sqrt(r.lo_.get(), x.lo_.get(), MPFR_RNDD);
  mpfr_abs(r.lo_.get(), r.lo_.get(), MPFR_RNDD);  // sqrt(-0) = -0 -> +0
  mpfr_sqrt(r.hi_.get(), x.hi_.get(), MPFR_RNDU);
  return r;
}

MpfrInterval square(const MpfrInterval& x) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_srcptr a = x.lo_.get(), b = x.hi_.get();
  if (nonneg(a)) {
    mpfr_sqr(r.lo_.get(), a, MPFR_RNDD);
    mpfr_sqr(r.hi_.get(), b, MPFR_RNDU);
  } else if (nonpos(b)) {
    mpfr_sqr(r.lo_.get(), b, MPFR_RNDD);
    mpfr_sqr(r.hi_.get(), a, MPFR_RNDU);
  } else {
    mpfr_set_zero(r.lo_.get(), 1);
    mpfr_sqr(r.hi_.get(), mpfr_cmpabs(a, b) >= 0 ? a : b, MPFR_RNDU);
  }
  return r;
}

MpfrInterval abs(const MpfrInterval& x) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_srcptr a = x.lo_.get(), b = x.hi_.get();
  if (nonneg(a)) {
    mpfr_set(r.lo_.get(), a, MPFR_RNDD);
    mpfr_set(r.hi_.get(), b, MPFR_RNDU);
  } else if (nonpos(b)) {
    mpfr_neg(r.lo_.get(), b, MPFR_RNDD);
    mpfr_neg(r.hi_.get(), a, MPFR_RNDU);
  } else {
    mpfr_set_zero(r.lo_.get(), 1);
    if (mpfr_cmpabs(a, b) >= 0) mpfr_neg(r.hi_.get(), a, MPFR_RNDU);
    else mpfr_set(r.hi_.get(), b, MPFR_RNDU);
  }
  return r;
}

MpfrInterval min(const MpfrInterval& x, const MpfrInterval& y) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_min(r.lo_.get(), x.lo_.get(), y.lo_.get(), MPFR_RNDD);
  mpfr_min(r.hi_.get(), x.hi_.get(), y.hi_.get(), MPFR_RNDU);
  return r;
}

MpfrInterval max(const MpfrInterval& x, const MpfrInterval& y) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_max(r.lo_.get(), x.lo_.get(), y.lo_.get(), MPFR_RNDD);
  mpfr_max(r.hi_.get(), x.hi_.get(), y.hi_.get(), MPFR_RNDU);
  return r;
}

MpfrInterval hull(const MpfrInterval& x, const MpfrInterval& y) {
  MpfrInterval r{MpfrInterval::Uninit{}};
  mpfr_min(r.lo_.get(), x.lo_.get(), y.lo_.get(), MPFR_RNDD);
  mpfr_max(r.hi_.get(), x.hi_.get(), y.hi_.get(), MPFR_RNDU);
  return r;
}

bool subset(const MpfrInterval& inner, const MpfrInterval& outer) {
  return mpfr_lessequal_p(outer.lo_.get(), inner.lo_.get()) && mpfr_lessequal_p(inner.hi_.get(), outer.hi_.get());
}

std::string MpfrInterval::to_string(int digits) const {
  if (digits < 1) digits = 1;
  if (digits > 200) digits = 200;
  char buf[2 * 230 + 8];
  free_mpfr_caches_at_thread_exit();  // mpfr_snprintf keeps an mpz_t per thread
  mpfr_snprintf(buf, sizeof buf, "[%.*RDg, %.*RUg]", digits, lo_.get(), digits, hi_.get());
  return buf;
}

std::ostream& operator<<(std::ostream& os, const MpfrInterval& x) { return os << x.to_string(); }

}  // namespace certimesh::verifier
