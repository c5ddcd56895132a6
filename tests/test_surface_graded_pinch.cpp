// The surface-graded mesher's pinch repair (surface_graded_stuffer.hpp, `stuff --graded-surface
// --pinch-rounds N`): the pinch rounds' sizing field, the nesting that keeps the grid away
// from the pinches what it was, the CLI's validation, and a thin torus whose boundary pinches
// at its H and ends a closed 2-manifold.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "mesh/mesh_quality.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/size_field.hpp"
#include "meshers/stuffing/surface_graded_grid.hpp"
#include "meshers/stuffing/surface_graded_pinches.hpp"
#include "meshers/stuffing/surface_graded_stuffer.hpp"
#include "support_cli.hpp"
#include "support_surface_graded.hpp"

namespace certimesh::stuffing {
namespace {

using test_support::committed_scheme;

TEST(SurfaceGradedPinch, FieldIsTheBallsSpacingInsideAndAtLeastTheFinestOutside) {
  const auto h = parse_size_field("plane:0,0,1,0:0.01:1");  // h = 0.01 + |z|: below the finest at z = 0
  const auto p = pinch_size_field(*h, 0.1, {{{0, 0, 0}, 0.3, 0.05}, {{0.2, 0, 0}, 0.15, 0.025}});
  EXPECT_EQ(p->at({0, 0, 0}), 0.05);      // in the first ball, whatever h says (0.01)
  EXPECT_EQ(p->at({0.15, 0, 0}), 0.025);  // in both: the finer ball's
  EXPECT_EQ(p->at({0.33, 0, 0}), 0.025);  // in the second only
  EXPECT_EQ(p->at({0, 0, 0.31}), h->at({0, 0, 0.31}));  // outside, h above the finest: h
  EXPECT_EQ(p->at({0.5, 0, 0}), 0.1);     // outside, h below the finest: the finest
  EXPECT_EQ(p->at({0, 0.3, 0}), 0.05);    // on the sphere: inside
  EXPECT_NE(p->describe().find("refined at 2 pinches"), std::string::npos) << p->describe();
}

// The grid at H/2 with the top level one higher and the field max(h, H) is the grid at H with
// every coordinate doubled (the lattices nest, the top cubes are the same): the pinch rounds
// change the grid only in their balls. A fine_at point carried at its level (2p, level 1)
// refines as it did at H (p, level 0). Both families.
TEST(SurfaceGradedPinch, HalfSpacingWithTheFinestFloorIsTheSameGrid) {
  const auto h = parse_size_field("plane:1,0,0,0.3:0.1:0.4");
  for (const GridFamily family : {GridFamily::Kuhn, GridFamily::RedGreen}) {
    SCOPED_TRACE(grid_family_name(family));
    const SchemeShapes shapes(committed_scheme(family == GridFamily::Kuhn ? "surface-graded.json" : "red-green-local-size-cut.json"));
    SurfaceGradedGridOptions o;
    o.family = family;
    o.spacing = 0.1;
    o.top_level = 2;
    o.origin = {0.013, -0.021, 0.007};
    o.lo = {-0.35, -0.3, -0.25};
    o.hi = {0.3, 0.25, 0.4};
    o.fine_at = {{2, 2, 2}};
    const SurfaceGradedGrid g = surface_graded_grid(*h, o, shapes);
    SurfaceGradedGridOptions half = o;
    half.spacing = 0.05;
    half.top_level = 3;
    half.fine_at = {{4, 4, 4}};
    half.fine_at_level = {1};
    const auto floor = pinch_size_field(*h, 0.1, {});
    const SurfaceGradedGrid g2 = surface_graded_grid(*floor, half, shapes);
    const auto tets = [](const SurfaceGradedGrid& x, int64_t scale) {
      std::set<std::array<int64_t, 12>> out;
      for (const auto& t : x.tets) {
        std::array<Vec3i, 4> v;
        for (int k = 0; k < 4; ++k) v[size_t(k)] = scale * x.vertices[size_t(t[size_t(k)])];
        std::sort(v.begin(), v.end(), [](const Vec3i& a, const Vec3i& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
        out.insert({v[0].x, v[0].y, v[0].z, v[1].x, v[1].y, v[1].z, v[2].x, v[2].y, v[2].z, v[3].x, v[3].y, v[3].z});
      }
      return out;
    };
    EXPECT_GT(g.size_refinements, 0);
    EXPECT_EQ(g2.tets.size(), g.tets.size());
    EXPECT_TRUE(tets(g2, 1) == tets(g, 2));
    // Carried to level 0 instead, the point refines below the old finest: the level matters.
    half.fine_at_level = {0};
    EXPECT_GT(surface_graded_grid(*floor, half, shapes).tets.size(), g.tets.size());
  }
}

TEST(SurfaceGradedPinch, BoundaryPinchesAreTheNonManifoldVertices) {
  // Two tetrahedra sharing one vertex: their boundary is two closed sheets meeting at it.
  TetMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  m.tets = {{0, 1, 2, 3}, {0, 4, 6, 5}};
  m.boundary = certimesh::boundary_faces(m);
  EXPECT_EQ(boundary_pinches(m), std::vector<int32_t>{0});
  m.tets.pop_back();
  m.boundary = certimesh::boundary_faces(m);
  EXPECT_TRUE(boundary_pinches(m).empty());
}

TEST(SurfaceGradedPinch, CliValidatesPinchRoundsAndTheSchemesGrid) {
  for (const std::string bad : {"-1", "9"}) {
    const auto r = test_support::run_cli("stuff --shape sphere -H 0.5 --graded-surface --pinch-rounds " + bad);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--pinch-rounds must be in 0..8"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const auto alone = test_support::run_cli("stuff --shape sphere -H 0.5 --pinch-rounds 2");
  EXPECT_EQ(alone.code, 2) << alone.err;
  EXPECT_NE(alone.err.find("need --graded-surface"), std::string::npos) << alone.err;
  const std::string rg = std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/red-green-local-size-cut.json";
  const auto contra = test_support::run_cli("stuff --shape sphere -H 0.5 --graded-surface --grid kuhn --scheme " + rg);
  EXPECT_EQ(contra.code, 2) << contra.err;
  EXPECT_NE(contra.err.find("its grid red-green contradicts --grid kuhn"), std::string::npos) << contra.err;
  EXPECT_EQ(std::count(contra.err.begin(), contra.err.end(), '\n'), 1) << contra.err;
  const auto dflt = test_support::run_cli("stuff --shape sphere -H 0.5 --graded-surface --scheme " + rg);  // --grid's default, kuhn
  EXPECT_EQ(dflt.code, 2) << dflt.err;
}

SurfaceGradedOptions thin_torus_options() {
  SurfaceGradedOptions o;
  o.grid = GridFamily::Kuhn;
  o.top_level = 3;
  o.stuffing.spacing = 0.09;
  o.stuffing.alpha_long = committed_scheme("surface-graded.json").alpha.value().alpha_long;
  o.stuffing.alpha_short = committed_scheme("surface-graded.json").alpha.value().alpha_short;
  o.stuffing.alpha_row.reset();
  return o;
}

// A tube 1.3 H thick: at H its boundary pinches (what main writes); the pinch rounds end it
// a closed 2-manifold, sound and conforming, on a grid finer only where it pinched.
TEST(SurfaceGradedPinchSlow, ThinTorusEndsAClosedManifold) {
  const auto f = make_shape("torus(1,0.06)");
  const auto h = parse_size_field("plane:0,0,1,0:0.09:0.15");
  SurfaceGradedOptions off = thin_torus_options();
  off.pinch_rounds = 0;
  const SurfaceGradedParts before = stuff_surface_graded_parts(*f, *h, off, committed_scheme("surface-graded.json"));
  EXPECT_TRUE(refusal(before, "").empty());
  EXPECT_GT(before.pinches.size(), 0u);
  EXPECT_FALSE(measure_quality(before.mesh).boundary_closed_manifold);
  const SurfaceGradedOptions o = thin_torus_options();
  const SurfaceGradedParts p = stuff_surface_graded_parts(*f, *h, o, committed_scheme("surface-graded.json"));
  EXPECT_GE(p.pinch_rounds, 1);
  ASSERT_EQ(p.pinches_repaired.size(), size_t(p.pinch_rounds));
  EXPECT_EQ(p.pinches_repaired[0], int64_t(before.pinches.size()));
  EXPECT_TRUE(p.pinches.empty());
  EXPECT_EQ(p.grid_options.spacing, std::ldexp(0.09, -p.pinch_rounds));
  expect_sound_parts(p, o);
  expect_conforming_mesh(p);
  // The balls refined the grid.
  EXPECT_GT(p.grid.tets.size(), before.grid.tets.size());
}

}  // namespace
}  // namespace certimesh::stuffing
