// Shared by the mesher tests: options for a row of Table 3.1, and the checks every stuffed
// mesh must pass.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/tet_mesh.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/stuffing_options.hpp"

namespace certimesh::test_support {

// Row `row`'s α at spacing h, with the row's warping order unless `ordered` says otherwise.
inline stuffing::StuffingOptions row_options(int row, double h, int ordered = -1) {
  stuffing::StuffingOptions o;
  const auto& r = stuffing::alpha_row(row);
  o.spacing = h;
  o.alpha_long = r.alpha_long;
  o.alpha_short = r.alpha_short;
  o.alpha_row = row;
  o.ordered_warping = ordered < 0 ? r.ordered_warping : ordered != 0;
  return o;
}

// v in [lo − slack, hi + slack]; a NaN bound does not bind.
inline bool within(double v, double lo, double hi, double slack = 0) {
  return (std::isnan(lo) || v >= lo - slack) && (std::isnan(hi) || v <= hi + slack);
}

// The mesh's angles inside the bounds. The bounds are rounded outward to 4 decimals, so a
// measured angle may touch them only within double rounding. Dihedral angles are checked
// for a row that bounds them and a mesh without inverted tetrahedra; exposed plane angles
// when `exposed`.
inline void expect_angles_within(const MeshQuality& q, const stuffing::AngleBounds& b, bool exposed) {
  constexpr double slack = 1e-9;
  if (!std::isnan(b.min_dihedral) && q.inverted_tetrahedra == 0) {
    EXPECT_TRUE(within(q.dihedral_deg.min, b.min_dihedral, b.max_dihedral, slack)) << q.dihedral_deg.min;
    EXPECT_TRUE(within(q.dihedral_deg.max, b.min_dihedral, b.max_dihedral, slack)) << q.dihedral_deg.max;
  }
  EXPECT_TRUE(within(q.plane_deg.min, b.min_plane, b.max_plane, slack)) << q.plane_deg.min;
  EXPECT_TRUE(within(q.plane_deg.max, b.min_plane, b.max_plane, slack)) << q.plane_deg.max;
  if (exposed) {
    EXPECT_TRUE(within(q.exposed_plane_deg.min, b.min_exposed_plane, b.max_exposed_plane, slack)) << q.exposed_plane_deg.min;
    EXPECT_TRUE(within(q.exposed_plane_deg.max, b.min_exposed_plane, b.max_exposed_plane, slack)) << q.exposed_plane_deg.max;
  }
}

// Every directed boundary edge (a, b) is matched by as many (b, a): closed and consistently
// oriented, though an edge may be shared by four triangles.
inline bool watertight(const std::vector<std::array<int32_t, 3>>& tris) {
  std::vector<std::pair<int32_t, int32_t>> fwd, rev;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      fwd.push_back({t[k], t[(k + 1) % 3]});
      rev.push_back({t[(k + 1) % 3], t[k]});
    }
  std::sort(fwd.begin(), fwd.end());
  std::sort(rev.begin(), rev.end());
  return !tris.empty() && fwd == rev;
}

// max |f| over the boundary's vertices: how far they are from the zero-surface.
inline double worst_boundary_value(const TetMesh& m, const CutFunction& f) {
  double worst = 0;
  for (const auto& t : m.boundary)
    for (int32_t v : t) worst = std::max(worst, std::fabs(f.value(m.vertices[size_t(v)])));
  return worst;
}

// The faces of a mesh's tetrahedra that have one tetrahedron (the hull), each as its three
// vertices in world coordinates, sorted within the face.
using WorldTriangle = std::array<std::array<double, 3>, 3>;
inline std::multiset<WorldTriangle> hull_faces(const TetMesh& m) {
  std::map<std::array<int32_t, 3>, int> owners;
  for (const auto& t : m.tets)
    for (const auto& f : kTetFaces) {
      std::array<int32_t, 3> k{t[f[0]], t[f[1]], t[f[2]]};
      std::sort(k.begin(), k.end());
      ++owners[k];
    }
  std::multiset<WorldTriangle> out;
  for (const auto& [k, n] : owners) {
    if (n != 1) continue;
    WorldTriangle w;
    for (int i = 0; i < 3; ++i) w[size_t(i)] = {m.vertices[size_t(k[i])].x, m.vertices[size_t(k[i])].y, m.vertices[size_t(k[i])].z};
    std::sort(w.begin(), w.end());
    out.insert(w);
  }
  return out;
}

}  // namespace certimesh::test_support
