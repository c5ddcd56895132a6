// The exact quality test of lattice refinement (meshers/refinement/quality_test): Table 4.1
// tetrahedra that sit exactly at 30°, 135° and √5/2 are not bad and are decided exactly (in
// integers; the double filter leaves them undecided); a regular-like tetrahedron with
// non-dyadic coordinates is decided by the filter; a sliver is bad; β decides between the
// lattice-only and the input-vertex algorithms. The three evaluations agree with each other
// on random lattice tetrahedra, up to the largest coordinate differences the integer one
// accepts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "meshers/refinement/quality_test.hpp"

using namespace certimesh;
using namespace certimesh::refinement;

namespace {

struct Tester {
  QualityCounts counts;
  QualityTester lattice{5, 4, &counts};          // β = √5/2
  QualityTester input{29241, 15625, &counts};    // β = 1.368 = 171/125
};

TEST(RefineQualityTest, Table41BoundaryTetrahedraAreNotBadAndDecidedExactly) {
  Tester t;
  // min dihedral exactly 30°, radius-edge exactly √5/2 (Table 4.1, SC row 2).
  const Vec3d at30[4] = {{0, 0, 0}, {0, 0, 1}, {0, 2, 0}, {1, 1, 1}};
  EXPECT_FALSE(t.lattice.bad(at30));
  EXPECT_EQ(t.counts.integer, 1);
  // max dihedral exactly 135° (Table 4.1, SC row 1).
  const Vec3d at135[4] = {{0, 0, 2}, {0, 1, 1}, {0, 2, 2}, {1, 1, 3}};
  EXPECT_FALSE(t.lattice.bad(at135));
  EXPECT_EQ(t.counts.integer, 2);
  // The same tetrahedra scaled by 2^-3 and translated by a dyadic offset: still exact.
  Vec3d scaled[4];
  for (int i = 0; i < 4; ++i) scaled[i] = 0.125 * at30[i] + Vec3d{0.5, -0.25, 3.0};
  EXPECT_FALSE(t.lattice.bad(scaled));
  EXPECT_EQ(t.counts.integer, 3);
  // The filter cannot decide them; the rationals agree with the integers.
  for (const Vec3d* p : {at30, at135, static_cast<const Vec3d*>(scaled)}) {
    bool decided = true;
    t.lattice.bad_filter(p, &decided);
    EXPECT_FALSE(decided);
    EXPECT_FALSE(t.lattice.bad_rational(p));
  }
  EXPECT_EQ(t.counts.filter + t.counts.rational, 0);
}

TEST(RefineQualityTest, FilterDecidesAWellShapedTetrahedronOffTheGrid) {
  Tester t;
  // 70.53°, ratio √(3/8); scaled by 0.1 (not dyadic: no common grid within 61 bits).
  const Vec3d regular[4] = {{0, 0, 0}, {0, 0.1, 0.1}, {0.1, 0, 0.1}, {0.1, 0.1, 0}};
  bool decided = true;
  t.lattice.bad_integer(regular, &decided);
  EXPECT_FALSE(decided);
  EXPECT_FALSE(t.lattice.bad(regular));
  EXPECT_EQ(t.counts.filter, 1);
  EXPECT_EQ(t.counts.integer + t.counts.rational, 0);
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

TEST(RefineQualityTest, IntegerBoundFollowsBeta) {
  Tester t;
  EXPECT_EQ(t.lattice.max_diff_bits(), 14);  // 8·14 + 11 + 3 ≤ 127 (5, 4 have 3 bits)
  EXPECT_EQ(t.input.max_diff_bits(), 12);    // 8·12 + 11 + 15 ≤ 127 (29241 has 15 bits)
  EXPECT_THROW(QualityTester(0, 1, nullptr), std::invalid_argument);
}

// Integers, filter (when certain) and rationals agree: random small lattice tetrahedra at
// several scales (many sit on a threshold), and tetrahedra with coordinates at the corners
// of [−2^(B−1), 2^(B−1) − 1]³ translated by 2^40 — coordinate differences up to 2^B − 1, the
// largest the integer evaluation accepts, where an overflow would show as disagreement.
TEST(RefineQualityTest, EvaluationsAgree) {
  Tester t;
  std::mt19937_64 rng(5);
  int64_t filter = 0, bad = 0, n = 0;
  for (const QualityTester* q : {&t.lattice, &t.input}) {
    const int64_t h = int64_t(1) << (q->max_diff_bits() - 1);
    std::uniform_int_distribution<int64_t> small(-3, 3), jitter(0, 3), coin(0, 1);
    for (int it = 0; it < 4000; ++it) {
      const bool extreme = it % 4 == 0;
      const double scale = std::ldexp(1.0, int(rng() % 9) - 6);  // 2^-6 .. 2^2
      Vec3d p[4];
      for (auto& v : p)
        for (int a = 0; a < 3; ++a)
          v[a] = extreme ? 0x1p40 + double(coin(rng) ? h - 1 - jitter(rng) : -h + jitter(rng)) : scale * double(small(rng)) + 0.375 * a;
      bool di = false, df = false;
      const bool ri = q->bad_integer(p, &di);
      const bool rf = q->bad_filter(p, &df);
      const bool rr = q->bad_rational(p);
      ASSERT_TRUE(di) << "a lattice tetrahedron the integer evaluation does not accept";
      EXPECT_EQ(ri, rr);
      if (df) {
        EXPECT_EQ(rf, rr);
        ++filter;
      }
      bad += rr, ++n;
    }
    // One more bit of coordinate difference: the integer evaluation declines.
    const Vec3d p[4] = {{0, 0, 0}, {double(2 * h), 0, 0}, {0, 1, 0}, {0, 0, 1}};
    bool di = true;
    q->bad_integer(p, &di);
    EXPECT_FALSE(di);
  }
  EXPECT_GT(filter, 0);
  EXPECT_GT(bad, 0);
  EXPECT_LT(bad, n);
}

}  // namespace
