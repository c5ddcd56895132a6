// The exact orientation predicate: agrees with exact rational arithmetic on random and on
// nearly degenerate inputs, where the plain double determinant gets the sign wrong, and at
// every magnitude: inputs scaled far down (where the filter's products underflow) and far
// up, subnormal coordinates and coordinates of mixed magnitudes. The reference is GMP's
// mpq (independent of the predicate's own Boost rational path).
#include <gmp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/exact_orientation.hpp"
#include "geometry/tet_measures.hpp"

using namespace certimesh;

TEST(ExactOrientation, MatchesRationalArithmeticOnRandomTetrahedra) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    const Vec3d a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)}, d{u(rng), u(rng), u(rng)};
    EXPECT_EQ(orient3d_sign(a, b, c, d), orient3d_exact(a, b, c, d));
  }
}

TEST(ExactOrientation, NearlyCoplanarPointsWhereDoublesFail) {
  // d on the plane of a, b, c up to one ulp steps: the exact sign follows the step, the
  // double determinant often does not.
  const Vec3d a{0.1, 0.2, 0.3}, b{1.7, 0.4, 0.9}, c{0.3, 1.9, 0.6};
  int double_wrong = 0, checked = 0;
  for (int k = -40; k <= 40; ++k) {
    Vec3d d = 0.5 * (b + c);
    d.z = std::nextafter(d.z, k > 0 ? 10.0 : -10.0);
    for (int s = 1; s < std::abs(k); ++s) d.z = std::nextafter(d.z, k > 0 ? 10.0 : -10.0);
    const int exact = orient3d_exact(a, b, c, d);
    EXPECT_EQ(orient3d_sign(a, b, c, d), exact);
    const double o = orient6(a, b, c, d);
    double_wrong += (o > 0) - (o < 0) != exact;
    ++checked;
  }
  EXPECT_EQ(checked, 81);
  EXPECT_EQ(orient3d_sign(Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{1, 1, 0}), 0);
  EXPECT_EQ(orient3d_sign(Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}), 1);
  RecordProperty("double_wrong", double_wrong);
}

namespace {

// The sign of det[b−a, c−a, d−a] in GMP rationals (every finite double is one exactly).
int orient3d_gmp(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
  mpq_t m[3][3], t, s, det;
  const Vec3d* rows[3] = {&b, &c, &d};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      mpq_init(m[i][j]);
      mpq_t x;
      mpq_init(x);
      mpq_set_d(m[i][j], (*rows[i])[j]);
      mpq_set_d(x, a[j]);
      mpq_sub(m[i][j], m[i][j], x);
      mpq_clear(x);
    }
  mpq_inits(t, s, det, nullptr);
  // Expansion along the first row.
  for (int j = 0; j < 3; ++j) {
    const int k = (j + 1) % 3, l = (j + 2) % 3;
    mpq_mul(t, m[1][k], m[2][l]);
    mpq_mul(s, m[1][l], m[2][k]);
    mpq_sub(t, t, s);
    mpq_mul(t, t, m[0][j]);
    mpq_add(det, det, t);
  }
  const int sign = mpq_sgn(det);
  mpq_clears(t, s, det, nullptr);
  for (auto& row : m)
    for (auto& x : row) mpq_clear(x);
  return sign;
}

// `n` tetrahedra, half uniformly random in [−1, 1]³ and half with d within a few ulps of the
// plane abc (where the sign is hard), every coordinate then multiplied by 2^e (exact unless
// it underflows, which only changes the inputs, not the reference).
std::vector<std::array<Vec3d, 4>> scaled_tetrahedra(int n, int e, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> ulps(-4, 4);
  std::vector<std::array<Vec3d, 4>> out;
  const auto scale = [&](Vec3d p) { return Vec3d{std::ldexp(p.x, e), std::ldexp(p.y, e), std::ldexp(p.z, e)}; };
  for (int i = 0; i < n; ++i) {
    const Vec3d a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    Vec3d d{u(rng), u(rng), u(rng)};
    if (i % 2) {
      const double s = u(rng), t = u(rng);
      d = a + s * (b - a) + t * (c - a);
      for (int k = ulps(rng); k != 0; k += k > 0 ? -1 : 1) d.z = std::nextafter(d.z, k > 0 ? 2.0 : -2.0);
    }
    out.push_back({scale(a), scale(b), scale(c), scale(d)});
  }
  return out;
}

