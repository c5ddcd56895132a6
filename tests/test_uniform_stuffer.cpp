// Uniform stuffing: volume convergence, Corollary 5, determinism, domain search, torture,
// warping post-conditions and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/errors.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_point_location.hpp"
#include "support_stuffing.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

using test_support::row_options;

class NanFunction final : public CutFunction {
 public:
  double value(const Vec3d& p) const override { return p.x > 0.3 ? std::nan("") : 1 - std::sqrt(dot(p, p)); }
  Box3 bounds() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
  std::vector<Vec3d> seeds() const override { return {{0, 0, 0}}; }
  std::string describe() const override { return "nan-test"; }
};

class LyingBounds final : public CutFunction {
 public:
  double value(const Vec3d& p) const override { return 2 - std::sqrt(dot(p, p)); }
  Box3 bounds() const override { return {{-1, -1, -1}, {1, 1, 1}}; }
  std::vector<Vec3d> seeds() const override { return {{0, 0, 0}}; }
  std::string describe() const override { return "lying-bounds"; }
};

}  // namespace

TEST(UniformStuffer, SphereVolumeConvergesAndIsWithinOnePercentAtH005) {
  const auto f = make_shape("sphere");
  const double exact = 4.0 / 3.0 * 3.14159265358979323846;
  double previous = 1e9;
  for (double h : {0.2, 0.1, 0.05}) {
    const auto r = stuff_uniform(*f, row_options(3, h));
    const double err = std::fabs(measure_quality(r.mesh).volume - exact) / exact;
    EXPECT_LT(err, previous) << "H = " << h;
    previous = err;
    if (h == 0.05) { EXPECT_LT(err, 0.01); }
  }
}

TEST(UniformStuffer, Corollary5PointsFarFromTheSurfaceAreClassifiedCorrectly) {
  for (const char* shape : {"sphere", "torus"}) {
    const auto f = make_shape(shape);  // both are signed distances: |f| is the distance
    for (int row : {2, 3, 13}) {
      const auto o = row_options(row, 0.09);
      const auto r = stuff_uniform(*f, o);
      const test_support::PointLocator loc(r.mesh);
      const double omega = corollary5_omega_v(o.alpha_long, o.alpha_short) * o.spacing;
      const Box3 b = f->bounds();
      std::mt19937_64 rng(11);
      int tested = 0;
      for (int i = 0; i < 4000; ++i) {
        Vec3d p;
        for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(b.lo[a] - 0.2, b.hi[a] + 0.2)(rng);
        const double v = f->value(p);
        if (std::fabs(v) <= omega) continue;
        ++tested;
        EXPECT_EQ(loc.inside(p), v > 0) << shape << " row " << row << " at " << p.x << "," << p.y << "," << p.z;
      }
      EXPECT_GT(tested, 1000);
    }
  }
}

TEST(UniformStuffer, ContinuationAndScanGiveTheSameMesh) {
  const auto f = make_shape("torus");
  auto o = row_options(2, 0.1);
  const auto a = stuff_uniform(*f, o);
  o.search = DomainSearch::Scan;
  const auto b = stuff_uniform(*f, o);
  EXPECT_EQ(a.mesh.tets.size(), b.mesh.tets.size());
  EXPECT_EQ(a.mesh.boundary.size(), b.mesh.boundary.size());
  EXPECT_NEAR(measure_quality(a.mesh).volume, measure_quality(b.mesh).volume, 1e-12);
  EXPECT_LT(a.stats.cut_function_evaluations, b.stats.cut_function_evaluations);
  EXPECT_EQ(a.stats.domain_search, "continuation");
}

TEST(UniformStuffer, OutputIsDeterministic) {
  const auto f = make_shape("gyroid");
  const auto o = row_options(5, 0.08);
  const auto a = stuff_uniform(*f, o), b = stuff_uniform(*f, o);
  ASSERT_EQ(a.mesh.tets.size(), b.mesh.tets.size());
  EXPECT_EQ(a.mesh.tets, b.mesh.tets);
  EXPECT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (size_t i = 0; i < a.mesh.vertices.size(); ++i) EXPECT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
}

