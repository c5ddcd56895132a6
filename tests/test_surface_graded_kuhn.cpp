// The surface-graded mesher on its Kuhn grid (meshers/stuffing/kuhn_grid.hpp, `stuff
// --graded-surface --grid kuhn`): the grid is conforming, of the scheme's shapes, and
// self-similar below its top (every transition the start-3 one of the committed
// surface-graded.json, derived as kuhn-bisection-g3-s3); issue 17's mesh bullet on it at the best safe Kuhn α.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cases/surface_patches.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/kuhn_grid.hpp"
#include "meshers/stuffing/surface_graded_sizes.hpp"
#include "meshers/stuffing/surface_graded_stuffer.hpp"
#include "support_cli.hpp"
#include "support_models.hpp"
#include "support_surface_graded.hpp"
#include "verifier/scheme_prover.hpp"

namespace certimesh::stuffing {
namespace {

const cases::Scheme& kuhn_scheme() { return test_support::committed_scheme("surface-graded.json"); }

SurfaceGradedGridOptions box_options(int top) {
  SurfaceGradedGridOptions o;
  o.family = GridFamily::Kuhn;
  o.spacing = 1;
  o.top_level = top;
  o.lo = {0, 0, 0};
  o.hi = {8, 8, 8};
  return o;
}

// The box of the grid's vertices (doubled coordinates).
std::pair<Vec3i, Vec3i> vertex_box(const SurfaceGradedGrid& g) {
  Vec3i lo = g.vertices.at(0), hi = lo;
  for (const auto& v : g.vertices)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
  return {lo, hi};
}

// Conforming (every face of one tetrahedron lies on the cover's outer boundary: no hanging
// vertex inside), volumes adding up to the cover's, only the Sommerville classes.
void expect_conforming_grid(const SurfaceGradedGrid& g) {
  const auto [lo, hi] = vertex_box(g);
  std::map<std::array<int32_t, 3>, int> owners;
  int64_t volume6_sum = 0;
  for (size_t t = 0; t < g.tets.size(); ++t) {
    const auto& T = g.tets[t];
    const Vec3i &a = g.vertices[size_t(T[0])], &b = g.vertices[size_t(T[1])], &c = g.vertices[size_t(T[2])], &d = g.vertices[size_t(T[3])];
    const int64_t v6 = orient6(a, b, c, d);
    ASSERT_GT(v6, 0);
    volume6_sum += v6;
    const std::string k = cases::sommerville_class({a, b, c, d});
    ASSERT_EQ(k, g.closure[t]);
    for (const auto& f : kTetFaces) {
      std::array<int32_t, 3> key{T[size_t(f[0])], T[size_t(f[1])], T[size_t(f[2])]};
      std::sort(key.begin(), key.end());
      ++owners[key];
    }
  }
  const Vec3i span = hi - lo;
  EXPECT_EQ(volume6_sum, 6 * span.x * span.y * span.z);
  for (const auto& [key, n] : owners) {
    ASSERT_LE(n, 2);
    if (n == 2) continue;
    bool outer = false;  // all three vertices on one face of the cover's box
    for (int a = 0; a < 3 && !outer; ++a)
      for (const int64_t side : {lo[a], hi[a]}) {
        bool on = true;
        for (int32_t v : key) on = on && g.vertices[size_t(v)][a] == side;
        outer = outer || on;
      }
    ASSERT_TRUE(outer) << "a face of one tetrahedron inside the grid: a hanging vertex the closure missed";
  }
}

TEST(SurfaceGradedKuhnGrid, TopLevelIsTheSelfSimilarGridThreeBisectionsBelowKuhn) {
  // Constant h: no refinement; the top level is the Kuhn grid bisected three times, whose
  // interior vertices have 10 or 26 edges (the Kuhn grid itself: 14), as three more
  // bisections reproduce at half the size (cases/surface_patches.hpp, start 3).
  const auto coarse = parse_size_field("const:100");
  const SurfaceGradedGrid g = kuhn_grid(*coarse, box_options(1), SchemeShapes(kuhn_scheme()));
  expect_conforming_grid(g);
  EXPECT_EQ(g.size_refinements, 0);
  EXPECT_EQ(g.balance_refinements, 0);
  const SurfaceGradedEdges e(g.vertices, g.tets, {0, 0, 0}, 1);
  const auto [lo, hi] = vertex_box(g);
  std::set<int> degrees;
  for (int64_t v = 0; v < e.size(); ++v) {
    const Vec3i& p = e.coords(v);
    bool interior = true;
    for (int a = 0; a < 3; ++a) interior = interior && p[a] > lo[a] + 8 && p[a] < hi[a] - 8;
    if (interior) degrees.insert(e.degree(v));
  }
  EXPECT_EQ(degrees, (std::set<int>{10, 26}));
  for (size_t t = 0; t < g.tets.size(); ++t) ASSERT_EQ(g.level[t], 1);
}

TEST(SurfaceGradedKuhnGrid, PlaneFieldRefinesWholeCubesOnOneSideConforming) {
  // h = 1 + |z|/4: a K tetrahedron of level k refines where h < 2^k at its four vertices, so
  // level 0 is refined in the level-1 cubes within |z| < 4 (doubled z in [-4, 4]: the cube
  // [4, 8] has h = 2 on its top) and level 2 starts at the level-2 cube whose top has h = 4 (doubled z
  // 16): whole cubes on one side of a cube face. C and B closures only on the coarse side of
  // each transition.
  const auto h = parse_size_field("plane:0,0,1,0:1:0.25");
  const SurfaceGradedGrid g = kuhn_grid(*h, box_options(2), SchemeShapes(kuhn_scheme()));
  expect_conforming_grid(g);
  EXPECT_GT(g.size_refinements, 0);
  EXPECT_GT(g.balance_refinements, 0);
  std::map<int, std::set<std::string>> kinds;
  std::map<int, std::pair<int64_t, int64_t>> z_range;  // per level: the doubled z its tetrahedra span
  for (size_t t = 0; t < g.tets.size(); ++t) {
    kinds[g.level[t]].insert(g.closure[t]);
    auto [it, fresh] = z_range.emplace(int(g.level[t]), std::pair<int64_t, int64_t>{INT64_MAX, INT64_MIN});
    for (int32_t v : g.tets[t]) {
      const int64_t z = g.vertices[size_t(v)].z;
      it->second.first = std::min(it->second.first, z);
      it->second.second = std::max(it->second.second, z);
    }
  }
  EXPECT_EQ(kinds[0], (std::set<std::string>{"K"}));  // nothing finer to close against
  EXPECT_EQ(kinds[1], (std::set<std::string>{"K", "C", "B"}));
  EXPECT_EQ(kinds[2], (std::set<std::string>{"K", "C", "B"}));
  // Refined by size: the level-1 cubes in [-4, 4]; the closure of the next layer ([4, 8] and
  // [-8, -4]) completes level-0 K tetrahedra in its half next to them, up to the cube centre.
  EXPECT_EQ(z_range.at(0), (std::pair<int64_t, int64_t>{-6, 6}));
  EXPECT_EQ(z_range.at(2).first, 16);
}

TEST(SurfaceGradedKuhnGrid, FineAtRefinesClosureTetrahedraToLevelZero) {
  // The stuffer's retry (SurfaceGradedGridOptions::fine_at) at a vertex of a level-1 C or B
  // closure tetrahedron: every tetrahedron at it ends a level-0 K tetrahedron, through the K
  // tetrahedron the closure one was bisected from (a retry refining only K tetrahedra left
  // it: issue 17, reports/surface-grading.md session 8c), and the grid stays conforming.
  const auto h = parse_size_field("plane:0,0,1,0:1:0.25");
  SurfaceGradedGridOptions o = box_options(2);
  const SchemeShapes shapes(kuhn_scheme());
  const SurfaceGradedGrid g = kuhn_grid(*h, o, shapes);
  Vec3i at{};
  bool found = false;
  for (size_t t = 0; t < g.tets.size() && !found; ++t)
    if (g.level[t] == 1 && g.closure[t] != "K") {
      for (int32_t v : g.tets[t]) {  // a vertex away from the cover's boundary
        const Vec3i& p = g.vertices[size_t(v)];
        if (std::abs(p.x) <= 8 && std::abs(p.y) <= 8 && std::abs(p.z) <= 16) at = p, found = true;
      }
    }
  ASSERT_TRUE(found);
  o.fine_at = {at};
  const SurfaceGradedGrid r = kuhn_grid(*h, o, shapes);
  expect_conforming_grid(r);
  EXPECT_GT(r.size_refinements, g.size_refinements);
  int at_vertex = 0;
  for (size_t t = 0; t < r.tets.size(); ++t)
    for (int32_t v : r.tets[t])
      if (r.vertices[size_t(v)] == at) {
        ++at_vertex;
        EXPECT_EQ(int(r.level[t]), 0);
        EXPECT_EQ(r.closure[t], "K");
      }
  EXPECT_GT(at_vertex, 0);
}

TEST(SurfaceGradedKuhnGrid, CliRejectsAnUnknownGridWithOneLine) {
  const auto bad = test_support::run_cli("stuff --shape sphere -H 0.2 --graded-surface --grid hex --size-field const:0.2 --top-level 0 -q");
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--grid must be red-green or kuhn"), std::string::npos) << bad.err;
  const auto alone = test_support::run_cli("stuff --shape sphere --grid kuhn -q");
  EXPECT_EQ(alone.code, 2) << alone.err;
  EXPECT_NE(alone.err.find("need --graded-surface"), std::string::npos) << alone.err;
}

// Without --grid, stuff --graded-surface meshes the Kuhn grid with the best scheme found
// (surface-graded.json); without --alpha-*, at its scheme's "alpha" (the best scheme's: the
// searched Kuhn α), and at row 9 with a scheme that has none; all of it is in --json.
TEST(SurfaceGradedKuhnGrid, CliMeshesAtTheSchemesAlphaByDefault) {
  const std::string stats = test_support::temp_path("kuhn-default-alpha.json");
  const auto stats_of = [&](const std::string& args) {
    const auto r = test_support::run_cli("stuff --shape sphere -H 0.2 --graded-surface --size-field const:0.2 --top-level 0 --threads 1 -q --json " + stats + args);
    EXPECT_EQ(r.code, 0) << r.err;
    std::ifstream in(stats);
    return nlohmann::json::parse(in);
  };
  const auto kuhn = stats_of("");
  EXPECT_EQ(kuhn["grid"], "kuhn");
  EXPECT_EQ(kuhn["scheme"], kuhn_scheme().name);
  EXPECT_EQ(kuhn["alpha_long"], kuhn_scheme().alpha.value().alpha_long);
  EXPECT_EQ(kuhn["alpha_short"], kuhn_scheme().alpha.value().alpha_short);
  EXPECT_TRUE(kuhn["alpha_row"].is_null());
  const auto red_green = stats_of(" --grid red-green");
  EXPECT_EQ(red_green["grid"], "red-green");
  EXPECT_EQ(red_green["scheme"], "red-green-local-size-cut");
  EXPECT_EQ(red_green["alpha_row"], 9);
  EXPECT_EQ(red_green["alpha_long"], alpha_row(9).alpha_long);
  EXPECT_EQ(stats_of(" --grid kuhn")["scheme"], kuhn_scheme().name);
  EXPECT_EQ(stats_of(" --alpha-row 7")["alpha_row"], 7);
  std::filesystem::remove(stats);
}

// The Kuhn grid at top level 3 and the scheme's α, the searched (0.33, 0.41): the scheme's
// data, what stuff meshes at.
SurfaceGradedOptions kuhn_options() {
  SurfaceGradedOptions o;
  o.grid = GridFamily::Kuhn;
  o.top_level = 3;
  o.stuffing.alpha_long = kuhn_scheme().alpha.value().alpha_long;
  o.stuffing.alpha_short = kuhn_scheme().alpha.value().alpha_short;
  o.stuffing.alpha_row.reset();
  return o;
}

// The scheme's bounds at o's α, proven here (what --check-bounds does, at 1e-2°).
std::array<verifier::ColumnResult, verifier::kColumns> proven_kuhn_bounds(const SurfaceGradedOptions& o) {
  verifier::ProveOptions po;
  po.tolerance_deg = 1e-2;
  const auto proof = verifier::prove_scheme_row(kuhn_scheme(), 0, cases::scheme_alpha_spec(kuhn_scheme(), o.stuffing.alpha_long, o.stuffing.alpha_short), po);
  EXPECT_TRUE(proof.variants.at(0).safe);
  return proof.variants.at(0).combined;
}

// Issue 17's mesh bullet (expect_axis_graded_surface_within_bounds) on the Kuhn grid at the
// scheme's α, the searched (0.33, 0.41) (reports/surface-grading.md, session 7b), where the
// proof this test runs must reach the goal, at least 5° and at most 170°; every
// tetrahedron matched, no retry.
TEST(SurfaceGradedKuhn, AxisGradedSphereAndBunnyGradeTheSurfaceWithinTheProvenBounds) {
  SurfaceGradedOptions o = kuhn_options();
  o.refine_rounds = 0;
  const auto bounds = proven_kuhn_bounds(o);
  ASSERT_TRUE(bounds[0].bounded && bounds[1].bounded);
  EXPECT_GE(bounds[0].bound, 5.0) << bounds[0].case_id;
  EXPECT_LE(bounds[1].bound, 170.0) << bounds[1].case_id;
  std::vector<AxisGradedRun> runs;
  runs.push_back({"sphere", make_shape("sphere"), 0.035, "plane:0,0,1,-1:0.035:0.15"});
  const std::string bunny = test_support::cgal_model("bunny00.off");
  // Fine at x = -0.5, coarse toward +x: fine at x = +0.5 instead (level 3 at the other end)
  // leaves two non-manifold boundary vertices at H 0.02 — a resolution limit of level-3 cubes
  // (8H), not of the scheme; at H 0.0267 level 3 is not reached (reports/surface-grading.md, 7a).
  if (!bunny.empty()) runs.push_back({"bunny00", load_triangle_surface(bunny), 0.02, "plane:1,0,0,0.5:0.02:0.2"});
  for (const AxisGradedRun& run : runs) {
    SCOPED_TRACE(run.name + " " + run.field);
    const SurfaceGradedParts p = expect_axis_graded_surface_within_bounds(run, o, kuhn_scheme(), bounds);
    EXPECT_TRUE(p.unmatched_tets.empty());
  }
}

// A sizing graded around a point (not along an axis): the transitions near the surface are
// outside the scheme, and the retries refine the refused tetrahedra's vertices to level 0 —
// closure tetrahedra at them too (kuhn_grid.hpp; refining only K ones left 192 refused at
// 3 rounds, issue 17, reports/surface-grading.md session 8c). The mesh: sound, a closed
// 2-manifold of one component, every angle inside the bounds proven here.
TEST(SurfaceGradedKuhn, PointGradedSphereRetriesMeshWithinTheProvenBounds) {
  SurfaceGradedOptions o = kuhn_options();
  o.stuffing.spacing = 0.15;
  const auto bounds = proven_kuhn_bounds(o);
  const SurfaceGradedParts p = stuff_surface_graded_parts(*make_shape("sphere"), *parse_size_field("point:1,0,0:0.15:0.5"), o, kuhn_scheme());
  EXPECT_GT(p.rounds, 0);
  expect_sound_parts(p, o);
  expect_conforming_mesh(p);
  const MeshQuality q = measure_quality(p.mesh);
  EXPECT_EQ(q.boundary_euler_characteristic, 2);
  expect_inside_bounds(q, bounds);
}

}  // namespace
}  // namespace certimesh::stuffing
