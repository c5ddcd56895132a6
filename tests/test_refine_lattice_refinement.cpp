// Lattice refinement (meshers/refinement): the guarantees of thesis §4.4 (Algorithm 1) and
// §4.5 (Algorithm 3) on sphere, torus and box, uniform and graded, with and without input
// vertices. Angles and radius-edge ratios are re-checked here independently of the mesher:
// in double, and in exact rationals (boost::multiprecision::cpp_rational, not GMP) for every
// tetrahedron near a bound — Table 4.1 tetrahedra sit exactly at 30°, 135° and √5/2.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <random>

#include "geometry/errors.hpp"
#include "geometry/lattices.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/refinement/lattice_refinement.hpp"
#include "support_point_location.hpp"

namespace {
using namespace certimesh;
using namespace certimesh::refinement;
using Rat = boost::multiprecision::cpp_rational;
using RV = Vec3<Rat>;

RV rv(const Vec3d& p) { return {Rat(p.x), Rat(p.y), Rat(p.z)}; }

// Exact: every dihedral angle in [30°, 135°] and R² ≤ β² e_min².
struct ExactCheck {
  bool angles_ok = true, ratio_ok = true;
};
ExactCheck exact_check(const std::array<Vec3d, 4>& p, const Rat& beta2) {
  ExactCheck r;
  const RV q[4] = {rv(p[0]), rv(p[1]), rv(p[2]), rv(p[3])};
  static constexpr int E[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  Rat emin2 = -1;
  for (const auto& e : E) {
    const RV a = q[e[0]], ab = q[e[1]] - a, ac = q[e[2]] - a, ad = q[e[3]] - a;
    const RV n1 = cross(ab, ac), n2 = cross(ab, ad);
    const Rat d = dot(n1, n2), m = dot(n1, n1) * dot(n2, n2);
    if (d > 0 && 4 * d * d > 3 * m) r.angles_ok = false;  // < 30°
    if (d < 0 && 2 * d * d > m) r.angles_ok = false;      // > 135°
    const Rat l2 = dot(ab, ab);
    if (emin2 < 0 || l2 < emin2) emin2 = l2;
  }
  const RV u = q[1] - q[0], v = q[2] - q[0], w = q[3] - q[0];
  const Rat D = 2 * dot(u, cross(v, w));
  const RV N = dot(u, u) * cross(v, w) + dot(v, v) * cross(w, u) + dot(w, w) * cross(u, v);
  if (dot(N, N) > beta2 * emin2 * D * D) r.ratio_ok = false;
  return r;
}

double dihedral_cos(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
  const Vec3d ab = b - a, n1 = cross(ab, c - a), n2 = cross(ab, d - a);
  return dot(n1, n2) / std::sqrt(dot(n1, n1) * dot(n2, n2));
}

struct Checked {
  double min_deg = 180, max_deg = 0, max_ratio = 0;
  int64_t exact_checks = 0;
};

// All the guarantees, asserted. Returns the measured figures.
Checked check_guarantees(const CutFunction& f, const RefineOptions& o, const RefineResult& r, double beta, const Rat& beta2, double nn_bound) {
  Checked c;
  const TetMesh& m = r.mesh;
  EXPECT_GT(m.tets.size(), 0u);
  EXPECT_FALSE(r.stats.hit_vertex_limit);
  const MeshQuality q = measure_quality(m);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
  // The boundary the mesher reads off the triangulation is the tet list's one-owner faces.
  EXPECT_GT(m.boundary.size(), 0u);
  EXPECT_EQ(q.boundary_mismatch, 0);
  int bad_exact = 0;
  for (const auto& t : m.tets) {
    const std::array<Vec3d, 4> p{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], m.vertices[t[3]]};
    static constexpr int E[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
    bool near = false;
    for (const auto& e : E) {
      const double cs = dihedral_cos(p[e[0]], p[e[1]], p[e[2]], p[e[3]]);
      const double deg = std::acos(std::clamp(cs, -1.0, 1.0)) * 180 / M_PI;
      c.min_deg = std::min(c.min_deg, deg), c.max_deg = std::max(c.max_deg, deg);
      if (deg < 30 + 1e-6 || deg > 135 - 1e-6) near = true;
    }
    const double ratio = radius_edge_ratio(p[0], p[1], p[2], p[3]);
    c.max_ratio = std::max(c.max_ratio, ratio);
    if (ratio > beta - 1e-9) near = true;
    if (near) {
      ++c.exact_checks;
      const auto ex = exact_check(p, beta2);
      if (!ex.angles_ok || !ex.ratio_ok) ++bad_exact;
    }
  }
  EXPECT_EQ(bad_exact, 0) << "tetrahedra outside [30°, 135°] or above the radius-edge bound (exact)";
  EXPECT_GE(c.min_deg, 30 - 1e-6);
  EXPECT_LE(c.max_deg, 135 + 1e-6);
  EXPECT_LE(c.max_ratio, beta + 1e-9);
  // Refinement vertices are points of their labelled lattice (exact).
  int not_lattice = 0;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& l = r.labels[i];
    if (l.kind == LabelKind::Input) continue;
    const lattice::Lattice L = l.kind == LabelKind::SC ? lattice::SC(l.level) : lattice::BCC(l.level);
    const int u = lattice::finest_unit(L);
    Vec3i g;
    bool integral = true;
    for (int a = 0; a < 3; ++a) {
      const double s = std::ldexp(m.vertices[i][a], -u);
      integral = integral && s == std::floor(s);
      g[a] = int64_t(s);
    }
    if (!integral || !lattice::contains(L, g, u)) ++not_lattice;
  }
  EXPECT_EQ(not_lattice, 0);
  // Every input vertex is an output vertex.
  for (const auto& p : o.input_vertices) EXPECT_NE(std::find(m.vertices.begin(), m.vertices.end(), p), m.vertices.end());
  // Coverage: random samples of Ω lie in some tetrahedron.
  test_support::PointLocator loc(m);
  std::mt19937_64 rng(7);
  const Box3 b = f.bounds();
  int samples = 0, missed = 0;
  while (samples < 3000) {
    Vec3d p;
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(b.lo[a], b.hi[a])(rng);
    if (f.value(p) < 0) continue;
    ++samples;
    if (!loc.inside(p)) ++missed;
  }
  EXPECT_EQ(missed, 0);
  // Grading and sizing.
  EXPECT_GE(r.stats.min_nn_over_lfs, nn_bound);
  EXPECT_LE(r.stats.max_circumradius_over_sizing, 1 + 1e-9);
  return c;
}

struct Case {
  const char* name;
  const char* shape;
  double size;
  double rate;
  Sizing::Source source;
};

class RefineAlgorithm1 : public ::testing::TestWithParam<Case> {};

TEST_P(RefineAlgorithm1, AnglesRatiosCoverageGrading) {
  const Case& k = GetParam();
  const auto f = make_shape(k.shape);
  RefineOptions o;
  o.sizing.size = k.size;
  o.sizing.rate = k.rate;
  o.sizing.source = k.source;
  o.sizing.point = {1, 0, 0};
  const RefineResult r = refine(*f, o);
  EXPECT_EQ(r.stats.input_vertices, 0);
  EXPECT_GT(r.stats.insertions_size, 0);
  EXPECT_GT(r.stats.insertions_quality, 0);
  const Checked c = check_guarantees(*f, o, r, kBetaLattice, Rat(5) / 4, 1 / 6.701);
  std::printf("[%s] %zu tets, %lld lattice vertices, dihedral [%.4f, %.4f], max R/e %.4f, min nn/lfs %.4f, %.2f s\n", k.name, r.mesh.tets.size(),
              (long long)r.stats.lattice_vertices, c.min_deg, c.max_deg, c.max_ratio, r.stats.min_nn_over_lfs, r.stats.seconds_total);
}

INSTANTIATE_TEST_SUITE_P(Shapes, RefineAlgorithm1,
                         ::testing::Values(Case{"sphere_uniform", "sphere", 0.2, 0, Sizing::Source::None},
                                           Case{"torus_uniform", "torus", 0.15, 0, Sizing::Source::None},
                                           Case{"box_uniform", "box", 0.25, 0, Sizing::Source::None},
                                           Case{"sphere_graded_boundary", "sphere", 0.08, 0.5, Sizing::Source::Boundary},
                                           Case{"torus_graded_point", "torus", 0.03, 0.4, Sizing::Source::Point},
                                           Case{"box_graded_boundary", "box", 0.1, 0.6, Sizing::Source::Boundary}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RefineAlgorithm1, GradedUsesFewerVerticesThanUniform) {
  const auto f = make_shape("sphere");
  RefineOptions u, g;
  u.sizing.size = g.sizing.size = 0.1;
  g.sizing.rate = 0.5;
  g.sizing.source = Sizing::Source::Boundary;
  const auto ru = refine(*f, u), rg = refine(*f, g);
  EXPECT_LT(rg.stats.lattice_vertices, ru.stats.lattice_vertices);
  EXPECT_LT(rg.stats.finest_level, rg.stats.coarsest_level);
}

// ---- Algorithm 3: input vertices ----
std::vector<Vec3d> random_points(int n, double radius, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-radius, radius);
  std::vector<Vec3d> v;
  while (int(v.size()) < n) {
    const Vec3d p{u(rng), u(rng), u(rng)};
    if (dot(p, p) < radius * radius) v.push_back(p);
  }
  return v;
}

struct InputCase {
  const char* name;
  const char* shape;
  double size;
  std::vector<Vec3d> points;
};

std::vector<InputCase> input_cases() {
  std::vector<InputCase> c;
  c.push_back({"random", "sphere", 0.4, random_points(12, 0.9, 1)});
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3d> cop, clu, lat, mixed;
  for (int i = 0; i < 12; ++i) cop.push_back({0.6 * u(rng), 0.6 * u(rng), 1e-7 * u(rng)});  // nearly coplanar
  for (int i = 0; i < 8; ++i) clu.push_back({0.3 + 1e-4 * u(rng), 0.1 + 1e-4 * u(rng), -0.2 + 1e-4 * u(rng)});  // clustered
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) lat.push_back({0.25 * i, 0.125 * j, 0.0625});  // on lattice points
  c.push_back({"nearly_coplanar", "sphere", 0.4, cop});
  c.push_back({"clustered", "sphere", 0.4, clu});
  c.push_back({"on_lattice_points", "sphere", 0.4, lat});
  c.push_back({"torus_random", "torus", 0.3, {{1.1, 0.1, 0.05}, {-0.9, 0.2, -0.1}, {0.05, 1.2, 0.2}, {0.7, -0.7, 0.0}}});
  c.push_back({"box_random", "box", 0.5, random_points(8, 0.95, 3)});
  return c;
}

