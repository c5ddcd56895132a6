// Step 2 of isosurface stuffing: cut points on the grid edges with a + and a − endpoint.
#include <atomic>
#include <cmath>
#include <vector>

#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

// Fraction from a toward b where f crosses zero. Bisection keeps the bracket [lo, hi] with
// f(a + lo(b−a)) of a's sign and f(a + hi(b−a)) of b's, until its width times the edge
// length is at most `tolerance`·H; the cut is the bracket's midpoint, so it lies within
// tolerance·H/2 of a true sign change of f along the edge (of a zero, if f is continuous).
// It reads only signs (f.sign(), cheaper than f's value for a triangle surface).
// Pure (f is a function of the point): safe on any thread; *evaluations counts the calls.
double bisect(const CutFunction& f, const Vec3d& a, const Vec3d& b, double fa, double width_limit, int64_t* evaluations) {
  double lo = 0, hi = 1;
  const bool a_positive = fa > 0;
  while (hi - lo > width_limit) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // no double between: as tight as it gets
    ++*evaluations;
    const double v = Evaluator::checked_sign(f, lerp(a, b, mid));
    if (v == 0) return mid;
    if ((v > 0) == a_positive) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// A cut edge found by the sequential pass; its fraction is computed in parallel.
struct PendingCut {
  int64_t i, j, e;
  double limit;     // bisection width limit
  int32_t slot;     // cache entry to fill, or −1
  double t;
  bool known;       // t came from the cache
};

// One implementation for every lattice topology (lattice_grid.hpp): each edge is visited
// once, from its owner, in point-index order, so cut ids follow (owner, edge) order. The
// fractions are computed on evaluation_threads() threads; each depends on its edge alone,
// so the cuts are the same for every thread count.
template <class G, bool kCache>
void cut_points_on(PointState& s, const G& g, Evaluator& f, bool linear, double tolerance, CutCache* cache) {
  std::vector<PendingCut> pending;
  for (int64_t i = 0; i < g.size(); ++i) {
    if (!s.in_p(i) || s.digit[i] == 1) continue;
    const int deg = g.degree(i);
    for (int k = 0; k < deg; ++k) {
      bool owner;
      const int64_t e = g.edge_at(i, k, &owner);
      if (!owner) continue;
      const int64_t j = g.neighbor_at(i, k);
      if (!s.in_p(j) || !s.has_cut(i, j)) continue;
      PendingCut c{i, j, e, tolerance * g.h() / g.length_at(i, k), -1, 0, false};
      if constexpr (kCache) {
        const auto [id, fresh] = cache->edges.insert(g.coords(i) + g.coords(j));
        if (fresh) {
          c.slot = id;
          cache->t.push_back(0);
        } else {
          c.t = cache->t[size_t(id)];
          c.known = true;
        }
      }
      pending.push_back(c);
    }
  }
  const CutFunction& fn = f.function();
  std::atomic<int64_t> evaluations{0};
  parallel_chunks(int64_t(pending.size()), evaluation_threads(), 256, [&](int64_t begin, int64_t end) {
    int64_t n = 0;
    for (int64_t q = begin; q < end; ++q) {
      PendingCut& c = pending[size_t(q)];
      if (c.known) continue;
      const Vec3d a = g.world(c.i), b = g.world(c.j);
      if (auto exact = fn.crossing(a, b)) c.t = *exact;
      else if (linear) c.t = s.value[c.i] / (s.value[c.i] - s.value[c.j]);
      else c.t = bisect(fn, a, b, s.value[c.i], c.limit, &n);
      // A crossing exactly at an endpoint would be a zero there, which has no cut.
      if (!(c.t > 0 && c.t < 1)) c.t = std::fmin(std::fmax(c.t, 0x1p-52), 1 - 0x1p-53);
    }
    evaluations += n;
  });
  f.add_count(evaluations);
  for (const PendingCut& c : pending) {
    if (c.slot >= 0) cache->t[size_t(c.slot)] = c.t;
    s.edge_cut[c.e] = int32_t(s.cuts.size());
    s.cuts.push_back({c.e, c.t, lerp(g.world(c.i), g.world(c.j), c.t)});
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
