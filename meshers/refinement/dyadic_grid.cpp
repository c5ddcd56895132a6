#include "meshers/refinement/dyadic_grid.hpp"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>

namespace certimesh::refinement {

bool to_common_grid(const double* x, int n, int max_bits, int64_t* m, int* unit) {
  // From the IEEE 754 fields: |x| = mant · 2^e with mant < 2^53 (subnormals: exponent field 0).
  uint64_t mant[16];
  int e[16];
  if (n > 16) return false;
  int lo = INT_MAX, hi = INT_MIN;  // lowest set bit, and |x| < 2^hi, over the nonzero x
  for (int i = 0; i < n; ++i) {
    const auto b = std::bit_cast<uint64_t>(x[i]);
    const int field = int((b >> 52) & 0x7ff);
    if (field == 0x7ff) return false;  // infinity or NaN
    mant[i] = b & ((uint64_t(1) << 52) - 1);
    if (field != 0) mant[i] |= uint64_t(1) << 52;
    e[i] = (field != 0 ? field : 1) - 1075;
    if (mant[i] == 0) continue;
    lo = std::min(lo, e[i] + std::countr_zero(mant[i]));
    hi = std::max(hi, e[i] + 64 - std::countl_zero(mant[i]));
  }
  if (lo == INT_MAX) {
    for (int i = 0; i < n; ++i) m[i] = 0;
    *unit = 0;
    return true;
  }
  if (hi - lo > max_bits) return false;
  for (int i = 0; i < n; ++i) {
    if (mant[i] == 0) {
      m[i] = 0;
      continue;
    }
    // mant·2^(e−lo): shift right by the (zero) low bits or left, below 2^max_bits either way.
    const int s = e[i] - lo;
    const uint64_t v = s >= 0 ? mant[i] << s : mant[i] >> -s;
    m[i] = std::signbit(x[i]) ? -int64_t(v) : int64_t(v);
  }
  *unit = lo;
  return true;
}

}  // namespace certimesh::refinement
