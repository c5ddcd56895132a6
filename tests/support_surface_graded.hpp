// Test support for the surface-graded mesher: the committed red-green local-size scheme, and
// that scheme with the shapes of the green-2 closures added (no warps), which lets the grid
// grade around points (tests/test_surface_graded_grid.cpp shows why it is needed).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "cases/scheme.hpp"
#include "cases/surface_patches.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh::test_support {

inline const cases::Scheme& red_green_scheme() {
  static const cases::Scheme s = cases::read_scheme(std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/red-green-local-size-uncut.json");
  return s;
}

inline cases::Scheme with_green_two_shapes() {
  cases::Scheme s = red_green_scheme();
  s.name = "with-green-2-shapes";
  const std::array<Vec3i, 4> coarse{Vec3i{2, 2, 2}, Vec3i{6, 2, 2}, Vec3i{4, 4, 4}, Vec3i{4, 0, 4}};
  std::string kind;
  for (const auto& split : std::vector<std::vector<std::pair<int, int>>>{{{0, 1}, {2, 3}}, {{0, 1}, {1, 2}}, {{0, 1}, {0, 2}}, {{0, 2}, {1, 2}}})
    for (auto k : cases::green_children(coarse, split, kind)) {
      if (orient6(k[0], k[1], k[2], k[3]) < 0) std::swap(k[2], k[3]);
      cases::WholeClass w;
      w.tag = "green-2-test." + std::to_string(s.whole.size());
      w.kind = kind;
      w.v = k;
      s.whole.push_back(w);
    }
  return s;
}

}  // namespace certimesh::test_support
