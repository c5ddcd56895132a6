// The graded octree (thesis §3.5.2–3.5.4): the Continuation Condition, the extra leaves that
// protect half-pyramids and the Weak Balance Condition on hand-made leaf sets, each showing
// exactly what the rule adds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "geometry/errors.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/graded_octree.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/lattice_state.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

std::vector<Vec3i> sorted(const CubeSet& s) {
  std::vector<Vec3i> v(s.begin(), s.end());
  std::sort(v.begin(), v.end(), zyx_less);
  return v;
}

std::vector<Vec3i> sorted_v(std::vector<Vec3i> v) {
  std::sort(v.begin(), v.end(), zyx_less);
  return v;
}

// f = +1 except at the listed lattice points.
ProbeValues probes_with(std::vector<std::pair<Vec3i, double>> special) {
  return ProbeValues([special](const Vec3i& p) {
    for (const auto& [q, v] : special)
      if (q == p) return v;
    return 1.0;
  });
}

}  // namespace

TEST(GradedOctree, ContinuationConditionAroundANegativeCornerMakesAllEightCubesLeaves) {
  // One negative corner (2,2,2) of leaf 0: the face rule adds the leaves across the three
  // faces through it; the corner rule adds the same three; closing over the new leaves
  // gives every cube incident on that corner, and nothing else.
  for (double v : {-1.0, 0.0}) {
    auto f = probes_with({{{2, 2, 2}, v}});
    CubeSet leaves{{0, 0, 0}};
    EXPECT_EQ(enforce_continuation_condition(leaves, f), 7);
    std::vector<Vec3i> want;
    for (int k = 0; k < 8; ++k) want.push_back({k & 1, (k >> 1) & 1, (k >> 2) & 1});
    EXPECT_EQ(sorted(leaves), sorted_v(want)) << "corner value " << v;
  }
}

