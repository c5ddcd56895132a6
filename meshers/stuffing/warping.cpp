// Step 3 of isosurface stuffing: warping violated lattice points onto the zero-surface.
//
// A cut point c on edge e violates endpoint v when |cv| < α·|e| (α by edge colour). With
// α_short = 0.5 (Table 3.1 row 13) a cut exactly at a red edge's midpoint violates the
// endpoint on Z³+(½,½,½) but not the one on Z³ (§3.6). A violated point moves to its
// nearest violating cut point; ties go to the lowest direction index of bcc::kDirections.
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

struct Warper {
  LatticeState& s;
  double alpha[2];  // [black, red]
  double len[2];

  // Distance from i to the cut on its edge in direction d if that cut violates i, else +∞.
  double violation(int64_t i, int d) const {
    const int64_t j = s.grid.neighbor(i, d);
    if (!s.has_cut(i, j)) return std::numeric_limits<double>::infinity();
    bool owner;
    const int64_t e = s.grid.edge(i, d, &owner);
    const double t = s.cuts[s.edge_cut[e]].t;
    const double ti = owner ? t : 1 - t;
    const int red = d >= 6 ? 1 : 0;
    const double a = alpha[red];
    const bool violated = ti < a || (red && a == 0.5 && ti == 0.5 && s.grid.parity(i) == 1);
    return violated ? ti * len[red] : std::numeric_limits<double>::infinity();
  }
  bool violated(int64_t i) const {
    for (int d = 0; d < 14; ++d)
      if (violation(i, d) < std::numeric_limits<double>::infinity()) return true;
    return false;
  }
  // Nearest violating direction, optionally only toward unviolated positive neighbours.
  int nearest(int64_t i, bool toward_unviolated_positive) const {
    int best = -1;
    double best_dist = std::numeric_limits<double>::infinity();
    for (int d = 0; d < 14; ++d) {
      const double dist = violation(i, d);
      if (!(dist < best_dist)) continue;
      if (toward_unviolated_positive) {
        const int64_t j = s.grid.neighbor(i, d);
        if (s.digit[j] != 2 || violated(j)) continue;
      }
      best = d;
      best_dist = dist;
    }
    return best;
  }
  void warp(int64_t i, int d) {
    bool owner;
    const int64_t e = s.grid.edge(i, d, &owner);
    s.warped_to[i] = s.edge_cut[e];
    s.digit[i] = 1;
  }
};

std::vector<int64_t> warping_order(const LatticeState& s, const std::vector<Vec3i>& first) {
  const LatticeGrid& g = s.grid;
  std::vector<int64_t> order;
  std::vector<char> listed;
  if (!first.empty()) {
    listed.assign(size_t(g.size()), 0);
    for (const Vec3i& p : first) {
      if (!g.contains(p)) continue;
      const int64_t i = g.index(p);
      if (!s.in_p(i) || listed[i]) continue;
      listed[i] = 1;
      order.push_back(i);
    }
  }
  const Vec3i n = g.dims();
  const int64_t per = g.size() / 2;
  for (int64_t kz = 0; kz < 2 * n.z; ++kz) {
    const int64_t par = kz & 1, z = kz >> 1;
    for (int64_t y = 0; y < n.y; ++y)
      for (int64_t x = 0; x < n.x; ++x) {
        const int64_t i = par * per + (z * n.y + y) * n.x + x;
        if (s.in_p(i) && s.digit[i] != 1 && (listed.empty() || !listed[i])) order.push_back(i);
      }
  }
  return order;
}

}  // namespace

WarpStats warp_lattice(LatticeState& s, double alpha_long, double alpha_short, bool ordered, const std::vector<Vec3i>& order_first) {
  Warper w{s, {alpha_long, alpha_short}, {s.grid.h(), s.grid.h() * std::sqrt(3.0) / 2}};
  WarpStats st;
  const std::vector<int64_t> order = warping_order(s, order_first);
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
  std::vector<int32_t> rank(size_t(s.grid.size()), std::numeric_limits<int32_t>::max());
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
    for (int e = 0; e < 14; ++e) {
      const int64_t r = s.grid.neighbor(q, e);
      if (s.digit[r] != 2 || w.violated(r)) continue;
      for (int f = 0; f < 14; ++f) {
        const int64_t q2 = s.grid.neighbor(r, f);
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

}  // namespace certimesh::stuffing
