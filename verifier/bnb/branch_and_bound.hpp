// The branch-and-bound engine of every proof search in the verifier (the angle problems of
// Tables 3.2/3.3, Theorem 14's objectives and its 30° statement): one traversal, one split
// rule, one budget, one place where every closed part of the box is reported.
//
// ---------------------------------------------------------------------------------------
// WHAT run() GUARANTEES
// ---------------------------------------------------------------------------------------
//  * Coverage. The nodes run() hands to the problem form a bisection tree of the root: the
//    children's regions tile their parent's exactly (box.hpp: both halves share the double
//    split point), and a node that is not split is closed or exhausted. So when the problem
//    closes each component once on every path from the root — where it drops it from a
//    node (evaluate, still_open) or at exhaustion — the closures' regions of each component
//    tile the root exactly, and its statement holds over the whole root except on the
//    regions closed Undecided. The tests check this tiling for every problem.
//  * Termination. Every evaluated node is closed, or split into proper halves, or handed
//    to the problem's exhausted() hook: once Settings::max_boxes boxes were evaluated
//    (Exhaustion::BoxBudget), or when no dimension may be split (Exhaustion::Resolution:
//    every splittable dimension has reached max_depth halvings, or width <= min_width, or
//    has no double strictly between its ends).
//  * Exhaustion policy. exhausted() must close every component it leaves with
//    Closure::BoundAsIs / Degenerate (OnExhausted::BoundAsIs: the result stays a proven,
//    looser bound) or Closure::Undecided (OnExhausted::RecordUndecided: the result proves
//    nothing about that box); a closure of another kind there, or of these kinds
//    elsewhere, throws std::logic_error.
//  * Determinism. run() is sequential and uses no global state: for the same problem
//    (same answers from its hooks) it evaluates the same boxes in the same order, whatever
//    the thread count of the caller. Parallelism is over independent searches
//    (verifier/parallel_for.hpp), each with its own problem and observer, results written
//    by index. Best-first ties are broken by the standard heap algorithm on the key alone
//    (push_heap/pop_heap, as std::priority_queue): deterministic for one standard library.
//  * Observation. Observer::closed(Leaf) is called once per closure, with the data in
//    leaf.hpp; the observer cannot change the search. With NoObserver nothing is built.
//
// What run() does NOT guarantee: the soundness of a closing test (that is the problem's
// interval arithmetic), nor that a problem reports every component it drops.
//
// ---------------------------------------------------------------------------------------
// THE SEARCH
// ---------------------------------------------------------------------------------------
//  Order::DepthFirst: a stack; a node is evaluated when it is taken (so the tests see the
//    incumbent as improved by every box before it). Children are pushed in child order,
//    so the last child is taken first.
//  Order::BestFirst: a max-heap on Node::key; a node is evaluated when it is created (its
//    key is its bound), and re-tested by still_open() when it is taken (the incumbent may
//    have improved since).
//  Taking a node that stays open: if max_boxes boxes were evaluated, exhausted(BoxBudget);
//    else choose the dimensions to split (SplitRule; a pinned dimension, a point of the box,
//    is never split); none: exhausted(Resolution); else bisect each chosen dimension at its
//    midpoint (box.hpp) and create the 2^k children in child order: codes c = 0 … 2^N − 1
//    whose set bits are all chosen dimensions, increasing; child c takes the upper half of
//    dimension d iff bit d of c is set. A child inherits the node's region and box halves,
//    depths (+1 in split dimensions), pins and state.
//  Settings::max_boxes counts evaluations (the number reported as Stats::boxes); the nodes
//    already created when it is reached are each still evaluated (depth-first) or re-tested
//    (best-first) once, then exhausted, so Stats::boxes may exceed it by the open frontier.
//
// ---------------------------------------------------------------------------------------
// THE PROBLEM (a class P with)
// ---------------------------------------------------------------------------------------
//   static constexpr int kDims;       dimension N of the box (1..8)
//   using State = ...;                per-node data copied to the children (e.g. the list of
//                                     components still open); default-constructible
//   using Evidence = ...;             per-closure data for the observer (bnb::NoEvidence)
//   template <class C> bool evaluate(Node<N, State>& node, C& closer);
//       Tests the node's open components on node.box; closes each settled one with
//       closer.close(component, closure, bound, evidence); may pin dimensions first
//       (node.pin, which shrinks node.box to a face); sets node.key (best-first). Returns
//       whether a component stays open.
//   template <class C> void exhausted(Node<N, State>& node, Exhaustion why, C& closer);
//       Closes every open component as the policy says (see above). Depth-first: called
//       right after evaluate() of the same node, so it may reuse that evaluation.
//   template <class C> bool still_open(Node<N, State>& node, C& closer);   (best-first)
//       Re-tests a queued node against the current incumbent; closes what it settles.
//   unsigned split_mask(const Node<N, State>& node, const Settings&);  (SplitRule::ByProblem)
//       The dimensions to bisect (bit i: dimension i); 0: exhausted(Resolution).
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "verifier/bnb/box.hpp"
#include "verifier/bnb/leaf.hpp"

