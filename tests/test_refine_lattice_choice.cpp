// Lattice-point choices of lattice refinement (meshers/refinement/lattice_choice): covering
// radii, Algorithm 2's level and nearest point, the tangent-ball point, the point inside a
// circumsphere and the forbidden regions, each checked against its exact definition.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/lattices.hpp"
#include "meshers/refinement/lattice_choice.hpp"

using namespace certimesh;
using namespace certimesh::refinement;
namespace lat = certimesh::lattice;

namespace {

// Is the world point w (an exact double) a point of L?
bool on_lattice(const lat::Lattice& L, const Vec3d& w) {
  const int u = lat::finest_unit(L);
  Vec3i p;
  for (int a = 0; a < 3; ++a) {
    const double g = std::ldexp(w[a], -u);
    if (g != std::floor(g)) return false;
    p[a] = int64_t(g);
  }
  return lat::contains(L, p, u);
}

TEST(RefineLatticeChoice, CoveringRadii) {
  EXPECT_EQ(covering_radius2(lat::SC(0)), Q(3, 4));
  EXPECT_EQ(covering_radius2(lat::BCC(0)), Q(5, 16));
  EXPECT_EQ(covering_radius2(lat::SC(1)), Q(3));
  EXPECT_EQ(covering_radius2(lat::BCC(-1)), Q(5, 64));
}

TEST(RefineLatticeChoice, Algorithm2Cases) {
  const QV c = vq(Vec3d{0.3, 0.2, 0.1});
  // r = 1 ∈ (√3/2, √3], r ≤ √5/2: case 1, SC_0, the nearest point of Z³.
  Choice ch = algorithm2(c, Q(1), false);
  EXPECT_EQ(ch.L, lat::SC(0));
  EXPECT_EQ(ch.w, (Vec3d{0, 0, 0}));
  // r = 3/2 > √5/2: case 2, BCC_1 (2Z³ ∪ 2Z³+1), nearest coset point (0, 0, 0).
  ch = algorithm2(c, Q(9, 4), false);
  EXPECT_EQ(ch.L, lat::BCC(1));
  EXPECT_EQ(ch.w, (Vec3d{0, 0, 0}));
  // The level boundary is exact: r = √3/2 = A belongs to j = −1 (r ∈ (2^-1 A, A]), and
  // r > 2^-1 √5/2 makes it case 2: BCC_0.
  ch = algorithm2(c, Q(3, 4), false);
  EXPECT_EQ(ch.L, lat::BCC(0));
  EXPECT_THROW(algorithm2(c, Q(0), false), std::logic_error);
}

TEST(RefineLatticeChoice, Algorithm2PointIsOnItsLatticeWithinTheCoveringRadius) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-5, 5), rad(0.01, 40);
  for (int i = 0; i < 300; ++i) {
    const Vec3d cd{pos(rng), pos(rng), pos(rng)};
    const double r = rad(rng);
    for (bool safety : {false, true}) {
      const Choice ch = algorithm2(vq(cd), Q(r) * Q(r), safety);
      ASSERT_TRUE(on_lattice(ch.L, ch.w)) << lat::name(ch.L);
      const QV d = vq(ch.w) - vq(cd);
      EXPECT_LE(dot(d, d), covering_radius2(ch.L));  // Lemma 10
      // The level: r ∈ (2^j A, 2^(j+1) A] with j = level (SC) or level − 1 (BCC).
      const int j = ch.L.kind == lat::LatticeKind::SC ? ch.L.level : ch.L.level - 1;
      const Rad A = safety ? rad_A_rho() : rad_sqrt3_half();
      EXPECT_GT(cmp_rad(Q(r) * Q(r) * pow2(-2 * j), A, true), 0);
      EXPECT_LE(cmp_rad(Q(r) * Q(r) * pow2(-2 * (j + 1)), A, true), 0);
    }
  }
}

TEST(RefineLatticeChoice, TangentBallPoint) {
  // Ball of squared radius r(BCC_1)² = 5/4 tangent at the origin, towards +x.
  const QV dir{Q(1), Q(0), Q(0)};
  const auto w = tangent_ball_point(lat::BCC(1), Vec3d{0, 0, 0}, dir, Q(1), Q(5, 4));
  ASSERT_TRUE(w.has_value());  // Lemma 10: the ball has a radius of at least r(L)
  EXPECT_TRUE(on_lattice(lat::BCC(1), *w));
  EXPECT_NE(*w, (Vec3d{0, 0, 0}));
  const QV x = vq(*w);
  const Q d = dot(x, dir), x2 = dot(x, x);
  EXPECT_GT(d, 0);
  EXPECT_LE(x2 * x2, Q(4) * Q(5, 4) * d * d);
  // A ball too small to hold a point of SC_2 other than its tangent point.
  EXPECT_FALSE(tangent_ball_point(lat::SC(2), Vec3d{0, 0, 0}, dir, Q(1), Q(1, 4)).has_value());
}

TEST(RefineLatticeChoice, InsideSpherePointIsStrict) {
  // The unit cube's circumsphere: its eight corners lie on it, none strictly inside.
  const QSphere cube{vq(Vec3d{0.5, 0.5, 0.5}), Q(3, 4)};
  EXPECT_FALSE(inside_sphere_point(lat::SC(0), cube).has_value());
  const QSphere bigger{cube.c, Q(3, 4) + Q(1, 1000)};
  const auto w = inside_sphere_point(lat::SC(0), bigger);
  ASSERT_TRUE(w.has_value());
  EXPECT_TRUE(on_lattice(lat::SC(0), *w));
  // circumsphere_q of a tetrahedron of the cube's corners is that sphere.
  const Vec3d t[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const QSphere s = circumsphere_q(t);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(s.c[a], cube.c[a]);
  EXPECT_EQ(s.r2, cube.r2);
}

TEST(RefineLatticeChoice, ForbiddenRegionBoundaryIsExact) {
  // R(w, k) = {q : ‖q − w‖∞ ≤ 2^k σ}, σ = (2+√6)/4 = 1.11237243569579...
  const Vec3d w{1, 2, 3};
  EXPECT_TRUE(in_forbidden(Vec3d{1 + 1.1123724356957, 2, 3}, w, 0));
  EXPECT_FALSE(in_forbidden(Vec3d{1 + 1.1123724356958, 2, 3}, w, 0));
  EXPECT_TRUE(in_forbidden(Vec3d{1, 2 - 2.2247448713915, 3 + 2.2}, w, 1));
  EXPECT_FALSE(in_forbidden(Vec3d{1, 2, 3 - 2.2247448713916}, w, 1));
  EXPECT_TRUE(in_forbidden(w, w, -3));
}

}  // namespace
