#include "verifier/interval/mpfr_real.hpp"

#include <stdexcept>

#include "verifier/interval/mpfr_thread_caches.hpp"

namespace certimesh::verifier {

namespace {
thread_local mpfr_prec_t g_real_prec = 256;
}

void MpfrReal::set_default_precision(mpfr_prec_t bits) {
  if (bits < MPFR_PREC_MIN || bits > MPFR_PREC_MAX) throw std::invalid_argument("MpfrReal: bad precision");
  g_real_prec = bits;
}
mpfr_prec_t MpfrReal::default_precision() { return g_real_prec; }

MpfrReal::MpfrReal() : v_(g_real_prec) {}
MpfrReal::MpfrReal(int v) : v_(g_real_prec) { mpfr_set_si(v_.get(), v, MPFR_RNDN); }
MpfrReal::MpfrReal(long v) : v_(g_real_prec) { mpfr_set_si(v_.get(), v, MPFR_RNDN); }
MpfrReal::MpfrReal(long long v) : v_(g_real_prec) { mpfr_set_si(v_.get(), static_cast<long>(v), MPFR_RNDN); }
MpfrReal::MpfrReal(double v) : v_(g_real_prec) { mpfr_set_d(v_.get(), v, MPFR_RNDN); }
MpfrReal::MpfrReal(mpfr_srcptr v) : v_(g_real_prec) { mpfr_set(v_.get(), v, MPFR_RNDN); }

std::string MpfrReal::to_string(int digits) const {
  if (digits < 1) digits = 1;
  if (digits > 200) digits = 200;
  char buf[240];
  free_mpfr_caches_at_thread_exit();  // mpfr_snprintf keeps an mpz_t per thread
  mpfr_snprintf(buf, sizeof buf, "%.*Rg", digits, v_.get());
  return buf;
}

#define CERTIMESH_MPFR_REAL_OP(OP, FN)                             \
  MpfrReal operator OP(const MpfrReal& a, const MpfrReal& b) {     \
    MpfrReal r;                                                    \
    FN(r.v_.get(), a.v_.get(), b.v_.get(), MPFR_RNDN);             \
    return r;                                                      \
  }
CERTIMESH_MPFR_REAL_OP(+, mpfr_add)
CERTIMESH_MPFR_REAL_OP(-, mpfr_sub)
CERTIMESH_MPFR_REAL_OP(*, mpfr_mul)
#undef CERTIMESH_MPFR_REAL_OP

MpfrReal operator/(const MpfrReal& a, const MpfrReal& b) {
  if (mpfr_zero_p(b.v_.get())) throw std::domain_error("MpfrReal: division by zero");
  MpfrReal r;
  mpfr_div(r.v_.get(), a.v_.get(), b.v_.get(), MPFR_RNDN);
  return r;
}
MpfrReal operator-(const MpfrReal& a) {
  MpfrReal r;
  mpfr_neg(r.v_.get(), a.v_.get(), MPFR_RNDN);
  return r;
}
MpfrReal sqrt(const MpfrReal& a) {
  if (mpfr_sgn(a.v_.get()) < 0) throw std::domain_error("MpfrReal: sqrt of a negative number");
  MpfrReal r;
  mpfr_sqrt(r.v_.get(), a.v_.get(), MPFR_RNDN);
  return r;
}
MpfrReal abs(const MpfrReal& a) {
  MpfrReal r;
  mpfr_abs(r.v_.get(), a.v_.get(), MPFR_RNDN);
  return r;
}
MpfrReal min(const MpfrReal& a, const MpfrReal& b) {
  MpfrReal r;
  mpfr_min(r.v_.get(), a.v_.get(), b.v_.get(), MPFR_RNDN);
  return r;
}
MpfrReal max(const MpfrReal& a, const MpfrReal& b) {
  MpfrReal r;
  mpfr_max(r.v_.get(), a.v_.get(), b.v_.get(), MPFR_RNDN);
  return r;
}

}  // namespace certimesh::verifier
