// Test support for the branch-and-bound engine (verifier/bnb): an observer that records every
// leaf, and an exact check that a set of boxes tiles a root box.
#pragma once
#include <algorithm>
#include <map>
#include <vector>

#include "verifier/bnb/box.hpp"
#include "verifier/bnb/leaf.hpp"

namespace certimesh::test {

// Whether `boxes` tile `root` exactly: every point of root lies in one box, and no two boxes
// share interior points. Decided exactly (comparisons of doubles only) for tilings made by
// recursive cuts (guillotine tilings, which bisection makes): finds a coordinate no box
// straddles, and recurses on both sides; false for gaps, overlaps and boxes outside root.
template <int N>
bool tiles(const verifier::bnb::Box<N>& root, std::vector<verifier::bnb::Box<N>> boxes) {
  if (boxes.empty()) return false;
  for (const auto& b : boxes)
    if (!root.contains(b)) return false;
  if (boxes.size() == 1) return boxes[0] == root;
  for (int i = 0; i < N; ++i) {
    std::sort(boxes.begin(), boxes.end(), [i](const auto& a, const auto& b) { return a.lo[i] < b.lo[i]; });
    double reach = boxes[0].hi[i];
    for (size_t k = 1; k < boxes.size(); ++k) {
      if (boxes[k].lo[i] >= reach && boxes[k].lo[i] > root.lo[i]) {  // every box before k ends at or below the cut
        const double cut = boxes[k].lo[i];
        if (reach != cut) return false;  // a gap between the two sides
        auto below = root, above = root;
        below.hi[i] = cut;
        above.lo[i] = cut;
        return tiles(below, std::vector<verifier::bnb::Box<N>>(boxes.begin(), boxes.begin() + long(k))) &&
               tiles(above, std::vector<verifier::bnb::Box<N>>(boxes.begin() + long(k), boxes.end()));
      }
      reach = std::max(reach, boxes[k].hi[i]);
    }
  }
  return false;  // no cut: boxes overlap
}

// One recorded leaf (a copy of what the observer saw).
template <int N, class Evidence = verifier::bnb::NoEvidence>
struct RecordedLeaf {
  verifier::bnb::Box<N> region, box;
  verifier::bnb::PinTrail<N> pins;
  std::array<int, N> depth{};
  int component = 0;
  verifier::bnb::Closure closure{};
  verifier::bnb::Exhaustion exhaustion{};
  double bound = 0;
  Evidence evidence{};
  bool operator==(const RecordedLeaf& o) const {
    return region == o.region && box == o.box && depth == o.depth && component == o.component && closure == o.closure &&
           exhaustion == o.exhaustion && (bound == o.bound || (bound != bound && o.bound != o.bound));
  }
};

template <int N, class Evidence = verifier::bnb::NoEvidence>
struct LeafRecorder {
  std::vector<RecordedLeaf<N, Evidence>> leaves;
  void closed(const verifier::bnb::Leaf<N, Evidence>& l) {
    leaves.push_back({l.region, l.box, l.pins, l.depth, l.component, l.closure, l.exhaustion, l.bound, l.evidence});
  }
  // The regions closed for each component.
  std::map<int, std::vector<verifier::bnb::Box<N>>> regions_by_component() const {
    std::map<int, std::vector<verifier::bnb::Box<N>>> m;
    for (const auto& l : leaves) m[l.component].push_back(l.region);
    return m;
  }
};

}  // namespace certimesh::test