class RefineAlgorithm3 : public ::testing::TestWithParam<InputCase> {};

TEST_P(RefineAlgorithm3, InputVerticesKeptAnglesRatios) {
  const InputCase& k = GetParam();
  const auto f = make_shape(k.shape);
  RefineOptions o;
  o.sizing.size = k.size;
  o.input_vertices = k.points;
  const RefineResult r = refine(*f, o);
  EXPECT_EQ(r.stats.input_vertices, int64_t(k.points.size()));
  const Checked c = check_guarantees(*f, o, r, kBetaInput, Rat(1368 * 1368) / Rat(1000 * 1000), 1 / 53.086);
  std::printf("[%s] %zu tets, %lld lattice + %zu input vertices, dihedral [%.4f, %.4f], max R/e %.4f, min nn/lfs %.4f, alg5 %lld alg6 %lld, %.2f s\n",
              k.name, r.mesh.tets.size(), (long long)r.stats.lattice_vertices, k.points.size(), c.min_deg, c.max_deg, c.max_ratio,
              r.stats.min_nn_over_lfs, (long long)r.stats.algorithm5_calls, (long long)r.stats.algorithm6_calls, r.stats.seconds_total);
}

INSTANTIATE_TEST_SUITE_P(Inputs, RefineAlgorithm3, ::testing::ValuesIn(input_cases()), [](const auto& info) { return std::string(info.param.name); });

// ---- bad input ----
TEST(RefineInput, Rejected) {
  const auto f = make_shape("sphere");
  RefineOptions o;
  o.sizing.size = 0;
  EXPECT_THROW(refine(*f, o), InputError);
  o.sizing.size = -1;
  EXPECT_THROW(refine(*f, o), InputError);
  o.sizing.size = std::nan("");
  EXPECT_THROW(refine(*f, o), InputError);
  o.sizing.size = 0.5;
  o.input_vertices = {{0, 0, 0}, {0.1, 0.2, 0.3}, {0, 0, 0}};
  EXPECT_THROW(refine(*f, o), InputError);
  o.input_vertices = {{0, std::nan(""), 0}};
  EXPECT_THROW(refine(*f, o), InputError);
  o.input_vertices.clear();
  o.sizing.rate = 2;
  o.sizing.source = Sizing::Source::Boundary;
  EXPECT_THROW(refine(*f, o), InputError);
  o.sizing.rate = 0;
  const auto empty = make_shape("intersection(sphere(0.5), translate(3, 0, 0, sphere(0.5)))");
  EXPECT_THROW(refine(*empty, o), InputError);
}

}  // namespace
