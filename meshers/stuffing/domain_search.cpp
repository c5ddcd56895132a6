// Step 1 of isosurface stuffing: find P by continuation over the BCC grid or by a scan.
//
// Both evaluate f in batches: continuation grows P breadth first (a batch is the set of
// new neighbours of the previous batch's nonnegative points), the scan takes the region in
// blocks. A batch is evaluated on evaluation_threads() threads; since f is a function of
// the point and the batches themselves do not depend on timing, P and every value in it —
// hence the mesh — are the same whatever the thread count.
//
// With signs_only (every cut method but linear interpolation reads only signs) a point
// gets f.sign(), continued from a neighbour where the function can prove the continuation
// (CutFunction::sign_along: a closed triangle surface counts the edge's crossings exactly),
// which costs a segment query instead of a winding-number sum: continuation continues from
// the point that queued it, the scan from the previous point of its row.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

// A point queued in the current batch: already "in P" for deduplication.
constexpr uint8_t kPending = 4;
// Batches smaller than this are evaluated on the calling thread.
constexpr size_t kMinParallelBatch = 256;

std::string where(const Vec3d& w) {
  return "(" + std::to_string(w.x) + ", " + std::to_string(w.y) + ", " + std::to_string(w.z) + ")";
}
std::string where(const LatticeState& s, int64_t i) { return where(s.grid.world(i)); }

// A point to evaluate, and the neighbour its sign may be continued from: the point in P
// that queued it (continuation), the previous point of the batch (kFromPrevious: the scan's
// neighbour along x), or none (−1).
struct Queued {
  int64_t point, from;
};
constexpr int64_t kFromPrevious = -2;
// Batches are evaluated in chunks of this many points, on any thread; a kFromPrevious
// point at the start of a chunk is evaluated afresh, so the chunks are independent.
constexpr int64_t kChunk = 128;

// f at point i, or with signs_only its sign: continued from neighbour `from` (whose value
// is v_from) where the function can (CutFunction::sign_along), else evaluated.
double point_value(const LatticeState& s, const CutFunction& fn, int64_t i, int64_t from, double v_from, bool signs_only) {
  const Vec3d p = s.grid.world(i);
  if (!signs_only) return fn.value(p);
  if (from >= 0)
    if (const std::optional<double> v = fn.sign_along(s.grid.world(from), v_from, p)) return *v;
  return fn.sign(p);
}

void store(LatticeState& s, const CutFunction& fn, int64_t i, double v) {
  if (std::isnan(v)) throw InputError("cut function " + fn.describe() + " returned NaN at " + where(s, i));
  s.value[i] = v;
  s.digit[i] = digit_of(v);
}

// Every value depends on its point, its `from` and the chunk boundaries alone (multiples
// of kChunk, or of the function's preferred batch), never on the thread count. A function
// that prefers batches (CutFunction::preferred_batch) gets one values()/signs() call per
// chunk, without continuation; the others are evaluated point by point, continued where
// they can.
void evaluate_batch(LatticeState& s, Evaluator& f, const std::vector<Queued>& batch, bool signs_only) {
  const CutFunction& fn = f.function();
  const int64_t n = int64_t(batch.size());
  std::vector<double> v(batch.size());
  const int64_t preferred = fn.preferred_batch();
  const auto chunk = [&](int64_t b, int64_t e) {
    if (preferred > 0) {
      std::vector<Vec3d> w(size_t(e - b));
      for (int64_t k = b; k < e; ++k) w[size_t(k - b)] = s.grid.world(batch[k].point);
      if (signs_only) fn.signs(w.data(), v.data() + b, w.size());
      else fn.values(w.data(), v.data() + b, w.size());
      return;
    }
    for (int64_t k = b; k < e; ++k) {
      const Queued& q = batch[k];
      if (q.from == kFromPrevious) {
        v[k] = point_value(s, fn, q.point, k > b ? batch[k - 1].point : -1, k > b ? v[k - 1] : 0, signs_only);
      } else {
        v[k] = point_value(s, fn, q.point, q.from, q.from >= 0 ? s.value[q.from] : 0, signs_only);
      }
    }
  };
  const int64_t grain = preferred > 0 ? std::max(kChunk, preferred) : kChunk;
  const int threads = evaluation_threads();
  if (threads <= 1 || batch.size() < kMinParallelBatch) {
    for (int64_t b = 0; b < n; b += grain) chunk(b, std::min(n, b + grain));
  } else {
    parallel_chunks(n, threads, grain, chunk);
    add_batch_evaluations(n);
  }
  f.add_count(n);
  for (int64_t k = 0; k < n; ++k) store(s, fn, batch[k].point, v[k]);
}

