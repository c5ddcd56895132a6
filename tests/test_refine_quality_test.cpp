// The exact quality test of lattice refinement (meshers/refinement/quality_test): Table 4.1
// tetrahedra that sit exactly at 30°, 135° and √5/2 are not bad and are decided exactly (the
// double filter leaves them undecided); a regular-like tetrahedron is decided by the filter;
// a sliver is bad; β decides between the lattice-only and the input-vertex algorithms.
#include <gtest/gtest.h>

#include "meshers/refinement/quality_test.hpp"

using namespace certimesh;
using namespace certimesh::refinement;

namespace {

struct Tester {
  int64_t exact = 0;
  QualityTester lattice{Q(5, 4), 1.25, &exact};                                       // β = √5/2
  QualityTester input{Q(1368 * 1368, 1000 * 1000), 1.368 * 1.368, &exact};            // β = 1.368
};

TEST(RefineQualityTest, Table41BoundaryTetrahedraAreNotBadAndDecidedExactly) {
  Tester t;
  // min dihedral exactly 30°, radius-edge exactly √5/2 (Table 4.1, SC row 2).
  const Vec3d at30[4] = {{0, 0, 0}, {0, 0, 1}, {0, 2, 0}, {1, 1, 1}};
  EXPECT_FALSE(t.lattice.bad(at30));
  EXPECT_EQ(t.exact, 1);
  // max dihedral exactly 135° (Table 4.1, SC row 1).
  const Vec3d at135[4] = {{0, 0, 2}, {0, 1, 1}, {0, 2, 2}, {1, 1, 3}};
  EXPECT_FALSE(t.lattice.bad(at135));
  EXPECT_EQ(t.exact, 2);
  // The same tetrahedra scaled by 2^-3 and translated by a dyadic offset: still exact.
  Vec3d scaled[4];
  for (int i = 0; i < 4; ++i) scaled[i] = 0.125 * at30[i] + Vec3d{0.5, -0.25, 3.0};
  EXPECT_FALSE(t.lattice.bad(scaled));
}

TEST(RefineQualityTest, FilterDecidesAWellShapedTetrahedron) {
  Tester t;
  const Vec3d regular[4] = {{0, 0, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 0}};  // 70.53°, ratio √(3/8)
  EXPECT_FALSE(t.lattice.bad(regular));
  EXPECT_EQ(t.exact, 0);
}

TEST(RefineQualityTest, SliverAndRadiusEdgeAreBad) {
  Tester t;
  const Vec3d sliver[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.01}};
  EXPECT_TRUE(t.lattice.bad(sliver));
  EXPECT_TRUE(t.input.bad(sliver));
  // Dihedral angles in [48.19°, 90°], radius-edge ratio √6/2 ≈ 1.2247: bad for β = √5/2 only.
  const Vec3d ratio[4] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {2, 0, 0}};
  EXPECT_TRUE(t.lattice.bad(ratio));
  EXPECT_FALSE(t.input.bad(ratio));
}

}  // namespace
