#include "verifier/alpha/unsafe_box.hpp"

#include <algorithm>
#include <utility>

#include "geometry/tet_measures.hpp"
#include "parallel/map_indexed.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier::alpha {
namespace {

// One block's verdict as it travels between ranks (parallel/codec.hpp).
struct BlockVerdict {
  uint8_t unsafe = 0;
  std::vector<UnsafeBoxTest::Corner> may_invert;
};
[[maybe_unused]] void encode(parallel::ByteWriter& w, const BlockVerdict& v) {
  parallel::encode(w, v.unsafe);
  parallel::encode(w, v.may_invert);
}
[[maybe_unused]] void decode(parallel::ByteReader& r, BlockVerdict& v) {
  parallel::decode(r, v.unsafe);
  parallel::decode(r, v.may_invert);
}

}  // namespace

UnsafeBoxTest::UnsafeBoxTest(const cases::RowSpec& reference) {
  for (int o = 0; o < 12; ++o)
    for (const auto& pl : cases::warped_bcc_placements(o, reference)) placements_.push_back(pl);
  auto all = std::make_shared<std::vector<Corner>>();
  for (size_t p = 0; p < placements_.size(); ++p)
    for (int ends = 0; ends < 16; ++ends) {
      bool repeat = false;  // the high end of a point segment is its low end: that corner is another's
      for (int k = 0; k < 4; ++k) repeat |= (ends >> k & 1) == 1 && placements_[p][size_t(k)].seg.is_point();
      if (!repeat) all->push_back({uint32_t(p), uint8_t(ends)});
    }
  all_ = std::move(all);
}

UnsafeBoxTest::Verdict UnsafeBoxTest::test(const AlphaBox& box, const Corners& within) const {
  const std::vector<Corner>& corners = within ? *within : *all_;
  auto [unsafe, may_invert] = test_range(box, corners.data(), corners.data() + corners.size());
  if (unsafe) return {true, nullptr};
  // None ruled out: share the enclosing box's list (an open box holds one list, not a copy).
  if (within && may_invert.size() == within->size()) return {false, within};
  return {false, std::make_shared<const std::vector<Corner>>(std::move(may_invert))};
}

UnsafeBoxTest::Verdict UnsafeBoxTest::test_shared(const AlphaBox& box, int threads) const {
  constexpr int64_t kBlock = 8192;  // corners per work item (a few ms)
  const int64_t n = int64_t(all_->size()), blocks = (n + kBlock - 1) / kBlock;
  parallel::RoundOptions round;
  round.threads = threads;
  round.label = "α search: unsafe corners";
  const auto parts = parallel::map_indexed<BlockVerdict>(
      blocks,
      [&](int64_t b) {
        const Corner* at = all_->data() + b * kBlock;
        auto [unsafe, may_invert] = test_range(box, at, at + std::min(kBlock, n - b * kBlock));
        return BlockVerdict{uint8_t(unsafe), std::move(may_invert)};
      },
      round);
  auto may_invert = std::make_shared<std::vector<Corner>>();
  for (const BlockVerdict& p : parts) {
    if (p.unsafe) return {true, nullptr};
    may_invert->insert(may_invert->end(), p.may_invert.begin(), p.may_invert.end());
  }
  return {false, std::move(may_invert)};
}

std::pair<bool, std::vector<UnsafeBoxTest::Corner>> UnsafeBoxTest::test_range(const AlphaBox& box, const Corner* begin, const Corner* end_) const {
  std::vector<Corner> may_invert;
  RoundingScope up;
  const AlphaValues<IntervalFast> a{IntervalFast(box.lo[0], box.hi[0]), IntervalFast(box.lo[1], box.hi[1])};
  // The segment ends of the current placement, each computed once (corners come grouped by
  // placement: they are made in placement order and filtered in order).
  std::array<std::array<Vec3<IntervalFast>, 2>, 4> end;
  std::array<uint8_t, 4> have{};  // bit e: end e of vertex k computed
  uint32_t current = UINT32_MAX;
  for (const Corner* it = begin; it != end_; ++it) {
    const Corner& c = *it;
    if (c.placement != current) {
      current = c.placement;
      have = {};
    }
    const auto& pl = placements_[c.placement];
    std::array<Vec3<IntervalFast>, 4> p;
    for (int k = 0; k < 4; ++k) {
      const int e = c.ends >> k & 1;
      if (!(have[size_t(k)] >> e & 1)) {
        end[size_t(k)][size_t(e)] = segment_end<IntervalFast>(pl[size_t(k)].seg, e, a);
        have[size_t(k)] |= uint8_t(1 << e);
      }
      p[size_t(k)] = end[size_t(k)][size_t(e)];
    }
    const IntervalFast v = orient6(p[0], p[1], p[2], p[3]);
    if (v.upper() < 0) return {true, {}};
    if (v.lower() < 0) may_invert.push_back(c);
  }
  return {false, std::move(may_invert)};
}

}  // namespace certimesh::verifier::alpha
