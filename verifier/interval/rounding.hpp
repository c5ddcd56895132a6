// Outward-rounded interval arithmetic over IEEE-754 binary64 (`double`).
//
// ---------------------------------------------------------------------------------------
// WHAT THIS FILE GUARANTEES (read before using either type in a proof)
// ---------------------------------------------------------------------------------------
//
//  Interval      = boost::numeric::interval<double,
//                      policies<save_state<OpaqueRoundedArith>, checking_strict<double>>>
//
//   * Every operation that Boost.Interval implements with the rounding policy (+, -, *, /,
//     sqrt, square, conversion from integers, the mixed double/interval forms) returns
//     endpoints that are the CORRECTLY ROUNDED values of the exact endpoint formula: the
//     lower endpoint is computed in FE_DOWNWARD, the upper in FE_UPWARD, each by ONE
//     IEEE operation (so for point operands the endpoints are exactly MPFR's RNDD / RNDU
//     results at 53 bits, subnormals and overflow included). unary -, abs, min, max are
//     exact.  The result therefore contains the exact real result for every choice of
//     reals in the operands.
//   * Each operation saves the caller's rounding mode and restores it before returning
//     (save_state), so it may be freely mixed with ordinary code in any rounding mode.
//     On x86-64 only the SSE MXCSR is switched (three ldmxcsr per operation; see
//     RoundingControl).
//   * Each operand and each result crosses an optimisation barrier (an empty
//     `asm volatile` that claims to modify the value, cf. CGAL's IA_opacify): the compiler
//     cannot fold constants (sqrt(Interval(2.0)) has nonzero width), cannot share one
//     division between the two rounding directions, and cannot move the arithmetic across
//     the fesetround calls. The guarantee thus does NOT depend on -frounding-math being
//     given in the translation unit that instantiates the templates (it is given for
//     certimesh_verifier anyway). It does depend on: SSE2 double arithmetic (x86-64; no
//     x87 excess precision; checked by #error), no -ffast-math (checked by #error), and
//     the FPU not being in flush-to-zero / denormals-are-zero mode (checked by the
//     start-up self-test, which includes subnormal results). Contraction into FMA cannot
//     happen inside an operation (every product is a separate barrier-protected value).
//   * checking_strict: creating an interval with a NaN endpoint or an empty interval
//     throws (std::runtime_error-derived from Boost); sqrt of an interval entirely < 0
//     throws. NOTE Boost semantics kept unchanged: sqrt([l,u]) with l < 0 <= u CLAMPS
//     to [0, sqrt(u)] (the enclosure of sqrt over the non-negative part), and division by
//     an interval containing 0 returns a half-line or the whole line (infinite endpoints),
//     it does not throw. Callers that need "the denominator is certainly nonzero" must
//     test `zero_in(y)` themselves. (MpfrInterval throws in both cases.)
//   * Transcendentals are NOT provided here (Boost's would use libm, which ignores the
//     rounding mode). Use atan2_bounds.hpp (MPFR) for angles.
//
//  IntervalFast  = boost::numeric::interval<double,
//                      policies<OpaqueRoundedArithUp, checking_strict<double>>>
//
//   * PRECONDITION: the current rounding mode is FE_UPWARD. Establish it with a
//     `RoundingScope` (RAII: sets FE_UPWARD, restores the previous mode on destruction).
//     Outside a RoundingScope the results are NOT enclosures -- nothing checks this at run
//     time (call `rounding_is_upward()` in a debug assertion if in doubt).
//   * Under the precondition: + - * / square and integer conversion return the same
//     correctly rounded endpoints as Interval (lower endpoints are computed as
//     -(round_up(-exact)) which is exactly round_down(exact)); sqrt's lower endpoint
//     switches to FE_DOWNWARD and back, so it is also correctly rounded. Same barriers,
//     same checking, same Boost clamping/infinite-division semantics as Interval.
//     Cost ~3-5 ns per operation.
//   * Inside a RoundingScope EVERY double operation of the thread rounds upward, including
//     plain `double` arithmetic in the caller and libm calls (glibc's transcendental
//     functions may then return garbage). Keep the scope tight: one box evaluation.
//
//  Conversions between Interval and IntervalFast are exact (same endpoints).
// ---------------------------------------------------------------------------------------
#pragma once

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <boost/numeric/interval.hpp>

