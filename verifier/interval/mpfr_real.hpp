// MpfrReal: a round-to-nearest MPFR number with value semantics -- the POINT evaluation
// type for witnesses ("evaluated in MPFR at >= 128 bits") and the independent oracle of
// the interval tests. It is NOT an enclosure: each operation is correctly rounded to
// nearest at the value's precision, so an expression of n operations is accurate to a
// few n ulps of its intermediate magnitudes at that precision (2^-256 by default).
//
// Precision: every value created or computed takes the calling thread's
// MpfrReal::default_precision() (initially 256 bits); copies keep their precision.
// Works as the number type of geometry/tet_measures.hpp.
// sqrt of a negative number and division by zero throw std::domain_error.
#pragma once

#include <mpfr.h>

#include <string>

#include "verifier/interval/mpfr_num.hpp"

namespace certimesh::verifier {

class MpfrReal {
 public:
  static void set_default_precision(mpfr_prec_t bits);
  static mpfr_prec_t default_precision();

  MpfrReal();  // 0
  MpfrReal(int v);
  MpfrReal(long v);
  MpfrReal(long long v);
  MpfrReal(double v);
  explicit MpfrReal(mpfr_srcptr v);  // rounded to nearest at the default precision

  mpfr_srcptr get() const { return v_.get(); }
  mpfr_ptr get_mutable() { return v_.get(); }
  double to_double(mpfr_rnd_t rnd = MPFR_RNDN) const { return mpfr_get_d(v_.get(), rnd); }
  int sign() const { return mpfr_sgn(v_.get()); }
  std::string to_string(int digits = 30) const;

  friend MpfrReal operator+(const MpfrReal& a, const MpfrReal& b);
  friend MpfrReal operator-(const MpfrReal& a, const MpfrReal& b);
  friend MpfrReal operator*(const MpfrReal& a, const MpfrReal& b);
  friend MpfrReal operator/(const MpfrReal& a, const MpfrReal& b);
  friend MpfrReal operator-(const MpfrReal& a);
  friend MpfrReal sqrt(const MpfrReal& a);
  friend MpfrReal abs(const MpfrReal& a);
  friend MpfrReal min(const MpfrReal& a, const MpfrReal& b);
  friend MpfrReal max(const MpfrReal& a, const MpfrReal& b);
  friend bool operator<(const MpfrReal& a, const MpfrReal& b) { return mpfr_less_p(a.get(), b.get()); }

 private:
  interval_detail::MpfrNum v_;
};

}  // namespace certimesh::verifier
