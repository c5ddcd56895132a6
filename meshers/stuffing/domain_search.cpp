// Step 1 of isosurface stuffing: find P by continuation over the BCC grid or by a scan.
//
// Both evaluate f in batches: continuation grows P breadth first (a batch is the set of
// new neighbours of the previous batch's nonnegative points), the scan takes the region in
// blocks. A batch is evaluated on evaluation_threads() threads; since f is a function of
// the point and the batches themselves do not depend on timing, P and every value in it —
// hence the mesh — are the same whatever the thread count.
#include <algorithm>
#include <cmath>
#include <string>

#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

// A point queued in the current batch: already "in P" for deduplication.
constexpr uint8_t kPending = 4;
// Batches smaller than this are evaluated in order through the Evaluator.
constexpr size_t kMinParallelBatch = 256;

std::string where(const Vec3d& w) {
  return "(" + std::to_string(w.x) + ", " + std::to_string(w.y) + ", " + std::to_string(w.z) + ")";
}
std::string where(const LatticeState& s, int64_t i) { return where(s.grid.world(i)); }

void evaluate(LatticeState& s, Evaluator& f, int64_t i) {
  const double v = f(s.grid.world(i));
  s.value[i] = v;
  s.digit[i] = digit_of(v);
}

// The batch through CutFunction::values, in chunks of the function's preferred size (at
// least 128 points), on evaluation_threads() threads when it is large enough.
void evaluate_batch(LatticeState& s, Evaluator& f, const std::vector<int64_t>& batch) {
  const CutFunction& fn = f.function();
  const int64_t n = int64_t(batch.size());
  if (n == 0) return;
  const bool parallel = evaluation_threads() > 1 && batch.size() >= kMinParallelBatch;
  std::vector<Vec3d> w(batch.size());
  std::vector<double> v(batch.size());
  for (int64_t k = 0; k < n; ++k) w[k] = s.grid.world(batch[k]);
  const int64_t grain = std::max<int64_t>(128, fn.preferred_batch());
  parallel_chunks(n, parallel ? evaluation_threads() : 1, grain,
                  [&](int64_t b, int64_t e) { fn.values(w.data() + b, v.data() + b, size_t(e - b)); });
  f.add_count(n);
  if (parallel) add_batch_evaluations(n);
  for (int64_t k = 0; k < n; ++k) {
    if (std::isnan(v[k])) throw InputError("cut function " + fn.describe() + " returned NaN at " + where(w[k]));
    s.value[batch[k]] = v[k];
    s.digit[batch[k]] = digit_of(v[k]);
  }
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

// Breadth first from the nonnegative points in `frontier`.
void flood(LatticeState& s, Evaluator& f, std::vector<int64_t> frontier) {
  std::vector<int64_t> batch;
  while (!frontier.empty()) {
    batch.clear();
    for (int64_t i : frontier) {
      if (s.digit[i] == 0 || !may_expand(s, i)) continue;
      for (int d = 0; d < 14; ++d) {
        const int64_t j = s.grid.neighbor(i, d);
        if (s.in_p(j)) continue;
        if (!s.in_region(s.grid.coords(j))) continue;
        s.digit[j] = kPending;
        batch.push_back(j);
      }
    }
    evaluate_batch(s, f, batch);
    frontier.clear();
    for (int64_t j : batch)
      if (s.digit[j] != 0) frontier.push_back(j);
  }
}

}  // namespace

std::string find_domain(LatticeState& s, Evaluator& f, bool scan) {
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
          if (!s.in_p(j)) evaluate(s, f, j);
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
    if (!scan) flood(s, f, std::move(stack));
  } else {
    how = "scan";
  }
  if (scan) {
    // In blocks, so the index list stays small beside the grid.
    constexpr int64_t kBlock = int64_t(1) << 20;
    std::vector<int64_t> batch;
    for (int64_t b = 0; b < g.size(); b += kBlock) {
      batch.clear();
      for (int64_t i = b; i < std::min(g.size(), b + kBlock); ++i) {
        const Vec3i p = g.coords(i);
        // Points on the grid's outer layers are never in the region (kMargin ≥ 1).
        if (s.in_p(i) || !g.contains(p) || !s.in_region(p)) continue;
        batch.push_back(i);
      }
      evaluate_batch(s, f, batch);
    }
    for (int64_t i = 0; i < g.size(); ++i)
      if (s.in_p(i) && s.digit[i] != 0) may_expand(s, i);
  }
  return how;
}

}  // namespace certimesh::stuffing
