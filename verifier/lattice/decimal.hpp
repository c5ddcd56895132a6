// Certified decimal values of exact lattice quantities, for tables a person reads.
//
// An angle given by its exact cosine (ExactCos) or a length given by its exact square
// (Ratio) is enclosed at 256 bits with MPFR's directed roundings (sqrt and atan2u in
// degrees, RNDD for the lower end and RNDU for the upper), then rounded to `decimals`
// places in the requested direction:
//   Nearest: the correctly rounded decimal of the exact value; if the enclosure straddles
//            a rounding boundary (not seen for any lattice value) it throws rather than guess.
//   Down:    a decimal <= the exact value (for lower bounds).
//   Up:      a decimal >= the exact value (for upper bounds).
// libm is never used.
#pragma once
#include <cstdint>
#include <string>

#include "verifier/lattice/exact_tet.hpp"

namespace certimesh::verifier::lattice {

enum class DecimalRounding { Nearest, Down, Up };

struct Decimal {
  int64_t scaled = 0;  // value · 10^decimals, an integer
  int decimals = 4;
  std::string str() const;  // "35.2644"
  double value() const;     // the double nearest to str() (for JSON)
};

Decimal angle_deg_decimal(const ExactCos& c, int decimals, DecimalRounding mode = DecimalRounding::Nearest);
Decimal sqrt_decimal(const Ratio& square, int decimals, DecimalRounding mode = DecimalRounding::Nearest);
// A real given by an MPFR enclosure [lo, hi] (any precision).
Decimal enclosure_decimal(const void* lo_mpfr, const void* hi_mpfr, int decimals, DecimalRounding mode);

// "√5/2", "3/4", "√(5/3)": the square root of an exact rational, written exactly.
std::string sqrt_ratio_symbolic(const Ratio& square);
std::string ratio_str(const Ratio& r);

}  // namespace certimesh::verifier::lattice
