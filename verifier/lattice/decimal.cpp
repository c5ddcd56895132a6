#include "verifier/lattice/decimal.hpp"

#include <mpfr.h>

#include <cstdio>
#include <stdexcept>

#include "verifier/interval/mpfr_thread_caches.hpp"

namespace certimesh::verifier::lattice {

namespace {

constexpr mpfr_prec_t kBits = 256;

struct Mp {
  mpfr_t v;
  Mp() { mpfr_init2(v, kBits); }
  ~Mp() { mpfr_clear(v); }
  Mp(const Mp&) = delete;
  Mp& operator=(const Mp&) = delete;
};

// Exact: |v| < 2^127 fits in 256 bits.
void set_i128(mpfr_ptr r, i128 v) {
  const bool neg = v < 0;
  unsigned __int128 u = neg ? (unsigned __int128)(-(v + 1)) + 1 : (unsigned __int128)v;
  mpfr_set_uj(r, uintmax_t(u >> 64), MPFR_RNDN);
  mpfr_mul_2ui(r, r, 64, MPFR_RNDN);
  Mp lo;
  mpfr_set_uj(lo.v, uintmax_t(u & ~uint64_t(0)), MPFR_RNDN);
  mpfr_add(r, r, lo.v, MPFR_RNDN);
  if (neg) mpfr_neg(r, r, MPFR_RNDN);
}

int64_t to_int(mpfr_srcptr x, mpfr_rnd_t rnd) {
  Mp r;
  mpfr_rint(r.v, x, rnd);
  return int64_t(mpfr_get_sj(r.v, MPFR_RNDN));
}

i128 isqrt_exact(i128 n, bool* exact) {
  const int64_t r = certimesh::lattice::isqrt(n);
  *exact = i128(r) * r == n;
  return r;
}

}  // namespace

std::string Decimal::str() const {
  int64_t p = 1;
  for (int i = 0; i < decimals; ++i) p *= 10;
  const bool neg = scaled < 0;
  const int64_t a = neg ? -scaled : scaled;
  char buf[64];
  if (decimals == 0) std::snprintf(buf, sizeof buf, "%s%lld", neg ? "-" : "", (long long)a);
  else std::snprintf(buf, sizeof buf, "%s%lld.%0*lld", neg ? "-" : "", (long long)(a / p), decimals, (long long)(a % p));
  return buf;
}

double Decimal::value() const { return std::stod(str()); }

Decimal enclosure_decimal(const void* lo_p, const void* hi_p, int decimals, DecimalRounding mode) {
  const auto lo = static_cast<mpfr_srcptr>(lo_p);
  const auto hi = static_cast<mpfr_srcptr>(hi_p);
  Mp sl, sh;
  mpfr_set(sl.v, lo, MPFR_RNDD);
  mpfr_set(sh.v, hi, MPFR_RNDU);
  for (int i = 0; i < decimals; ++i) {
    mpfr_mul_ui(sl.v, sl.v, 10, MPFR_RNDD);
    mpfr_mul_ui(sh.v, sh.v, 10, MPFR_RNDU);
  }
  Decimal d;
  d.decimals = decimals;
  switch (mode) {
    case DecimalRounding::Down: d.scaled = to_int(sl.v, MPFR_RNDD); break;
    case DecimalRounding::Up: d.scaled = to_int(sh.v, MPFR_RNDU); break;
    case DecimalRounding::Nearest: {
      const int64_t a = to_int(sl.v, MPFR_RNDN), b = to_int(sh.v, MPFR_RNDN);
      if (a != b) throw std::runtime_error("decimal rounding undecided at 256 bits (value on a rounding boundary)");
      d.scaled = a;
    } break;
  }
  return d;
}

Decimal angle_deg_decimal(const ExactCos& c, int decimals, DecimalRounding mode) {
  // θ = atan2(√(d − x²), x); x is exact, the square root is enclosed.
  free_mpfr_caches_at_thread_exit();  // mpfr_atan2u caches per thread
  Mp y2, ylo, yhi, x, tlo, thi;
  set_i128(y2.v, c.d - c.x * c.x);
  mpfr_sqrt(ylo.v, y2.v, MPFR_RNDD);
  mpfr_sqrt(yhi.v, y2.v, MPFR_RNDU);
  set_i128(x.v, c.x);
  // ∂θ/∂y = x/(x² + y²) has the sign of x.
  if (c.x >= 0) {
    mpfr_atan2u(tlo.v, ylo.v, x.v, 360, MPFR_RNDD);
    mpfr_atan2u(thi.v, yhi.v, x.v, 360, MPFR_RNDU);
  } else {
    mpfr_atan2u(tlo.v, yhi.v, x.v, 360, MPFR_RNDD);
    mpfr_atan2u(thi.v, ylo.v, x.v, 360, MPFR_RNDU);
  }
  return enclosure_decimal(tlo.v, thi.v, decimals, mode);
}

Decimal sqrt_decimal(const Ratio& square, int decimals, DecimalRounding mode) {
  Mp n, d, qlo, qhi;
  set_i128(n.v, square.num);
  set_i128(d.v, square.den);
  mpfr_div(qlo.v, n.v, d.v, MPFR_RNDD);
  mpfr_div(qhi.v, n.v, d.v, MPFR_RNDU);
  mpfr_sqrt(qlo.v, qlo.v, MPFR_RNDD);
  mpfr_sqrt(qhi.v, qhi.v, MPFR_RNDU);
  return enclosure_decimal(qlo.v, qhi.v, decimals, mode);
}

std::string ratio_str(const Ratio& r) {
  const auto s = [](i128 v) { return std::to_string((long long)v); };
  return r.den == 1 ? s(r.num) : s(r.num) + "/" + s(r.den);
}

std::string sqrt_ratio_symbolic(const Ratio& square) {
  const auto s = [](i128 v) { return std::to_string((long long)v); };
  bool en = false, ed = false;
  const i128 rn = isqrt_exact(square.num, &en), rd = isqrt_exact(square.den, &ed);
  if (en && ed) return rd == 1 ? s(rn) : s(rn) + "/" + s(rd);
  if (ed) return "√" + s(square.num) + (rd == 1 ? "" : "/" + s(rd));
  if (en) return (rn == 1 ? std::string("1") : s(rn)) + "/√" + s(square.den);
  return "√(" + ratio_str(square) + ")";
}

}  // namespace certimesh::verifier::lattice