namespace certimesh::verifier::bnb {

enum class Order : uint8_t { DepthFirst, BestFirst };

enum class SplitRule : uint8_t {
  AllFreeDims,  // bisect every dimension of positive width (2^k children); the box is at its
                // resolution once no dimension is wider than min_width
  WidestDim,    // bisect the widest dimension wider than min_width (the first of equals)
  ByProblem,    // P::split_mask decides
};

enum class OnExhausted : uint8_t { BoundAsIs, RecordUndecided };

struct Settings {
  Order order = Order::DepthFirst;
  SplitRule split = SplitRule::AllFreeDims;
  int64_t max_boxes = std::numeric_limits<int64_t>::max();  // evaluations before BoxBudget
  int max_depth = std::numeric_limits<int>::max();          // halvings of one dimension
  double min_width = 0;                                     // a dimension this narrow is not split
  OnExhausted on_exhausted = OnExhausted::RecordUndecided;
};

template <int N, class State>
struct Node {
  Box<N> region;             // the part of the root this node answers for
  Box<N> box;                // region with the pinned dimensions collapsed: where tests run
  std::array<int, N> depth{};
  PinTrail<N> pins;
  double key = -std::numeric_limits<double>::infinity();  // best-first priority (largest first)
  State state{};

  // The objective's derivative in `dim` has the proven sign `derivative_sign` over `box`,
  // so its extreme over the region lies on one face: tests continue on that face.
  void pin(int dim, int derivative_sign, bool high_face) {
    if (box.is_point(dim)) throw std::logic_error("bnb::Node::pin: dimension already a point");
    if (high_face) box.lo[dim] = box.hi[dim];
    else box.hi[dim] = box.lo[dim];
    pins.pin[pins.count++] = Pin{uint8_t(dim), high_face, int8_t(derivative_sign)};
  }
};

struct Stats {
  int64_t boxes = 0;      // evaluations
  int64_t closures = 0;   // Closer::close calls (= leaves observed)
  int64_t exhausted = 0;  // nodes handed to exhausted()
};

// The problem's handle on the node being evaluated: close(...) settles a component over
// the node's region and reports it to the observer.
template <class NodeT, class Observer, class Evidence>
class Closer {
 public:
  static constexpr int N = decltype(NodeT::region)::dims;
  Closer(const NodeT& node, Observer& obs, Stats& stats, Exhaustion why = Exhaustion::None,
         OnExhausted policy = OnExhausted::RecordUndecided)
      : node_(node), obs_(obs), stats_(stats), why_(why), policy_(policy) {}

  void close(int component, Closure closure, double bound = std::numeric_limits<double>::quiet_NaN(),
             const Evidence& evidence = Evidence{}) {
    if (!allowed(closure)) throw std::logic_error(std::string("bnb: closure ") + closure_name(closure) + " not allowed here");
    ++stats_.closures;
    if constexpr (observes<Observer>())
      obs_.closed(Leaf<N, Evidence>{node_.region, node_.box, node_.pins, node_.depth, component, closure, why_, bound, evidence});
  }
  Exhaustion exhaustion() const { return why_; }

 private:
  bool allowed(Closure c) const {
    const bool exhaustion_kind = c == Closure::BoundAsIs || c == Closure::Degenerate || c == Closure::Undecided;
    if (why_ == Exhaustion::None) return !exhaustion_kind;
    return policy_ == OnExhausted::BoundAsIs ? c == Closure::BoundAsIs || c == Closure::Degenerate : c == Closure::Undecided;
  }
  const NodeT& node_;
  Observer& obs_;
  Stats& stats_;
  Exhaustion why_;
  OnExhausted policy_;
};

namespace detail {

template <class P, class Observer>
class Search {
 public:
  static constexpr int N = P::kDims;
  using NodeT = Node<N, typename P::State>;
  using CloserT = Closer<NodeT, Observer, typename P::Evidence>;

  Search(P& p, const Settings& s, Observer& obs) : p_(p), s_(s), obs_(obs) {}

  Stats run(const Box<N>& root, typename P::State&& root_state) {
    NodeT r;
    r.region = r.box = root;
    r.state = std::move(root_state);
    if (s_.order == Order::DepthFirst) depth_first(std::move(r));
    else if constexpr (requires(NodeT& n, CloserT& c) { p_.still_open(n, c); }) best_first(std::move(r));
    else throw std::logic_error("bnb: Order::BestFirst needs P::still_open");
    return stats_;
  }

