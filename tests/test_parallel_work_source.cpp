// parallel/work_source.hpp: guided range lengths (long first, never below the grain, never
// past the end) and the local counter handing out every index exactly once, also when
// many threads take from it at the same time.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "parallel/work_source.hpp"

using certimesh::parallel::guided_range_length;
using certimesh::parallel::IndexRange;
using certimesh::parallel::LocalCounter;

TEST(ParallelWorkSource, GuidedLengths) {
  EXPECT_EQ(guided_range_length(1000, 2, 1), 62);   // remaining / (8 · workers)
  EXPECT_EQ(guided_range_length(3, 2, 1), 1);
  EXPECT_EQ(guided_range_length(3, 2, 10), 3);      // the grain, but not past the end
  EXPECT_EQ(guided_range_length(100, 4, 20), 20);
  EXPECT_EQ(guided_range_length(80, 0, 0), 10);     // at least one worker
  EXPECT_EQ(guided_range_length(5, 1, 0), 1);       // grain ≥ 1
  EXPECT_EQ(guided_range_length(1, 64, 1), 1);
}

TEST(ParallelWorkSource, LocalCounterRangesShrinkAndCoverOnce) {
  LocalCounter c(100, 2, 1);
  std::vector<IndexRange> got;
  for (IndexRange r; c.next(r);) got.push_back(r);
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front().begin, 0);
  EXPECT_EQ(got.front().end, 6);
  for (size_t i = 1; i < got.size(); ++i) {
    EXPECT_EQ(got[i].begin, got[i - 1].end);
    EXPECT_LE(got[i].end - got[i].begin, got[i - 1].end - got[i - 1].begin);
  }
  EXPECT_EQ(got.back().end, 100);
  IndexRange r;
  EXPECT_FALSE(c.next(r));  // and from then on
  EXPECT_EQ(c.handed_out(), 100);
}

TEST(ParallelWorkSource, LocalCounterUnderContention) {
  const int64_t n = 200000;
  LocalCounter c(n, 8, 1);
  std::vector<std::vector<int>> seen(8, std::vector<int>(size_t(n)));
  std::vector<std::thread> pool;
  for (int t = 0; t < 8; ++t)
    pool.emplace_back([&, t] {
      for (IndexRange r; c.next(r);)
        for (int64_t i = r.begin; i < r.end; ++i) ++seen[size_t(t)][size_t(i)];
    });
  for (auto& t : pool) t.join();
  for (int64_t i = 0; i < n; ++i) {
    int total = 0;
    for (const auto& s : seen) total += s[size_t(i)];
    ASSERT_EQ(total, 1) << "index " << i;
  }
  LocalCounter empty(0, 2, 1);
  IndexRange r;
  EXPECT_FALSE(empty.next(r));
}
