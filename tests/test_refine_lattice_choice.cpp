// Lattice-point choices of lattice refinement (meshers/refinement/lattice_choice): covering
// radii, Algorithm 2's level and nearest point, the tangent-ball point, the point inside a
// circumsphere and the forbidden regions, each checked against its exact definition.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <random>
#include <sstream>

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

// The tangent-ball point against its definition, with an independent exact membership test
// (boost cpp_rational): the chosen w is a member, and no member is nearer the ball's centre
// (double distance, the choice's tie-break); no point iff no member. Directions of small
// integers, some with lattice points exactly on the sphere (the __int128 test), and with
// denominators 3^45 (numerators beyond int64: the rational test).
TEST(RefineLatticeChoice, TangentBallPointIsTheNearestMember) {
  using R = boost::multiprecision::cpp_rational;
  const auto rq = [](const Q& q) {
    std::ostringstream os;
    os << q;
    return R(os.str());
  };
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> small(-4, 4), coin(0, 1);
  int found = 0, none = 0, ties = 0;
  for (int it = 0; it < 300; ++it) {
    const bool huge = it % 5 == 0;
    const lat::Lattice L = coin(rng) ? lat::BCC(int(rng() % 3) - 2) : lat::SC(int(rng() % 3) - 3);
    const Vec3d v{small(rng) * 0x1p-4, small(rng) * 0x1p-4, small(rng) * 0x1p-4};
    QV dir{Q(small(rng)), Q(small(rng)), Q(small(rng))};
    if (it % 3 == 2) dir = {Q(coin(rng) ? 1 : -1), Q(coin(rng) ? 3 : -3), Q(coin(rng) ? 3 : -3)};  // |dir| = √19 ...
    if (it % 6 == 2) dir = {Q(coin(rng) ? 1 : -1), Q(coin(rng) ? 1 : -1), Q(coin(rng) ? 1 : -1)};  // ... √3: ties with SC
    if (dir.x == 0 && dir.y == 0 && dir.z == 0) dir.x = 1;
    if (huge)
      for (int a = 0; a < 3; ++a) dir[a] = dir[a] / Q(2954312706550833698643.0) + Q(1, 3);  // ~3^45
    const Q dir2 = dot(dir, dir);
    const Q rB2 = covering_radius2(L) * Q(1 + int(rng() % 3), it % 3 == 1 ? 16 : 1);  // r(L)/4: often no member
    const auto w = tangent_ball_point(L, v, dir, dir2, rB2);
    const R d2 = rq(dir2), r2 = rq(rB2);
    const R dx = rq(dir.x), dy = rq(dir.y), dz = rq(dir.z);
    const auto member = [&](const Vec3d& p) {
      if (p == v) return false;
      const R x = R(p.x) - R(v.x), y = R(p.y) - R(v.y), z = R(p.z) - R(v.z);
      const R d = x * dx + y * dy + z * dz, n = x * x + y * y + z * z;
      return d > 0 && n * n * d2 <= 4 * r2 * d * d;
    };
    const double rb = std::sqrt(qd(rB2));
    const Vec3d dd = vd(dir);
    const Vec3d cen = v + (rb / norm(dd)) * dd;
    int members = 0;
    bool tie = false;
    double nearest = 1e300;
    lattice_points_near(L, cen - Vec3d{2 * rb, 2 * rb, 2 * rb}, cen + Vec3d{2 * rb, 2 * rb, 2 * rb}, [&](const Vec3d& p) {
      if (norm(p - cen) > 1.001 * rb) return;  // far outside the ball: not a member (saves rationals)
      if (member(p)) ++members, nearest = std::min(nearest, norm(p - cen));
      const R x = R(p.x) - R(v.x), y = R(p.y) - R(v.y), z = R(p.z) - R(v.z);
      const R d = x * dx + y * dy + z * dz, n = x * x + y * y + z * z;
      if (p != v && d > 0 && n * n * d2 == 4 * r2 * d * d) tie = true;
    });
    ties += tie;
    ASSERT_EQ(w.has_value(), members > 0) << it;
    if (!w) {
      ++none;
      continue;
    }
    ++found;
    EXPECT_TRUE(on_lattice(L, *w));
    EXPECT_TRUE(member(*w)) << it;
    EXPECT_EQ(norm(*w - cen), nearest) << it;
  }
  EXPECT_GT(found, 150);
  EXPECT_GT(none, 0);
  EXPECT_GT(ties, 0);  // lattice points exactly on the tangent sphere (members: a closed ball)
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
