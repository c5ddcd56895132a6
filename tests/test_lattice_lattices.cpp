// geometry/lattices.hpp: membership, the nesting of Proposition 1, enumeration in boxes
// and balls, coset representatives, and Proposition 2's e(L), r(L) computed exactly.
#include <gtest/gtest.h>

#include "geometry/lattices.hpp"
#include "verifier/lattice/decimal.hpp"
#include "verifier/lattice/proposition2.hpp"

namespace {
using namespace certimesh;
using namespace certimesh::lattice;
namespace vl = certimesh::verifier::lattice;

TEST(LatticeGeometry, Membership) {
  EXPECT_TRUE(contains(SC(0), {1, 2, 3}, 0));
  EXPECT_TRUE(contains(BCC(0), {1, 1, 1}, -1));   // (½,½,½)
  EXPECT_FALSE(contains(BCC(0), {1, 1, 0}, -1));
  EXPECT_TRUE(contains(FCC(0), {1, 1, 0}, -1));   // (½,½,0)
  EXPECT_FALSE(contains(FCC(0), {1, 1, 1}, -1));
  EXPECT_TRUE(contains(BCC(1), {1, 1, 1}, 0));
  EXPECT_FALSE(contains(SC(1), {1, 0, 0}, 0));
  EXPECT_TRUE(contains(SC(-2), {1, 0, 0}, -2));
  EXPECT_THROW(contains(BCC(0), {0, 0, 0}, 0), std::invalid_argument);  // half-integers need unit <= -1
}

// Proposition 1: BCC_{k+1} ⊂ SC_k ⊂ BCC_k, strictly, for several k.
TEST(LatticeGeometry, NestingOfProposition1) {
  for (int k = -3; k <= 3; ++k) {
    const int unit = k - 1;
    EXPECT_TRUE(is_sublattice(BCC(k + 1), SC(k), unit)) << k;
    EXPECT_TRUE(is_sublattice(SC(k), BCC(k), unit)) << k;
    EXPECT_FALSE(is_sublattice(SC(k), BCC(k + 1), unit)) << k;
    EXPECT_FALSE(is_sublattice(BCC(k), SC(k), unit)) << k;
    EXPECT_EQ(next_coarser(SC(k)), BCC(k + 1));
    EXPECT_EQ(next_coarser(BCC(k)), SC(k));
    EXPECT_EQ(next_finer(next_coarser(SC(k))), SC(k));
    // Point-by-point on a box as well.
    for_each_point_in_box(BCC(k + 1), unit, {-4, -4, -4}, {4, 4, 4}, [&](const Vec3i& p) { EXPECT_TRUE(contains(SC(k), p, unit)); });
  }
  // FCC_1 ⊂ SC_0 ⊂ FCC_0 too (used by the mis-scaling tests).
  EXPECT_TRUE(is_sublattice(FCC(1), SC(0), -1));
}

TEST(LatticeGeometry, BoxAndBallEnumeration) {
  int n = 0;
  for_each_point_in_box(BCC(0), -1, {0, 0, 0}, {3, 3, 3}, [&](const Vec3i&) { ++n; });
  EXPECT_EQ(n, 8 + 8);  // 2³ even + 2³ odd
  n = 0;
  for_each_point_in_ball(SC(0), 0, {0, 0, 0}, 5, [&](const Vec3i&) { ++n; });
  EXPECT_EQ(n, 1 + 6 + 12 + 8 + 6 + 24);
  EXPECT_EQ(coset_representatives(SC(0), BCC(1), 0).size(), 4u);
  EXPECT_EQ(coset_representatives(BCC(1), SC(1), 0).size(), 2u);
  EXPECT_EQ(coset_representatives(SC(0), SC(1), 0).size(), 8u);
  EXPECT_EQ(cube_symmetries().size(), 48u);
}

// Proposition 2, computed: e(SC_k) = 2^k, e(BCC_k) = 2^k√3/2, r(SC_k) = 2^k√3/2,
// r(BCC_k) = 2^k√5/4 (and FCC: e = 2^k/√2, r = 2^k/2).
TEST(LatticeGeometry, Proposition2Computed) {
  using vl::sqrt_ratio_symbolic;
  auto c = vl::lattice_constants(SC(0));
  EXPECT_EQ(sqrt_ratio_symbolic(c.e2), "1");
  EXPECT_EQ(sqrt_ratio_symbolic(c.r2), "√3/2");
  c = vl::lattice_constants(BCC(0));
  EXPECT_EQ(sqrt_ratio_symbolic(c.e2), "√3/2");
  EXPECT_EQ(sqrt_ratio_symbolic(c.r2), "√5/4");
  c = vl::lattice_constants(FCC(0));
  EXPECT_EQ(sqrt_ratio_symbolic(c.e2), "1/√2");
  EXPECT_EQ(sqrt_ratio_symbolic(c.r2), "1/2");
  for (int k = -2; k <= 3; ++k) {
    const auto s = vl::lattice_constants(SC(k)), b = vl::lattice_constants(BCC(k));
    const Ratio f = k >= 0 ? Ratio{i128(1) << (2 * k), 1} : Ratio{1, i128(1) << (-2 * k)};
    EXPECT_EQ(s.e2, Ratio::make(f.num, f.den)) << k;
    EXPECT_EQ(s.r2, Ratio::make(3 * f.num, 4 * f.den)) << k;
    EXPECT_EQ(b.e2, Ratio::make(3 * f.num, 4 * f.den)) << k;
    EXPECT_EQ(b.r2, Ratio::make(5 * f.num, 16 * f.den)) << k;
  }
  // The thesis's Voronoi vertex (½, ¼, 0) of BCC_0 is (up to symmetry) where we find it.
  EXPECT_EQ(vl::lattice_constants(BCC(0)).voronoi_vertex, "(0, 1/4, 1/2)");
}

}  // namespace