TEST(GradedOctree, ContinuationConditionForANegativeCentreAddsTheSixFaceNeighboursOnly) {
  // Centre negative, corners positive: every corner is opposite the centre, so the corner
  // rule adds the six face neighbours; their probes are all positive, so nothing more.
  auto f = probes_with({{{1, 1, 1}, -1.0}});
  CubeSet leaves{{0, 0, 0}};
  EXPECT_EQ(enforce_continuation_condition(leaves, f), 6);
  EXPECT_EQ(sorted(leaves), sorted_v({{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}));
}

TEST(GradedOctree, ContinuationConditionFaceRuleAlone) {
  // Centre zero... would trigger every corner; instead: a face with a zero corner and a
  // centre of the same sign as the other corners. The zero corner (0,0,0) counts as both
  // signs, so the three faces through it get leaves across (face rule) and the corner rule
  // adds the same three; closure then surrounds (0,0,0).
  auto f = probes_with({{{0, 0, 0}, 0.0}});
  CubeSet leaves{{0, 0, 0}};
  enforce_continuation_condition(leaves, f);
  EXPECT_EQ(leaves.size(), 8u);
  for (const Vec3i& c : leaves)
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(c[a] == 0 || c[a] == -1);
  // All-positive probes: the condition holds already.
  auto g = probes_with({});
  CubeSet one{{5, 5, 5}};
  EXPECT_EQ(enforce_continuation_condition(one, g), 0);
  // The range guard: a leaf outside the allowed range is an InputError, not a runaway.
  auto plane = ProbeValues([](const Vec3i& p) { return double(p.x) - 0.5; });
  CubeSet strip{{0, 0, 0}};
  CubeRange r;
  r.lo = {-3, -3, -3};
  r.hi = {3, 3, 3};
  EXPECT_THROW(enforce_continuation_condition(strip, plane, r), InputError);
}

TEST(GradedOctree, ExtraOctantsNeedAViolatedCentreAndTwoOppositeViolatedCornersOfAFace) {
  const CubeSet leaves{{0, 0, 0}};
  // Face +z of leaf 0 has corners (0,0,2), (2,0,2), (2,2,2), (0,2,2).
  EXPECT_EQ(extra_octants_for(leaves, {{1, 1, 1}, {0, 0, 2}, {2, 2, 2}}), std::vector<Vec3i>({{0, 0, 1}}));
  EXPECT_EQ(extra_octants_for(leaves, {{1, 1, 1}, {2, 0, 2}, {0, 2, 2}}), std::vector<Vec3i>({{0, 0, 1}}));
  // Adjacent (not opposite) corners, or no violated centre: nothing.
  EXPECT_TRUE(extra_octants_for(leaves, {{1, 1, 1}, {0, 0, 2}, {2, 0, 2}}).empty());
  EXPECT_TRUE(extra_octants_for(leaves, {{0, 0, 2}, {2, 2, 2}}).empty());
  // certimesh's diagonal rule: the opposite corners alone decide.
  EXPECT_EQ(extra_octants_for(leaves, {{0, 0, 2}, {2, 2, 2}}, false), std::vector<Vec3i>({{0, 0, 1}}));
  EXPECT_TRUE(extra_octants_for(leaves, {{1, 1, 1}, {0, 0, 2}, {2, 0, 2}}, false).empty());
  // Corners (0,0,0) and (2,2,0) are opposite on face −z, (0,0,0) and (2,0,2) on face −y,
  // (2,2,0) and (2,0,2) on face +x.
  EXPECT_EQ(extra_octants_for(leaves, {{1, 1, 1}, {0, 0, 0}, {2, 2, 0}, {2, 0, 2}}), sorted_v({{0, 0, -1}, {0, -1, 0}, {1, 0, 0}}));
  // Already a leaf across: nothing to add.
  EXPECT_TRUE(extra_octants_for(CubeSet{{0, 0, 0}, {0, 0, 1}}, {{1, 1, 1}, {0, 0, 2}, {2, 2, 2}}).empty());
}

TEST(GradedOctree, WeakBalanceRefinesTheCoarseOctantBesideASmallLeaf) {
  // Leaves 0 and (4,0,0): roots at level 2. Leaf (4,0,0)'s −x face (x = 8 doubled) lies on
  // the +x face of the level-2 octant 0, whose width is 4× the leaf's: its child (1,0,0) at
  // level 1, which contains those edges, must exist. Nothing else is added.
  const std::vector<Vec3i> leaves{{0, 0, 0}, {4, 0, 0}};
  OctreeOptions no_balance;
  no_balance.weak_balance = false;
  const GradedOctree raw(leaves, no_balance), balanced(leaves);
  ASSERT_EQ(raw.top_level(), 2);
  EXPECT_EQ(raw.sorted_level(1), sorted_v({{0, 0, 0}, {2, 0, 0}}));
  EXPECT_EQ(balanced.sorted_level(1), sorted_v({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}));
  EXPECT_EQ(balanced.sorted_level(2), raw.sorted_level(2));
  EXPECT_EQ(balanced.sorted_level(0), raw.sorted_level(0));
  EXPECT_EQ(balanced.stats().balance_added, 1);
  // A full block of leaves needs nothing.
  std::vector<Vec3i> block;
  for (int k = 0; k < 64; ++k) block.push_back({k & 3, (k >> 2) & 3, k >> 4});
  EXPECT_EQ(GradedOctree(block).stats().balance_added, 0);
}

TEST(GradedOctree, WeakBalanceCascadesAcrossLevels) {
  // Leaves 0 and (8,0,0): roots at level 3 (width 16 doubled). Leaf (8,0,0)'s −x face lies
  // on root 0's +x face: root 0 gets its level-2 child (1,0,0); that child (4× the leaf)
  // gets its level-1 child (3,0,0); that one is only 2× the leaf: the cascade stops.
  const std::vector<Vec3i> leaves{{0, 0, 0}, {8, 0, 0}};
  OctreeOptions raw_o;
  raw_o.weak_balance = false;
  const GradedOctree raw(leaves, raw_o), bal(leaves);
  ASSERT_EQ(bal.top_level(), 3);
  EXPECT_EQ(raw.sorted_level(2), sorted_v({{0, 0, 0}, {2, 0, 0}}));
  EXPECT_EQ(bal.sorted_level(2), sorted_v({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}));
  EXPECT_EQ(raw.sorted_level(1), sorted_v({{0, 0, 0}, {4, 0, 0}}));
  EXPECT_EQ(bal.sorted_level(1), sorted_v({{0, 0, 0}, {3, 0, 0}, {4, 0, 0}}));
  EXPECT_EQ(bal.sorted_level(0), raw.sorted_level(0));
  EXPECT_EQ(bal.stats().balance_added, 2);
}

TEST(GradedOctree, FromAFunctionFindsTheSurfaceAndStaysSparse) {
  const auto f = make_shape("sphere");
  StuffingOptions o;
  o.spacing = 0.05;
  Evaluator eval(*f);
  ProbeValues probes([&](const Vec3i& p) { return eval(Vec3d{0.5 * o.spacing * double(p.x), 0.5 * o.spacing * double(p.y), 0.5 * o.spacing * double(p.z)}); });
  const GradedOctree t = GradedOctree::from_function(*f, o, probes, eval);
  EXPECT_EQ(t.stats().domain_search, "continuation");
  // Every crossing cube of the sphere is a leaf: scan a slab and compare.
  ProbeValues check([&](const Vec3i& p) { return f->value(Vec3d{0.5 * o.spacing * double(p.x), 0.5 * o.spacing * double(p.y), 0.5 * o.spacing * double(p.z)}); });
  int64_t crossing = 0;
  for (int64_t y = -22; y <= 22; ++y)
    for (int64_t x = -22; x <= 22; ++x)
      if (crossing_cube({x, y, 0}, check)) {
        ++crossing;
        EXPECT_TRUE(t.has(0, {x, y, 0})) << x << "," << y;
      }
  EXPECT_GT(crossing, 100);
  // Sparse: probes ∝ the octree, far below the 2·41³ points of the bounding box.
  EXPECT_LT(double(probes.size()), 0.5 * 2 * 41.0 * 41 * 41);
  // Scan gives the same leaves.
  o.search = DomainSearch::Scan;
  Evaluator eval2(*f);
  ProbeValues probes2([&](const Vec3i& p) { return eval2(Vec3d{0.5 * o.spacing * double(p.x), 0.5 * o.spacing * double(p.y), 0.5 * o.spacing * double(p.z)}); });
  const GradedOctree s = GradedOctree::from_function(*f, o, probes2, eval2);
  EXPECT_EQ(s.sorted_level(0), t.sorted_level(0));
  EXPECT_EQ(s.stats().domain_search, "scan");
}

// The sphere with much larger declared bounds: the continuation's search range then holds
// more cubes than its visited bitset takes (2^28), so it keeps the visited cubes in a hash
// set instead.
struct WideBounds : CutFunction {
  const CutFunction& f;
  explicit WideBounds(const CutFunction& g) : f(g) {}
  double value(const Vec3d& p) const override { return f.value(p); }
  Box3 bounds() const override { return {{-40, -40, -40}, {40, 40, 40}}; }
  std::vector<Vec3d> seeds() const override { return f.seeds(); }
  std::string describe() const override { return "wide " + f.describe(); }
};

TEST(GradedOctree, VisitedCubesBeyondTheBitsetGiveTheSameOctree) {
  const auto f = make_shape("sphere");
  const WideBounds wide(*f);
  StuffingOptions o;
  o.spacing = 0.05;  // 1,605 cubes per axis in the wide range: 4.1e9 > 2^28
  const auto octree = [&](const CutFunction& g, size_t* evaluations) {
    Evaluator eval(g);
    ProbeValues probes([&](const Vec3i& p) { return g.value(Vec3d{0.5 * o.spacing * double(p.x), 0.5 * o.spacing * double(p.y), 0.5 * o.spacing * double(p.z)}); });
    GradedOctree t = GradedOctree::from_function(g, o, probes, eval);
    *evaluations = probes.size();
    return t;
  };
  size_t n_tight = 0, n_wide = 0;
  const GradedOctree tight = octree(*f, &n_tight), w = octree(wide, &n_wide);
  EXPECT_EQ(w.stats().domain_search, "continuation");
  ASSERT_EQ(w.top_level(), tight.top_level());
  for (int L = 0; L <= w.top_level(); ++L) EXPECT_EQ(w.sorted_level(L), tight.sorted_level(L)) << "level " << L;
  EXPECT_EQ(w.stats().crossing_cubes, tight.stats().crossing_cubes);
  EXPECT_EQ(n_wide, n_tight);  // the same cubes visited, the same probes
  EXPECT_GT(tight.leaf_count(), 1000);
}

TEST(GradedOctree, MaxLevelSplitsEveryCoarserOctantAndKeepsTheLeaves) {
  // Two leaves far apart: roots at level 4. With max_level 2 every octant above level 2 has
  // all eight children; the leaves are the same, and Weak Balance still adds what it needs.
  const std::vector<Vec3i> leaves{{0, 0, 0}, {17, 3, 9}};
  OctreeOptions capped;
  capped.max_level = 2;
  const GradedOctree free(leaves), t(leaves, capped);
  ASSERT_EQ(t.top_level(), free.top_level());
  ASSERT_GE(t.top_level(), 4);
  EXPECT_EQ(t.sorted_level(0), free.sorted_level(0));
  for (int L = 3; L <= t.top_level(); ++L)
    for (const Vec3i& k : t.level(L))
      for (int c = 0; c < 8; ++c) EXPECT_TRUE(t.has(L - 1, 2 * k + Vec3i{c & 1, (c >> 1) & 1, c >> 2})) << "level " << L;
  EXPECT_GT(t.stats().max_level_added, 0);
  EXPECT_EQ(free.stats().max_level_added, 0);
  // Every level-L octant of the free tree is one of the capped tree's.
  for (int L = 0; L <= t.top_level(); ++L)
    for (const Vec3i& k : free.level(L)) EXPECT_TRUE(t.has(L, k));
  // The memory guard: a deep tree split to level 1 would not fit a small limit.
  OctreeOptions tight = capped;
  tight.max_level = 1;
  tight.memory_limit_bytes = 1e4;
  EXPECT_THROW(GradedOctree(std::vector<Vec3i>{{0, 0, 0}, {1000, 0, 0}}, tight), InputError);
}

TEST(GradedOctree, GradingLayersSplitOctantsNearTheLeavesAndGrowWithN) {
  // Two leaves far apart: roots at level 5. Layers N: every level-L octant (L >= 2) within
  // N level-L keys of a leaf's level-L ancestor has all eight children; the leaves stay, and
  // each N's octree holds the previous one's.
  const std::vector<Vec3i> leaves{{0, 0, 0}, {37, 5, 19}};
  const GradedOctree free(leaves);
  ASSERT_GE(free.top_level(), 5);
  EXPECT_EQ(free.stats().grading_added, 0);
  const GradedOctree* previous = &free;
  std::vector<GradedOctree> trees;
  trees.reserve(3);
  for (int N : {1, 2, 3}) {
    OctreeOptions o;
    o.grading_layers = N;
    trees.emplace_back(leaves, o);
    const GradedOctree& t = trees.back();
    SCOPED_TRACE("N " + std::to_string(N));
    ASSERT_EQ(t.top_level(), free.top_level());
    EXPECT_EQ(t.sorted_level(0), free.sorted_level(0));
    EXPECT_GT(t.stats().grading_added, 0);
    EXPECT_GT(t.octant_count(), previous->octant_count());
    for (int L = 0; L <= t.top_level(); ++L)
      for (const Vec3i& k : previous->level(L)) EXPECT_TRUE(t.has(L, k)) << "level " << L;
    for (int L = 2; L <= t.top_level(); ++L)
      for (const Vec3i& k : t.level(L)) {
        bool near = false;
        for (const Vec3i& c : leaves)
          near |= std::abs((c.x >> L) - k.x) <= N && std::abs((c.y >> L) - k.y) <= N && std::abs((c.z >> L) - k.z) <= N;
        if (!near) continue;
        for (int c = 0; c < 8; ++c) EXPECT_TRUE(t.has(L - 1, 2 * k + Vec3i{c & 1, (c >> 1) & 1, c >> 2})) << "level " << L;
      }
    previous = &t;
  }
  OctreeOptions tight;
  tight.grading_layers = 64;
  tight.memory_limit_bytes = 1e4;
  EXPECT_THROW(GradedOctree(leaves, tight), InputError);
}

// ProbeValues::index_box changes only where ids are held: every point gets the id, and so
// the value and the place in the order of evaluation, it gets without a box, whether it is
// in the box or not, of one parity or mixed, and whether the box came before or after it.
TEST(GradedOctree, ProbeValuesInABoxGiveTheSameIdsAndValues) {
  const auto code = [](const Vec3i& p) { return double(p.x) + 1000.0 * double(p.y) + 1e6 * double(p.z); };
  std::vector<Vec3i> points;
  for (int64_t z = -7; z <= 9; ++z)
    for (int64_t y = -3; y <= 12; y += 3)
      for (int64_t x = -11; x <= 13; x += 2) points.push_back({x * ((z & 1) ? 1 : 3), y, z});  // some mixed parities, some far out
  for (size_t k = 0; k < points.size(); k += 7) points.push_back(points[k]);  // duplicates
  const std::vector<Vec3i> first(points.begin(), points.begin() + std::ptrdiff_t(points.size() / 3));
  ProbeValues plain(code), boxed(code), late(code);
  boxed.index_box({-8, -4, -6}, {9, 10, 8});
  std::vector<int32_t> ids_plain, ids_boxed, ids_late;
  plain.evaluate(first, &ids_plain);
  boxed.evaluate(first, &ids_boxed);
  late.evaluate(first, &ids_late);
  EXPECT_EQ(ids_boxed, ids_plain);
  late.index_box({-8, -4, -6}, {9, 10, 8});
  EXPECT_EQ(late.at({1, 1, 1}), plain.at({1, 1, 1}));  // at() of a new point, then evaluate()
  boxed.at({1, 1, 1});
  plain.evaluate(points, &ids_plain);
  boxed.evaluate(points, &ids_boxed);
  late.evaluate(points, &ids_late);
  EXPECT_EQ(ids_boxed, ids_plain);
  EXPECT_EQ(ids_late, ids_plain);
  ASSERT_EQ(boxed.size(), plain.size());
  EXPECT_LT(plain.size(), points.size());
  for (const Vec3i& p : points) {
    EXPECT_EQ(boxed.id(p), plain.id(p));
    EXPECT_EQ(late.id(p), plain.id(p));
    EXPECT_EQ(boxed.value(boxed.id(p)), code(p));
    EXPECT_EQ(boxed.known(p), code(p));
  }
  EXPECT_EQ(boxed.id({2, 2, 3}), -1);   // mixed parity, in the box, never evaluated
  EXPECT_EQ(boxed.id({0, 0, 0}), plain.id({0, 0, 0}));
  EXPECT_EQ(boxed.id({2, 4, 6}), -1);   // one parity, in the box, never evaluated
  EXPECT_THROW(boxed.known({2, 4, 6}), std::logic_error);
}

// zyx_ranks: a point's place in ascending (z, y, x) order, as std::sort gives it, for keys
// that share a word with their index (≤ 32 bits), keys of up to 63 bits, spans beyond the
// radix sort's (2^21: a comparison sort), a constant coordinate (a pass skipped), one point.
TEST(GradedOctree, ZyxRanksAreTheSortedPositions) {
  const auto expected = [](const std::vector<Vec3i>& p) {
    std::vector<int32_t> order(p.size()), rank(p.size());
    for (size_t i = 0; i < p.size(); ++i) order[i] = int32_t(i);
    std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) { return zyx_less(p[size_t(a)], p[size_t(b)]); });
    for (size_t r = 0; r < order.size(); ++r) rank[size_t(order[r])] = int32_t(r);
    return rank;
  };
  uint64_t state = 12345;
  const auto next = [&state](int64_t span) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return int64_t((state >> 20) % uint64_t(span));
  };
  for (const int64_t span : {int64_t(1), int64_t(7), int64_t(600), int64_t(1) << 20, int64_t(1) << 23}) {
    for (const bool flat : {false, true}) {
      PointIndex distinct;
      for (int k = 0; k < 3000; ++k) distinct.insert({next(span) - span / 3, next(span), flat ? 5 : next(span) - 2});
      const std::vector<Vec3i>& p = distinct.keys();
      EXPECT_EQ(zyx_ranks(p), expected(p)) << "span " << span << (flat ? ", z constant" : "");
      const std::vector<int32_t> order = zyx_order(p);
      for (size_t r = 1; r < order.size(); ++r) EXPECT_TRUE(zyx_less(p[size_t(order[r - 1])], p[size_t(order[r])]));
    }
  }
  EXPECT_EQ(zyx_ranks({{4, -9, 2}}), std::vector<int32_t>{0});
  EXPECT_TRUE(zyx_ranks({}).empty());
}

