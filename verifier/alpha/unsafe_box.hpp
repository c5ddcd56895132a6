// Is every α of a box unsafe (--safe)? The α search's test (search.hpp) that discards a box.
//
// A corner is a lone BCC tetrahedron's placement (one of the 12 orientations, its vertices
// possibly warped: cases::warped_bcc_placements) with each vertex at one end of its segment.
// When a corner's triple product is < 0 over the whole box, that tetrahedron inverts at every
// α of it (at an open end: the limit is < 0, so nearby attained placements invert too), and
// the box is unsafe. The product of each corner is enclosed in interval arithmetic over the
// box (outward rounding).
//
// Most corners can be ruled out for a box and everything inside it: when a corner's
// enclosure over a box B has lower end ≥ 0, its product is ≥ 0 at every α of B, so no
// enclosure over a box inside B has upper end < 0 (enclosures contain the exact values).
// A verdict therefore carries the corners that may still invert inside its box, and a box
// inside it is tested on those alone: the same verdict as on every corner, at a fraction of
// the cost (tests/test_alpha_unsafe_box.cpp checks both). The one test on every corner (the
// search's region, ~600,000 corners) is shared over the threads and ranks (test_shared).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "cases/enumerator.hpp"
#include "verifier/alpha/alpha_box.hpp"

namespace certimesh::verifier::alpha {

class UnsafeBoxTest {
 public:
  struct Corner {
    uint32_t placement = 0;  // index into the placements of every orientation, in order
    uint8_t ends = 0;        // bit k: vertex k at its segment's high end
  };
  // Corners that may invert somewhere in a box (null: every corner).
  using Corners = std::shared_ptr<const std::vector<Corner>>;
  struct Verdict {
    bool unsafe = false;
    Corners may_invert;  // when safe: the corners of `within` whose product may be < 0 in the box
  };

  // The corners of the lone BCC tetrahedra of the enumeration `reference` (any α of the regime:
  // the placements' segments are the same for every α of it, alpha_box.hpp).
  explicit UnsafeBoxTest(const cases::RowSpec& reference);

  // The verdict over `box`, tested on `within`: the may_invert of a verdict over a box that
  // contains this one, or null for every corner.
  Verdict test(const AlphaBox& box, const Corners& within = nullptr) const;
  // test(box) on every corner, in blocks shared over `threads` threads and, under mpirun, the
  // ranks: one round (parallel/map_indexed.hpp), the blocks' corners joined in block order,
  // so the verdict is the same bytes as test(box)'s on every rank. Not inside a round.
  Verdict test_shared(const AlphaBox& box, int threads) const;

  size_t corners() const { return all_->size(); }

 private:
  // The verdict on corners [begin, end): unsafe, or the corners of them that may invert.
  std::pair<bool, std::vector<Corner>> test_range(const AlphaBox& box, const Corner* begin, const Corner* end) const;

  std::vector<std::array<cases::Placement, 4>> placements_;
  Corners all_;
};

}  // namespace certimesh::verifier::alpha
