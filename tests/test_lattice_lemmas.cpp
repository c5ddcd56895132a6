// Lemmas 11 and 12 (verifier/lattice/lemma11.hpp, lemma12.hpp): proven, with the bound
// attainers of Fig. 4.4, and planted bad tetrahedra reported as counterexamples.
#include <gtest/gtest.h>

#include "verifier/lattice/lemma12.hpp"

namespace {
using namespace certimesh;
using namespace certimesh::verifier::lattice;

TEST(LatticeLemma11, Holds) {
  const auto r = prove_lemma11();
  EXPECT_TRUE(r.holds());
  EXPECT_EQ(r.max_radius2, Ratio::make(5, 4));
  EXPECT_GT(r.stats.tetrahedra, 0);
  EXPECT_EQ(r.min_dihedral.str(), "30.0000");
  EXPECT_EQ(r.max_dihedral.str(), "135.0000");
  // Fig. 4.4: exactly the first two tetrahedra of Table 4.1 attain a bound.
  ASSERT_EQ(r.attaining.size(), 2u);
  const Tet row1{{Vec3i{0, 0, 0}, Vec3i{0, 0, 1}, Vec3i{0, 2, 0}, Vec3i{1, 1, 1}}};
  const Tet row2{{Vec3i{0, 0, 1}, Vec3i{0, 1, 2}, Vec3i{0, 2, 1}, Vec3i{1, 1, 0}}};
  int found = 0;
  for (const auto& a : r.attaining) found += congruence_key(a.example) == congruence_key(row1) || congruence_key(a.example) == congruence_key(row2);
  EXPECT_EQ(found, 2);
}

TEST(LatticeLemma11, SameOnDoubledGrid) {
  Lemma11Options o;
  o.unit = -1;
  const auto r = prove_lemma11(o);
  EXPECT_TRUE(r.holds());
  EXPECT_EQ(r.stats.tetrahedra, prove_lemma11().stats.tetrahedra);
}

TEST(LatticeLemma11, PlantedSliverIsACounterexample) {
  Lemma11Options o;
  o.unit = -1;  // doubled grid: (1,1,½) is representable
  o.planted.push_back(Tet{{Vec3i{0, 0, 0}, Vec3i{2, 0, 0}, Vec3i{0, 2, 0}, Vec3i{2, 2, 1}}});
  const auto r = prove_lemma11(o);
  EXPECT_FALSE(r.holds());
  ASSERT_FALSE(r.counterexamples.empty());
  EXPECT_EQ(r.counterexamples.front().tet.v[3], (Vec3i{2, 2, 1}));
}

TEST(LatticeLemma11, LowerThresholdWouldFail) {
  // A radius bound just above √5/2's class boundary is not what the lemma states; with
  // the SC_1 covering radius √3 the statement is false (the enumeration finds slivers).
  Lemma11Options o;
  o.max_radius2 = Ratio::make(3, 1);
  EXPECT_FALSE(prove_lemma11(o).holds());
}

TEST(LatticeLemma12, Holds) {
  const auto r = prove_lemma12();
  EXPECT_TRUE(r.holds());
  EXPECT_EQ(r.max_radius2, Ratio::make(3, 1));  // (√3/2)² on the doubled grid
  EXPECT_GT(r.bad_angle, 0);
}

TEST(LatticeLemma12, PlantedEmptySliverIsACounterexample) {
  // Half-integer (non-lattice) points on the sphere of doubled radius √2 around the BCC
  // point (½,½,½): no SC_0 point is inside, and some of their tetrahedra have bad angles.
  std::vector<Vec3i> on;
  for (int x = 0; x <= 2; ++x)
    for (int y = 0; y <= 2; ++y)
      for (int z = 0; z <= 2; ++z)
        if ((x - 1) * (x - 1) + (y - 1) * (y - 1) + (z - 1) * (z - 1) == 2) on.push_back({x, y, z});
  Lemma12Options o;
  for (size_t a = 0; a < on.size(); ++a)
    for (size_t b = a + 1; b < on.size(); ++b)
      for (size_t c = b + 1; c < on.size(); ++c)
        for (size_t d = c + 1; d < on.size(); ++d) o.planted.push_back(Tet{{on[a], on[b], on[c], on[d]}});
  const auto r = prove_lemma12(o);
  EXPECT_FALSE(r.holds());
}

}  // namespace
