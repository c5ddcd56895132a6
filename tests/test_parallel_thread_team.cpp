// parallel/thread_team.hpp: every item once on every thread count, worker ids in range, a
// failing item stops the computing but not the draining (every range is still taken,
// as ranks waiting for them need), and a service runs on the calling thread until done.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "parallel/thread_team.hpp"

using namespace certimesh::parallel;

namespace {

// A source that counts how many ranges it handed out.
struct CountingSource : WorkSource {
  LocalCounter inner;
  std::atomic<int> ranges{0};
  CountingSource(int64_t n, int64_t workers) : inner(n, workers, 1) {}
  bool next(IndexRange& r) override {
    if (!inner.next(r)) return false;
    ++ranges;
    return true;
  }
};

}  // namespace

TEST(ParallelThreadTeam, EveryItemOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 5}) {
    const int64_t n = 1000;
    std::vector<std::atomic<int>> hits(n);
    std::atomic<bool> bad_worker{false};
    LocalCounter c(n, threads, 1);
    const Failure f = run_team(threads, c, [&](int64_t i, int worker) {
      hits[size_t(i)]++;
      if (worker < 0 || worker >= threads) bad_worker = true;
    });
    EXPECT_FALSE(f);
    EXPECT_FALSE(bad_worker);
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
  }
}

TEST(ParallelThreadTeam, AFailureStopsComputingButTheSourceIsDrained) {
  const int64_t n = 5000;
  CountingSource src(n, 2);
  std::atomic<int64_t> computed{0};
  const Failure f = run_team(2, src, [&](int64_t i, int) {
    if (i == 17) throw std::runtime_error("item 17");
    ++computed;
  });
  ASSERT_TRUE(f);
  EXPECT_EQ(f.index, 17);
  EXPECT_EQ(f.message, "item 17");
  EXPECT_LT(computed.load(), n - 1);  // it stopped early
  IndexRange r;
  EXPECT_FALSE(src.inner.next(r));    // yet every range was taken
}

TEST(ParallelThreadTeam, OfSeveralFailuresTheSmallestIndex) {
  // Items 300.. fail, and the later ones fail fast: on 4 threads some late item fails
  // first, yet every smaller item is still computed and 300 is the one reported.
  for (int threads : {1, 4}) {
    LocalCounter c(2000, threads, 1);
    const Failure f = run_team(threads, c, [&](int64_t i, int) {
      if (i >= 300) throw std::runtime_error("item " + std::to_string(i));
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    });
    EXPECT_EQ(f.index, 300);
    EXPECT_EQ(f.message, "item 300");
  }
}

TEST(ParallelThreadTeam, AServiceRunsOnTheCallingThreadUntilDone) {
  const int64_t n = 200;
  LocalCounter c(n, 2, 1);
  const auto caller = std::this_thread::get_id();
  std::atomic<bool> item_on_caller{false};
  int calls = 0;
  int64_t last_finished = -1;
  const Failure f = run_team(
      2, c,
      [&](int64_t, int) {
        if (std::this_thread::get_id() == caller) item_on_caller = true;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      },
      [&](TeamState& team) {
        ++calls;
        const bool done = team.wait_done_for(std::chrono::milliseconds(5));
        last_finished = team.finished_items();
        return done;
      });
  EXPECT_FALSE(f);
  EXPECT_FALSE(item_on_caller);  // with a service, the calling thread computes nothing
  EXPECT_GE(calls, 1);
  EXPECT_EQ(last_finished, n);
}
