// Doubles as exact integers on a common dyadic grid: x_i = m_i · 2^unit, m_i ∈ Z.
// Lattice refinement's vertices are lattice points (small multiples of a power of two), so
// the exact predicates on them can run in int64/__int128 arithmetic instead of GMP; a value
// set that has no such grid within the bit budget (an arbitrary input vertex, a rounded
// circumcentre) makes the caller fall back to rationals. Nothing here rounds.
// Internal to meshers/refinement/.
#pragma once
#include <bit>
#include <cstdint>

namespace certimesh::refinement {

using i128 = __int128;

// The coarsest grid 2^unit holding every x[0..n) as an integer m[i], provided every
// |m[i]| < 2^max_bits (max_bits ≤ 62, n ≤ 16). False, leaving m and unit unspecified, when
// some x[i] is not finite or the spread of exponents needs more than max_bits bits. All
// zeros: unit 0.
bool to_common_grid(const double* x, int n, int max_bits, int64_t* m, int* unit);

// The number of bits of |v|: the least b ≥ 0 with |v| < 2^b.
inline int bit_length(i128 v) {
  const unsigned __int128 a = v < 0 ? -(unsigned __int128)v : (unsigned __int128)v;
  const auto h = uint64_t(a >> 64), l = uint64_t(a);
  return h ? 128 - std::countl_zero(h) : 64 - std::countl_zero(l);
}

}  // namespace certimesh::refinement
