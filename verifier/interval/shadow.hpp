// Shadow mode of the interval layer (a debug build: cmake -DCERTIMESH_SHADOW=ON; CI runs it
// on row 13 of Table 3.2, `make shadow-test`).
//
// WHAT IT CHECKS. Every endpoint that the rounding policies of `Interval` and `IntervalFast`
// (rounding.hpp) compute — each add/sub/mul/div/sqrt _down and _up and each inexact integer
// conversion, i.e. every rounded operation from which Boost.Interval builds the endpoints of
// + − × ÷ sqrt square and the mixed forms — is recomputed in MPFR on the SAME double operands
// (the operand endpoints Boost chose: points of the operand intervals), and the run aborts
// unless
//     r_down <= op(x, y)   resp.   r_up >= op(x, y)
// for the EXACT real op(x, y). The comparison is exact: MPFR rounds op(x, y) toward −∞ (for
// _down) or +∞ (for _up) at 128 bits, and since r is a double (representable at 128 bits),
// r <= op(x, y) iff r <= RNDD_128(op(x, y)), and r >= op(x, y) iff r >= RNDU_128(op(x, y)).
// (MPFR's exponent range holds every product and quotient of doubles, subnormals included.)
// The MPFR work runs in round-to-nearest with the caller's mode restored afterwards.
// So it catches a rounding mode that is not in force (a RoundingScope missing around
// IntervalFast code, a mode changed by a library call), an optimisation that moved or
// folded an operation across the mode switch, and flush-to-zero — anywhere in a proof run,
// not only in the start-up self-test.
//
// WHAT IT DOES NOT CHECK. Boost's choice of which endpoint products form an interval
// product (its case analysis on signs) — taken as given; `MpfrInterval` (its own directed
// roundings, the second backend); operations on infinities or NaN (skipped: checking_strict
// and the callers handle them); `median` (a point, not a bound).
//
// In a normal build the policies do not call it (zero cost); `check` is compiled in every
// build so that its tests run in the normal suite.
#pragma once
#include <cstdint>
#include <type_traits>

namespace certimesh::verifier::shadow {

enum class Op : uint8_t { Add, Sub, Mul, Div, Sqrt };

// Aborts (message on stderr, then std::abort) unless r <= op(x, y) (up = false) or
// r >= op(x, y) (up = true) exactly; y is ignored for Sqrt.
void check(Op op, bool up, double x, double y, double r);
// The same for the conversion of the integer v to the double r.
void check_conversion_signed(long long v, bool up, double r);
void check_conversion_unsigned(unsigned long long v, bool up, double r);
template <class U>
void check_conversion(U v, bool up, double r) {
  if constexpr (std::is_signed_v<U>) check_conversion_signed(static_cast<long long>(v), up, r);
  else check_conversion_unsigned(static_cast<unsigned long long>(v), up, r);
}
// Endpoints checked so far (all threads).
uint64_t checks();
// What a violation does: abort (the default), or count and continue (tests only).
void set_abort_on_violation(bool abort);
uint64_t violations();

}  // namespace certimesh::verifier::shadow

#if defined(CERTIMESH_SHADOW)
#define CERTIMESH_SHADOW_CHECK(op, up, x, y, r) ::certimesh::verifier::shadow::check(::certimesh::verifier::shadow::Op::op, up, x, y, r)
#define CERTIMESH_SHADOW_CHECK_CONV(v, up, r) ::certimesh::verifier::shadow::check_conversion(v, up, r)
#else
#define CERTIMESH_SHADOW_CHECK(op, up, x, y, r) ((void)0)
#define CERTIMESH_SHADOW_CHECK_CONV(v, up, r) ((void)0)
#endif
