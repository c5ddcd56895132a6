// bnb::Box<N>: a closed axis-parallel box [lo_0, hi_0] × … × [lo_{N-1}, hi_{N-1}] of
// doubles, the unit every branch-and-bound search in the verifier splits and closes.
//
// Exactness (what a certificate checker may rely on):
//  * Every endpoint is a double, hence an exact dyadic rational m·2^e; a box is a set of
//    reals, never an approximation of one.
//  * bisect(i) splits dimension i at the double m = fl(½·(lo_i + hi_i)), rounded in the
//    caller's rounding mode, and both halves carry that same double: [lo_i, m] and
//    [m, hi_i] cover [lo_i, hi_i] exactly, whatever the rounding. A dimension is only
//    bisected when lo_i < m < hi_i (can_bisect), so both halves are proper.
//  * Roots with dyadic endpoints of moderate size (the angle problems' [0, 1]) are halved
//    exactly: m is the true midpoint, every leaf is [k·2^-d, (k+1)·2^-d] in each dimension.
//    Roots whose ends are rounded enclosures of irrationals (Theorem 14's σ) may get a
//    rounded m at some depth; the tiling stays exact (shared m).
//  * A dimension with lo_i == hi_i is a point (a parameter a problem does not use, or one
//    pinned to a face); it is never bisected.
#pragma once
#include <array>
#include <cstddef>

namespace certimesh::verifier::bnb {

template <int N>
struct Box {
  static_assert(N >= 1 && N <= 8, "bnb::Box: 1 to 8 dimensions");
  static constexpr int dims = N;
  std::array<double, N> lo{}, hi{};

  double width(int i) const { return hi[i] - lo[i]; }
  double midpoint(int i) const { return 0.5 * (lo[i] + hi[i]); }
  bool is_point(int i) const { return lo[i] == hi[i]; }
  bool can_bisect(int i) const {
    const double m = midpoint(i);
    return lo[i] < m && m < hi[i];
  }
  // The lower (upper = false) or upper half in dimension i, split at m.
  Box half(int i, double m, bool upper) const {
    Box b = *this;
    (upper ? b.lo : b.hi)[i] = m;
    return b;
  }
  bool contains(const Box& o) const {
    for (int i = 0; i < N; ++i)
      if (o.lo[i] < lo[i] || o.hi[i] > hi[i]) return false;
    return true;
  }
  bool operator==(const Box& o) const = default;
};

}  // namespace certimesh::verifier::bnb