// A point with f ≥ 0 needs all 14 neighbours in P. Beyond a user's clip box they are left
// out (the mesh is clipped there); at the border of the function's own bounds box it means
// the bounds are wrong, and the mesh would be silently cut: that is an error.
bool may_expand(const LatticeState& s, int64_t i) {
  const Vec3i p = s.grid.coords(i);
  bool inside = true;
  for (int a = 0; a < 3; ++a) inside &= p[a] - 2 >= s.region_lo[a] && p[a] + 2 <= s.region_hi[a];
  if (inside || s.region_is_clip) return true;
  throw InputError("cut function is nonnegative at " + where(s, i) + ", at the border of the box it declares as its bounds");
}

// Breadth first from the nonnegative points in `frontier`. A new point is queued by the
// first frontier point (in frontier order) that reaches it.
void flood(LatticeState& s, Evaluator& f, std::vector<int64_t> frontier, bool signs_only) {
  std::vector<Queued> batch;
  while (!frontier.empty()) {
    batch.clear();
    for (int64_t i : frontier) {
      if (s.digit[i] == 0 || !may_expand(s, i)) continue;
      for (int d = 0; d < 14; ++d) {
        const int64_t j = s.grid.neighbor(i, d);
        if (s.in_p(j)) continue;
        if (!s.in_region(s.grid.coords(j))) continue;
        s.digit[j] = kPending;
        batch.push_back({j, i});
      }
    }
    evaluate_batch(s, f, batch, signs_only);
    frontier.clear();
    for (const Queued& q : batch)
      if (s.digit[q.point] != 0) frontier.push_back(q.point);
  }
}

}  // namespace

std::string find_domain(LatticeState& s, Evaluator& f, bool scan, bool signs_only) {
  const LatticeGrid& g = s.grid;
  std::string how = "continuation";
  std::vector<int64_t> stack;
  if (!scan) {
    const auto seeds = f.function().seeds();
    if (seeds.empty()) {
      scan = true;
      how = "scan (the cut function gives no seed points)";
    }
    for (const Vec3d& seed : seeds) {
      // The nearest even and odd lattice points, then their neighbours, until one is ≥ 0.
      Vec3i near[2];
      for (int par = 0; par < 2; ++par)
        for (int a = 0; a < 3; ++a) {
          const double u = (seed[a] - g.origin()[a]) / (0.5 * g.h());
          near[par][a] = 2 * int64_t(std::llround((u - par) / 2)) + par;
        }
      bool found = false;
      for (int par = 0; par < 2 && !found; ++par) {
        if (!g.interior(near[par]) || !s.in_region(near[par])) continue;
        const int64_t i = g.index(near[par]);
        std::vector<int64_t> probe{i};
        for (int d = 0; d < 14; ++d) probe.push_back(g.neighbor(i, d));
        for (int64_t j : probe) {
          if (!s.in_p(j)) evaluate_batch(s, f, {{j, -1}}, signs_only);
          if (s.digit[j] != 0) {
            stack.push_back(j);
            found = true;
          }
        }
      }
      if (!found) {
        scan = true;
        how = "scan (a seed point has no nonnegative lattice point near it)";
        break;
      }
    }
    if (!scan) flood(s, f, std::move(stack), signs_only);
  } else {
    how = "scan";
  }
  if (scan) {
    // In blocks, so the index list stays small beside the grid.
    constexpr int64_t kBlock = int64_t(1) << 20;
    std::vector<Queued> batch;
    for (int64_t b = 0; b < g.size(); b += kBlock) {
      batch.clear();
      for (int64_t i = b; i < std::min(g.size(), b + kBlock); ++i) {
        const Vec3i p = g.coords(i);
        // Points on the grid's outer layers are never in the region (kMargin ≥ 1).
        if (s.in_p(i) || !g.contains(p) || !s.in_region(p)) continue;
        const bool after_neighbour = !batch.empty() && batch.back().point == i - 1 && g.coords(i - 1) == Vec3i{p.x - 2, p.y, p.z};
        batch.push_back({i, after_neighbour ? kFromPrevious : -1});
      }
      evaluate_batch(s, f, batch, signs_only);
    }
    for (int64_t i = 0; i < g.size(); ++i)
      if (s.in_p(i) && s.digit[i] != 0) may_expand(s, i);
  }
  return how;
}

}  // namespace certimesh::stuffing
