// The grading constants of Theorem 13 (§4.4.2) and §4.5.2, computed from their formulas
// with MPFR intervals (128 bits): a vertex's nearest neighbour is at least lfs(v)/C away,
//   §4.4.2: a = 2√3 + √5, b = √3 + √5,                 C = max(1 + a, 1 + 2b/√3)
//   §4.5.2: σ = (2+√6)/4, ρ = √3·σ, α = (1+4ρ/√3)(√3+2ρ) + √5/2,
//           a = α + √5 + 5√3 + 5ρ, b = (a+√5)/2,        C = max(1 + a, 1 + 2b/σ)
// The printed C is rounded UP (a valid divisor for the lower bound lfs/C).
#pragma once
#include <string>

#include "verifier/lattice/decimal.hpp"

namespace certimesh::verifier::lattice {

struct GradingConstant {
  std::string section;
  Decimal a, b, C;        // a, b nearest to 4 places; C rounded up to 3 places
  Decimal C_nearest;      // C to 6 places, nearest
};

GradingConstant grading_constant_4_4();
GradingConstant grading_constant_4_5();

}  // namespace certimesh::verifier::lattice
