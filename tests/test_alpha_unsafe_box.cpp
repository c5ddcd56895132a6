// The α search's unsafe-box test (verifier/alpha/unsafe_box.hpp): boxes wholly beyond the
// safe boundary α_long = 1/4 are unsafe, boxes below it and across it are not, and a box
// tested on the corners its enclosing box left gets the same verdict as on every corner.
#include <gtest/gtest.h>

#include "verifier/alpha/setting.hpp"
#include "verifier/alpha/unsafe_box.hpp"

using namespace certimesh;
using namespace certimesh::verifier::alpha;

namespace {

UnsafeBoxTest ordered_safe_test() {
  Setting s;
  s.safe = true;
  s.ordered_warping = true;
  return UnsafeBoxTest(spec_at(s, 0.25, 0.43));
}

}  // namespace

TEST(AlphaUnsafeBox, BeyondAQuarterIsUnsafeBelowAndAcrossItIsNot) {
  const UnsafeBoxTest t = ordered_safe_test();
  EXPECT_TRUE(t.test({{0.26, 0.42}, {0.27, 0.43}}).unsafe);
  EXPECT_FALSE(t.test({{0.24, 0.42}, {0.245, 0.43}}).unsafe);
  // Across 1/4 (its part ≤ 1/4 is safe) and up to it (the product is 0, not < 0, at 1/4).
  EXPECT_FALSE(t.test({{0.24, 0.42}, {0.26, 0.43}}).unsafe);
  EXPECT_FALSE(t.test({{0.245, 0.42}, {0.25, 0.43}}).unsafe);
}

TEST(AlphaUnsafeBox, AnEnclosingBoxsCornersGiveTheSameVerdicts) {
  const UnsafeBoxTest t = ordered_safe_test();
  const AlphaBox outer{{0.23999, 0.41978}, {0.25999, 0.43978}};  // bench/mpi-speedup.sh's region
  const UnsafeBoxTest::Verdict v = t.test(outer);
  ASSERT_FALSE(v.unsafe);
  ASSERT_TRUE(v.may_invert);
  // Most corners are ruled out for the whole region: that is what makes the search's tests cheap.
  EXPECT_LT(v.may_invert->size() * 20, t.corners());
  int unsafe = 0, safe = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 4; ++j) {
      const double w = 0.0025, h = 0.005;
      const AlphaBox b{{outer.lo[0] + i * w, outer.lo[1] + j * h}, {outer.lo[0] + (i + 1) * w, outer.lo[1] + (j + 1) * h}};
      const UnsafeBoxTest::Verdict every = t.test(b), inherited = t.test(b, v.may_invert);
      EXPECT_EQ(every.unsafe, inherited.unsafe) << b.str();
      ++(every.unsafe ? unsafe : safe);
      if (every.unsafe) continue;
      // A grandchild: tested on the child's corners, the same verdict again.
      const AlphaBox g{b.lo, {0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1])}};
      EXPECT_EQ(t.test(g).unsafe, t.test(g, inherited.may_invert).unsafe) << g.str();
    }
  EXPECT_GT(unsafe, 0);  // the region holds both kinds
  EXPECT_GT(safe, 0);
}

// The test on every corner shared over threads (and ranks: tests/mpi_search_alpha_identical.sh)
// is the sequential test's verdict, corner for corner, in the same order.
TEST(AlphaUnsafeBox, SharedOverThreadsIsTheSameVerdict) {
  const UnsafeBoxTest t = ordered_safe_test();
  for (const AlphaBox& b : {AlphaBox{{0.23999, 0.41978}, {0.25999, 0.43978}}, AlphaBox{{0.26, 0.42}, {0.27, 0.43}}}) {
    const UnsafeBoxTest::Verdict one = t.test(b), shared = t.test_shared(b, 2);
    ASSERT_EQ(one.unsafe, shared.unsafe) << b.str();
    if (one.unsafe) continue;
    ASSERT_EQ(one.may_invert->size(), shared.may_invert->size());
    for (size_t i = 0; i < one.may_invert->size(); ++i) {
      EXPECT_EQ((*one.may_invert)[i].placement, (*shared.may_invert)[i].placement);
      EXPECT_EQ((*one.may_invert)[i].ends, (*shared.may_invert)[i].ends);
    }
  }
}
