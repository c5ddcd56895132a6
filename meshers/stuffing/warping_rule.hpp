// The warping rule of isosurface stuffing (thesis §3.1.3, §3.3, §3.6): the one statement of
// it that the meshers' warping step (warping.cpp) and the proof's case models
// (cases/enumerator.cpp, cases/graded_cases.cpp) both ask, so that a change here changes the
// meshes and the enumerated cases together.
//
// Fractions are measured along a grid edge from one endpoint v, in units of the edge's
// length; α is α_long on black edges and α_short on red ones. The rule decides exactly:
//   1. violation    a cut at fraction t from v violates v iff t < α, or t = α and the
//                   midpoint convention gives the cut to v (only on a red edge with
//                   α_short = ½: the thesis gives it to the odd end, on Z³+(½,½,½), §3.6);
//   2. landing      the fractions from v at which a violated v can land along one edge: the
//                   violating cut fractions, (0, α) or (0, α] (closed where 1. takes t = α);
//   3. survival     the fractions at which a cut survives warping unviolated: the central
//                   part [α, 1 − α], each end open where 1. takes it, or nothing (a red edge
//                   with α_short = ½: its only candidate, the midpoint, violates an end);
//   4. choice       a violated point warps to its nearest violating cut; of equal distances
//                   the edge first in the topology's tie-break order wins (the uniform grid:
//                   the lowest bcc::kDirections index);
//   5. ordering     ordered warping's first loop warps a negative point only toward an
//                   unviolated positive neighbour; that neighbour never warps (cuts only
//                   disappear), so an ordered warp never aims at a point that also warps —
//                   the case enumerators' "never toward a 0-labelled vertex". Any order:
//                   it may.
// What the rule does not decide: the order in which points are visited (warping.cpp) and
// which placements a vertex labelled 0 or ± has besides its warps (the enumerators).
//
// WarpingConventions holds the thesis's choices; every other value is a mutation, there so
// that a test can show the mesher and the proof change together (tests/test_warping_rule.cpp).
#pragma once
#include <cstdint>
#include <limits>
#include <optional>

#include "geometry/bcc_lattice.hpp"

namespace certimesh::stuffing {

// Which end of a red edge a cut exactly at its midpoint violates when α_short = ½.
enum class MidpointEnd : uint8_t {
  Odd,      // the end on Z³+(½,½,½) (the thesis, §3.6)
  Even,     // mutation: the end on Z³
  Neither,  // mutation (and the enumerator's midpoint-convention rule switched off)
};
// Which of several equally near violating cuts a point warps to.
enum class TieBreak : uint8_t {
  FirstEdge,  // the first in tie-break order (the thesis implementation's choice)
  LastEdge,   // mutation
};

struct WarpingConventions {
  MidpointEnd midpoint = MidpointEnd::Odd;
  TieBreak ties = TieBreak::FirstEdge;
  // Ordered warping's first loop warps only toward *unviolated* positive neighbours (§3.1.3).
  // false (mutation): toward any positive neighbour, which may itself warp later.
  bool ordered_targets_unviolated = true;
  friend bool operator==(const WarpingConventions&, const WarpingConventions&) = default;
};

// One end of a range of edge fractions, exactly: one + alpha·α (α of the edge's colour).
struct FractionEnd {
  int8_t one = 0, alpha = 0;
  bool closed = true;
  double value(double a) const { return double(one) + double(alpha) * a; }
  friend bool operator==(const FractionEnd&, const FractionEnd&) = default;
};
struct FractionRange {
  FractionEnd lo, hi;
  friend bool operator==(const FractionRange&, const FractionRange&) = default;
};

// The `local-size` warp limit of a surface-graded grid (issue 17; cases::WarpLimit::LocalSize
// models it, the surface-graded mesher applies it): a vertex v whose shortest grid edge has
// squared length shortest2 (doubled lattice units) may warp along a grid edge of squared
// length edge2 only within (p/4)·α of that edge, p the largest in 1..4 with
// p·|e| ≤ 4·b(v), b(v) = (2/√3)·√shortest2 — the black edge of a BCC lattice whose red edge
// is v's shortest: v moves at most α·b(v) whatever the edge. Exact in integers; uniform BCC
// edges (black 4 / red 3 at shortest 3) keep p = 4, their whole α. Returns p.
inline int local_size_quarters(int64_t edge2, int64_t shortest2) {
  int p = 4;
  while (p > 1 && 3 * int64_t(p) * p * edge2 > 64 * shortest2) --p;
  return p;
}

class WarpingRule {
 public:
  // alpha_long, alpha_short ∈ (0, ½] (StuffingOptions validates them); ordered: ordered
  // warping (§3.1.3); conventions: the thesis's unless a test mutates them.
  WarpingRule(double alpha_long, double alpha_short, bool ordered, WarpingConventions conventions = {});

