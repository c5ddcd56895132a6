// Graded-interior stuffing (thesis §3.5): valid meshes within the (graded) Table 3.2 bounds
// for sphere, torus and gyroid, boundary identical to the uniform mesher's, far fewer
// elements at fine resolutions, statistics and bad input.
#include <gtest/gtest.h>

#include "support_stuffing.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <functional>
#include <map>
#include <set>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/graded_background.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "support_cli.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

using test_support::row_options;

using test_support::expect_angles_within;
using test_support::watertight;
using test_support::worst_boundary_value;
using test_support::hull_faces;

// The boundary as a set of oriented triangles in world coordinates (rotated to start at
// the smallest vertex).
using WorldTri = std::array<std::array<double, 3>, 3>;
std::multiset<WorldTri> world_boundary(const TetMesh& m) {
  std::multiset<WorldTri> out;
  for (const auto& t : m.boundary) {
    WorldTri a;
    for (int k = 0; k < 3; ++k) a[size_t(k)] = {m.vertices[t[k]].x, m.vertices[t[k]].y, m.vertices[t[k]].z};
    const size_t i = size_t(std::min_element(a.begin(), a.end()) - a.begin());
    out.insert({a[i], a[(i + 1) % 3], a[(i + 2) % 3]});
  }
  return out;
}

struct Cell {
  int row;
  bool ordered;
};

class GradedMatrix : public ::testing::TestWithParam<Cell> {};

TEST_P(GradedMatrix, ValidWithinTheGradedBoundsAndTheSameBoundaryAsUniform) {
  const Cell c = GetParam();
  const AngleBounds& b = graded_guaranteed_bounds(c.row);  // the proven graded table, diagonal octants
  struct ShapeAt {
    const char* shape;
    double spacing;
  };
  const ShapeAt shapes[] = {{"sphere", 0.21}, {"sphere", 0.13}, {"sphere", 0.083}, {"torus", 0.15},
                            {"torus", 0.1},   {"torus", 0.067}, {"gyroid", 0.11},  {"gyroid", 0.077}};
  for (const auto& s : shapes) {
    SCOPED_TRACE(std::string(s.shape) + " H=" + std::to_string(s.spacing));
    const auto f = make_shape(s.shape);
    const StuffingOptions o = row_options(c.row, s.spacing, c.ordered);
    const auto r = stuff_graded(*f, o);
    const MeshQuality q = measure_quality(r.mesh);
    ASSERT_GT(q.tetrahedra, 100);
    ASSERT_TRUE(r.stats.graded.has_value());
    const GradedStats& g = *r.stats.graded;
    int64_t per_kind = 0;
    for (int64_t n : g.output_tets) per_kind += n;
    EXPECT_EQ(per_kind + r.stats.quadruple_zero_kept, q.tetrahedra);
    EXPECT_GT(g.output_tets[size_t(BackgroundKind::HalfPyramid)], 0);
    expect_angles_within(q, b, true);
    if (alpha_row(c.row).safe) {
      EXPECT_EQ(q.inverted_tetrahedra, 0);
    }
    EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
    EXPECT_EQ(r.stats.nonconforming_faces, 0);
    EXPECT_EQ(q.boundary_mismatch, 0);
    if (std::string(s.shape) != "gyroid") {
      EXPECT_TRUE(q.boundary_closed_manifold);
    }
    EXPECT_TRUE(watertight(r.mesh.boundary));
    const double slope = std::string(s.shape) == "gyroid" ? 2.0 : 1.0;
    EXPECT_LE(worst_boundary_value(r.mesh, *f), slope * o.bisection_tolerance * o.spacing + 1e-15);
    if (std::string(s.shape) == "sphere") {
      EXPECT_EQ(q.boundary_euler_characteristic, 2);
    }
    if (std::string(s.shape) == "torus") {
      EXPECT_EQ(q.boundary_euler_characteristic, 0);
    }
    // Same origin, leaf width and warping order: the boundary triangulation is the uniform
    // mesher's, triangle for triangle.
    const auto u = stuff_uniform(*f, o);
    EXPECT_TRUE(world_boundary(r.mesh) == world_boundary(u.mesh)) << "graded " << r.mesh.boundary.size() << " vs uniform " << u.mesh.boundary.size();
    EXPECT_EQ(r.stats.warped_positive, u.stats.warped_positive);
    EXPECT_EQ(r.stats.warped_negative, u.stats.warped_negative);
    EXPECT_NEAR(q.volume, measure_quality(u.mesh).volume, 1e-9 * q.volume);
    EXPECT_LE(q.tetrahedra, int64_t(u.mesh.tets.size()));
  }
}