// enforce_continuation_condition with the first leaves' probe ids given (`known`) adds the
// leaves, in the order, that it adds looking them up; given from a later leaf on (`from`),
// the known ids are that leaf's and the next ones'.
TEST(GradedOctree, ContinuationConditionWithKnownProbeIdsAddsTheSameLeaves) {
  // A sphere of radius 4.3 leaf widths in doubled coordinates, its crossing cubes in scan order.
  const auto f = [](const Vec3i& p) { return double(p.x * p.x + p.y * p.y + p.z * p.z) - 74.0; };
  std::vector<Vec3i> crossing;
  ProbeValues scan(f);
  for (int64_t z = -6; z <= 5; ++z)
    for (int64_t y = -6; y <= 5; ++y)
      for (int64_t x = -6; x <= 5; ++x)
        if (crossing_cube({x, y, z}, scan)) crossing.push_back({x, y, z});
  ASSERT_GT(crossing.size(), 100u);
  // Only every other crossing cube: the condition then adds leaves.
  std::vector<Vec3i> seeds;
  for (size_t i = 0; i < crossing.size(); i += 2) seeds.push_back(crossing[i]);
  for (const size_t from : {size_t(0), size_t(7)}) {
    ProbeValues looked_up(f), given(f);
    CubeSet a(seeds.begin(), seeds.end()), b(seeds.begin(), seeds.end());
    LeafPoints ids;
    for (size_t i = from; i < seeds.size(); ++i) {
      std::vector<Vec3i> probes;
      for (int k = 0; k < kCubeProbes; ++k) probes.push_back(cube_probe(seeds[i], k));
      std::vector<int32_t> got;
      given.evaluate(probes, &got);
      looked_up.evaluate(probes, &got);  // the same points evaluated first in both
      ids.push_back({});
      std::copy(got.begin(), got.end(), ids.back().begin());
    }
    ids.resize(ids.size() - 3);  // the last leaves' ids not given: those are looked up
    const int64_t added_a = enforce_continuation_condition(a, looked_up, {}, false, from);
    const int64_t added_b = enforce_continuation_condition(b, given, {}, false, from, &ids);
    EXPECT_GT(added_a, 0);
    EXPECT_EQ(added_b, added_a) << "from " << from;
    EXPECT_EQ(b.keys(), a.keys()) << "from " << from;
    EXPECT_EQ(given.size(), looked_up.size());
  }
}
