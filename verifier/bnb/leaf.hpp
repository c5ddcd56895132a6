// What a branch-and-bound search tells its observer: every part of the root box it closed,
// the test that closed it and the data a checker needs to re-check that test.
//
// The unit of closure is (region, component): a problem may bound several functions
// ("components": Theorem 14's tetrahedra) over one box and drop each from the search where
// it is settled; a problem with one function uses component 0. For every component the
// regions of its leaves tile the root box exactly (no gap, no overlap: see box.hpp), which
// a checker verifies before it re-checks any leaf.
//
// A leaf's claim is about its `region`. Its test ran on `box`: the region with every pinned
// dimension collapsed to the face it was pinned to. A pin (dim, face, derivative_sign) is a
// monotonicity step: the objective's partial derivative in `dim` has the recorded sign over
// the region with the earlier pins already collapsed, so its extreme over the region lies
// on that face. To re-check a leaf: re-prove each pin's sign in order, then the closing
// test on `box`.
#pragma once
#include <array>
#include <cstdint>
#include <limits>

#include "verifier/bnb/box.hpp"

namespace certimesh::verifier::bnb {

// Which test closed a leaf (for Conjunction: the sub-tests are in the evidence).
enum class Closure : uint8_t {
  ThresholdSign,     // a sign test proves the objective on the right side of the threshold
                     // over the box (the angle problems: sin t·x − cos t·y ≤ 0); bound = t
  TrivialThreshold,  // the threshold is beyond every value the objective can take; bound = t
  EnclosureBound,    // the objective's enclosure over the box (naive ∩ mean-value form) is
                     // within the threshold; bound = its proven endpoint
  QueuedBound,       // best-first: the bound computed when the node was queued is within the
                     // threshold reached since; bound = that bound (the node's key)
  Conjunction,       // every part of the objective closed by its own test, listed in the
                     // evidence (Theorem 14's six edges)
  ExactCorner,       // (part) monotone towards a corner of the closed root, decided exactly there
  ExactSegment,      // (part) monotone but in one coordinate: decided exactly along a root edge
  Counterexample,    // (part) the statement fails at a point of the box (closed as failed)
  BoundAsIs,         // out of budget or resolution: bounded by the enclosure as it is;
                     // bound = that (looser, still proven) endpoint
  Degenerate,        // out of budget or resolution and the enclosure is unusable (a flat
                     // simplex): bound = the trivial bound
  Undecided,         // out of budget or resolution: recorded undecided (bound = the enclosure
                     // endpoint where the problem has one, else NaN)
};

constexpr const char* closure_name(Closure c) {
  switch (c) {
    case Closure::ThresholdSign: return "threshold-sign";
    case Closure::TrivialThreshold: return "trivial-threshold";
    case Closure::EnclosureBound: return "enclosure-bound";
    case Closure::QueuedBound: return "queued-bound";
    case Closure::Conjunction: return "conjunction";
    case Closure::ExactCorner: return "exact-corner";
    case Closure::ExactSegment: return "exact-segment";
    case Closure::Counterexample: return "counterexample";
    case Closure::BoundAsIs: return "bound-as-is";
    case Closure::Degenerate: return "degenerate";
    case Closure::Undecided: return "undecided";
  }
  return "?";
}

// Why a box was closed without its test succeeding.
enum class Exhaustion : uint8_t {
  None,        // its test closed it
  BoxBudget,   // Settings::max_boxes boxes were evaluated
  Resolution,  // no dimension may be split any more (max_depth or min_width reached)
};

constexpr const char* exhaustion_name(Exhaustion e) {
  switch (e) {
    case Exhaustion::None: return "none";
    case Exhaustion::BoxBudget: return "box-budget";
    case Exhaustion::Resolution: return "resolution";
  }
  return "?";
}

struct Pin {
  uint8_t dim = 0;
  bool high_face = false;      // collapsed to hi[dim] (else lo[dim])
  int8_t derivative_sign = 0;  // +1 or −1: the sign proven for ∂objective/∂x_dim
};

// The pins of a node, in the order applied (each dimension at most once).
template <int N>
struct PinTrail {
  std::array<Pin, N> pin{};
  uint8_t count = 0;
  const Pin* begin() const { return pin.data(); }
  const Pin* end() const { return pin.data() + count; }
};

struct NoEvidence {};

template <int N, class Evidence = NoEvidence>
struct Leaf {
  const Box<N>& region;            // the part of the root this leaf answers for
  const Box<N>& box;               // where the closing test ran (region, pins collapsed)
  const PinTrail<N>& pins;
  const std::array<int, N>& depth;  // halvings of each dimension from the root
  int component = 0;
  Closure closure = Closure::EnclosureBound;
  Exhaustion exhaustion = Exhaustion::None;
  double bound = std::numeric_limits<double>::quiet_NaN();  // what the closure proves (see Closure)
  const Evidence& evidence;
};

// The observer a search takes by default: no call, no leaf built (zero cost).
struct NoObserver {
  static constexpr bool kObserves = false;
  template <class L>
  void closed(const L&) {}
};

// A type-erased observer, for the non-template entry points (solve_angle, prove_theorem14):
// one virtual call per leaf.
template <int N, class Evidence = NoEvidence>
struct LeafObserver {
  static constexpr bool kObserves = true;
  virtual ~LeafObserver() = default;
  virtual void closed(const Leaf<N, Evidence>& leaf) = 0;
};

// Whether an observer type wants leaves (any type without kObserves = false does).
template <class O>
constexpr bool observes() {
  if constexpr (requires { O::kObserves; }) return O::kObserves;
  else return true;
}

}  // namespace certimesh::verifier::bnb
