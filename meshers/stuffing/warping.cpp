// Step 3 of isosurface stuffing: warping violated lattice points onto the zero-surface.
//
// A cut point c on edge e violates endpoint v when |cv| < α·|e| (α by edge colour). With
// α_short = 0.5 (Table 3.1 row 13) a cut exactly at a red edge's midpoint violates the
// endpoint on Z³+(½,½,½) but not the one on Z³ (§3.6). A violated point moves to its
// nearest violating cut point; ties go to the lowest direction index of bcc::kDirections
// (on a SparseLattice: the first edge in its tie-break order, which is the same).
//
// Default order: the caller's `order_first` points, then every point by ascending doubled
// z, then y, then x. Ordered warping (§3.1.3) first warps negative points toward unviolated
// positive neighbours — always the earliest eligible point in that order — then every
// violated positive point. The result depends only on f, H, α and the order.
#include <cmath>
#include <limits>
#include <queue>

#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

template <class G>
struct Warper {
  PointState& s;
  const G& g;
  double alpha[2];  // [black, red]

  // Distance from i to the cut on its edge k if that cut violates i, else +∞.
  double violation(int64_t i, int k) const {
    const int64_t j = g.neighbor_at(i, k);
    if (!s.has_cut(i, j)) return std::numeric_limits<double>::infinity();
    bool owner;
    const int64_t e = g.edge_at(i, k, &owner);
    const double t = s.cuts[s.edge_cut[e]].t;
    const double ti = owner ? t : 1 - t;
    const int red = g.color_at(i, k);  // 0 black, 1 red (a blue edge is never cut)
    const double a = alpha[red];
    const bool violated = ti < a || (red && a == 0.5 && ti == 0.5 && g.odd_end_at(i, k));
    return violated ? ti * g.length_at(i, k) : std::numeric_limits<double>::infinity();
  }
  bool violated(int64_t i) const {
    const int deg = g.degree(i);
    for (int k = 0; k < deg; ++k)
      if (violation(i, k) < std::numeric_limits<double>::infinity()) return true;
    return false;
  }
  // Nearest violating edge, optionally only toward unviolated positive neighbours.
  int nearest(int64_t i, bool toward_unviolated_positive) const {
    int best = -1;
    double best_dist = std::numeric_limits<double>::infinity();
    const int deg = g.degree(i);
    for (int k = 0; k < deg; ++k) {
      const double dist = violation(i, k);
      if (!(dist < best_dist)) continue;
      if (toward_unviolated_positive) {
        const int64_t j = g.neighbor_at(i, k);
        if (s.digit[j] != 2 || violated(j)) continue;
      }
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
std::vector<int64_t> warping_order(const PointState& s, const G& g, const std::vector<Vec3i>& first) {
  std::vector<int64_t> order;
  std::vector<char> listed;
  if (!first.empty()) {
    listed.assign(size_t(g.size()), 0);
    for (const Vec3i& p : first) {
      const int64_t i = g.lookup(p);
      if (i < 0) continue;
      if (!s.in_p(i) || listed[i]) continue;
      listed[i] = 1;
      order.push_back(i);
    }
  }
  g.for_each_in_order([&](int64_t i) {
    if (s.in_p(i) && s.digit[i] != 1 && (listed.empty() || !listed[i])) order.push_back(i);
  });
  return order;
}

template <class G>
WarpStats warp_on(PointState& s, const G& g, double alpha_long, double alpha_short, bool ordered, const std::vector<Vec3i>& order_first) {
  Warper<G> w{s, g, {alpha_long, alpha_short}};
  WarpStats st;
  const std::vector<int64_t> order = warping_order(s, g, order_first);
  if (!ordered) {
    for (int64_t i : order) {
      if (s.digit[i] == 1) continue;
      const int d = w.nearest(i, false);
      if (d < 0) continue;
      (s.digit[i] == 2 ? st.warped_positive : st.warped_negative)++;
      w.warp(i, d);
    }
    return st;
  }
  // Loop 1: negative points violated by a cut on an edge to an unviolated positive point.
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
    if (d < 0) continue;  // re-queued if a positive neighbour becomes unviolated
    w.warp(q, d);
    ++st.warped_negative;
    // q's cuts are gone: a positive neighbour may now be unviolated, which can make its
    // negative neighbours eligible (the cascade of §3.1.3).
    const int qdeg = g.degree(q);
    for (int e = 0; e < qdeg; ++e) {
      const int64_t r = g.neighbor_at(q, e);
      if (s.digit[r] != 2 || w.violated(r)) continue;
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

WarpStats warp_lattice(LatticeState& s, double alpha_long, double alpha_short, bool ordered, const std::vector<Vec3i>& order_first) {
  return warp_on(s, s.grid, alpha_long, alpha_short, ordered, order_first);
}

WarpStats warp_lattice(PointState& s, const SparseLattice& g, double alpha_long, double alpha_short, bool ordered,
                       const std::vector<Vec3i>& order_first) {
  return warp_on(s, g, alpha_long, alpha_short, ordered, order_first);
}

std::vector<uint8_t> violated_points(const PointState& s, const SparseLattice& g, double alpha_long, double alpha_short) {
  const Warper<SparseLattice> w{const_cast<PointState&>(s), g, {alpha_long, alpha_short}};
  std::vector<uint8_t> out(size_t(g.size()), 0);
  for (int64_t i = 0; i < g.size(); ++i) out[size_t(i)] = s.in_p(i) && s.digit[i] != 1 && w.violated(i);
  return out;
}

}  // namespace certimesh::stuffing
