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

}  // namespace

void compute_cut_points(LatticeState& s, Evaluator& f, bool linear, double tolerance) {
  const LatticeGrid& g = s.grid;
  const double black_len = g.h(), red_len = g.h() * std::sqrt(3.0) / 2;
  for (int64_t i = 0; i < g.size(); ++i) {
    if (!s.in_p(i) || s.digit[i] == 1) continue;
    for (int slot = 0; slot < bcc::kOwnedDirections; ++slot) {
      const int d = bcc::owned_direction(slot);
      const int64_t j = g.neighbor(i, d);
      if (!s.in_p(j) || !s.has_cut(i, j)) continue;
      const Vec3d a = g.world(i), b = g.world(j);
      double t;
      if (auto exact = f.function().crossing(a, b)) {
        t = *exact;
      } else if (linear) {
        t = s.value[i] / (s.value[i] - s.value[j]);
      } else {
        const double len = d < 6 ? black_len : red_len;
        t = bisect(f, a, b, s.value[i], tolerance * g.h() / len);
      }
      if (!(t > 0 && t < 1)) {
        // A crossing exactly at an endpoint would be a zero there, which has no cut.
        t = std::fmin(std::fmax(t, 0x1p-52), 1 - 0x1p-53);
      }
      const int64_t e = i * bcc::kOwnedDirections + slot;
      s.edge_cut[e] = int32_t(s.cuts.size());
      s.cuts.push_back({e, t, lerp(a, b, t)});
    }
  }
}

}  // namespace certimesh::stuffing
