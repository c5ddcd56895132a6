// Step 2 of isosurface stuffing: cut points on the grid edges with a + and a − endpoint.
#include <cmath>

#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

// Fraction from a toward b where f crosses zero. Bisection keeps the bracket [lo, hi] with
// f(a + lo(b−a)) of a's sign and f(a + hi(b−a)) of b's, until its width times the edge
// length is at most `tolerance`·H; the cut is the bracket's midpoint, so it lies within
// tolerance·H/2 of a true sign change of f along the edge (of a zero, if f is continuous).
double bisect(Evaluator& f, const Vec3d& a, const Vec3d& b, double fa, double width_limit) {
  double lo = 0, hi = 1;
  const bool a_positive = fa > 0;
  while (hi - lo > width_limit) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // no double between: as tight as it gets
    const double v = f(lerp(a, b, mid));
    if (v == 0) return mid;
    if ((v > 0) == a_positive) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// One implementation for every lattice topology (lattice_grid.hpp): each edge is visited
// once, from its owner, in point-index order, so cut ids follow (owner, edge) order.
template <class G, bool kCache>
void cut_points_on(PointState& s, const G& g, Evaluator& f, bool linear, double tolerance, CutCache* cache) {
  for (int64_t i = 0; i < g.size(); ++i) {
    if (!s.in_p(i) || s.digit[i] == 1) continue;
    const int deg = g.degree(i);
    for (int k = 0; k < deg; ++k) {
      bool owner;
      const int64_t e = g.edge_at(i, k, &owner);
      if (!owner) continue;
      const int64_t j = g.neighbor_at(i, k);
      if (!s.in_p(j) || !s.has_cut(i, j)) continue;
      const Vec3d a = g.world(i), b = g.world(j);
      double t;
      double* known = nullptr;
      if constexpr (kCache) {
        const auto [it, fresh] = cache->t.try_emplace({g.coords(i), g.coords(j)}, 0.0);
        known = fresh ? &it->second : nullptr;
        if (!fresh) t = it->second;
      }
      if (!kCache || known) {
        if (auto exact = f.function().crossing(a, b)) {
          t = *exact;
        } else if (linear) {
          t = s.value[i] / (s.value[i] - s.value[j]);
        } else {
          t = bisect(f, a, b, s.value[i], tolerance * g.h() / g.length_at(i, k));
        }
        if (!(t > 0 && t < 1)) {
          // A crossing exactly at an endpoint would be a zero there, which has no cut.
          t = std::fmin(std::fmax(t, 0x1p-52), 1 - 0x1p-53);
        }
        if (known) *known = t;
      }
      s.edge_cut[e] = int32_t(s.cuts.size());
      s.cuts.push_back({e, t, lerp(a, b, t)});
    }
  }
}

}  // namespace

void compute_cut_points(LatticeState& s, Evaluator& f, bool linear, double tolerance) {
  cut_points_on<LatticeGrid, false>(s, s.grid, f, linear, tolerance, nullptr);
}

void compute_cut_points(PointState& s, const SparseLattice& g, Evaluator& f, bool linear, double tolerance, CutCache* cache) {
  if (cache) cut_points_on<SparseLattice, true>(s, g, f, linear, tolerance, cache);
  else cut_points_on<SparseLattice, false>(s, g, f, linear, tolerance, nullptr);
}

}  // namespace certimesh::stuffing