 private:
  void depth_first(NodeT&& root) {
    work_.push_back(std::move(root));
    while (!work_.empty()) {
      NodeT n = std::move(work_.back());
      work_.pop_back();
      if (!evaluate(n)) continue;
      expand(n, [&](NodeT&& c) { work_.push_back(std::move(c)); });
    }
  }
  void best_first(NodeT&& root) {
    const auto less = [](const NodeT& a, const NodeT& b) { return a.key < b.key; };
    const auto push = [&](NodeT&& c) {
      if (!evaluate(c)) return;
      work_.push_back(std::move(c));
      std::push_heap(work_.begin(), work_.end(), less);
    };
    push(std::move(root));
    while (!work_.empty()) {
      std::pop_heap(work_.begin(), work_.end(), less);
      NodeT n = std::move(work_.back());
      work_.pop_back();
      CloserT c(n, obs_, stats_);
      if (!p_.still_open(n, c)) continue;
      expand(n, push);
    }
  }
  bool evaluate(NodeT& n) {
    ++stats_.boxes;
    CloserT c(n, obs_, stats_);
    return p_.evaluate(n, c);
  }
  void exhaust(NodeT& n, Exhaustion why) {
    ++stats_.exhausted;
    CloserT c(n, obs_, stats_, why, s_.on_exhausted);
    p_.exhausted(n, why, c);
  }
  bool splittable(const NodeT& n, int i) const { return !n.box.is_point(i) && n.depth[i] < s_.max_depth && n.box.can_bisect(i); }
  unsigned split_mask(const NodeT& n) const {
    switch (s_.split) {
      case SplitRule::AllFreeDims: {
        unsigned mask = 0;
        bool wide = false;
        for (int i = 0; i < N; ++i) {
          if (!splittable(n, i)) continue;
          mask |= 1u << i;
          wide |= n.box.width(i) > s_.min_width;
        }
        return wide ? mask : 0u;
      }
      case SplitRule::WidestDim: {
        int axis = -1;
        double wmax = -1;
        for (int i = 0; i < N; ++i)
          if (splittable(n, i) && n.box.width(i) > s_.min_width && n.box.width(i) > wmax) {
            wmax = n.box.width(i);
            axis = i;
          }
        return axis < 0 ? 0u : 1u << axis;
      }
      case SplitRule::ByProblem:
        if constexpr (requires { p_.split_mask(n, s_); }) return p_.split_mask(n, s_);
        else throw std::logic_error("bnb: SplitRule::ByProblem needs P::split_mask");
    }
    return 0;
  }
  template <class Push>
  void expand(NodeT& n, Push&& push) {
    if (stats_.boxes >= s_.max_boxes) return exhaust(n, Exhaustion::BoxBudget);
    const unsigned mask = split_mask(n);
    if (mask == 0) return exhaust(n, Exhaustion::Resolution);
    std::array<double, N> mid{};
    for (int i = 0; i < N; ++i)
      if (mask >> i & 1) mid[i] = n.box.midpoint(i);
    for (unsigned code = 0; code < (1u << N); ++code) {
      if (code & ~mask) continue;
      NodeT c = n;
      for (int i = 0; i < N; ++i) {
        if (!(mask >> i & 1)) continue;
        const bool upper = code >> i & 1;
        c.region = c.region.half(i, mid[i], upper);
        c.box = c.box.half(i, mid[i], upper);
        ++c.depth[i];
      }
      push(std::move(c));
    }
  }

  P& p_;
  const Settings& s_;
  Observer& obs_;
  Stats stats_;
  std::vector<NodeT> work_;
};

}  // namespace detail

// Runs the search of `problem` over `root` (see the header comment).
template <class P, class Observer>
Stats run(P& problem, const Box<P::kDims>& root, typename P::State root_state, const Settings& settings, Observer& observer) {
  return detail::Search<P, Observer>(problem, settings, observer).run(root, std::move(root_state));
}
template <class P>
Stats run(P& problem, const Box<P::kDims>& root, typename P::State root_state, const Settings& settings) {
  NoObserver none;
  return run(problem, root, std::move(root_state), settings, none);
}
// With an optional observer: null runs the unobserved search (no leaf is built).
template <class P, class Observer>
Stats run(P& problem, const Box<P::kDims>& root, typename P::State root_state, const Settings& settings, Observer* observer) {
  if (observer) return run(problem, root, std::move(root_state), settings, *observer);
  return run(problem, root, std::move(root_state), settings);
}

}  // namespace certimesh::verifier::bnb
