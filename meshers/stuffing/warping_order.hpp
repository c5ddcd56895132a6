// The order in which the meshers visit points to warp them (warping.cpp's lattices and the
// surface-graded grid, surface_graded_stuffer.cpp): the caller's `first` points that are in P
// (a lattice configuration's "order": a replayed witness whose warp aims at a point that
// warps after it), then every other point of P that is not on the surface in the topology's
// own order (for_each_in_order). G: a topology with lookup(p) (−1 when absent) and
// for_each_in_order(fn).
#pragma once
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {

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

}  // namespace certimesh::stuffing
