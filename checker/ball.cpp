#include "checker/ball.hpp"

#include <arf.h>

namespace certimesh::check {
namespace {

thread_local bool tight_mode = false;

// [lo, hi] of a ball as exact arf endpoints.
void ends(const Ball& a, arf_t lo, arf_t hi) {
  arb_get_lbound_arf(lo, a.get(), ARF_PREC_EXACT);
  arb_get_ubound_arf(hi, a.get(), ARF_PREC_EXACT);
}

}  // namespace

bool Ball::tight() { return tight_mode; }
TightScope::TightScope() : saved_(tight_mode) { tight_mode = true; }
TightScope::~TightScope() { tight_mode = saved_; }

Ball Ball::interval(double lo, double hi) {
  Ball b;
  arf_t l, h;
  arf_init(l);
  arf_init(h);
  arf_set_d(l, lo);
  arf_set_d(h, hi);
  arb_set_interval_arf(b.get(), l, h, kPrec);
  arf_clear(l);
  arf_clear(h);
  return b;
}

double Ball::lower() const {
  arf_t t;
  arf_init(t);
  arb_get_lbound_arf(t, x_, kPrec);
  const double d = arf_get_d(t, ARF_RND_FLOOR);
  arf_clear(t);
  return d;
}
double Ball::upper() const {
  arf_t t;
  arf_init(t);
  arb_get_ubound_arf(t, x_, kPrec);
  const double d = arf_get_d(t, ARF_RND_CEIL);
  arf_clear(t);
  return d;
}

Ball operator+(const Ball& a, const Ball& b) {
  Ball r;
  arb_add(r.get(), a.get(), b.get(), kPrec);
  return r;
}
Ball operator-(const Ball& a, const Ball& b) {
  Ball r;
  arb_sub(r.get(), a.get(), b.get(), kPrec);
  return r;
}
Ball operator-(const Ball& a) {
  Ball r;
  arb_neg(r.get(), a.get());
  return r;
}
Ball operator*(const Ball& a, const Ball& b) {
  Ball r;
  if (!tight_mode || arb_is_exact(a.get()) || arb_is_exact(b.get()) || !arb_is_finite(a.get()) || !arb_is_finite(b.get())) {
    arb_mul(r.get(), a.get(), b.get(), kPrec);
    return r;
  }
  // The hull of the four endpoint products, each exact, rounded outward once.
  arf_t al, ah, bl, bh, p, lo, hi;
  arf_init(al), arf_init(ah), arf_init(bl), arf_init(bh), arf_init(p), arf_init(lo), arf_init(hi);
  ends(a, al, ah);
  ends(b, bl, bh);
  bool first = true;
  for (arf_srcptr x : {al, ah})
    for (arf_srcptr y : {bl, bh}) {
      arf_mul(p, x, y, ARF_PREC_EXACT, ARF_RND_DOWN);
      if (first || arf_cmp(p, lo) < 0) arf_set(lo, p);
      if (first || arf_cmp(p, hi) > 0) arf_set(hi, p);
      first = false;
    }
  arb_set_interval_arf(r.get(), lo, hi, kPrec);
  arf_clear(al), arf_clear(ah), arf_clear(bl), arf_clear(bh), arf_clear(p), arf_clear(lo), arf_clear(hi);
  return r;
}
Ball operator/(const Ball& a, const Ball& b) {
  Ball r;
  if (!tight_mode || arb_is_exact(b.get()) || !arb_is_finite(a.get()) || !arb_is_finite(b.get()) || arb_contains_zero(b.get())) {
    arb_div(r.get(), a.get(), b.get(), kPrec);
    return r;
  }
  // The hull of the four endpoint quotients (the divisor keeps one sign).
  arf_t al, ah, bl, bh;
  arf_init(al), arf_init(ah), arf_init(bl), arf_init(bh);
  ends(a, al, ah);
  ends(b, bl, bh);
  bool first = true;
  for (arf_srcptr x : {al, ah})
    for (arf_srcptr y : {bl, bh}) {
      Ball q, X, Y;
      arb_set_arf(X.get(), x);
      arb_set_arf(Y.get(), y);
      arb_div(q.get(), X.get(), Y.get(), kPrec);
      if (first) r = q;
      else arb_union(r.get(), r.get(), q.get(), kPrec);
      first = false;
    }
  arf_clear(al), arf_clear(ah), arf_clear(bl), arf_clear(bh);
  return r;
}
Ball sqrt_nonneg(const Ball& a) {
  Ball r;
  if (tight_mode && arb_is_finite(a.get()) && !arb_is_exact(a.get())) {
    // √ is increasing: the hull of the ends' roots.
    arf_t lo, hi;
    arf_init(lo), arf_init(hi);
    ends(a, lo, hi);
    if (arf_sgn(lo) < 0) arf_zero(lo);
    Ball l, h;
    arb_set_arf(l.get(), lo);
    arb_set_arf(h.get(), hi);
    arb_sqrt(l.get(), l.get(), kPrec);
    arb_sqrt(h.get(), h.get(), kPrec);
    arb_union(r.get(), l.get(), h.get(), kPrec);
    arf_clear(lo), arf_clear(hi);
    return r;
  }
  arb_sqrtpos(r.get(), a.get(), kPrec);
  return r;
}

Ball nonnegative_part(const Ball& a) {
  if (a.nonnegative() || !a.finite()) return a;
  Ball r;
  arf_t lo, hi;
  arf_init(lo), arf_init(hi);
  arf_zero(lo);
  arb_get_ubound_arf(hi, a.get(), kPrec);
  if (arf_sgn(hi) < 0) arf_zero(hi);
  arb_set_interval_arf(r.get(), lo, hi, kPrec);
  arf_clear(lo), arf_clear(hi);
  return r;
}

void sin_cos_deg(double deg, Ball& s, Ball& c) {
  Ball x(deg);
  arb_div_ui(x.get(), x.get(), 180, kPrec);
  arb_sin_cos_pi(s.get(), c.get(), x.get(), kPrec);
}

Ball atan2_deg(const Ball& y, const Ball& x) {
  Ball r, pi;
  arb_atan2(r.get(), y.get(), x.get(), kPrec);
  arb_const_pi(pi.get(), kPrec);
  arb_div(r.get(), r.get(), pi.get(), kPrec);
  arb_mul_ui(r.get(), r.get(), 180, kPrec);
  return r;
}

bool ge(const Ball& a, double d) { return (a - Ball(d)).nonnegative(); }
bool le(const Ball& a, double d) { return (a - Ball(d)).nonpositive(); }

}  // namespace certimesh::check