INSTANTIATE_TEST_SUITE_P(Rows, GradedMatrix,
                         ::testing::Values(Cell{1, false}, Cell{2, false}, Cell{3, false}, Cell{3, true}, Cell{5, true}, Cell{9, false},
                                           Cell{10, true}, Cell{11, false}, Cell{12, false}, Cell{13, true}),
                         [](const ::testing::TestParamInfo<Cell>& i) {
                           return "row" + std::to_string(i.param.row) + (i.param.ordered ? "_ordered" : "_anyorder");
                         });

}  // namespace

TEST(GradedStuffer, ElementCountRatioGrowsWithResolution) {
  const auto f = make_shape("sphere");
  double previous = 0, previous_vertices = 0;
  for (int n : {20, 40, 80}) {
    const StuffingOptions o = row_options(2, 2.0 / n, false);
    const auto g = stuff_graded(*f, o);
    const auto u = stuff_uniform(*f, o);
    const double ratio = double(u.mesh.tets.size()) / double(g.mesh.tets.size());
    SCOPED_TRACE("N = " + std::to_string(n) + ": uniform " + std::to_string(u.mesh.tets.size()) + ", graded " + std::to_string(g.mesh.tets.size()));
    EXPECT_GT(ratio, previous);
    previous = ratio;
    if (n == 80) {
      EXPECT_GE(ratio, 3.0);
    }
    // Sparse: the background grows with the surface (×4 per halving of H, plus the octree's
    // depth), not with the volume (×8), and at N = 80 it is far below the bounding box's
    // 2·81³ lattice points.
    const double vertices = double(g.stats.graded->background_vertices);
    if (previous_vertices > 0) {
      EXPECT_LT(vertices / previous_vertices, 5.0);
    }
    previous_vertices = vertices;
    if (n == 80) {
      EXPECT_LT(vertices, 0.2 * 2.0 * std::pow(n + 1.0, 3));
    }
  }
}

TEST(GradedStuffer, ExtraOctantsCanBeSwitchedOffAndAreCounted) {
  const auto f = make_shape("gyroid");
  StuffingOptions o = row_options(3, 0.08, false);
  const auto on = stuff_graded(*f, o);
  o.graded_extra_octants = ExtraOctants::None;
  const auto off = stuff_graded(*f, o);
  EXPECT_GT(on.stats.graded->extra_octants, 0);
  EXPECT_EQ(off.stats.graded->extra_octants, 0);
  EXPECT_GE(on.stats.graded->leaves, off.stats.graded->leaves + on.stats.graded->extra_octants);
  // Both are valid meshes with the uniform boundary.
  for (const auto* r : {&on, &off}) {
    const auto q = measure_quality(r->mesh);
    EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
    EXPECT_EQ(q.boundary_mismatch, 0);
    EXPECT_EQ(q.inverted_tetrahedra, 0);
  }
  EXPECT_TRUE(world_boundary(on.mesh) == world_boundary(off.mesh));
}

TEST(GradedStuffer, StatsAreConsistentAndOutputIsDeterministic) {
  const auto f = make_shape("torus");
  const StuffingOptions o = row_options(5, 0.08, true);
  const auto a = stuff_graded(*f, o), b = stuff_graded(*f, o);
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  EXPECT_EQ(a.mesh.boundary, b.mesh.boundary);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (size_t i = 0; i < a.mesh.vertices.size(); ++i) EXPECT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
  const GradedStats& g = *a.stats.graded;
  EXPECT_GE(g.octree_depth, 3);
  EXPECT_GE(g.leaves, g.crossing_cubes + g.continuation_added + g.extra_octants);
  for (int k = 0; k < 4; ++k) EXPECT_GT(g.background_tets[size_t(k)], 0) << kind_name(BackgroundKind(k));
  for (int k = 0; k < 4; ++k) EXPECT_LE(g.output_tets[size_t(k)], k == 0 ? 3 * g.background_tets[0] : g.background_tets[size_t(k)]);
  EXPECT_EQ(a.stats.domain_search, "continuation");
  // Scan finds the same mesh.
  StuffingOptions os = o;
  os.search = DomainSearch::Scan;
  const auto s = stuff_graded(*f, os);
  EXPECT_EQ(s.mesh.tets.size(), a.mesh.tets.size());
  EXPECT_TRUE(world_boundary(s.mesh) == world_boundary(a.mesh));
}