#include "verifier/interval/shadow.hpp"

#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#if !defined(__x86_64__) && !defined(__aarch64__)
#error "certimesh interval rounding: only x86-64 (SSE2) and aarch64 are supported"
#endif
#if defined(__x86_64__) && !defined(__SSE2_MATH__)
#error "certimesh interval rounding: double arithmetic must be SSE2 (no x87 excess precision)"
#endif
#if defined(__FAST_MATH__)
#error "certimesh interval rounding: never compile with -ffast-math"
#endif

namespace certimesh::verifier {

namespace interval_detail {

// Optimisation barrier: the compiler must assume the asm reads and rewrites x, so it
// knows nothing about the value afterwards (no constant folding, no CSE between the two
// rounding directions), and volatile asm is not moved across the fesetround calls.
[[gnu::always_inline]] inline double opaque(double x) {
#if defined(__x86_64__)
  asm volatile("" : "+x"(x));
#else
  asm volatile("" : "+w"(x));
#endif
  return x;
}

// The same for the operand of an integer/other conversion (forced through memory).
template <class U>
[[gnu::always_inline]] inline U opaque_any(U x) {
  asm volatile("" : "+m"(x));
  return x;
}

// True if the integer v converts to double exactly (|v| <= 2^53).
template <class U>
constexpr bool int_fits_double(U v) {
  if constexpr (std::is_signed_v<U>) {
    return v >= -(static_cast<long long>(1) << 53) && v <= (static_cast<long long>(1) << 53);
  } else {
    return static_cast<unsigned long long>(v) <= (1ULL << 53);
  }
}

}  // namespace interval_detail

// Rounding-mode control for the interval policies. On x86-64 all double arithmetic is SSE,
// so the policies switch only the MXCSR rounding bits (stmxcsr/ldmxcsr: a few ns, where
// glibc's fesetround also reloads the x87 control word and costs ~25 ns). The saved and
// restored state is the whole MXCSR, so the caller's mode (and the x87 mode, which is
// never touched) is exactly as before. On other targets: <cfenv>.
#if defined(__x86_64__)
struct RoundingControl {
  using rounding_mode = unsigned int;
  static constexpr unsigned kMask = 0x6000u, kNearest = 0x0000u, kDown = 0x2000u, kUp = 0x4000u, kZero = 0x6000u;
  static void get_rounding_mode(rounding_mode& m) { m = _mm_getcsr(); }
  static void set_rounding_mode(rounding_mode m) { _mm_setcsr(m); }
  static void downward() { _mm_setcsr((_mm_getcsr() & ~kMask) | kDown); }
  static void upward() { _mm_setcsr((_mm_getcsr() & ~kMask) | kUp); }
  static void to_nearest() { _mm_setcsr(_mm_getcsr() & ~kMask); }
  static void toward_zero() { _mm_setcsr(_mm_getcsr() | kZero); }
  static double to_int(const double& r) { return std::nearbyint(interval_detail::opaque(r)); }
  static double force_rounding(const double& r) { return interval_detail::opaque(r); }
};
// True if the SSE unit of the calling thread rounds toward +infinity.
inline bool sse_rounding_is_upward() { return (_mm_getcsr() & RoundingControl::kMask) == RoundingControl::kUp; }
inline bool sse_rounding_is_nearest() { return (_mm_getcsr() & RoundingControl::kMask) == RoundingControl::kNearest; }
// True if the SSE unit flushes subnormal results or inputs to zero (FTZ / DAZ).
inline bool sse_flushes_subnormals() { return (_mm_getcsr() & 0x8040u) != 0; }
#else
struct RoundingControl : boost::numeric::interval_lib::rounding_control<double> {
  static double force_rounding(const double& r) { return interval_detail::opaque(r); }
};
inline bool sse_rounding_is_upward() { return std::fegetround() == FE_UPWARD; }
inline bool sse_rounding_is_nearest() { return std::fegetround() == FE_TONEAREST; }
inline bool sse_flushes_subnormals() { return false; }
#endif

// Rounding policy replacing boost::numeric::interval_lib::rounded_arith_std<double>:
// every endpoint is one IEEE operation in the right rounding mode, between barriers.
// Use under save_state<> (it changes the mode and does not restore it).
struct OpaqueRoundedArith : RoundingControl {
  using T = double;

