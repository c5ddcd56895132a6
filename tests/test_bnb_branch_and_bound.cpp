// The branch-and-bound engine (verifier/bnb) on small synthetic problems: the leaves tile the
// root exactly in both orders and every split rule, counts under budget and resolution
// exhaustion, best-first order, pins, several components, five dimensions, the exhaustion
// policy, exact dyadic leaves, and results independent of the observer and thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>

#include "support_bnb_tiling.hpp"
#include "verifier/bnb/branch_and_bound.hpp"
#include "verifier/parallel_for.hpp"

using namespace certimesh::verifier::bnb;
using certimesh::test::LeafRecorder;
using certimesh::test::tiles;
using certimesh::verifier::parallel_for;

namespace {

template <int N>
Box<N> unit_box() {
  Box<N> b;
  for (int i = 0; i < N; ++i) b.lo[i] = 0, b.hi[i] = 1;
  return b;
}

// "The box does not contain the point a" (a not dyadic, so never on a split): every box
// but one per level closes; the one containing a is split until the budget or resolution.
template <int N>
struct AvoidPoint {
  static constexpr int kDims = N;
  struct State {};
  using Evidence = NoEvidence;
  std::array<double, N> a{};
  std::vector<Box<N>> evaluated;  // in evaluation order
  OnExhausted policy = OnExhausted::RecordUndecided;
  AvoidPoint() {
    for (int i = 0; i < N; ++i) a[i] = 1.0 / (3 + 2 * i);
  }
  bool contains_a(const Box<N>& b) const {
    for (int i = 0; i < N; ++i)
      if (a[i] < b.lo[i] || a[i] > b.hi[i]) return false;
    return true;
  }
  template <class C>
  bool evaluate(Node<N, State>& n, C& c) {
    evaluated.push_back(n.box);
    n.key = contains_a(n.box) ? 1 : 0;
    if (contains_a(n.box)) return true;
    c.close(0, Closure::EnclosureBound, 1.0);
    return false;
  }
  template <class C>
  bool still_open(Node<N, State>& n, C&) {
    return n.key > 0;
  }
  template <class C>
  void exhausted(Node<N, State>&, Exhaustion, C& c) {
    c.close(0, policy == OnExhausted::BoundAsIs ? Closure::BoundAsIs : Closure::Undecided, 0.0);
  }
};

// The one leaf closed by exhausted() (the tests below have one).
template <class Rec>
const auto& exhausted_leaf(const Rec& rec) {
  const auto it = std::find_if(rec.leaves.begin(), rec.leaves.end(), [](const auto& l) { return l.exhaustion != Exhaustion::None; });
  if (it == rec.leaves.end()) throw std::runtime_error("no exhausted leaf");
  return *it;
}

template <int N>
Settings settings(Order o, SplitRule r, int depth, int64_t boxes = std::numeric_limits<int64_t>::max()) {
  Settings s;
  s.order = o;
  s.split = r;
  s.max_depth = depth;
  s.max_boxes = boxes;
  return s;
}

TEST(BnbEngine, LeavesTileTheRootInBothOrdersAndSplitRules) {
  for (Order o : {Order::DepthFirst, Order::BestFirst})
    for (SplitRule r : {SplitRule::AllFreeDims, SplitRule::WidestDim}) {
      AvoidPoint<3> p;
      LeafRecorder<3> rec;
      const Stats st = run(p, unit_box<3>(), {}, settings<3>(o, r, 6), rec);
      EXPECT_TRUE(tiles(unit_box<3>(), rec.regions_by_component()[0])) << int(o) << int(r);
      EXPECT_EQ(st.closures, int64_t(rec.leaves.size()));
      EXPECT_EQ(st.boxes, int64_t(p.evaluated.size()));
      EXPECT_EQ(st.exhausted, 1);  // the box around a, at depth 6 in every dimension
      const auto& last = exhausted_leaf(rec);
      EXPECT_EQ(last.closure, Closure::Undecided);
      EXPECT_EQ(last.exhaustion, Exhaustion::Resolution);
      EXPECT_EQ(last.depth, (std::array<int, 3>{6, 6, 6}));
      // AllFreeDims: 8 children a level, one open; WidestDim: 2 children a halving.
      EXPECT_EQ(st.boxes, r == SplitRule::AllFreeDims ? 1 + 8 * 6 : 1 + 2 * 18);
    }
}

TEST(BnbEngine, BrokenTilingsAreDetected) {
  const Box<2> root = unit_box<2>();
  auto q = [](double a, double b, double c, double d) { return Box<2>{{a, c}, {b, d}}; };
  EXPECT_TRUE(tiles(root, {q(0, .5, 0, 1), q(.5, 1, 0, .5), q(.5, 1, .5, 1)}));
  EXPECT_FALSE(tiles(root, {q(0, .5, 0, 1), q(.5, 1, 0, .5)}));                      // gap
  EXPECT_FALSE(tiles(root, {q(0, .5, 0, 1), q(.25, 1, 0, .5), q(.5, 1, .5, 1)}));    // overlap
  EXPECT_FALSE(tiles(root, {q(0, .5, 0, 1), q(.5, 1, 0, 1), q(.5, 1, 0, 1)}));       // twice
  EXPECT_FALSE(tiles(root, {q(0, .5, 0, 1), q(.5, 1.5, 0, 1)}));                     // outside
}

TEST(BnbEngine, DepthFirstTakesTheLastChildFirst) {
  AvoidPoint<2> p;
  run(p, unit_box<2>(), {}, settings<2>(Order::DepthFirst, SplitRule::AllFreeDims, 2));
  ASSERT_GE(p.evaluated.size(), 5u);
  // After the root: child 3 (upper, upper), 2 (lower x, upper y), 1, then 0 (contains a).
  EXPECT_EQ(p.evaluated[1], (Box<2>{{.5, .5}, {1, 1}}));
  EXPECT_EQ(p.evaluated[2], (Box<2>{{0, .5}, {.5, 1}}));
  EXPECT_EQ(p.evaluated[3], (Box<2>{{.5, 0}, {1, .5}}));
  EXPECT_EQ(p.evaluated[4], (Box<2>{{0, 0}, {.5, .5}}));
}

TEST(BnbEngine, BoxBudgetCountsEvaluationsAndExhaustsTheFrontier) {
  // Depth first, 2-D: root (1), four children (5), a's child split (9 > 6): exhausted.
  for (OnExhausted policy : {OnExhausted::RecordUndecided, OnExhausted::BoundAsIs}) {
    AvoidPoint<2> p;
    p.policy = policy;
    LeafRecorder<2> rec;
    Settings s = settings<2>(Order::DepthFirst, SplitRule::AllFreeDims, 40, 6);
    s.on_exhausted = policy;
    const Stats st = run(p, unit_box<2>(), {}, s, rec);
    EXPECT_EQ(st.boxes, 9);
    EXPECT_EQ(st.exhausted, 1);
    EXPECT_EQ(exhausted_leaf(rec).exhaustion, Exhaustion::BoxBudget);
    EXPECT_EQ(exhausted_leaf(rec).closure, policy == OnExhausted::BoundAsIs ? Closure::BoundAsIs : Closure::Undecided);
    EXPECT_TRUE(tiles(unit_box<2>(), rec.regions_by_component()[0]));
  }
}

TEST(BnbEngine, ResolutionByMinWidth) {
  AvoidPoint<2> p;
  Settings s = settings<2>(Order::DepthFirst, SplitRule::AllFreeDims, std::numeric_limits<int>::max());
  s.min_width = 0.125;  // split while some side is wider than 1/8: three levels
  LeafRecorder<2> rec;
  const Stats st = run(p, unit_box<2>(), {}, s, rec);
  EXPECT_EQ(st.boxes, 1 + 4 * 3);
  EXPECT_EQ(exhausted_leaf(rec).region.width(0), 0.125);
  EXPECT_EQ(exhausted_leaf(rec).exhaustion, Exhaustion::Resolution);
}

TEST(BnbEngine, LeavesAreExactDyadicBoxes) {
  AvoidPoint<3> p;
  LeafRecorder<3> rec;
  run(p, unit_box<3>(), {}, settings<3>(Order::DepthFirst, SplitRule::WidestDim, 20), rec);
  for (const auto& l : rec.leaves)
    for (int i = 0; i < 3; ++i) {
      const double k = std::ldexp(l.region.lo[i], l.depth[i]);
      EXPECT_EQ(k, std::floor(k));
      EXPECT_EQ(l.region.width(i), std::ldexp(1.0, -l.depth[i]));
    }
}

// Maximise f(x) = x(1 − x) + y/8 on [0, 1]²: exact upper bound over a box, incumbent at box
// centres; a box closes once its bound is within tol of the incumbent.
struct Peak {
  static constexpr int kDims = 2;
  struct State {};
  using Evidence = NoEvidence;
  double W = -1, tol = 1e-3;
  std::vector<double> taken;  // keys of the nodes taken, in order
  static double f(double x, double y) { return x * (1 - x) + y / 8; }
  static double upper(const Box<2>& b) {
    const double x = std::clamp(0.5, b.lo[0], b.hi[0]);
    return f(x, b.hi[1]);
  }
  template <class C>
  bool evaluate(Node<2, State>& n, C& c) {
    W = std::max(W, f(n.box.midpoint(0), n.box.midpoint(1)));
    n.key = upper(n.box);
    if (n.key > W + tol) return true;
    c.close(0, Closure::EnclosureBound, n.key);
    return false;
  }
  template <class C>
  bool still_open(Node<2, State>& n, C& c) {
    taken.push_back(n.key);
    if (n.key > W + tol) return true;
    c.close(0, Closure::QueuedBound, n.key);
    return false;
  }
  template <class C>
  void exhausted(Node<2, State>& n, Exhaustion, C& c) {
    c.close(0, Closure::Undecided, n.key);
  }
};

TEST(BnbEngine, BestFirstTakesTheLargestKeyAndBoundsTheMaximum) {
  Peak bf, df;
  LeafRecorder<2> rb, rd;
  const Stats sb = run(bf, unit_box<2>(), {}, settings<2>(Order::BestFirst, SplitRule::WidestDim, 30), rb);
  const Stats sd = run(df, unit_box<2>(), {}, settings<2>(Order::DepthFirst, SplitRule::WidestDim, 30), rd);
  ASSERT_GT(bf.taken.size(), 3u);
  // Children's bounds never exceed their parent's: the keys come out in decreasing order.
  EXPECT_TRUE(std::is_sorted(bf.taken.rbegin(), bf.taken.rend()));
  for (auto* r : {&rb, &rd}) {
    EXPECT_TRUE(tiles(unit_box<2>(), r->regions_by_component()[0]));
    double ub = -1;
    for (const auto& l : r->leaves) ub = std::max(ub, l.bound);
    EXPECT_GE(ub, 0.375);           // the true maximum f(1/2, 1)
    EXPECT_LE(ub, 0.375 + 1e-3);    // within the tolerance
  }
  EXPECT_EQ(sb.exhausted, 0);
  EXPECT_EQ(sd.exhausted, 0);
}

// Minimise f(x) = x0 + (x1 − 1/3)² against the threshold 10^-3: increasing in x0, so x0
// is pinned to its low face at the root; the rest fails only near (0, 1/3).
struct Pinned {
  static constexpr int kDims = 2;
  struct State {};
  using Evidence = NoEvidence;
  template <class C>
  bool evaluate(Node<2, State>& n, C& c) {
    if (!n.box.is_point(0)) n.pin(0, +1, /*high_face=*/false);
    const double d = std::max({0.0, n.box.lo[1] - 1.0 / 3, 1.0 / 3 - n.box.hi[1]});
    if (n.box.lo[0] + d * d >= 1e-3) {
      c.close(0, Closure::ThresholdSign, 1e-3);
      return false;
    }
    return true;
  }
  template <class C>
  void exhausted(Node<2, State>&, Exhaustion, C& c) {
    c.close(0, Closure::BoundAsIs, 0.0);
  }
};

TEST(BnbEngine, PinsCollapseTheBoxNotTheRegion) {
  Pinned p;
  LeafRecorder<2> rec;
  Settings s = settings<2>(Order::DepthFirst, SplitRule::AllFreeDims, 12);
  s.on_exhausted = OnExhausted::BoundAsIs;
  run(p, unit_box<2>(), {}, s, rec);
  EXPECT_TRUE(tiles(unit_box<2>(), rec.regions_by_component()[0]));
  bool exhausted = false;
  for (const auto& l : rec.leaves) {
    ASSERT_EQ(l.pins.count, 1);
    EXPECT_EQ(l.pins.pin[0].dim, 0);
    EXPECT_FALSE(l.pins.pin[0].high_face);
    EXPECT_EQ(l.pins.pin[0].derivative_sign, 1);
    EXPECT_EQ(l.region.lo[0], 0.0);  // never split in x0 after the pin
    EXPECT_EQ(l.region.hi[0], 1.0);
    EXPECT_EQ(l.box.lo[0], 0.0);
    EXPECT_EQ(l.box.hi[0], 0.0);
    EXPECT_EQ(l.depth[0], 0);
    exhausted |= l.exhaustion == Exhaustion::Resolution;
  }
  EXPECT_TRUE(exhausted);
}

// Two components over one box: component 0 closes at depth 1, component 1 at depth 3; a
// node closes once both did.
struct TwoComponents {
  static constexpr int kDims = 1;
  struct State {
    std::vector<int> open{0, 1};
  };
  using Evidence = int;  // the depth it closed at
  template <class C>
  bool evaluate(Node<1, State>& n, C& c) {
    std::vector<int> keep;
    for (int k : n.state.open) {
      const bool closes = n.depth[0] >= (k == 0 ? 1 : 3);
      if (closes) c.close(k, Closure::EnclosureBound, 0.0, n.depth[0]);
      else keep.push_back(k);
    }
    n.state.open = keep;
    return !keep.empty();
  }
  template <class C>
  void exhausted(Node<1, State>& n, Exhaustion, C& c) {
    for (int k : n.state.open) c.close(k, Closure::Undecided);
  }
};

TEST(BnbEngine, EveryComponentTilesTheRoot) {
  TwoComponents p;
  LeafRecorder<1, int> rec;
  const Stats st = run(p, unit_box<1>(), {}, settings<1>(Order::DepthFirst, SplitRule::AllFreeDims, 10), rec);
  const auto by = rec.regions_by_component();
  ASSERT_EQ(by.size(), 2u);
  EXPECT_TRUE(tiles(unit_box<1>(), by.at(0)));
  EXPECT_TRUE(tiles(unit_box<1>(), by.at(1)));
  EXPECT_EQ(by.at(0).size(), 2u);  // [0, 1/2] and [1/2, 1], at depth 1
  EXPECT_EQ(by.at(1).size(), 8u);
  EXPECT_EQ(st.boxes, 1 + 2 + 4 + 8);
  for (const auto& l : rec.leaves) EXPECT_EQ(l.evidence, l.depth[0]);
}

// Splits only dimension 1 (SplitRule::ByProblem).
struct OnlySecondDim : AvoidPoint<2> {
  unsigned split_mask(const Node<2, State>& n, const Settings& s) const { return n.depth[1] < s.max_depth ? 2u : 0u; }
};

TEST(BnbEngine, ProblemDefinedSplit) {
  OnlySecondDim p;
  LeafRecorder<2> rec;
  run(p, unit_box<2>(), {}, settings<2>(Order::DepthFirst, SplitRule::ByProblem, 5), rec);
  EXPECT_TRUE(tiles(unit_box<2>(), rec.regions_by_component()[0]));
  for (const auto& l : rec.leaves) EXPECT_EQ(l.region.width(0), 1.0);
  EXPECT_EQ(rec.leaves.size(), 6u);
}

TEST(BnbEngine, FiveDimensions) {
  // The α search adds two interval parameters to the three of an angle problem.
  AvoidPoint<5> p;
  LeafRecorder<5> rec;
  const Stats st = run(p, unit_box<5>(), {}, settings<5>(Order::DepthFirst, SplitRule::AllFreeDims, 3), rec);
  EXPECT_EQ(st.boxes, 1 + 32 * 3);
  EXPECT_TRUE(tiles(unit_box<5>(), rec.regions_by_component()[0]));
}

// Closes with the wrong kind for the context.
struct WrongKinds : AvoidPoint<2> {
  bool undecided_in_evaluate = false;
  template <class C>
  bool evaluate(Node<2, State>& n, C& c) {
    if (undecided_in_evaluate) {
      c.close(0, Closure::Undecided);
      return false;
    }
    return AvoidPoint<2>::evaluate(n, c);
  }
  template <class C>
  void exhausted(Node<2, State>&, Exhaustion, C& c) {
    c.close(0, Closure::Undecided);  // under OnExhausted::BoundAsIs: not allowed
  }
};

TEST(BnbEngine, ExhaustionPolicyIsEnforced) {
  Settings s = settings<2>(Order::DepthFirst, SplitRule::AllFreeDims, 2);
  s.on_exhausted = OnExhausted::BoundAsIs;
  WrongKinds a;
  EXPECT_THROW(run(a, unit_box<2>(), {}, s), std::logic_error);
  WrongKinds b;
  b.undecided_in_evaluate = true;
  s.on_exhausted = OnExhausted::RecordUndecided;
  EXPECT_THROW(run(b, unit_box<2>(), {}, s), std::logic_error);
}

TEST(BnbEngine, ObserverAndThreadCountDoNotChangeTheSearch) {
  // Eight independent searches (different points a), on 1 and on 2 threads, with and
  // without an observer: the same boxes, in the same order, and the same leaves.
  const int n = 8;
  const auto solve = [&](int threads, bool observe) {
    std::vector<std::vector<Box<3>>> evaluated(n);
    std::vector<LeafRecorder<3>> rec(n);
    parallel_for(n, threads, [&](int64_t i) {
      AvoidPoint<3> p;
      p.a[0] = 1.0 / (3 + double(i));
      const Settings s = settings<3>(i % 2 ? Order::BestFirst : Order::DepthFirst, SplitRule::WidestDim, 8);
      if (observe) run(p, unit_box<3>(), {}, s, rec[i]);
      else run(p, unit_box<3>(), {}, s);
      evaluated[i] = p.evaluated;
    });
    return std::make_pair(evaluated, rec);
  };
  const auto [e1, r1] = solve(1, true);
  const auto [e2, r2] = solve(2, true);
  const auto [e0, r0] = solve(2, false);
  EXPECT_EQ(e1, e2);
  EXPECT_EQ(e1, e0);
  for (int i = 0; i < n; ++i) EXPECT_EQ(r1[i].leaves, r2[i].leaves);
}

}  // namespace