// How many signs orient3d_sign gets wrong on `tets` (each checked against GMP).
int wrong_signs(const std::vector<std::array<Vec3d, 4>>& tets) {
  int wrong = 0;
  for (const auto& t : tets) wrong += orient3d_sign(t[0], t[1], t[2], t[3]) != orient3d_gmp(t[0], t[1], t[2], t[3]);
  return wrong;
}

}  // namespace

TEST(ExactOrientation, GmpReferenceAgreesWithTheRationalPath) {
  for (const auto& t : scaled_tetrahedra(2000, 0, 11)) EXPECT_EQ(orient3d_exact(t[0], t[1], t[2], t[3]), orient3d_gmp(t[0], t[1], t[2], t[3]));
  EXPECT_EQ(orient3d_gmp(Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}), 1);
}

// Scaling by a power of two changes no sign in exact arithmetic, but it moves the filter's
// products out of the normal range: tiny inputs underflow (the error is then absolute, not
// relative to the permanent), huge ones overflow.
TEST(ExactOrientation, ScaledInputsAtEveryMagnitude) {
  for (const int e : {-1074 + 60, -1000, -700, -600, -400, -356, -340, -300, -200, 200, 300, 340, 400, 500, 900, 1000}) {
    const int wrong = wrong_signs(scaled_tetrahedra(3000, e, uint64_t(1000 + e)));
    EXPECT_EQ(wrong, 0) << "coordinates scaled by 2^" << e;
  }
}

TEST(ExactOrientation, SubnormalCoordinates) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int64_t> m(-(int64_t(1) << 40), int64_t(1) << 40);
  std::vector<std::array<Vec3d, 4>> tets;
  for (int i = 0; i < 4000; ++i) {
    std::array<Vec3d, 4> t;
    for (auto& p : t) p = Vec3d{std::ldexp(double(m(rng)), -1074), std::ldexp(double(m(rng)), -1074), std::ldexp(double(m(rng)), -1074)};
    tets.push_back(t);
  }
  EXPECT_EQ(wrong_signs(tets), 0);
}

// Every coordinate of its own magnitude (2^-700 .. 2^+400): products of very different
// sizes, some underflowing next to others that do not.
TEST(ExactOrientation, MixedMagnitudeCoordinates) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> ex(-700, 400);
  std::vector<std::array<Vec3d, 4>> tets;
  for (int i = 0; i < 4000; ++i) {
    std::array<Vec3d, 4> t;
    for (auto& p : t) p = Vec3d{std::ldexp(u(rng), ex(rng)), std::ldexp(u(rng), ex(rng)), std::ldexp(u(rng), ex(rng))};
    if (i % 4 == 0) t[0] = Vec3d{0, 0, 0};
    tets.push_back(t);
  }
  EXPECT_EQ(wrong_signs(tets), 0);
  // Constructed: the term that decides the sign, 2^500·2^-600·2^-600 = 2^-700, underflows
  // inside the filter (its inner product 2^-1200 is flushed to 0) while a smaller term,
  // −2^-300·1·2^-600 = −2^-900, survives; the exact determinant is 2^-700 − 2^-900 > 0.
  const Vec3d a{0, 0, 0}, b{0x1p500, 0x1p-300, 0}, c{1, 0x1p-600, 0}, d{0, 0, 0x1p-600};
  EXPECT_EQ(orient3d_gmp(a, b, c, d), 1);
  EXPECT_EQ(orient3d_sign(a, b, c, d), 1);
}
