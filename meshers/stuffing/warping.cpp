// Step 3 of isosurface stuffing: warping violated lattice points onto the zero-surface.
//
// What violates a point, where it may land, which cut it takes and what ordered warping
// allows are the WarpingRule's (warping_rule.hpp), which the proof's case enumerators ask
// too; this file only visits the points. A violated point moves to its nearest violating
// cut point, ties broken by the rule in the topology's tie-break order (bcc::kDirections
// index on the uniform grid; on a SparseLattice the first edge in its order, the same).
//
// Default order: the caller's `order_first` points, then every point by ascending doubled
// z, then y, then x. Ordered warping (§3.1.3) first warps negative points toward the
// neighbours the rule allows (unviolated positive ones) — always the earliest eligible
// point in that order — then every violated positive point. The result depends only on f,
// H, the rule and the order.
#include <cmath>
#include <limits>
#include <queue>

#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/warping_order.hpp"
#include "meshers/stuffing/warping_rule.hpp"

namespace certimesh::stuffing {
namespace {

template <class G>
struct Warper {
  PointState& s;
  const G& g;
  const WarpingRule rule;

  // Distance from i to the cut on its edge k if that cut violates i, else +∞.
  double violation(int64_t i, int k) const {
    const int64_t j = g.neighbor_at(i, k);
    if (!s.has_cut(i, j)) return WarpingRule::kNone;
    bool owner;
    const int64_t e = g.edge_at(i, k, &owner);
    const double t = s.cuts[s.edge_cut[e]].t;
    const double ti = owner ? t : 1 - t;
    const auto color = bcc::EdgeColor(g.color_at(i, k));  // a blue edge is never cut
    return rule.violates(ti, color, g.odd_end_at(i, k)) ? ti * g.length_at(i, k) : WarpingRule::kNone;
  }
  bool violated(int64_t i) const {
    const int deg = g.degree(i);
    for (int k = 0; k < deg; ++k)
      if (violation(i, k) < WarpingRule::kNone) return true;
    return false;
  }
  // May i warp toward neighbour j in ordered warping's first loop?
  bool first_loop_target(int64_t j) const {
    return rule.first_loop_target(s.digit[j] == 2, [&] { return violated(j); });
  }
  // The violating edge i warps along (−1: none), optionally only toward first-loop targets.
  int nearest(int64_t i, bool first_loop) const {
    int best = -1;
    double best_dist = WarpingRule::kNone;
    const int deg = g.degree(i);
    for (int k = 0; k < deg; ++k) {
      const double dist = violation(i, k);
      if (!rule.replaces(dist, best_dist)) continue;
      if (first_loop && !first_loop_target(g.neighbor_at(i, k))) continue;
      best = k;
      best_dist = dist;
    }
    return best;
  }
  void warp(int64_t i, int k) {
    bool owner;
    const int64_t e = g.edge_at(i, k, &owner);
    s.warped_to[i] = s.edge_cut[e];
    s.digit[i] = 1;
  }
};

template <class G>
WarpStats warp_on(PointState& s, const G& g, const WarpingRule& rule, const std::vector<Vec3i>& order_first) {
  Warper<G> w{s, g, rule};
  WarpStats st;
  const std::vector<int64_t> order = warping_order(s, g, order_first);
  if (!rule.ordered()) {
    for (int64_t i : order) {
      if (s.digit[i] == 1) continue;
      const int d = w.nearest(i, false);
      if (d < 0) continue;
      (s.digit[i] == 2 ? st.warped_positive : st.warped_negative)++;
      w.warp(i, d);
    }
    return st;
  }
  // Loop 1: negative points violated by a cut on an edge to a first-loop target.
  std::vector<int32_t> rank(size_t(g.size()), std::numeric_limits<int32_t>::max());
  for (size_t r = 0; r < order.size(); ++r) rank[order[r]] = int32_t(r);
  using Item = std::pair<int32_t, int64_t>;  // (rank, index): min-heap by rank
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (int64_t i : order)
    if (s.digit[i] == 0 && w.nearest(i, false) >= 0) heap.push({rank[i], i});
  while (!heap.empty()) {
    const int64_t q = heap.top().second;
    heap.pop();
    if (s.digit[q] != 0) continue;
    const int d = w.nearest(q, true);
    if (d < 0) continue;  // re-queued if a neighbour becomes a first-loop target
    w.warp(q, d);
    ++st.warped_negative;
    // q's cuts are gone: a positive neighbour may now be unviolated, a first-loop target,
    // which can make its negative neighbours eligible (the cascade of §3.1.3).
    const int qdeg = g.degree(q);
    for (int e = 0; e < qdeg; ++e) {
      const int64_t r = g.neighbor_at(q, e);
      if (!w.first_loop_target(r)) continue;
      const int rdeg = g.degree(r);
      for (int f = 0; f < rdeg; ++f) {
        const int64_t q2 = g.neighbor_at(r, f);
        if (s.digit[q2] == 0) heap.push({rank[q2], q2});
      }
    }
  }
  // Loop 2: every violated positive point.
  for (int64_t i : order) {
    if (s.digit[i] != 2) continue;
    const int d = w.nearest(i, false);
    if (d < 0) continue;
    ++st.warped_positive;
    w.warp(i, d);
  }
  return st;
}

}  // namespace

WarpStats warp_lattice(LatticeState& s, const WarpingRule& rule, const std::vector<Vec3i>& order_first) {
  return warp_on(s, s.grid, rule, order_first);
}

WarpStats warp_lattice(PointState& s, const SparseLattice& g, const WarpingRule& rule, const std::vector<Vec3i>& order_first) {
  return warp_on(s, g, rule, order_first);
}

std::vector<uint8_t> violated_points(const PointState& s, const SparseLattice& g, const WarpingRule& rule) {
  const Warper<SparseLattice> w{const_cast<PointState&>(s), g, rule};
  std::vector<uint8_t> out(size_t(g.size()), 0);
  for (int64_t i = 0; i < g.size(); ++i) out[size_t(i)] = s.in_p(i) && s.digit[i] != 1 && w.violated(i);
  return out;
}

}  // namespace certimesh::stuffing