  void init() {}

  template <class U>
  T conv_down(U const& v) {
    if constexpr (std::is_same_v<U, double> || std::is_same_v<U, float>) {
      return static_cast<T>(v);  // exact
    } else {
      static_assert(std::is_integral_v<U>, "OpaqueRoundedArith: convert from integers or double");
      if (interval_detail::int_fits_double(v)) return static_cast<T>(v);
      this->downward();
      const T r = interval_detail::opaque(static_cast<T>(interval_detail::opaque_any(v)));
      CERTIMESH_SHADOW_CHECK_CONV(v, false, r);
      return r;
    }
  }
  template <class U>
  T conv_up(U const& v) {
    if constexpr (std::is_same_v<U, double> || std::is_same_v<U, float>) {
      return static_cast<T>(v);
    } else {
      static_assert(std::is_integral_v<U>, "OpaqueRoundedArith: convert from integers or double");
      if (interval_detail::int_fits_double(v)) return static_cast<T>(v);
      this->upward();
      const T r = interval_detail::opaque(static_cast<T>(interval_detail::opaque_any(v)));
      CERTIMESH_SHADOW_CHECK_CONV(v, true, r);
      return r;
    }
  }

#define CERTIMESH_IA_OP2(NAME, OP, DIR, SOP, UP)                                                    \
  T NAME(const T& x, const T& y) {                                                                 \
    this->DIR();                                                                                   \
    const T r = interval_detail::opaque(interval_detail::opaque(x) OP interval_detail::opaque(y)); \
    CERTIMESH_SHADOW_CHECK(SOP, UP, x, y, r);                                                      \
    return r;                                                                                      \
  }
  CERTIMESH_IA_OP2(add_down, +, downward, Add, false)
  CERTIMESH_IA_OP2(sub_down, -, downward, Sub, false)
  CERTIMESH_IA_OP2(mul_down, *, downward, Mul, false)
  CERTIMESH_IA_OP2(div_down, /, downward, Div, false)
  CERTIMESH_IA_OP2(add_up, +, upward, Add, true)
  CERTIMESH_IA_OP2(sub_up, -, upward, Sub, true)
  CERTIMESH_IA_OP2(mul_up, *, upward, Mul, true)
  CERTIMESH_IA_OP2(div_up, /, upward, Div, true)
#undef CERTIMESH_IA_OP2

  T median(const T& x, const T& y) {
    this->to_nearest();
    return interval_detail::opaque((interval_detail::opaque(x) + interval_detail::opaque(y)) / 2);
  }
  T sqrt_down(const T& x) {
    this->downward();
    const T r = interval_detail::opaque(std::sqrt(interval_detail::opaque(x)));
    CERTIMESH_SHADOW_CHECK(Sqrt, false, x, 0.0, r);
    return r;
  }
  T sqrt_up(const T& x) {
    this->upward();
    const T r = interval_detail::opaque(std::sqrt(interval_detail::opaque(x)));
    CERTIMESH_SHADOW_CHECK(Sqrt, true, x, 0.0, r);
    return r;
  }
  // floor/ceil are exact and independent of the rounding mode.
  T int_down(const T& x) { return std::floor(x); }
  T int_up(const T& x) { return std::ceil(x); }
};

// Rounding policy for IntervalFast: ASSUMES the rounding mode is FE_UPWARD (see
// RoundingScope) and never changes it except around sqrt_down and inexact integer
// conversions, where it switches to FE_DOWNWARD and back to FE_UPWARD.
// round_down(e) is computed as -round_up(-e), which is exact IEEE identity.
struct OpaqueRoundedArithUp : RoundingControl {
  using T = double;

  void init() { this->upward(); }  // only used if wrapped in save_state<>