TEST(UniformStuffer, LinearCutsKeepTheAngleGuarantee) {
  const auto f = make_shape("torus");
  auto o = row_options(3, 0.08);
  o.cut = CutMethod::Linear;
  const auto r = stuff_uniform(*f, o);
  const auto q = measure_quality(r.mesh);
  const auto& b = published_bounds(3);
  EXPECT_GE(q.dihedral_deg.min, b.min_dihedral);
  EXPECT_LE(q.dihedral_deg.max, b.max_dihedral);
  EXPECT_TRUE(q.boundary_closed_manifold);
  // Fewer evaluations than bisection: one per lattice point in P.
  EXPECT_EQ(r.stats.cut_function_evaluations, r.stats.lattice_points);
}

TEST(UniformStuffer, TortureStillGivesAValidMeshWithinTheBoundsOfSafeRows) {
  for (int row : {3, 4, 5, 12}) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      const auto f = make_shape("torture(" + std::to_string(seed) + ", 1)");
      const auto r = stuff_uniform(*f, row_options(row, 0.1));
      const auto q = measure_quality(r.mesh);
      const auto& b = published_bounds(row);
      SCOPED_TRACE("row " + std::to_string(row) + " seed " + std::to_string(seed));
      ASSERT_GT(q.tetrahedra, 0);
      EXPECT_EQ(q.inverted_tetrahedra, 0);
      EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
      EXPECT_EQ(q.boundary_mismatch, 0);
      EXPECT_GE(q.dihedral_deg.min, b.min_dihedral);
      EXPECT_LE(q.dihedral_deg.max, b.max_dihedral);
      EXPECT_GE(q.plane_deg.min, b.min_plane);
      EXPECT_LE(q.plane_deg.max, b.max_plane);
      EXPECT_GE(q.exposed_plane_deg.min, b.min_exposed_plane);
      EXPECT_LE(q.exposed_plane_deg.max, b.max_exposed_plane);
    }
  }
}

TEST(UniformStuffer, NoViolatedPointSurvivesWarping) {
  // After warping (either order) no cut point violates an endpoint of its edge.
  for (bool ordered : {false, true}) {
    const auto f = make_shape("gyroid");
    const auto o = row_options(8, 0.07);
    LatticeState s;
    {
      // Reuse the mesher's own pipeline pieces on a scan of the box.
      const double half = 0.5 * o.spacing;
      const Vec3i lo{-24, -24, -24};
      s.grid = LatticeGrid(lo, {25, 25, 25}, o.origin, o.spacing);
      s.region_lo = {-20, -20, -20};
      s.region_hi = {20, 20, 20};
      s.region_is_clip = true;
      const size_t N = size_t(s.grid.size());
      s.value.assign(N, std::nan(""));
      s.digit.assign(N, kNotInP);
      s.edge_cut.assign(N * bcc::kOwnedDirections, -1);
      s.warped_to.assign(N, -1);
      (void)half;
    }
    Evaluator e(*f);
    find_domain(s, e, true);
    compute_cut_points(s, e, false, 1e-12);
    const WarpingRule rule(o.alpha_long, o.alpha_short, ordered);
    const auto ws = warp_lattice(s, rule, {});
    EXPECT_GT(ws.warped_positive + ws.warped_negative, 100);
    int violated = 0;
    for (int64_t i = 0; i < s.grid.size(); ++i) {
      if (!s.in_p(i) || s.digit[i] == 1 || !s.grid.interior(s.grid.coords(i))) continue;
      for (int d = 0; d < 14; ++d) {
        const int64_t j = s.grid.neighbor(i, d);
        if (!s.in_p(j) || !s.has_cut(i, j)) continue;
        bool owner;
        const int64_t ed = s.grid.edge(i, d, &owner);
        const double t = owner ? s.cuts[s.edge_cut[ed]].t : 1 - s.cuts[s.edge_cut[ed]].t;
        violated += rule.violates(t, bcc::direction_color(d), s.grid.parity(i) == 1);
      }
    }
    EXPECT_EQ(violated, 0) << (ordered ? "ordered" : "any order");
    if (ordered) {
      // Ordered warping: no point warped along an edge whose other endpoint also warped.
      int both = 0;
      for (int64_t i = 0; i < s.grid.size(); ++i) {
        if (s.warped_to[i] < 0) continue;
        const CutPoint& c = s.cuts[s.warped_to[i]];
        const int64_t owner = c.edge / bcc::kOwnedDirections;
        const int64_t other = owner == i ? s.grid.neighbor(owner, bcc::owned_direction(int(c.edge % bcc::kOwnedDirections))) : owner;
        both += s.warped_to[other] >= 0;
      }
      EXPECT_EQ(both, 0);
    }
  }
}

