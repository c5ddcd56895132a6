// Test support for the surface-graded mesher: the committed red-green local-size scheme, and
// that scheme with the shapes of the green-2 closures added (no warps), which lets the grid
// grade around points (tests/test_surface_graded_grid.cpp shows why it is needed); what every
// mesher run must show (sound warps, a conforming mesh), on either grid family; and issue 17's
// mesh bullet on one axis-graded surface, on either family.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cases/scheme.hpp"
#include "cases/surface_patches.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/size_field.hpp"
#include "meshers/stuffing/surface_graded_sizes.hpp"
#include "meshers/stuffing/surface_graded_stuffer.hpp"
#include "verifier/scheme_prover.hpp"

namespace certimesh::test_support {

// A committed scheme of cases/schemes/ by file name, read once per test program.
inline const cases::Scheme& committed_scheme(const std::string& file) {
  static std::map<std::string, cases::Scheme> read;
  auto it = read.find(file);
  if (it == read.end()) it = read.emplace(file, cases::read_scheme(std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/" + file)).first;
  return it->second;
}

inline const cases::Scheme& red_green_scheme() { return committed_scheme("red-green-local-size-uncut.json"); }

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

namespace certimesh::stuffing {

// What every run must show: the uncut part is valid (no inverted tetrahedron, no face of
// three), every warped vertex moved within its local-size limit along a grid edge, and
// every warped uncut tetrahedron's class with stars is a whole class of the scheme.
inline void expect_sound_parts(const SurfaceGradedParts& p, const SurfaceGradedOptions& o) {
  const MeshQuality q = measure_quality(p.mesh);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
  EXPECT_TRUE(p.uncovered_tets.empty()) << p.uncovered_tets.size() << " warped uncut tetrahedra outside the case model";
  const WarpingRule rule = warping_rule(o.stuffing);
  const SurfaceGradedEdges e(p.grid.vertices, p.grid.tets, p.grid_options.origin, p.grid_options.spacing);  // a pinch round's spacing
  int64_t warped = 0;
  for (int64_t v = 0; v < e.size(); ++v) {
    const int32_t u = p.warped_along[size_t(v)];
    if (u < 0) continue;
    ++warped;
    ASSERT_EQ(p.digit[size_t(v)], 1);
    const Vec3i d = e.coords(u) - e.coords(v);
    const int quarters = local_size_quarters(d.x * d.x + d.y * d.y + d.z * d.z, e.shortest2(v));
    ASSERT_EQ(p.warp_quarters[size_t(v)], quarters);
    const bool red = std::abs(d.x) == std::abs(d.y) && std::abs(d.y) == std::abs(d.z);
    const double alpha = rule.alpha(red ? bcc::EdgeColor::Red : bcc::EdgeColor::Black) * quarters / 4.0;
    const Vec3d a = e.world(v), b = e.world(u), m = p.position[size_t(v)];
    const Vec3d ab = b - a, am = m - a;
    const double t = dot(am, ab) / dot(ab, ab);
    ASSERT_GT(t, 0);
    ASSERT_LE(t, alpha + 1e-12);
    ASSERT_NEAR(std::sqrt(dot(am - t * ab, am - t * ab)), 0, 1e-9);  // on the edge
  }
  EXPECT_EQ(warped, p.warped);
}

// A mesh of the domain from the scheme's stencils: nothing refused, valid, and conforming —
// every face of one owner (a boundary face) has no unwarped + vertex (it lies on the cut
// surface, not inside the domain where two stencils would fail to meet).
inline void expect_conforming_mesh(const SurfaceGradedParts& p) {
  EXPECT_TRUE(p.refused_tets.empty()) << refusal(p, "surface-graded");
  EXPECT_EQ(p.open_faces, 0);
  EXPECT_GT(p.stencil_tets, 0);
  const MeshQuality q = measure_quality(p.mesh);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
  EXPECT_EQ(q.boundary_mismatch, 0);
  EXPECT_TRUE(q.boundary_closed_manifold);
  std::set<std::array<double, 3>> inside;
  for (size_t v = 0; v < p.digit.size(); ++v)
    if (p.digit[v] == 2) inside.insert({p.position[v].x, p.position[v].y, p.position[v].z});
  std::map<std::array<int32_t, 3>, int> owners;
  for (const auto& t : p.mesh.tets)
    for (const auto& f : kTetFaces) {
      std::array<int32_t, 3> k{t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]};
      std::sort(k.begin(), k.end());
      ++owners[k];
    }
  int64_t open = 0;
  for (const auto& [k, n] : owners) {
    if (n != 1) continue;
    for (int32_t v : k) {
      const Vec3d& x = p.mesh.vertices[size_t(v)];
      if (inside.count({x.x, x.y, x.z})) ++open;
    }
  }
  EXPECT_EQ(open, 0) << "boundary faces touching an interior (+) vertex: stencils that do not conform";
}

// Every measured angle column of q inside the proven bounds (1e-9° for the measurement's rounding).
inline void expect_inside_bounds(const MeshQuality& q, const std::array<verifier::ColumnResult, verifier::kColumns>& bounds) {
  const double measured[verifier::kColumns] = {q.dihedral_deg.min, q.dihedral_deg.max, q.plane_deg.min,
                                               q.plane_deg.max,    q.exposed_plane_deg.min, q.exposed_plane_deg.max};
  for (int c = 0; c < verifier::kColumns; ++c) {
    ASSERT_TRUE(bounds[size_t(c)].bounded);
    if (c % 2 == 0) EXPECT_GE(measured[c], bounds[size_t(c)].bound - 1e-9) << verifier::column_name(verifier::Column(c));
    else EXPECT_LE(measured[c], bounds[size_t(c)].bound + 1e-9) << verifier::column_name(verifier::Column(c));
  }
}

// One surface of issue 17's mesh bullet: a shape or model, its finest H and a sizing field
// graded along an axis (the schemes' planar transition).
struct AxisGradedRun {
  std::string name;
  CutFunctionPtr f;
  double H;
  std::string field;
};

// Issue 17's mesh bullet on one run, on o's grid family at o's α: sound and conforming parts,
// a closed 2-manifold boundary of one component (no inverted tetrahedron, nothing refused),
// every angle inside `bounds` (the proof the caller ran: what --check-bounds does), boundary
// triangles, grouped by background level, growing at least 4x in mean longest edge from
// level 0 to the coarsest (levels 0..3 at least), and fewer tetrahedra than interior-only
// grading (stuff --graded, row 9) at the same finest H. Returns the parts for the family's own
// checks.
inline SurfaceGradedParts expect_axis_graded_surface_within_bounds(const AxisGradedRun& run, SurfaceGradedOptions o, const cases::Scheme& scheme,
                                                                    const std::array<verifier::ColumnResult, verifier::kColumns>& bounds) {
  o.stuffing.spacing = run.H;
  SurfaceGradedParts p = stuff_surface_graded_parts(*run.f, *parse_size_field(run.field), o, scheme);
  expect_sound_parts(p, o);
  expect_conforming_mesh(p);
  const MeshQuality q = measure_quality(p.mesh);
  EXPECT_EQ(q.boundary_euler_characteristic, 2);
  expect_inside_bounds(q, bounds);
  const SurfaceSizes sizes = surface_sizes(p);
  EXPECT_GE(sizes.levels.size(), 4u);  // levels 0..3 on the surface
  if (sizes.levels.empty()) return p;
  EXPECT_EQ(sizes.levels.front().level, 0);
  EXPECT_GE(sizes.ratio(), 4.0);
  StuffingOptions g;
  g.spacing = run.H;
  const AlphaRow& r9 = alpha_row(9);
  g.alpha_long = r9.alpha_long;
  g.alpha_short = r9.alpha_short;
  g.alpha_row = 9;
  const StuffingResult interior = stuff_graded(*run.f, g);
  EXPECT_LT(p.mesh.tets.size(), interior.mesh.tets.size());
  std::printf("%s: %zu tetrahedra (stuff --graded: %zu), surface %.2fx over levels %d..%d, dihedral %.4f..%.4f\n", run.name.c_str(), p.mesh.tets.size(),
              interior.mesh.tets.size(), sizes.ratio(), sizes.levels.front().level, sizes.levels.back().level, q.dihedral_deg.min, q.dihedral_deg.max);
  return p;
}

}  // namespace certimesh::stuffing
