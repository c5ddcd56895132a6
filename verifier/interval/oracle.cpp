#include "verifier/interval/oracle.hpp"

#include <cfenv>
#include <cstdio>

namespace certimesh::verifier::interval_check {

const char* op_name(Op op) {
  switch (op) {
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Sqrt: return "sqrt";
  }
  return "?";
}

double mpfr_rounded(Op op, double a, double b, mpfr_rnd_t rnd) {
  const int saved = std::fegetround();
  if (saved != FE_TONEAREST) std::fesetround(FE_TONEAREST);
  mpfr_t x, y, r;
  mpfr_init2(x, 53);
  mpfr_init2(y, 53);
  mpfr_init2(r, 53);
  mpfr_set_d(x, a, MPFR_RNDN);  // exact
  mpfr_set_d(y, b, MPFR_RNDN);
  switch (op) {
    case Op::Add: mpfr_add(r, x, y, rnd); break;
    case Op::Sub: mpfr_sub(r, x, y, rnd); break;
    case Op::Mul: mpfr_mul(r, x, y, rnd); break;
    case Op::Div: mpfr_div(r, x, y, rnd); break;
    case Op::Sqrt: mpfr_sqrt(r, x, rnd); break;
  }
  const double d = mpfr_get_d(r, rnd);
  mpfr_clear(x);
  mpfr_clear(y);
  mpfr_clear(r);
  if (saved != FE_TONEAREST) std::fesetround(saved);
  return d;
}

double random_double(std::mt19937_64& rng, bool wide) {
  const std::uint64_t bits = rng();
  const std::uint64_t sign = bits >> 63;
  if ((bits & 7) == 0) {  // small integer
    const double v = static_cast<double>(static_cast<int>((bits >> 8) & 0xffff) - 0x8000);
    return v;
  }
  const std::uint64_t mant = rng() & ((1ULL << 52) - 1);
  std::uint64_t expfield;
  if (wide) {
    expfield = rng() % 2047;  // 0 = subnormal/zero, 2046 = largest finite binade
  } else {
    expfield = 1023 - 60 + rng() % 121;
  }
  const std::uint64_t u = (sign << 63) | (expfield << 52) | mant;
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}

std::string describe(Op op, double a, double b, double lo, double hi, double want_lo, double want_hi) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "%a %s %a: got [%a, %a], MPFR RNDD/RNDU [%a, %a]", a, op_name(op), op == Op::Sqrt ? 0.0 : b,
                lo, hi, want_lo, want_hi);
  return buf;
}

}  // namespace certimesh::verifier::interval_check