  template <class U>
  T conv_down(U const& v) {
    if constexpr (std::is_same_v<U, double> || std::is_same_v<U, float>) {
      return static_cast<T>(v);
    } else {
      static_assert(std::is_integral_v<U>, "OpaqueRoundedArithUp: convert from integers or double");
      if (interval_detail::int_fits_double(v)) return static_cast<T>(v);
      this->downward();
      const T r = interval_detail::opaque(static_cast<T>(interval_detail::opaque_any(v)));
      this->upward();
      CERTIMESH_SHADOW_CHECK_CONV(v, false, r);
      return r;
    }
  }
  template <class U>
  T conv_up(U const& v) {
    if constexpr (std::is_same_v<U, double> || std::is_same_v<U, float>) {
      return static_cast<T>(v);
    } else {
      static_assert(std::is_integral_v<U>, "OpaqueRoundedArithUp: convert from integers or double");
      if (interval_detail::int_fits_double(v)) return static_cast<T>(v);
      const T r = interval_detail::opaque(static_cast<T>(interval_detail::opaque_any(v)));
      CERTIMESH_SHADOW_CHECK_CONV(v, true, r);
      return r;
    }
  }

#define CERTIMESH_IA_UP(NAME, EXPR, SOP, UP)       \
  T NAME(const T& x, const T& y) {                 \
    using interval_detail::opaque;                 \
    const T r = EXPR;                              \
    CERTIMESH_SHADOW_CHECK(SOP, UP, x, y, r);      \
    return r;                                      \
  }
  CERTIMESH_IA_UP(add_up, opaque(opaque(x) + opaque(y)), Add, true)
  CERTIMESH_IA_UP(sub_up, opaque(opaque(x) - opaque(y)), Sub, true)
  CERTIMESH_IA_UP(mul_up, opaque(opaque(x) * opaque(y)), Mul, true)
  CERTIMESH_IA_UP(div_up, opaque(opaque(x) / opaque(y)), Div, true)
  CERTIMESH_IA_UP(add_down, -opaque(opaque(-x) - opaque(y)), Add, false)
  CERTIMESH_IA_UP(sub_down, -opaque(opaque(y) - opaque(x)), Sub, false)
  CERTIMESH_IA_UP(mul_down, -opaque(opaque(-x) * opaque(y)), Mul, false)
  CERTIMESH_IA_UP(div_down, -opaque(opaque(-x) / opaque(y)), Div, false)
#undef CERTIMESH_IA_UP

  // Any point of [x, y] will do for a median; rounding upward keeps it <= y.
  T median(const T& x, const T& y) {
    return interval_detail::opaque((interval_detail::opaque(x) + interval_detail::opaque(y)) / 2);
  }
  T sqrt_up(const T& x) {
    const T r = interval_detail::opaque(std::sqrt(interval_detail::opaque(x)));
    CERTIMESH_SHADOW_CHECK(Sqrt, true, x, 0.0, r);
    return r;
  }
  T sqrt_down(const T& x) {
    this->downward();
    const T r = interval_detail::opaque(std::sqrt(interval_detail::opaque(x)));
    this->upward();
    CERTIMESH_SHADOW_CHECK(Sqrt, false, x, 0.0, r);
    return r;
  }
  T int_down(const T& x) { return std::floor(x); }
  T int_up(const T& x) { return std::ceil(x); }
};

using IntervalPolicies =
    boost::numeric::interval_lib::policies<boost::numeric::interval_lib::save_state<OpaqueRoundedArith>,
                                           boost::numeric::interval_lib::checking_strict<double>>;
using IntervalFastPolicies =
    boost::numeric::interval_lib::policies<OpaqueRoundedArithUp,
                                           boost::numeric::interval_lib::checking_strict<double>>;

// Safe everywhere; ~30 ns per operation.
using Interval = boost::numeric::interval<double, IntervalPolicies>;
// Only inside a RoundingScope; ~3-5 ns per operation.
using IntervalFast = boost::numeric::interval<double, IntervalFastPolicies>;

// True if the calling thread currently rounds toward +infinity (the IntervalFast
// precondition; on x86-64 this reads the SSE unit's MXCSR, which is what double uses).
inline bool rounding_is_upward() { return sse_rounding_is_upward(); }

// RAII: sets FE_UPWARD for the calling thread, restores the previous mode on exit.
// Not copyable/movable; nest freely (inner scopes restore FE_UPWARD).
class RoundingScope {
 public:
  RoundingScope() : saved_(std::fegetround()) {
    std::fesetround(FE_UPWARD);
    asm volatile("" ::: "memory");
  }
  ~RoundingScope() {
    asm volatile("" ::: "memory");
    std::fesetround(saved_);
  }
  RoundingScope(const RoundingScope&) = delete;
  RoundingScope& operator=(const RoundingScope&) = delete;

 private:
  int saved_;
};

}  // namespace certimesh::verifier
