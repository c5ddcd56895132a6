// Step 2 of isosurface stuffing: cut points on the grid edges with a + and a − endpoint.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/surface_graded_edges.hpp"

namespace certimesh::stuffing {
namespace {

// A cut edge found by the sequential pass; its fraction is computed in parallel.
struct PendingCut {
  int64_t i, j, e;
  double limit;     // bisection width limit
  int32_t slot;     // cache entry to fill, or −1
  double t;
  bool known;       // t came from the cache
};

// Fractions from a toward b where f crosses zero, for the pending cuts [begin, end) that
// need bisection (CutFunction::signs: only signs are read, cheaper than f's value for a
// triangle surface). Each bracket [lo, hi] keeps f(a + lo(b−a)) of a's sign and
// f(a + hi(b−a)) of b's, until its width times the edge length is at most `tolerance`·H;
// the cut is the bracket's midpoint, so it lies within tolerance·H/2 of a true sign change
// of f along the edge (of a zero, if f is continuous). Every edge sees the same midpoints
// as if bisected alone, so the cuts do not depend on the batching. Returns the number of
// evaluations.
struct Bracket {
  double lo = 0, hi = 1;
  // Whether to evaluate at the midpoint; else the cut is mid (as tight as asked, or as tight
  // as doubles get).
  bool open(double limit, double mid) const { return hi - lo > limit && mid > lo && mid < hi; }
  // The midpoint's sign v: true when the bracket is done (v == 0: a zero, the cut is mid).
  bool step(const CutFunction& f, const Vec3d& p, double v, bool a_positive, double mid) {
    if (std::isnan(v))
      throw InputError("cut function " + f.describe() + " returned NaN at (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
    if (v == 0) return true;
    if ((v > 0) == a_positive) lo = mid;
    else hi = mid;
    return false;
  }
};

// A function without a batch size: each edge to the end on its own, in registers (the
// lock-step loop below spent most of its time copying brackets).
template <class G>
int64_t bisect_each(const CutFunction& f, const G& g, const PointState& s, PendingCut* cuts, const std::vector<int64_t>& which) {
  int64_t evaluations = 0;
  for (int64_t q : which) {
    PendingCut& c = cuts[q];
    const Vec3d a = g.world(c.i), b = g.world(c.j);
    const bool a_positive = s.value[c.i] > 0;
    Bracket br;
    while (true) {
      const double mid = 0.5 * (br.lo + br.hi);
      if (!br.open(c.limit, mid)) {
        c.t = mid;
        break;
      }
      const Vec3d p = lerp(a, b, mid);
      double v;
      f.signs(&p, &v, 1);
      ++evaluations;
      if (br.step(f, p, v, a_positive, mid)) {
        c.t = mid;
        break;
      }
    }
  }
  return evaluations;
}

// A function with a batch size (a cost per call): all brackets in lock step, so that f is
// called once per step on every bracket still open.
template <class G>
int64_t bisect_all(const CutFunction& f, const G& g, const PointState& s, PendingCut* cuts, const std::vector<int64_t>& which) {
  if (f.preferred_batch() <= 0) return bisect_each(f, g, s, cuts, which);
  struct Open {
    PendingCut* c;
    Vec3d a, b;
    Bracket br;
    bool a_positive;
  };
  std::vector<Open> open;
  open.reserve(which.size());
  for (int64_t q : which) {
    PendingCut& c = cuts[q];
    open.push_back({&c, g.world(c.i), g.world(c.j), {}, s.value[c.i] > 0});
  }
  std::vector<Vec3d> mids;
  std::vector<double> v;
  int64_t evaluations = 0;
  while (!open.empty()) {
    size_t kept = 0;
    for (Open& o : open) {
      const double mid = 0.5 * (o.br.lo + o.br.hi);
      if (o.br.open(o.c->limit, mid)) open[kept++] = o;
      else o.c->t = mid;
    }
    open.resize(kept);
    if (open.empty()) break;
    mids.resize(open.size());
    v.resize(open.size());
    for (size_t k = 0; k < open.size(); ++k) mids[k] = lerp(open[k].a, open[k].b, 0.5 * (open[k].br.lo + open[k].br.hi));
    f.signs(mids.data(), v.data(), mids.size());
    evaluations += int64_t(mids.size());
    kept = 0;
    for (size_t k = 0; k < open.size(); ++k) {
      Open& o = open[k];
      const double mid = 0.5 * (o.br.lo + o.br.hi);
      if (o.br.step(f, mids[k], v[k], o.a_positive, mid)) o.c->t = mid;
      else open[kept++] = o;
    }
    open.resize(kept);
  }
  return evaluations;
}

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
      pending.push_back({i, j, e, tolerance * g.h() / g.length_at(i, k), -1, 0, false});
    }
  }
  if constexpr (kCache) {
    // The cached fractions, in the order the cuts were found; each table slot starts loading
    // a few cuts ahead (one wait on memory per cut otherwise: the cuts are scattered over
    // the table).
    constexpr size_t kAhead = 8;
    const auto key = [&g](const PendingCut& c) { return g.coords(c.i) + g.coords(c.j); };
    for (size_t q = 0; q < pending.size(); ++q) {
      if (q + kAhead < pending.size()) cache->edges.prefetch(key(pending[q + kAhead]));
      PendingCut& c = pending[q];
      const auto [id, fresh] = cache->edges.insert(key(c));
      if (fresh) {
        c.slot = id;
        cache->t.push_back(0);
      } else {
        c.t = cache->t[size_t(id)];
        c.known = true;
      }
    }
  }
  const CutFunction& fn = f.function();
  std::atomic<int64_t> evaluations{0};
  const int64_t grain = std::max<int64_t>(256, fn.preferred_batch());
  parallel_chunks(int64_t(pending.size()), evaluation_threads(), grain, [&](int64_t begin, int64_t end) {
    std::vector<int64_t> bisect;
    for (int64_t q = begin; q < end; ++q) {
      PendingCut& c = pending[size_t(q)];
      if (c.known) continue;
      if (auto exact = fn.crossing(g.world(c.i), g.world(c.j))) c.t = *exact;
      else if (linear) c.t = s.value[c.i] / (s.value[c.i] - s.value[c.j]);
      else bisect.push_back(q);
    }
    const int64_t n = bisect_all(fn, g, s, pending.data(), bisect);
    for (int64_t q = begin; q < end; ++q) {
      PendingCut& c = pending[size_t(q)];
      // A crossing exactly at an endpoint would be a zero there, which has no cut.
      if (!c.known && !(c.t > 0 && c.t < 1)) c.t = std::fmin(std::fmax(c.t, 0x1p-52), 1 - 0x1p-53);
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

void compute_cut_points(PointState& s, const SurfaceGradedEdges& g, Evaluator& f, bool linear, double tolerance) {
  cut_points_on<SurfaceGradedEdges, false>(s, g, f, linear, tolerance, nullptr);
}

}  // namespace certimesh::stuffing
