// SortedKeyCursors (meshers/stuffing/sorted_key_cursors.hpp): each slot's finds agree with a
// search of the sorted keys while its targets grow in (z, y, x) order, and a target below
// the slot's previous one is refused, not answered "absent".
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "meshers/stuffing/sorted_key_cursors.hpp"

namespace {

using certimesh::Vec3i;
using certimesh::stuffing::SortedKeyCursors;
using certimesh::stuffing::ZyxLess;

std::vector<Vec3i> sorted_keys() {
  std::vector<Vec3i> keys;
  for (int64_t z = -3; z <= 3; ++z)
    for (int64_t y = -3; y <= 3; ++y)
      for (int64_t x = -3; x <= 3; ++x)
        if ((x * 7 + y * 3 + z * 5) % 4 != 0) keys.push_back({x, y, z});  // holes, so misses happen
  std::sort(keys.begin(), keys.end(), ZyxLess{});
  return keys;
}

TEST(SortedKeyCursors, FindsWhatASearchFindsForTargetsInOrder) {
  const std::vector<Vec3i> keys = sorted_keys();
  SortedKeyCursors<2> cursors(keys);
  int found = 0, missed = 0;
  for (const Vec3i& k : keys) {  // slot 0: K + (1, 0, 0); slot 1: K + (0, 1, 1)
    for (int slot = 0; slot < 2; ++slot) {
      const Vec3i t = slot == 0 ? Vec3i{k.x + 1, k.y, k.z} : Vec3i{k.x, k.y + 1, k.z + 1};
      const auto it = std::find(keys.begin(), keys.end(), t);
      const int32_t want = it == keys.end() ? -1 : int32_t(it - keys.begin());
      ASSERT_EQ(cursors.find(slot, t), want) << "slot " << slot << " target (" << t.x << "," << t.y << "," << t.z << ")";
      (want >= 0 ? found : missed) += 1;
    }
  }
  EXPECT_GT(found, 100);
  EXPECT_GT(missed, 100);
}

TEST(SortedKeyCursors, ATargetBelowThePreviousOneIsRefused) {
  const std::vector<Vec3i> keys = sorted_keys();
  SortedKeyCursors<1> cursors(keys);
  EXPECT_GE(cursors.find(0, keys[keys.size() / 2]), 0);
  EXPECT_THROW(cursors.find(0, keys[keys.size() / 4]), std::logic_error);
}

}  // namespace
