// Step 1 of isosurface stuffing: find P by continuation over the BCC grid or by a scan.
#include <cmath>
#include <string>

#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

std::string where(const LatticeState& s, int64_t i) {
  const Vec3d w = s.grid.world(i);
  return "(" + std::to_string(w.x) + ", " + std::to_string(w.y) + ", " + std::to_string(w.z) + ")";
}

void evaluate(LatticeState& s, Evaluator& f, int64_t i) {
  const double v = f(s.grid.world(i));
  s.value[i] = v;
  s.digit[i] = digit_of(v);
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

void flood(LatticeState& s, Evaluator& f, std::vector<int64_t>& stack) {
  while (!stack.empty()) {
    const int64_t i = stack.back();
    stack.pop_back();
    if (s.digit[i] == 0 || !may_expand(s, i)) continue;
    for (int d = 0; d < 14; ++d) {
      const int64_t j = s.grid.neighbor(i, d);
      if (s.in_p(j)) continue;
      if (!s.in_region(s.grid.coords(j))) continue;
      evaluate(s, f, j);
      if (s.digit[j] != 0) stack.push_back(j);
    }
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
    if (!scan) flood(s, f, stack);
  } else {
    how = "scan";
  }
  if (scan) {
    for (int64_t i = 0; i < g.size(); ++i) {
      const Vec3i p = g.coords(i);
      if (s.in_p(i) || !g.contains(p) || !s.in_region(p)) continue;
      // Points on the grid's outer layers are never in the region (kMargin ≥ 1).
      evaluate(s, f, i);
    }
    for (int64_t i = 0; i < g.size(); ++i)
      if (s.in_p(i) && s.digit[i] != 0) may_expand(s, i);
  }
  return how;
}

}  // namespace certimesh::stuffing
