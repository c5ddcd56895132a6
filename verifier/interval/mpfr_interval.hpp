// MpfrInterval: an interval [lo, hi] with MPFR endpoints, the second arithmetic backend.
//
// GUARANTEES
//  * Every operation computes each endpoint by ONE correctly rounded MPFR operation:
//    the lower endpoint rounded toward -inf (MPFR_RNDD), the upper toward +inf (RNDU),
//    applied to the exact optimal endpoint formula (sign case analysis for * and /).
//    The result contains the exact real result for all reals in the operands.
//    MPFR's exponent range is far wider than double's: no overflow/underflow occurs for
//    any value reachable from double inputs by the operations below.
//  * PRECISION: every value created or computed takes the calling thread's default
//    precision at that moment (set_default_precision; initially 53 bits). Copies keep
//    the source's precision. Operands of any precision may be mixed.
//    Construction from double / int is exact whenever the default precision is >= 53
//    (double), >= 32 (int), >= 64 (long / long long); otherwise it rounds outward.
//  * Domain errors THROW std::domain_error (unlike Boost.Interval, which returns
//    infinite/clamped results):
//      - division by an interval that contains 0 (including an endpoint equal to 0);
//      - sqrt of an interval whose lower endpoint is < 0 (a lower endpoint of -0 or +0
//        is accepted and gives a lower result of +0);
//      - construction from NaN or +-inf, or from lo > hi.
//  * lower() / upper() return doubles rounded outward (RNDD / RNDU), so
//    [lower(), upper()] contains [lo, hi]. lower_mpfr()/upper_mpfr() give the exact
//    endpoints.
//  * Value semantics (copy, move). Thread-safe as long as each value is used by one
//    thread at a time (MPFR is built thread-safe; the default precision is thread_local).
//
// Works unchanged as the number type of geometry/tet_measures.hpp (T(int), T(double),
// + - * /, unary -, ADL sqrt/abs/min).
#pragma once

#include <mpfr.h>

#include <iosfwd>
#include <string>

#include "verifier/interval/mpfr_num.hpp"

namespace certimesh::verifier {

class MpfrInterval {
 public:
  // Thread-local default precision (bits) for all values created from now on in this
  // thread. Throws std::invalid_argument outside [MPFR_PREC_MIN, MPFR_PREC_MAX].
  static void set_default_precision(mpfr_prec_t bits);
  static mpfr_prec_t default_precision();

  // RAII: sets the default precision, restores the previous one on destruction.
  class PrecisionScope {
   public:
    explicit PrecisionScope(mpfr_prec_t bits) : saved_(default_precision()) { set_default_precision(bits); }
    ~PrecisionScope() { set_default_precision(saved_); }
    PrecisionScope(const PrecisionScope&) = delete;
    PrecisionScope& operator=(const PrecisionScope&) = delete;

   private:
    mpfr_prec_t saved_;
  };

  MpfrInterval();  // [0, 0]
  MpfrInterval(int v);
  MpfrInterval(long v);
  MpfrInterval(long long v);
  MpfrInterval(unsigned v);
  MpfrInterval(unsigned long v);
  MpfrInterval(unsigned long long v);
  MpfrInterval(double v);
  MpfrInterval(double lo, double hi);
  // Outward rounding of [lo, hi] to the default precision.
  MpfrInterval(mpfr_srcptr lo, mpfr_srcptr hi);

  MpfrInterval(const MpfrInterval&) = default;
  MpfrInterval(MpfrInterval&&) noexcept = default;
  MpfrInterval& operator=(const MpfrInterval&) = default;
  MpfrInterval& operator=(MpfrInterval&&) noexcept = default;
  ~MpfrInterval() = default;

  double lower() const;  // rounded toward -inf
  double upper() const;  // rounded toward +inf
  mpfr_srcptr lower_mpfr() const { return lo_.get(); }
  mpfr_srcptr upper_mpfr() const { return hi_.get(); }
  mpfr_prec_t precision() const { return lo_.prec(); }

  bool contains(double v) const;        // lo <= v <= hi
  bool contains(mpfr_srcptr v) const;   // lo <= v <= hi
  bool contains_zero() const;           // lo <= 0 <= hi
  bool certainly_positive() const;      // lo > 0
  bool certainly_negative() const;      // hi < 0
  bool is_point() const;                // lo == hi

  MpfrInterval& operator+=(const MpfrInterval& o);
  MpfrInterval& operator-=(const MpfrInterval& o);
  MpfrInterval& operator*=(const MpfrInterval& o);
  MpfrInterval& operator/=(const MpfrInterval& o);

  friend MpfrInterval operator+(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval operator-(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval operator*(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval operator/(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval operator-(const MpfrInterval& a);
  friend MpfrInterval sqrt(const MpfrInterval& a);
  friend MpfrInterval square(const MpfrInterval& a);
  friend MpfrInterval abs(const MpfrInterval& a);
  friend MpfrInterval min(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval max(const MpfrInterval& a, const MpfrInterval& b);
  // Hull and intersection-test helpers.
  friend MpfrInterval hull(const MpfrInterval& a, const MpfrInterval& b);
  friend bool subset(const MpfrInterval& inner, const MpfrInterval& outer);

  // "[lo, hi]" with both endpoints printed outward-rounded to `digits` significant digits.
  std::string to_string(int digits = 17) const;

 private:
  struct Uninit {};
  explicit MpfrInterval(Uninit);  // endpoints at default precision, value 0

  interval_detail::MpfrNum lo_, hi_;
};

std::ostream& operator<<(std::ostream& os, const MpfrInterval& x);

}  // namespace certimesh::verifier
