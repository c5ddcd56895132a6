// parallel/map_indexed.hpp in one process (the MPI rounds: test_parallel_distributed_round):
// results by index whatever the thread count and grain, results that are not trivially
// copyable, empty rounds, the smallest failing index's error rethrown with its type, and
// for_each_index's progress.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sched.h>
#endif

#include "geometry/errors.hpp"
#include "parallel/map_indexed.hpp"
#include "support_parallel.hpp"

using namespace certimesh::parallel;
using certimesh::test::uneven_item;

TEST(ParallelMapIndexed, ResultsByIndexForEveryThreadCountAndGrain) {
  const int64_t n = 700;
  std::vector<double> reference(n);
  for (int64_t i = 0; i < n; ++i) reference[size_t(i)] = uneven_item(i);
  for (int threads : {1, 2, 3})
    for (int64_t grain : {1, 16, 1000}) {
      RoundOptions o;
      o.threads = threads;
      o.grain = grain;
      o.label = "uneven";
      EXPECT_EQ(map_indexed<double>(n, uneven_item, o), reference) << threads << " threads, grain " << grain;
    }
}

TEST(ParallelMapIndexed, ResultsThatAreNotTriviallyCopyable) {
  const auto out = map_indexed<std::vector<std::string>>(50, [](int64_t i) { return std::vector<std::string>(size_t(i % 4), std::to_string(i)); });
  ASSERT_EQ(out.size(), 50u);
  EXPECT_TRUE(out[0].empty());
  EXPECT_EQ(out[7], (std::vector<std::string>{"7", "7", "7"}));
}

TEST(ParallelMapIndexed, EmptyRound) {
  EXPECT_TRUE(map_indexed<int>(0, [](int64_t) -> int { throw std::logic_error("never called"); }).empty());
}

TEST(ParallelMapIndexed, TheSmallestFailingIndexIsRethrownWithItsType) {
  RoundOptions o;
  o.threads = 1;  // in index order: 40 is met first
  EXPECT_THROW(map_indexed<int>(
                   100,
                   [](int64_t i) {
                     if (i == 40) throw certimesh::InputError("item 40");
                     if (i == 60) throw std::logic_error("item 60");
                     return int(i);
                   },
                   o),
               certimesh::InputError);
  o.threads = 2;
  try {
    map_indexed<int>(
        1000,
        [](int64_t i) {
          if (i >= 500) throw std::logic_error("item " + std::to_string(i));
          return 0;
        },
        o);
    FAIL() << "no exception";
  } catch (const RoundError& e) {
    // Whichever thread fails first, the smallest failing index is the one reported.
    EXPECT_STREQ(e.what(), "item 500");
  }
}

TEST(ParallelMapIndexed, ForEachIndexAndProgress) {
  std::vector<int> hit(300);
  std::vector<int64_t> reported;
  for_each_index(
      300, 2,
      [&](int64_t i) {
        hit[size_t(i)] = 1;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      },
      [&](int64_t done) { reported.push_back(done); });
  for (int h : hit) EXPECT_EQ(h, 1);
  ASSERT_FALSE(reported.empty());
  EXPECT_EQ(reported.back(), 300);  // the last report, once every item is done
  for (size_t i = 1; i < reported.size(); ++i) EXPECT_GE(reported[i], reported[i - 1]);
}

TEST(ParallelMapIndexed, OneProcessWithoutASession) {
  EXPECT_EQ(rank(), 0);
  EXPECT_EQ(ranks(), 1);
  EXPECT_TRUE(is_root());
  EXPECT_FALSE(distributed());
  EXPECT_GE(default_threads(), 1);
}

#if defined(__linux__)
// A process bound to one core (mpirun's default binding for <= 2 ranks, taskset) gets one
// default thread, not the host's core count: two threads would share that core.
TEST(ParallelMapIndexed, DefaultThreadsFollowTheCpuAffinity) {
  cpu_set_t saved;
  ASSERT_EQ(sched_getaffinity(0, sizeof saved, &saved), 0);
  if (CPU_COUNT(&saved) < 2) GTEST_SKIP() << "needs 2 cores to bind to 1";
  int first = 0;
  while (!CPU_ISSET(first, &saved)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  const int bound = default_threads();
  ASSERT_EQ(sched_setaffinity(0, sizeof saved, &saved), 0);
  EXPECT_EQ(bound, 1);
  EXPECT_GE(default_threads(), 1);
}
#endif