namespace {

// A cut function given by a lambda, with the unit box as bounds and the origin as seed.
class Custom final : public CutFunction {
 public:
  explicit Custom(std::function<double(const Vec3d&)> f, std::vector<Vec3d> seeds = {{0, 0, 0}}) : f_(std::move(f)), seeds_(std::move(seeds)) {}
  double value(const Vec3d& p) const override { return f_(p); }
  Box3 bounds() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
  std::vector<Vec3d> seeds() const override { return seeds_; }
  std::string describe() const override { return "custom"; }

 private:
  std::function<double(const Vec3d&)> f_;
  std::vector<Vec3d> seeds_;
};

}  // namespace

TEST(GradedStuffer, BadInputIsAClearInputError) {
  const auto sphere = make_shape("sphere");
  const auto expect_error = [&](const CutFunction& f, StuffingOptions o, const char* what) {
    try {
      stuff_graded(f, o);
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  StuffingOptions o;
  o.box = std::make_pair(Vec3d{-2, -2, -2}, Vec3d{2, 2, 2});
  expect_error(*sphere, o, "--double-sided");
  o = StuffingOptions{};
  o.spacing = 0;
  expect_error(*sphere, o, "spacing");
  o = StuffingOptions{};
  o.spacing = 0.01;
  o.memory_limit_bytes = 1e5;
  expect_error(*sphere, o, "MB");
  const auto radius = [](const Vec3d& p) { return std::sqrt(dot(p, p)); };
  expect_error(Custom([&](const Vec3d& p) { return p.x > 0.3 ? std::nan("") : 0.9 - radius(p); }), StuffingOptions{}, "NaN");
  expect_error(Custom([&](const Vec3d& p) { return 2 - radius(p); }), StuffingOptions{}, "bounds");  // f >= 0 beyond its bounds
  expect_error(Custom([](const Vec3d&) { return -1.0; }, {}), StuffingOptions{}, "no zero-surface");
  // A bubble around the origin (a corner of the roots, deep in the coarse interior) that the
  // continuation from the seed (0.5, 0, 0) never reaches: the surface crosses coarse
  // background tetrahedra, which is an error, not a silently wrong mesh.
  const Custom bubble([&](const Vec3d& p) { return std::min(0.9 - radius(p), radius(p) - 0.25); }, {{0.5, 0, 0}});
  o = StuffingOptions{};
  o.spacing = 0.05;
  expect_error(bubble, o, "do not resolve");
  o.search = DomainSearch::Scan;  // the scan finds the bubble's cubes: a valid mesh with a cavity
  const auto q = measure_quality(stuff_graded(bubble, o).mesh);
  EXPECT_TRUE(q.boundary_closed_manifold);
  EXPECT_EQ(q.boundary_euler_characteristic, 4);  // two spheres
  EXPECT_EQ(q.inverted_tetrahedra, 0);
}

TEST(GradedStuffer, CliGradedWritesPerKindCounts) {
  using test_support::run_cli;
  const std::string json = test_support::temp_path("graded.json");
  const auto r = run_cli("stuff --graded --shape sphere --spacing 0.1 --alpha-row 2 --check-bounds -q --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  std::filesystem::remove(json);
  EXPECT_EQ(j["graded"]["extra_octants_rule"], "diagonal");
  EXPECT_GE(j["graded"]["octree_depth"].get<int>(), 3);
  EXPECT_GT(j["graded"]["background_tetrahedra"]["half-pyramid"].get<int64_t>(), 0);
  int64_t sum = 0;
  for (const auto& [k, v] : j["graded"]["output_tetrahedra"].items()) sum += v.get<int64_t>();
  EXPECT_EQ(sum, j["tetrahedra"].get<int64_t>());
  EXPECT_EQ(j["table_3_2_published"]["mesh_within"], true);
  const auto bad = run_cli("stuff --graded --box -2,-2,-2,2,2,2 --shape sphere --spacing 0.2");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--double-sided"), std::string::npos) << bad.err;
  const auto off = run_cli("stuff --graded --extra-octants none --shape gyroid --spacing 0.08 -q --json -");
  ASSERT_EQ(off.code, 0) << off.err;
  EXPECT_EQ(nlohmann::json::parse(off.out)["graded"]["extra_octants"], 0);
  const auto thesis = run_cli("stuff --graded --extra-octants thesis --shape gyroid --spacing 0.08 -q --json -");
  ASSERT_EQ(thesis.code, 0) << thesis.err;
  EXPECT_LE(nlohmann::json::parse(thesis.out)["graded"]["extra_octants"].get<int64_t>(), nlohmann::json::parse(run_cli("stuff --graded --shape gyroid --spacing 0.08 -q --json -").out)["graded"]["extra_octants"].get<int64_t>())
      << "the diagonal rule adds at least the thesis's leaves";
  EXPECT_EQ(run_cli("stuff --graded --extra-octants thesis --check-bounds --shape sphere --spacing 0.2").code, 2);
  EXPECT_EQ(run_cli("stuff --graded --extra-octants sometimes --shape sphere --spacing 0.2").code, 2);
}

TEST(GradedStuffer, MaxLevelTradesCountForSmallerInteriorTetrahedra) {
  // The sphere at N = 40: roots at level 5. Capping the octants at level 2 (width 4H) keeps
  // the boundary and the proven bounds, and makes every tetrahedron at most that size.
  const auto f = make_shape("sphere");
  StuffingOptions o = row_options(2, 0.05, false);
  const auto free = stuff_graded(*f, o);
  ASSERT_GE(free.stats.graded->octree_depth, 4);
  o.graded_max_level = 2;
  const auto capped = stuff_graded(*f, o);
  const auto uniform = stuff_uniform(*f, o);
  EXPECT_GT(capped.mesh.tets.size(), free.mesh.tets.size());
  EXPECT_LT(capped.mesh.tets.size(), uniform.mesh.tets.size());
  EXPECT_GT(capped.stats.graded->max_level_added, 0);
  EXPECT_TRUE(world_boundary(capped.mesh) == world_boundary(uniform.mesh));
  const MeshQuality q = measure_quality(capped.mesh);
  expect_angles_within(q, graded_guaranteed_bounds(2), true);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
  EXPECT_NEAR(q.volume, measure_quality(free.mesh).volume, 1e-9 * q.volume);
  double longest = 0;
  for (const auto& t : capped.mesh.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const Vec3d d = capped.mesh.vertices[size_t(t[j])] - capped.mesh.vertices[size_t(t[i])];
        longest = std::max(longest, std::sqrt(dot(d, d)));
      }
  // A half-pyramid's blue diagonal, √2 times its octant's width, is the longest background
  // edge; warping moves an end by less than H/2.
  EXPECT_LE(longest, std::sqrt(2.0) * 4 * o.spacing + o.spacing) << "a tetrahedron wider than a level-2 octant";
  EXPECT_GT(longest, std::sqrt(2.0) * 2 * o.spacing) << "no level-2 octant left";
  o.graded_max_level = 0;
  EXPECT_THROW(stuff_graded(*f, o), InputError);
  using test_support::run_cli;
  EXPECT_EQ(run_cli("stuff --graded --max-level 2 --shape sphere --spacing 0.1 --alpha-row 2 --check-bounds -q").code, 0);
  EXPECT_EQ(run_cli("stuff --max-level 2 --shape sphere --spacing 0.1").code, 2);
  EXPECT_EQ(run_cli("stuff --graded --max-level 0 --shape sphere --spacing 0.1").code, 2);
}

TEST(GradedStuffer, GradingRateTradesCountMonotonicallyAndKeepsTheBounds) {
  // The sphere at N = 40: more layers per size, more tetrahedra (never fewer; from 2 layers
  // on the whole interior is at most level 2 wide and only octants outside the sphere, which
  // make no tetrahedra, are added), the same boundary as the uniform mesh, the proven
  // bounds, no inverted tetrahedron.
  const auto f = make_shape("sphere");
  StuffingOptions o = row_options(2, 0.05, false);
  const auto uniform = stuff_uniform(*f, o);
  size_t previous = stuff_graded(*f, o).mesh.tets.size();
  int64_t octants = 0;
  for (int N : {1, 2, 3}) {
    SCOPED_TRACE("grading rate " + std::to_string(N));
    o.graded_grading_rate = N;
    const auto g = stuff_graded(*f, o);
    if (N <= 2) EXPECT_GT(g.mesh.tets.size(), previous);
    else EXPECT_EQ(g.mesh.tets.size(), previous);
    EXPECT_GT(g.stats.graded->octants, octants);
    octants = g.stats.graded->octants;
    EXPECT_LT(g.mesh.tets.size(), uniform.mesh.tets.size());
    EXPECT_GT(g.stats.graded->grading_added, 0);
    EXPECT_TRUE(world_boundary(g.mesh) == world_boundary(uniform.mesh));
    const MeshQuality q = measure_quality(g.mesh);
    expect_angles_within(q, graded_guaranteed_bounds(2), true);
    EXPECT_EQ(q.inverted_tetrahedra, 0);
    EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
    previous = g.mesh.tets.size();
  }
  o.graded_grading_rate = 0;
  EXPECT_THROW(stuff_graded(*f, o), InputError);
  using test_support::run_cli;
  EXPECT_EQ(run_cli("stuff --graded --grading-rate 2 --shape sphere --spacing 0.1 --alpha-row 2 --check-bounds -q").code, 0);
  EXPECT_EQ(run_cli("stuff --graded --grading-rate 2 --max-level 3 --shape torus --spacing 0.08 --alpha-row 3 --check-bounds -q").code, 0);
  EXPECT_EQ(run_cli("stuff --grading-rate 2 --shape sphere --spacing 0.1").code, 2);
  EXPECT_EQ(run_cli("stuff --graded --grading-rate 0 --shape sphere --spacing 0.1").code, 2);
}

namespace {

double region_volume(const TetMesh& m, int8_t region) {
  double v = 0;
  for (size_t t = 0; t < m.tets.size(); ++t)
    if (m.tet_region[t] == region) {
      const auto& T = m.tets[t];
      v += orient6(m.vertices[size_t(T[0])], m.vertices[size_t(T[1])], m.vertices[size_t(T[2])], m.vertices[size_t(T[3])]) / 6;
    }
  return v;
}

}  // namespace

// Double-sided graded meshing (rows 6–8): the sphere inside a box, both regions graded; the
// interface and the box's hull are the uniform double-sided mesher's, face for face; every
// interior face has exactly two tetrahedra; the mesh is within the proven double-sided
// graded bounds (reports/table-3.2-graded.md).
TEST(GradedStuffer, DoubleSidedSphereInABox) {
  const auto f = make_shape("sphere");
  for (int row : {6, 7, 8}) {
    SCOPED_TRACE("row " + std::to_string(row));
    StuffingOptions o = row_options(row, 0.1);
    o.double_sided = true;
    o.box = std::make_pair(Vec3d{-1.63, -1.52, -1.71}, Vec3d{1.58, 1.66, 1.6});
    const auto g = stuff_graded(*f, o);
    const auto u = stuff_uniform(*f, o);
    const MeshQuality q = measure_quality(g.mesh);
    ASSERT_EQ(g.mesh.tet_region.size(), g.mesh.tets.size());
    EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
    EXPECT_EQ(g.stats.nonconforming_faces, 0);
    EXPECT_EQ(q.inverted_tetrahedra, 0);
    expect_angles_within(q, graded_double_sided_bounds(row), true);
    // Both regions, graded: fewer tetrahedra than the uniform mesh, coarse ones on both sides.
    int64_t in[3] = {0, 0, 0};
    for (int8_t r : g.mesh.tet_region) ++in[r];
    EXPECT_GT(in[1], 0);
    EXPECT_GT(in[2], in[1]);
    EXPECT_LT(g.mesh.tets.size(), u.mesh.tets.size() / 2);
    // The interface (region 1's boundary) and the hull of the meshed box are the uniform
    // mesher's; so are the regions' volumes.
    EXPECT_TRUE(world_boundary(g.mesh) == world_boundary(u.mesh));
    EXPECT_TRUE(q.boundary_closed_manifold);
    EXPECT_EQ(q.boundary_euler_characteristic, 2);
    EXPECT_TRUE(hull_faces(g.mesh) == hull_faces(u.mesh)) << "every face with one tetrahedron lies on the box's hull, as in the uniform mesh";
    EXPECT_NEAR(region_volume(g.mesh, 1), region_volume(u.mesh, 1), 1e-9);
    EXPECT_NEAR(region_volume(g.mesh, 2), region_volume(u.mesh, 2), 1e-9);
    const auto& gs = *g.stats.graded;
    EXPECT_GT(gs.output_tets[size_t(BackgroundKind::Quadrisected)], 0);
    EXPECT_GE(gs.octree_depth, 3);
  }
  // The CLI: --check-bounds holds; off the double-sided rows it is refused (not proven).
  using test_support::run_cli;
  EXPECT_EQ(run_cli("stuff --graded --double-sided --box -1.5,-1.5,-1.5,1.5,1.5,1.5 --shape sphere --spacing 0.15 --alpha-row 7 --check-bounds -q").code, 0);
  EXPECT_EQ(run_cli("stuff --graded --double-sided --box -1.5,-1.5,-1.5,1.5,1.5,1.5 --shape sphere --spacing 0.15 --alpha-row 3 --check-bounds -q").code, 2);
}
