#include "meshers/refinement/exact_radicals.hpp"

#include <mpfr.h>

#include <stdexcept>
#include <utility>

namespace certimesh::refinement {

namespace {

// [lo, hi] ∋ K at `prec` bits (every operation rounded outward).
void rad_bounds(const Rad& k, mpfr_prec_t prec, mpfr_t lo, mpfr_t hi) {
  mpfr_t s, c, t;
  mpfr_inits2(prec, s, c, t, (mpfr_ptr)0);
  mpfr_set_q(lo, k.c0.mpq(), MPFR_RNDD);
  mpfr_set_q(hi, k.c0.mpq(), MPFR_RNDU);
  const std::pair<const Q*, unsigned> terms[] = {{&k.c2, 2}, {&k.c3, 3}, {&k.c5, 5}, {&k.c6, 6}};
  for (const auto& [coef, n] : terms) {
    if (*coef == 0) continue;
    const bool pos = *coef > 0;
    // lower bound of coef·√n
    mpfr_sqrt_ui(s, n, pos ? MPFR_RNDD : MPFR_RNDU);
    mpfr_set_q(c, coef->mpq(), MPFR_RNDD);
    mpfr_mul(t, c, s, MPFR_RNDD);
    mpfr_add(lo, lo, t, MPFR_RNDD);
    mpfr_sqrt_ui(s, n, pos ? MPFR_RNDU : MPFR_RNDD);
    mpfr_set_q(c, coef->mpq(), MPFR_RNDU);
    mpfr_mul(t, c, s, MPFR_RNDU);
    mpfr_add(hi, hi, t, MPFR_RNDU);
  }
  mpfr_clears(s, c, t, (mpfr_ptr)0);
}

}  // namespace

Q pow2(int k) {
  Q r(1);
  if (k >= 0) mpq_mul_2exp(r.mpq(), r.mpq(), unsigned(k));
  else mpq_div_2exp(r.mpq(), r.mpq(), unsigned(-k));
  return r;
}

int64_t qfloor(const Q& q) {
  mpz_t z;
  mpz_init(z);
  mpz_fdiv_q(z, mpq_numref(q.mpq()), mpq_denref(q.mpq()));
  const int64_t r = mpz_get_si(z);
  mpz_clear(z);
  return r;
}

int cmp_rad(const Q& x, const Rad& k, bool square) {
  const int nrad = (k.c2 != 0) + (k.c3 != 0) + (k.c5 != 0) + (k.c6 != 0);
  const auto sgn = [](const Q& q) { return q > 0 ? 1 : q < 0 ? -1 : 0; };
  if (nrad == 0) return sgn(x - (square ? k.c0 * k.c0 : k.c0));
  if (nrad == 1 && k.c0 == 0 && !square) {  // x vs c√n, c > 0: compare squares
    const Q c = k.c2 != 0 ? k.c2 : k.c3 != 0 ? k.c3 : k.c5 != 0 ? k.c5 : k.c6;
    const int n = k.c2 != 0 ? 2 : k.c3 != 0 ? 3 : k.c5 != 0 ? 5 : 6;
    return sgn(x * x - c * c * Q(n));
  }
  if (nrad == 1 && k.c0 == 0 && square) {
    const Q c = k.c2 != 0 ? k.c2 : k.c3 != 0 ? k.c3 : k.c5 != 0 ? k.c5 : k.c6;
    const int n = k.c2 != 0 ? 2 : k.c3 != 0 ? 3 : k.c5 != 0 ? 5 : 6;
    return sgn(x - c * c * Q(n));
  }
  // K is irrational (a nonzero combination of independent square roots plus a rational),
  // so x ≠ K: intervals of growing precision separate them.
  for (mpfr_prec_t prec = 96; prec <= 16384; prec *= 2) {
    mpfr_t lo, hi, xl, xh;
    mpfr_inits2(prec, lo, hi, xl, xh, (mpfr_ptr)0);
    rad_bounds(k, prec, lo, hi);
    if (square) {
      if (mpfr_sgn(lo) <= 0) {
        mpfr_clears(lo, hi, xl, xh, (mpfr_ptr)0);  // before the throw: they would leak
        throw std::logic_error("cmp_rad: K not positive");
      }
      mpfr_sqr(lo, lo, MPFR_RNDD);
      mpfr_sqr(hi, hi, MPFR_RNDU);
    }
    mpfr_set_q(xl, x.mpq(), MPFR_RNDD);
    mpfr_set_q(xh, x.mpq(), MPFR_RNDU);
    int r = 0;
    if (mpfr_cmp(xl, hi) > 0) r = 1;
    else if (mpfr_cmp(xh, lo) < 0) r = -1;
    mpfr_clears(lo, hi, xl, xh, (mpfr_ptr)0);
    if (r) return r;
  }
  throw std::logic_error("cmp_rad: could not separate a rational from an irrational constant");
}

}  // namespace certimesh::refinement
