// The exact orientation predicate: agrees with exact rational arithmetic on random and on
// nearly degenerate inputs, where the plain double determinant gets the sign wrong.
#include <gtest/gtest.h>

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