TEST(UniformStuffer, BadInputIsAClearInputError) {
  const auto sphere = make_shape("sphere");
  auto expect_error = [&](StuffingOptions o, const char* what) {
    try {
      stuff_uniform(*sphere, o);
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  StuffingOptions o;
  o.spacing = 0;
  expect_error(o, "spacing");
  o.spacing = -1;
  expect_error(o, "spacing");
  o = StuffingOptions{};
  o.alpha_long = 0.6;
  expect_error(o, "alpha_long");
  o = StuffingOptions{};
  o.alpha_short = 0;
  expect_error(o, "alpha_short");
  o = StuffingOptions{};
  o.spacing = 1e-4;
  expect_error(o, "MB");
  EXPECT_THROW(stuff_uniform(NanFunction{}, StuffingOptions{}), InputError);
  EXPECT_THROW(stuff_uniform(LyingBounds{}, StuffingOptions{}), InputError);
  EXPECT_THROW(make_shape("cube"), InputError);
  EXPECT_THROW(make_shape("sphere(-1)"), InputError);
  EXPECT_THROW(make_shape("union(sphere"), InputError);
  EXPECT_THROW(alpha_row(kAlphaRows + 1), InputError);
  EXPECT_THROW(graded_guaranteed_bounds(14), InputError);  // certimesh's row: no graded statement
}

TEST(UniformStuffer, DoubleSidedMeshesBothSidesCompatibly) {
  const auto f = make_shape("sphere");
  auto o = row_options(7, 0.12);
  o.double_sided = true;
  o.box = std::make_pair(Vec3d{-1.5, -1.5, -1.5}, Vec3d{1.5, 1.5, 1.5});
  const auto r = stuff_uniform(*f, o);
  ASSERT_EQ(r.mesh.tet_region.size(), r.mesh.tets.size());
  const auto q = measure_quality(r.mesh);
  EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  // Region 1's boundary is the sphere surface: closed, Euler characteristic 2, volume ≈ 4π/3.
  TetMesh inside;
  inside.vertices = r.mesh.vertices;
  double v_in = 0, v_all = 0;
  for (size_t i = 0; i < r.mesh.tets.size(); ++i) {
    const auto& t = r.mesh.tets[i];
    const double v = orient6(r.mesh.vertices[t[0]], r.mesh.vertices[t[1]], r.mesh.vertices[t[2]], r.mesh.vertices[t[3]]) / 6;
    v_all += v;
    if (r.mesh.tet_region[i] == 1) {
      inside.tets.push_back(t);
      v_in += v;
    }
  }
  inside.boundary = r.mesh.boundary;
  const auto qi = measure_quality(inside);
  EXPECT_TRUE(qi.boundary_closed_manifold);
  EXPECT_EQ(qi.boundary_euler_characteristic, 2);
  EXPECT_EQ(qi.boundary_mismatch, 0);
  EXPECT_NEAR(v_in, 4.0 / 3.0 * 3.14159265358979, 0.05);
  // Both regions together fill the union of BCC tetrahedra of the box: 12 per cell.
  EXPECT_GT(v_all, 2.7 * 2.7 * 2.7);
}
