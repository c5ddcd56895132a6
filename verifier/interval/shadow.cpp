#include "verifier/interval/shadow.hpp"

#include "verifier/interval/oracle.hpp"

#include <cstdint>  // before mpfr.h: mpfr_set_sj / mpfr_set_uj
#include <mpfr.h>

#include <atomic>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace certimesh::verifier::shadow {
namespace {

std::atomic<uint64_t> g_checks{0}, g_violations{0};
std::atomic<bool> g_abort{true};

// The oracle's operations, in the same order (the MPFR reference is shared with the
// start-up self-test: interval_check::mpfr_rounded).
interval_check::Op oracle_op(Op op) { return static_cast<interval_check::Op>(op); }
static_assert(int(Op::Add) == int(interval_check::Op::Add) && int(Op::Sub) == int(interval_check::Op::Sub) &&
              int(Op::Mul) == int(interval_check::Op::Mul) && int(Op::Div) == int(interval_check::Op::Div) &&
              int(Op::Sqrt) == int(interval_check::Op::Sqrt));

// The caller's rounding mode is restored on exit; MPFR works in round-to-nearest.
struct NearestScope {
  int saved = std::fegetround();
  NearestScope() { std::fesetround(FE_TONEAREST); }
  ~NearestScope() { std::fesetround(saved); }
};

void violation(const char* what) {
  g_violations.fetch_add(1, std::memory_order_relaxed);
  std::fprintf(stderr, "certimesh shadow: interval endpoint not an enclosure: %s\n", what);
  if (g_abort.load()) std::abort();
}

// r compared with the exact value e (rounded toward r's side at 128 bits): ok if r is on
// the right side.
bool right_side(mpfr_t e, bool up, double r) {
  const int c = mpfr_cmp_d(e, r);  // sign of e − r
  return up ? c <= 0 : c >= 0;
}

}  // namespace

void check(Op op, bool up, double x, double y, double r) {
  if (!std::isfinite(x) || !std::isfinite(r) || (op != Op::Sqrt && !std::isfinite(y))) return;
  if ((op == Op::Div && y == 0) || (op == Op::Sqrt && x < 0)) return;
  g_checks.fetch_add(1, std::memory_order_relaxed);
  // A double r encloses the exact value from above iff r >= its upward rounding to double
  // (from below: r <= its downward rounding); mpfr_rounded is that directed rounding.
  const double want = interval_check::mpfr_rounded(oracle_op(op), x, op == Op::Sqrt ? 0.0 : y, up ? MPFR_RNDU : MPFR_RNDD);
  const bool ok = up ? r >= want : r <= want;
  if (!ok) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s_%s(%.17g, %.17g) = %.17g is %s the exact value", interval_check::op_name(oracle_op(op)), up ? "up" : "down", x, y, r,
                  up ? "below" : "above");
    violation(buf);
  }
}

namespace {
// The integer as an exact 128-bit MPFR value (64 <= 128 bits), compared with r.
template <class SetInt>
void check_conversion_with(SetInt set, const char* digits, bool up, double r) {
  if (!std::isfinite(r)) return;
  g_checks.fetch_add(1, std::memory_order_relaxed);
  NearestScope ns;
  mpfr_t e;
  mpfr_init2(e, 128);
  set(e);
  const bool ok = right_side(e, up, r);
  mpfr_clear(e);
  if (!ok) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "conversion %s of %s = %.17g is %s it", up ? "up" : "down", digits, r, up ? "below" : "above");
    violation(buf);
  }
}
}  // namespace

void check_conversion_signed(long long v, bool up, double r) {
  char d[32];
  std::snprintf(d, sizeof d, "%lld", v);
  check_conversion_with([v](mpfr_t e) { mpfr_set_sj(e, intmax_t(v), MPFR_RNDN); }, d, up, r);
}

void check_conversion_unsigned(unsigned long long v, bool up, double r) {
  char d[32];
  std::snprintf(d, sizeof d, "%llu", v);
  check_conversion_with([v](mpfr_t e) { mpfr_set_uj(e, uintmax_t(v), MPFR_RNDN); }, d, up, r);
}

#if defined(CERTIMESH_SHADOW)
// The shadow build says what it checked when the program ends (CI's log shows it ran).
struct ExitReport {
  ~ExitReport() {
    if (g_checks.load() != 0)
      std::fprintf(stderr, "certimesh shadow: %llu interval endpoints checked against MPFR, %llu not enclosures\n", (unsigned long long)g_checks.load(),
                   (unsigned long long)g_violations.load());
  }
} g_exit_report;
#endif

uint64_t checks() { return g_checks.load(); }
uint64_t violations() { return g_violations.load(); }
void set_abort_on_violation(bool abort) { g_abort.store(abort); }

}  // namespace certimesh::verifier::shadow
