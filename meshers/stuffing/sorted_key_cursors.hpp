// SortedKeyCursors: look-ups in unique keys sorted by (z, y, x) without a hash table, for a
// pass that meets the keys in that order and asks, per slot, for targets that grow in that
// order (K + a fixed offset, or 2K + a fixed child bit pattern, K the key at hand: both
// keep the order of K). Each slot's cursor starts at a binary search and only moves
// forward, so a pass reads the keys in sequence where a hash look-up per target waits on
// memory. A key found is exactly one PointIndex::find finds; the answer is its index in the
// sorted keys.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "meshers/stuffing/lattice_grid.hpp"

namespace certimesh::stuffing {

template <int Slots>
class SortedKeyCursors {
 public:
  explicit SortedKeyCursors(const std::vector<Vec3i>& sorted_keys) : keys_(sorted_keys) { cursor_.fill(-1); }
  // The index of `target` among the keys, or −1; per slot, each target ≥ the one before in
  // (z, y, x) order.
  int32_t find(int slot, const Vec3i& target) {
    const int64_t n = int64_t(keys_.size());
    int64_t& c = cursor_[size_t(slot)];
    if (c < 0) c = int64_t(std::lower_bound(keys_.begin(), keys_.end(), target, ZyxLess{}) - keys_.begin());
    // The keys behind the cursor are below the slot's previous target; a target below one of
    // them breaks the order this relies on (it might be among them): a bug, not a miss.
    if (c > 0 && !zyx_less(keys_[size_t(c - 1)], target)) throw std::logic_error("SortedKeyCursors: a slot's targets are not in (z, y, x) order");
    while (c < n && zyx_less(keys_[size_t(c)], target)) ++c;
    return c < n && keys_[size_t(c)] == target ? int32_t(c) : -1;
  }

 private:
  const std::vector<Vec3i>& keys_;
  std::array<int64_t, size_t(Slots)> cursor_;
};

}  // namespace certimesh::stuffing
