// A branch and bound's leaves kept as values. bnb::Leaf refers into the search's frontier,
// so an observer must take what it needs while the search runs; a LeafTape copies every
// leaf as it closes and replays them later, in the order they closed, into the observer
// that wants them. The prover uses it when the search runs on one MPI rank (or thread) and
// the certificate writer sits on another: the tape travels with the search's result
// (trivially copyable leaves, parallel/codec.hpp) and the writer sees exactly the calls it
// would have seen watching the search itself.
#pragma once
#include <array>
#include <type_traits>
#include <vector>

#include "verifier/bnb/leaf.hpp"

namespace certimesh::verifier::bnb {

template <int N>
struct StoredLeaf {
  Box<N> region, box;
  PinTrail<N> pins;
  std::array<int, N> depth{};
  int component = 0;
  Closure closure = Closure::EnclosureBound;
  Exhaustion exhaustion = Exhaustion::None;
  double bound = 0;
};

// Leaves without evidence only (the angle problems' leaves carry none).
template <int N>
class LeafTape final : public LeafObserver<N> {
 public:
  void closed(const Leaf<N>& l) override { leaves.push_back({l.region, l.box, l.pins, l.depth, l.component, l.closure, l.exhaustion, l.bound}); }
  void replay(LeafObserver<N>& to) const {
    const NoEvidence none;
    for (const StoredLeaf<N>& s : leaves) to.closed(Leaf<N>{s.region, s.box, s.pins, s.depth, s.component, s.closure, s.exhaustion, s.bound, none});
  }
  std::vector<StoredLeaf<N>> leaves;
};

static_assert(std::is_trivially_copyable_v<StoredLeaf<3>>, "a stored leaf travels as its bytes");

}  // namespace certimesh::verifier::bnb
