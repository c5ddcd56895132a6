// The surface-graded mesher (meshers/stuffing/surface_graded_stuffer.hpp): its uncut part on
// graded spheres and bunny00, the coverage of its warps by the scheme's case model, the
// local-size warp limit, and the refusal of cut tetrahedra without stencils.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/surface_graded_sizes.hpp"
#include "meshers/stuffing/surface_graded_stuffer.hpp"
#include "support_cli.hpp"
#include "support_models.hpp"
#include "support_sanitized_scale.hpp"
#include "support_surface_graded.hpp"
#include "verifier/scheme_prover.hpp"

namespace certimesh::stuffing {
namespace {

using test_support::red_green_scheme;
using test_support::with_green_two_shapes;

SurfaceGradedOptions options(double H, int top) {
  SurfaceGradedOptions o;
  o.stuffing.spacing = H;
  o.top_level = top;
  return o;
}

TEST(SurfaceGradedStuffer, InteriorGradedSphereUncutPartAndRefusal) {
  // Fine on the unit sphere, coarse inside: every cut tetrahedron is a finest-level red
  // (BCC) one, and every warp is in the scheme's case model.
  const auto f = make_shape("sphere");
  const auto h = parse_size_field("shell:0,0,0,1:0.2:1");
  const SurfaceGradedOptions o = options(0.2, 2);
  const SurfaceGradedParts p = stuff_surface_graded_parts(*f, *h, o, red_green_scheme());
  ASSERT_FALSE(p.cut_tets.empty());
  for (int32_t t : p.cut_tets) {
    ASSERT_EQ(p.grid.level[size_t(t)], 0);
    ASSERT_EQ(p.grid.closure[size_t(t)], "red");
  }
  EXPECT_GT(p.warped, 0);
  expect_sound_parts(p, o);
  try {
    stuff_surface_graded(*f, *h, o, red_green_scheme());
    FAIL() << "a cut tetrahedron without stencils was meshed";
  } catch (const UnstenciledCut& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cut background tetrahedra outside the scheme " + red_green_scheme().name + " (class without stencils (red-BCC-L0."), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
    EXPECT_EQ(m.find("outside the scheme's case model"), std::string::npos) << m;
  }
}

TEST(SurfaceGradedStuffer, SurfaceGradedSphereWarpsOutsideTheCaseModelAreRefused) {
  // Fine at one point of the sphere, coarser along the surface away from it: the surface
  // crosses transitions at several levels. The warped uncut tetrahedra there have stars
  // that the planar-transition scheme does not model; the mesher finds them.
  const auto f = make_shape("sphere");
  const auto h = parse_size_field("point:1,0,0:0.05:0.5");
  const SurfaceGradedOptions o = options(0.1, 3);
  const cases::Scheme s = with_green_two_shapes();
  SurfaceGradedOptions once = o;
  once.refine_rounds = 0;
  const SurfaceGradedParts p = stuff_surface_graded_parts(*f, *h, once, s);
  std::set<int> cut_levels;
  for (int32_t t : p.cut_tets) cut_levels.insert(p.grid.level[size_t(t)]);
  EXPECT_GE(cut_levels.size(), 3u);
  EXPECT_EQ(*cut_levels.begin(), 0);
  EXPECT_FALSE(p.uncovered_tets.empty());
  EXPECT_NE(refusal(p, s.name).find("warped uncut tetrahedra outside the scheme's case model"), std::string::npos);
  EXPECT_EQ(measure_quality(p.mesh).inverted_tetrahedra, 0);
}

TEST(SurfaceGradedStuffer, Bunny00SurfaceGraded) {
  const std::string path = test_support::cgal_model("bunny00.off");
  if (path.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const auto f = load_triangle_surface(path);
  const Box3 b = f->bounds();
  const Vec3d d = b.hi - b.lo;
  const double H = std::sqrt(dot(d, d)) / 30;
  const Vec3d c = b.hi;  // fine at a corner of the box, coarse away from it
  const auto h = parse_size_field("point:" + std::to_string(c.x) + "," + std::to_string(c.y) + "," + std::to_string(c.z) + ":" + std::to_string(H) + ":0.5");
  const SurfaceGradedOptions o = options(H, 2);
  const SurfaceGradedParts p = stuff_surface_graded_parts(*f, *h, o, red_green_scheme());
  EXPECT_FALSE(p.cut_tets.empty());
  expect_sound_parts(p, o);
}

TEST(SurfaceGradedStuffer, CliRefusesCutTetrahedraWithOneLine) {
  const auto r = test_support::run_cli("stuff --shape sphere -H 0.2 --graded-surface --grid red-green --size-field shell:0,0,0,1:0.2:1 --top-level 2 -q --scheme " +
                                       std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/red-green-local-size-uncut.json");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cut background tetrahedra outside the scheme " + red_green_scheme().name + " (class without stencils (red-BCC-L0."), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto bad = test_support::run_cli("stuff --shape sphere --graded-surface --size-field blob:1");
  EXPECT_EQ(bad.code, 2) << bad.err;
  const auto alone = test_support::run_cli("stuff --shape sphere --size-field const:1");
  EXPECT_EQ(alone.code, 2) << alone.err;
}

const cases::Scheme& full_scheme() { return test_support::committed_scheme("red-green-local-size-cut.json"); }

SurfaceGradedOptions row9(double H, int top) {
  SurfaceGradedOptions o = options(H, top);
  const AlphaRow& r = alpha_row(9);
  o.stuffing.alpha_long = r.alpha_long;
  o.stuffing.alpha_short = r.alpha_short;
  o.stuffing.alpha_row = 9;
  return o;
}

TEST(SurfaceGradedStuffer, InteriorGradedSphereMeshedByTheSchemeStencils) {
  const auto f = make_shape("sphere");
  const auto h = parse_size_field("shell:0,0,0,1:0.2:1");
  const SurfaceGradedOptions o = row9(0.2, 2);
  const SurfaceGradedParts p = stuff_surface_graded_parts(*f, *h, o, full_scheme());
  expect_sound_parts(p, o);
  expect_conforming_mesh(p);
  EXPECT_NO_THROW(stuff_surface_graded(*f, *h, o, full_scheme()));
}

TEST(SurfaceGradedStuffer, PlaneGradedSphereTransitionsOutsideTheSchemeAreRefused) {
  // Fine at the plane z = 0, coarser away from it, but steeply (gradient 0.5): the grid's
  // transitions are the scheme's planar one, yet each level's band is so thin that stars
  // at one transition reach the next, which the scheme's patch (one transition) does not
  // model: refused with one line, no mesh (reports/surface-grading.md, session 5).
  const auto f = make_shape("sphere");
  const auto h = parse_size_field("plane:0,0,1,0:0.1:0.5");
  SurfaceGradedOptions o = row9(0.1, 3);
  o.refine_rounds = 0;
  const SurfaceGradedParts p = stuff_surface_graded_parts(*f, *h, o, full_scheme());
  std::set<int> cut_levels;
  for (int32_t t : p.cut_tets) cut_levels.insert(p.grid.level[size_t(t)]);
  EXPECT_GE(cut_levels.size(), 2u);
  EXPECT_FALSE(p.refused_tets.empty());
  const std::string line = refusal(p, full_scheme().name);
  EXPECT_NE(line.find("class with stars not in the scheme"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(measure_quality(p.mesh).inverted_tetrahedra, 0);
  EXPECT_THROW(stuff_surface_graded(*f, *h, o, full_scheme()), UnstenciledCut);
}

// The same field with the retries (the default): the grid is refined to level 0 around
// the tetrahedra whose stars the scheme lacks until none is left, and the mesh comes out —
// conforming and from the scheme's classes alone (here graded only inside: the refinement
// around those stars cascades to the finest level near the surface).
TEST(SurfaceGradedStuffer, RetriesRefineAwayStarsTheSchemeLacks) {
  const auto f = make_shape("sphere");
  const auto h = parse_size_field("plane:0,0,1,0:0.1:0.5");
  const SurfaceGradedOptions o = row9(0.1, 3);
  const SurfaceGradedParts p = stuff_surface_graded_parts(*f, *h, o, full_scheme());
  EXPECT_GE(p.rounds, 1);
  EXPECT_FALSE(p.grid_options.fine_at.empty());
  expect_sound_parts(p, o);
  expect_conforming_mesh(p);
  // Sanitized scale: stuff_surface_graded runs these parts again and throws on their refusal
  // line; the sanitized run checks that line on the parts above instead of a second run.
  if (test_support::kSanitizedScale)
    EXPECT_EQ(refusal(p, full_scheme().name), "");
  else
    EXPECT_NO_THROW(stuff_surface_graded(*f, *h, o, full_scheme()));
}

TEST(SurfaceGradedStuffer, CliMeshesWithinTheBoundsItProves) {
  // End to end: mesh written, valid, and --check-bounds against the scheme's row 9 proof that
  // the command runs; a row the scheme does not prove for this mesher is an input error.
  const std::string out = test_support::temp_path("surface-graded-sphere.vtu");
  std::remove(out.c_str());
  const auto r = test_support::run_cli("stuff --shape sphere -H 0.2 --graded-surface --grid red-green --size-field shell:0,0,0,1:0.2:1 --top-level 2 --check-bounds --threads 1 -o " + out);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("check-bounds: min_dihedral"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("LEAVES THE BOUND"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("boundary closed 2-manifold       yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("surface grading: mean longest triangle edge by background level level 0 "), std::string::npos) << r.out;
  std::ifstream written(out);
  EXPECT_TRUE(written.good());
  const auto row3 = test_support::run_cli("stuff --shape sphere -H 0.2 --graded-surface --grid red-green --size-field const:0.2 --top-level 0 --check-bounds --alpha-row 3 -q");
  EXPECT_EQ(row3.code, 2) << row3.err;
  EXPECT_NE(row3.err.find("is not a single-sided unordered row of scheme red-green-local-size-cut"), std::string::npos) << row3.err;
}

// Issue 17's mesh bullet (expect_axis_graded_surface_within_bounds) on the red-green grid at
// row 9, inside the scheme's row 9 bounds from the proof this test runs; the sizing graded
// along an axis is the scheme's planar transition, so no balance refinement, and the
// transitions are cut (the clamp path runs).
TEST(SurfaceGradedStuffer, AxisGradedSphereAndBunnyGradeTheSurfaceWithinTheProvenBounds) {
  verifier::ProveOptions po;
  po.tolerance_deg = 1e-2;
  const auto proof = verifier::prove_scheme_row(full_scheme(), 9, cases::scheme_row_spec(full_scheme(), 9), po);
  ASSERT_TRUE(proof.variants.at(0).safe);
  const auto& bounds = proof.variants.at(0).combined;
  std::vector<AxisGradedRun> runs;
  runs.push_back({"sphere", make_shape("sphere"), 0.05, "plane:0,0,1,-1:0.05:0.25"});
  const std::string bunny = test_support::cgal_model("bunny00.off");
  if (!bunny.empty()) {
    // H about the bounding-box diagonal / 60. At level 3 (8H) thin parts are near the
    // resolution limit: at H = 0.025 the same field gives a boundary that is not a 2-manifold.
    runs.push_back({"bunny00", load_triangle_surface(bunny), 0.0267, "plane:1,0,0,-0.5:0.0267:0.25"});
  }
  for (const AxisGradedRun& run : runs) {
    SCOPED_TRACE(run.name + " " + run.field);
    const SurfaceGradedParts p = expect_axis_graded_surface_within_bounds(run, row9(run.H, 3), full_scheme(), bounds);
    EXPECT_EQ(p.grid.balance_refinements, 0);
    EXPECT_GT(p.clamped, 0);  // transitions are cut: the clamp path runs
  }
}

}  // namespace
}  // namespace certimesh::stuffing
