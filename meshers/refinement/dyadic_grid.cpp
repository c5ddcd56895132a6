#include "meshers/refinement/dyadic_grid.hpp"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>

namespace certimesh::refinement {

bool to_common_grid(const double* x, int n, int max_bits, int64_t* m, int* unit) {
  int lo = INT_MAX, hi = INT_MIN;  // lowest set bit, and |x| < 2^hi, over the nonzero x
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) return false;
    if (x[i] == 0) continue;
    int e = 0;
    const double f = std::frexp(std::fabs(x[i]), &e);  // |x| = f·2^e, f ∈ [1/2, 1)
    const auto mant = uint64_t(std::ldexp(f, 53));     // exact: f has at most 53 bits
    lo = std::min(lo, e - 53 + std::countr_zero(mant));
    hi = std::max(hi, e);
  }
  if (lo == INT_MAX) {
    for (int i = 0; i < n; ++i) m[i] = 0;
    *unit = 0;
    return true;
  }
  if (hi - lo > max_bits) return false;
  for (int i = 0; i < n; ++i) m[i] = int64_t(std::ldexp(x[i], -lo));  // an integer below 2^62: exact
  *unit = lo;
  return true;
}

int bit_length(i128 v) {
  const unsigned __int128 a = v < 0 ? -(unsigned __int128)v : (unsigned __int128)v;
  const auto h = uint64_t(a >> 64), l = uint64_t(a);
  return h ? 128 - std::countl_zero(h) : 64 - std::countl_zero(l);
}

}  // namespace certimesh::refinement
