// Lattice-point choices of lattice refinement (meshers/refinement/lattice_choice): covering
// radii, Algorithm 2's level and nearest point, the tangent-ball point, the point inside a
// circumsphere and the forbidden regions, each checked against its exact definition.
#include <gtest/gtest.h>

#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "geometry/exact_orientation.hpp"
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

// The independent exact arithmetic of these tests (boost, not GMP), and a GMP rational in it.
using R = boost::multiprecision::cpp_rational;
R rq(const Q& q) {
  std::ostringstream os;
  os << q;
  return R(os.str());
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

// The double-input Algorithm 2 makes the rational one's choice: random centres and radii,
// centres on lattice points and half-way between the two BCC cosets (equidistant: the tie
// keeps the SC coset's point), radii a relative 1e-15 from a level boundary, and values the
// fast path must hand to the rationals (a tiny nonzero coordinate).
TEST(RefineLatticeChoice, Algorithm2FromDoublesMatchesRationals) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> pos(-3, 3), rad(0.02, 5);
  std::uniform_int_distribution<int> grid(-24, 24), kind(0, 4);
  const double A[2] = {std::sqrt(3.0) / 2, std::sqrt(3.0) + 0.75 * std::sqrt(2.0)};
  for (int i = 0; i < 3000; ++i) {
    Vec3d c{pos(rng), pos(rng), pos(rng)};
    double r = rad(rng);
    const bool safety = i % 2 == 1;
    switch (kind(rng)) {
      case 0: c = {grid(rng) * 0x1p-3, grid(rng) * 0x1p-3, grid(rng) * 0x1p-3}; break;            // lattice points
      case 1: c = {grid(rng) * 0x1p-4 + 0x1p-5, grid(rng) * 0x1p-4, grid(rng) * 0x1p-3}; break;   // coset ties
      case 2: r = std::ldexp(A[safety], int(rng() % 7) - 4) * (1 + (i % 3 - 1) * 1e-15); break;  // level boundary
      case 3: c.y = 1e-300; break;                                                                // no common grid
      default: break;
    }
    const Choice a = algorithm2(c, r, safety), b = algorithm2(vq(c), Q(r) * Q(r), safety);
    ASSERT_EQ(a.L, b.L) << i;
    ASSERT_EQ(a.w, b.w) << i;
  }
  EXPECT_THROW(algorithm2(Vec3d{0, 0, 0}, 0.0, false), std::logic_error);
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
  // The same sphere from integers (GridSphere), also scaled to SC_-3: still no point inside.
  EXPECT_TRUE(s.grid.valid);
  EXPECT_FALSE(inside_sphere_point(lat::SC(0), s).has_value());
  Vec3d t3[4];
  for (int i = 0; i < 4; ++i) t3[i] = 0.125 * t[i] + Vec3d{0.375, -1, 2};
  const QSphere s3 = circumsphere_q(t3);
  EXPECT_TRUE(s3.grid.valid);
  EXPECT_FALSE(inside_sphere_point(lat::SC(-3), s3).has_value());
  ASSERT_TRUE(inside_sphere_point(lat::BCC(-3), s3).has_value());  // the cube's centre
  EXPECT_EQ(*inside_sphere_point(lat::BCC(-3), s3), (Vec3d{0.4375, -0.9375, 2.0625}));
}

// circumsphere_q through four vertices (exact cpp_rational), from integers for lattice
// tetrahedra (GridSphere valid) and from rationals otherwise; inside_sphere_point is the
// nearest point strictly inside, lattice points on the sphere excluded.
TEST(RefineLatticeChoice, CircumsphereAndInsidePointAgainstTheDefinition) {
  std::mt19937_64 rng(23);
  std::uniform_int_distribution<int> small(-3, 3);
  int grid = 0, found = 0, none = 0, on_sphere = 0;
  for (int it = 0; it < 400; ++it) {
    const bool dyadic = it % 8 != 0;
    const double h = dyadic ? 0x1p-3 : 0.1;
    Vec3d p[4];
    for (auto& v : p) v = {small(rng) * h, small(rng) * h, small(rng) * h};
    if (orient3d_sign(p[0], p[1], p[2], p[3]) == 0) continue;
    const QSphere s = circumsphere_q(p);
    EXPECT_EQ(s.grid.valid, dyadic);
    grid += s.grid.valid;
    const R cx = rq(s.c.x), cy = rq(s.c.y), cz = rq(s.c.z), r2 = rq(s.r2);
    const auto dist2 = [&](const Vec3d& w) -> R {  // R, not an expression template of locals
      const R x = R(w.x) - cx, y = R(w.y) - cy, z = R(w.z) - cz;
      return x * x + y * y + z * z;
    };
    for (const auto& v : p) ASSERT_EQ(dist2(v), r2) << it;
    const Vec3d c = vd(s.c);
    const double r = std::sqrt(qd(s.r2));
    if (r > 0.75) continue;  // a flat tetrahedron's huge sphere: too many lattice points to check
    const lat::Lattice L = it % 3 == 0 ? lat::SC(-1) : it % 2 ? lat::SC(-3 + int(rng() % 2)) : lat::BCC(-2 + int(rng() % 2));
    const auto w = inside_sphere_point(L, s);
    int inside = 0;
    double nearest = 1e300;
    lattice_points_near(L, c - Vec3d{r, r, r}, c + Vec3d{r, r, r}, [&](const Vec3d& q) {
      const R d = dist2(q);
      on_sphere += d == r2;
      if (d < r2) ++inside, nearest = std::min(nearest, norm(q - c));
    });
    ASSERT_EQ(w.has_value(), inside > 0) << it;
    if (!w) {
      ++none;
      continue;
    }
    ++found;
    EXPECT_LT(dist2(*w), r2);
    EXPECT_EQ(norm(*w - c), nearest);
  }
  EXPECT_GT(grid, 250);
  EXPECT_GT(found, 50);
  EXPECT_GT(none, 0);
  EXPECT_GT(on_sphere, 100);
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
