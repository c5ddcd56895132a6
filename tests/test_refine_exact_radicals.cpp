// Exact radicals of lattice refinement (meshers/refinement/exact_radicals): powers of two,
// floors, and the sign of x − K for the thesis's constants K — rational, one radical (decided
// by squaring) and several radicals (MPFR intervals), including a rational 10^-49 from K.
#include <gtest/gtest.h>

#include <string>

#include "meshers/refinement/exact_radicals.hpp"

using namespace certimesh::refinement;

namespace {

// σ = (2+√6)/4 = 1.11237243569579452454932101867647284799148687016416753...
const std::string kSigma49 = "11123724356957945245493210186764728479914868701641";  // ⌊σ·10^49⌋
const std::string kTen49 = "1" + std::string(49, '0');

TEST(RefineExactRadicals, Pow2AndFloor) {
  EXPECT_EQ(pow2(0), Q(1));
  EXPECT_EQ(pow2(3), Q(8));
  EXPECT_EQ(pow2(-2), Q(1, 4));
  EXPECT_EQ(pow2(70) * pow2(-70), Q(1));
  EXPECT_EQ(qfloor(Q(7, 2)), 3);
  EXPECT_EQ(qfloor(Q(-1, 2)), -1);
  EXPECT_EQ(qfloor(Q(-4)), -4);
}

TEST(RefineExactRadicals, RationalAndOneRadical) {
  EXPECT_EQ(cmp_rad(Q(1, 2), Rad{Q(1, 2)}, false), 0);
  EXPECT_EQ(cmp_rad(Q(1, 4), Rad{Q(1, 2)}, true), 0);  // √(1/4) = 1/2
  // √3/2 = 0.8660254...
  EXPECT_EQ(cmp_rad(Q(866025, 1000000), rad_sqrt3_half(), false), -1);
  EXPECT_EQ(cmp_rad(Q(866026, 1000000), rad_sqrt3_half(), false), 1);
  EXPECT_EQ(cmp_rad(Q(3, 4), rad_sqrt3_half(), true), 0);  // exactly r(SC_0)²
  EXPECT_EQ(cmp_rad(Q(5, 4), rad_sqrt5_half(), true), 0);
  EXPECT_EQ(cmp_rad(Q(5, 4) + Q(1, 1000000000), rad_sqrt5_half(), true), 1);
}

TEST(RefineExactRadicals, SeveralRadicals) {
  // √3/2 + ρ = √3 + (3/4)√2 = 2.79271097934869858012...; squared 7.79923461417476714729...
  const Q e10(10000000000);
  EXPECT_EQ(cmp_rad(Q(27927109793) / e10, rad_A_rho(), false), -1);
  EXPECT_EQ(cmp_rad(Q(27927109794) / e10, rad_A_rho(), false), 1);
  EXPECT_EQ(cmp_rad(Q(77992346141) / e10, rad_A_rho(), true), -1);
  EXPECT_EQ(cmp_rad(Q(77992346142) / e10, rad_A_rho(), true), 1);
  // 10^-49 below and above σ: needs more than the first 96-bit attempt.
  const Q below(kSigma49 + "/" + kTen49), above = below + Q(Q(1) / Q(kTen49));
  EXPECT_EQ(cmp_rad(below, rad_sigma(), false), -1);
  EXPECT_EQ(cmp_rad(above, rad_sigma(), false), 1);
}

TEST(RefineExactRadicals, SquareOfANonPositiveConstantIsALogicError) {
  EXPECT_THROW(cmp_rad(Q(1), Rad{Q(-2), Q(1)}, true), std::logic_error);  // −2 + √2 < 0
}

}  // namespace
