// Test support for the branch-and-bound engine (verifier/bnb): an observer that records every
// leaf, and an exact check that a set of boxes tiles a root box.
#pragma once
#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "verifier/bnb/box.hpp"
#include "verifier/bnb/leaf.hpp"

namespace certimesh::test {

// Whether `boxes` tile `root` exactly: every point of root lies in one box, and no two boxes
// share interior points. Decided exactly (comparisons of doubles only) for tilings made by
// recursive cuts (guillotine tilings, which bisection makes): finds a coordinate no box
// straddles, and checks both sides; false for gaps, overlaps and boxes outside root. The
// sides wait on an explicit stack, not in recursion: n boxes may need n nested cuts (one box
// peeled off at a time), deeper than a thread's stack under ASan (stack-overflow in
// AngleBnb.OverAnAlphaBoxLeavesTileTheBoxAndBoundsHoldAtEveryAlpha, sanitized build).
template <int N>
bool tiles(const verifier::bnb::Box<N>& root, std::vector<verifier::bnb::Box<N>> boxes) {
  std::vector<std::pair<verifier::bnb::Box<N>, std::vector<verifier::bnb::Box<N>>>> pending;
  pending.emplace_back(root, std::move(boxes));
  while (!pending.empty()) {
    auto [region, part] = std::move(pending.back());
    pending.pop_back();
    if (part.empty()) return false;
    for (const auto& b : part)
      if (!region.contains(b)) return false;
    if (part.size() == 1) {
      if (!(part[0] == region)) return false;
      continue;
    }
    bool cut_found = false;
    for (int i = 0; i < N && !cut_found; ++i) {
      std::sort(part.begin(), part.end(), [i](const auto& a, const auto& b) { return a.lo[i] < b.lo[i]; });
      double reach = part[0].hi[i];
      for (size_t k = 1; k < part.size(); ++k) {
        if (part[k].lo[i] >= reach && part[k].lo[i] > region.lo[i]) {  // every box before k ends at or below the cut
          const double cut = part[k].lo[i];
          if (reach != cut) return false;  // a gap between the two sides
          auto below = region, above = region;
          below.hi[i] = cut;
          above.lo[i] = cut;
          pending.emplace_back(above, std::vector<verifier::bnb::Box<N>>(part.begin() + long(k), part.end()));
          pending.emplace_back(below, std::vector<verifier::bnb::Box<N>>(part.begin(), part.begin() + long(k)));
          cut_found = true;
          break;
        }
        reach = std::max(reach, part[k].hi[i]);
      }
    }
    if (!cut_found) return false;  // no cut: boxes overlap
  }
  return true;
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