  double alpha(bcc::EdgeColor c) const { return alpha_[int(c)]; }
  bool ordered() const { return ordered_; }
  const WarpingConventions& conventions() const { return conventions_; }

  // 1. Does a cut at fraction t ∈ (0, 1) from endpoint v violate v? odd_end: v is the
  //    edge's end on Z³+(½,½,½) (on a graded grid: the octant centre). In the hot loop.
  bool violates(double t, bcc::EdgeColor c, bool odd_end) const {
    const double a = alpha_[int(c)];
    return t < a || (t == a && takes_alpha_[int(c)][odd_end]);
  }
  // 1 with the local-size limit: a cut at fraction t from v violates v iff t < (p/4)·α, or,
  // at p = 4, exactly as violates() (p: local_size_quarters of v on the edge).
  bool violates_quarters(double t, bcc::EdgeColor c, bool odd_end, int p) const {
    return p == 4 ? violates(t, c, odd_end) : t < alpha_[int(c)] * double(p) / 4.0;
  }
  // Does a cut at exactly α from v violate v (the midpoint convention's end)?
  bool takes_alpha(bcc::EdgeColor c, bool odd_end) const { return takes_alpha_[int(c)][odd_end]; }

  // 2. The fractions from v at which v can land when it warps along an edge of colour c:
  //    (0, α), closed at α where takes_alpha.
  FractionRange landing(bcc::EdgeColor c, bool odd_end) const;

  // 3. The fractions from endpoint v at which a cut on an edge of colour c survives
  //    warping (violates neither end): [α, 1 − α], an end open where it violates the end it
  //    is α from; nullopt when that leaves nothing.
  std::optional<FractionRange> surviving_cuts(bcc::EdgeColor c, bool odd_end) const;
  // Can a cut survive on an edge of colour c at all (on every edge of that colour alike)?
  bool cuts_survive(bcc::EdgeColor c) const { return surviving_cuts(c, false).has_value(); }

  // 4. Scanning a point's edges in tie-break order: does a violating cut at distance
  //    `dist` replace the nearest so far, at `best` (+∞ before any)? dist = +∞: no cut.
  bool replaces(double dist, double best) const {
    return conventions_.ties == TieBreak::FirstEdge ? dist < best : dist <= best && dist < kNone;
  }

  // 5. Ordered warping's first loop: may a negative point warp toward a neighbour that is
  //    positive (`positive`) and violated (`violated()`, asked only when it matters)?
  template <class Violated>
  bool first_loop_target(bool positive, Violated&& violated) const {
    return positive && (!conventions_.ordered_targets_unviolated || !violated());
  }
  //    Can a point warp along an edge whose other endpoint warps too? (No under ordered
  //    warping with the thesis's first loop.)
  bool warps_toward_warping_points() const { return !(ordered_ && conventions_.ordered_targets_unviolated); }

  static constexpr double kNone = std::numeric_limits<double>::infinity();

 private:
  double alpha_[2];           // [black, red]; a blue (graded) edge is never cut
  bool takes_alpha_[2][2];    // [colour][odd end]: a cut at exactly α violates that end
  bool ordered_;
  WarpingConventions conventions_;
};

}  // namespace certimesh::stuffing
