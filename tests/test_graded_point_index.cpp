#include "meshers/stuffing/graded_point_index.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace certimesh::stuffing {
namespace {

// Ids in insertion order, duplicates found, absent keys not, across table growth.
TEST(PointIndex, IdsInInsertionOrderAcrossGrowth) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int64_t> c(-300, 300);
  PointIndex index;
  std::vector<Vec3i> order;
  for (int k = 0; k < 20000; ++k) {
    const Vec3i p{c(rng), c(rng), c(rng)};
    const auto [id, fresh] = index.insert(p);
    if (fresh) {
      EXPECT_EQ(id, int32_t(order.size()));
      order.push_back(p);
    } else {
      EXPECT_EQ(order[size_t(id)], p);
    }
  }
  ASSERT_EQ(index.size(), order.size());
  for (size_t id = 0; id < order.size(); ++id) {
    EXPECT_EQ(index[id], order[id]);
    EXPECT_EQ(index.find(order[id]), int32_t(id));
  }
  EXPECT_EQ(index.find({301, 0, 0}), -1);
  EXPECT_FALSE(index.contains({0, 0, -301}));
}

// Keys at the packed range's ends are told apart from each other and from their neighbours.
TEST(PointIndex, PackedRangeEnds) {
  const int64_t lo = -(int64_t(1) << 20), hi = (int64_t(1) << 20) - 1;
  PointIndex index{{lo, lo, lo}, {hi, hi, hi}, {lo, hi, lo}, {0, 0, 0}, {hi, lo, hi}};
  EXPECT_EQ(index.size(), 5u);
  EXPECT_EQ(index.find({hi, hi, hi}), 1);
  EXPECT_EQ(index.find({hi, lo, hi}), 4);
  EXPECT_EQ(index.find({hi, hi, lo}), -1);
  EXPECT_EQ(index.find({hi + 1, 0, 0}), -1);  // does not pack: not in a packed table
  EXPECT_EQ(index.find({0, lo - 1, 0}), -1);
}

// A key beyond the packed range switches to hashed words: every id and look-up unchanged.
TEST(PointIndex, WideKeysKeepIds) {
  PointIndex index;
  for (int64_t k = 0; k < 1000; ++k) index.insert({k, -k, 2 * k});
  const Vec3i wide{int64_t(1) << 40, -(int64_t(1) << 35), 3};
  const auto [id, fresh] = index.insert(wide);
  EXPECT_TRUE(fresh);
  EXPECT_EQ(id, 1000);
  EXPECT_EQ(index.find(wide), 1000);
  for (int64_t k = 0; k < 1000; ++k) EXPECT_EQ(index.find({k, -k, 2 * k}), int32_t(k));
  EXPECT_FALSE(index.insert({5, -5, 10}).second);
  EXPECT_EQ(index.insert({INT64_MIN / 2, 0, 0}).first, 1001);
  EXPECT_EQ(index.find({INT64_MIN / 2, 0, 0}), 1001);
  EXPECT_EQ(index.find({7, 7, 7}), -1);
  index.clear();
  EXPECT_TRUE(index.empty());
  EXPECT_EQ(index.find(wide), -1);
  EXPECT_EQ(index.insert({1, 2, 3}).first, 0);
}

// Dense blocks of keys (each 4×4×4 block fills a run of 64 slots) and their neighbours.
TEST(PointIndex, DenseBlocks) {
  PointIndex index;
  int32_t id = 0;
  for (int64_t z = -20; z < 20; ++z)
    for (int64_t y = -20; y < 20; ++y)
      for (int64_t x = -20; x < 20; ++x) EXPECT_EQ(index.insert({x, y, z}).first, id++);
  id = 0;
  for (int64_t z = -20; z < 20; ++z)
    for (int64_t y = -20; y < 20; ++y)
      for (int64_t x = -20; x < 20; ++x) EXPECT_EQ(index.find({x, y, z}), id++);
  for (int64_t k = -21; k <= 20; ++k) {
    EXPECT_EQ(index.find({k, k, 20}), -1);
    EXPECT_EQ(index.find({-21, k, 0}), -1);
  }
}

// insert_all is insert() of each key in order.
TEST(PointIndex, InsertAllIsInsertInOrder) {
  std::vector<Vec3i> keys;
  for (int64_t k = 0; k < 5000; ++k) keys.push_back({(k * 37) % 101, (k * 11) % 53, k % 7});
  PointIndex a, b;
  a.insert_all(keys);
  for (const Vec3i& p : keys) b.insert(p);
  EXPECT_EQ(a.keys(), b.keys());
}

}  // namespace
}  // namespace certimesh::stuffing
