// verifier/lattice/exact_tet.hpp: exact cosines and thresholds, circumspheres, insphere,
// congruence keys, certified decimals.
#include <gtest/gtest.h>

#include "verifier/lattice/decimal.hpp"
#include "verifier/lattice/exact_tet.hpp"

namespace {
using namespace certimesh;
using namespace certimesh::verifier::lattice;

TEST(LatticeExactTet, CubeCornerTetrahedron) {
  const Tet t{{Vec3i{0, 0, 0}, Vec3i{0, 0, 1}, Vec3i{0, 1, 0}, Vec3i{1, 1, 1}}};  // Table 4.1 SC row 3
  const auto s = circumsphere(t);
  ASSERT_FALSE(s.degenerate());
  EXPECT_EQ(s.radius2(), Ratio::make(3, 4));
  const auto f = tet_facts(t, s);
  EXPECT_TRUE(angle_equals(f.cos_min_dihedral(), kCosArccosSqrt6over3));
  EXPECT_TRUE(angle_equals(f.cos_max_dihedral(), kCosArccosMinusSqrt3over3));
  EXPECT_FALSE(angle_below(f.cos_min_dihedral(), kCos30));
  EXPECT_EQ(angle_deg_decimal(f.cos_min_dihedral(), 4).str(), "35.2644");
  EXPECT_EQ(angle_deg_decimal(f.cos_max_dihedral(), 4).str(), "125.2644");
  EXPECT_EQ(angle_deg_decimal(f.cos_min_dihedral(), 4, DecimalRounding::Down).str(), "35.2643");
  EXPECT_EQ(sqrt_decimal(f.radius_edge2, 4).str(), "0.8660");
  EXPECT_EQ(insphere_sign(s, {1, 0, 0}), 0);   // another cube corner: on the sphere
  EXPECT_EQ(insphere_sign(s, {2, 0, 0}), 1);
}

TEST(LatticeExactTet, ThresholdsAreExact) {
  // 90°: cos = 0.
  EXPECT_EQ(compare_cos(ExactCos{0, 5}, CosThreshold{1, 0, 1}), 0);
  // cos = 1/2 (60°) vs 30° (cos √3/2): 60° is above 30°.
  EXPECT_TRUE(angle_above(ExactCos{1, 4}, kCos30));
  // cos = −√2/2 exactly 135°.
  EXPECT_TRUE(angle_equals(ExactCos{-1, 2}, kCos135));
  EXPECT_TRUE(angle_above(ExactCos{-3, 10}, CosThreshold{-1, 1, 10}));  // cos −3/√10 < −1/√10
  EXPECT_TRUE(angle_below(ExactCos{3, 10}, CosThreshold{1, 1, 10}));
}

TEST(LatticeExactTet, CongruenceKeyIgnoresPlacement) {
  const Tet a{{Vec3i{0, 0, 0}, Vec3i{0, 0, 1}, Vec3i{0, 2, 0}, Vec3i{1, 1, 1}}};
  const Tet b{{Vec3i{5, 5, 5}, Vec3i{5, 4, 5}, Vec3i{5, 5, 3}, Vec3i{4, 4, 4}}};  // a reflected and shifted
  EXPECT_EQ(congruence_key(a), congruence_key(Tet{{b.v[3], b.v[0], b.v[2], b.v[1]}}));
  const Tet c{{Vec3i{0, 0, 0}, Vec3i{0, 0, 1}, Vec3i{0, 1, 0}, Vec3i{1, 1, 1}}};
  EXPECT_NE(congruence_key(a), congruence_key(c));
}

TEST(LatticeExactTet, SymbolicRoots) {
  EXPECT_EQ(sqrt_ratio_symbolic(Ratio::make(5, 4)), "√5/2");
  EXPECT_EQ(sqrt_ratio_symbolic(Ratio::make(1, 4)), "1/2");
  EXPECT_EQ(sqrt_ratio_symbolic(Ratio::make(5, 3)), "√(5/3)");
}

}  // namespace
