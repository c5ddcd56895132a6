// Two per-box rules of the α search (search.hpp), apart so that they can be tested alone.
#pragma once
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "verifier/alpha/alpha_box.hpp"
#include "verifier/alpha/setting.hpp"

namespace certimesh::verifier::alpha {

// The α a box is screened at: its centre, except that with --safe a box reaching across
// the safe boundary α_long = 1/4 (its low end ≤ 1/4 < its centre) is screened on that line
// (every α_long > 1/4 is unsafe, and the safe optimum of the objectives that improve toward
// it sits at 1/4 itself: search.hpp). Any α of the box would do for soundness (a screen
// only supplies witnesses and a proven incumbent); the line keeps the incumbent from
// waiting for boxes of width → 0 there.
inline std::array<double, 2> screen_point(const AlphaBox& box, const Setting& s) {
  auto c = box.centre();
  if (s.safe && box.lo[0] <= 0.25 && 0.25 < c[0]) c[0] = 0.25;
  return c;
}

// May a box be split by its witnesses alone, whatever its children? Only once a feasible α
// is known (incumbent finite) and the box's bound U (parent_u) is finite. The search asks
// this before it classifies the children (their safety is the costly part).
inline bool witness_split_possible_at(double parent_u, double incumbent) {
  return incumbent > -std::numeric_limits<double>::infinity() && std::isfinite(parent_u);
}

// Is a box worth splitting by its witnesses alone, without a screen? Only when it may be
// (witness_split_possible_at), and only when every kept child's excess U − incumbent is at
// most 3/4 of the parent's: where U is loose because the box is wide (the mean-value form's
// slack, proportional to the width), splitting tightens it; where no witness yet limits
// near the box, only a screen helps.
inline bool worth_a_witness_split(double parent_u, double incumbent, const std::vector<double>& kept_child_u) {
  if (!witness_split_possible_at(parent_u, incumbent)) return false;
  const double excess = parent_u - incumbent;
  for (double u : kept_child_u)
    if (u - incumbent > 0.75 * excess) return false;
  return true;
}

}  // namespace certimesh::verifier::alpha
