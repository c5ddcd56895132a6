// parallel/distributed_round (and the MPI schedules, parallel/mpi_*.hpp), run by CTest
// under `mpirun -np 2` (certimesh-mpi-tests; without mpirun the same tests run in one
// process). Every rank runs every test, in the same order; each checks what it got:
// results by index on every rank for both schedules, work really shared (slow items
// computed on more than one rank), Gather::Root, results of several kinds, the smallest
// failing index's error on every rank, ranks that disagree on a round.
//
// With --scenario NAME the binary instead plays a rank that leaves early (see main), for
// the tests that check that no rank waits forever and the run's exit code.
#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <cstring>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "geometry/errors.hpp"
#include "parallel/map_indexed.hpp"
#include "parallel/session.hpp"
#include "support_parallel.hpp"

using namespace certimesh::parallel;
using certimesh::test::uneven_item;

namespace {

class DistributedRound : public ::testing::TestWithParam<Schedule> {
 protected:
  void SetUp() override { set_schedule(GetParam()); }
  void TearDown() override { set_schedule(Schedule::SharedCounter); }
};

TEST_P(DistributedRound, ResultsByIndexOnEveryRank) {
  const int64_t n = 2000;
  std::vector<double> reference(n);
  for (int64_t i = 0; i < n; ++i) reference[size_t(i)] = uneven_item(i);
  for (int threads : {1, 2})
    for (int64_t grain : {1, 64}) {
      RoundOptions o;
      o.threads = threads;
      o.grain = grain;
      o.label = "uneven";
      EXPECT_EQ(map_indexed<double>(n, uneven_item, o), reference) << "rank " << rank() << ", " << threads << " threads, grain " << grain;
    }
}

TEST_P(DistributedRound, SlowItemsAreSharedOverTheRanks) {
  // Each item says where it ran; 60 items of 3 ms: with several ranks, each computes some.
  RoundOptions o;
  o.threads = 1;
  o.label = "where";
  const auto where = map_indexed<int32_t>(
      60,
      [](int64_t) {
        std::this_thread::sleep_for(std::chrono::milliseconds(3));
        return int32_t(rank());
      },
      o);
  ASSERT_EQ(where.size(), 60u);
  std::vector<int> per_rank(static_cast<size_t>(ranks()));
  for (int32_t r : where) {
    ASSERT_GE(r, 0);
    ASSERT_LT(r, ranks());
    ++per_rank[size_t(r)];
  }
  for (int r = 0; r < ranks(); ++r) EXPECT_GT(per_rank[size_t(r)], 0) << "rank " << r << " computed nothing";
}

TEST_P(DistributedRound, GatherOnTheRootOnly) {
  RoundOptions o;
  o.gather = Gather::Root;
  o.label = "root";
  const auto out = map_indexed<int64_t>(500, [](int64_t i) { return i * i; }, o);
  if (is_root()) {
    ASSERT_EQ(out.size(), 500u);
    for (int64_t i = 0; i < 500; ++i) EXPECT_EQ(out[size_t(i)], i * i);
  } else {
    EXPECT_TRUE(out.empty());
  }
}

TEST_P(DistributedRound, ResultsOfSeveralKindsAndSizes) {
  using Item = std::variant<std::string, std::vector<double>>;
  RoundOptions o;
  o.label = "kinds";
  const auto out = map_indexed<Item>(300, [](int64_t i) -> Item {
    if (i % 2) return std::string(size_t(i), char('a' + i % 26));
    return std::vector<double>(size_t(i) * 50, double(i));  // up to 60 kB
  }, o);
  ASSERT_EQ(out.size(), 300u);
  for (int64_t i = 0; i < 300; ++i) {
    if (i % 2) {
      EXPECT_EQ(std::get<std::string>(out[size_t(i)]), std::string(size_t(i), char('a' + i % 26)));
    } else {
      EXPECT_EQ(std::get<std::vector<double>>(out[size_t(i)]), std::vector<double>(size_t(i) * 50, double(i)));
    }
  }
  EXPECT_TRUE(map_indexed<int>(0, [](int64_t) { return 1; }, o).empty());
}

TEST_P(DistributedRound, EveryRankThrowsTheSmallestFailingIndex) {
  RoundOptions o;
  o.label = "fails";
  // Items 57 and 90 fail wherever they run; every rank gets item 57's error, typed.
  const auto f = [](int64_t i) {
    if (i == 57) throw certimesh::InputError("item 57 is bad input");
    if (i == 90) throw std::logic_error("item 90");
    std::this_thread::sleep_for(std::chrono::microseconds(300));
    return int(i);
  };
  try {
    map_indexed<int>(200, f, o);
    ADD_FAILURE() << "rank " << rank() << ": no exception";
  } catch (const certimesh::InputError& e) {
    EXPECT_STREQ(e.what(), "item 57 is bad input");
  }
  // An internal error names the rank it happened on (when distributed), the same text on
  // every rank.
  try {
    map_indexed<int>(50, [](int64_t i) -> int { throw std::logic_error("item " + std::to_string(i)); }, o);
    ADD_FAILURE() << "no exception";
  } catch (const RoundError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(distributed() ? what.rfind("rank ", 0) == 0 && what.ends_with(": item 0") : what == "item 0") << what;
  }
  // And the next round runs normally.
  EXPECT_EQ(map_indexed<int>(10, [](int64_t i) { return int(i); }, o)[9], 9);
}

TEST_P(DistributedRound, RanksThatDisagreeOnARoundAllThrow) {
  if (!distributed()) GTEST_SKIP() << "one process";
  RoundOptions o;
  o.label = "size";
  EXPECT_THROW(map_indexed<int>(10 + rank(), [](int64_t i) { return int(i); }, o), RanksDiverged);
  o.label = "label on rank " + std::to_string(rank());
  EXPECT_THROW(map_indexed<int>(10, [](int64_t i) { return int(i); }, o), RanksDiverged);
  o.label = "agreed again";
  EXPECT_EQ(map_indexed<int>(10, [](int64_t i) { return int(i); }, o).size(), 10u);
}

INSTANTIATE_TEST_SUITE_P(Schedules, DistributedRound, ::testing::Values(Schedule::SharedCounter, Schedule::Master),
                         [](const auto& info) { return std::string(schedule_name(info.param)); });

// A rank that leaves before the others' next round: `stops` ranks finish with `code`
// right away, the others start a round (of slow items, so that they are in it).
int play_scenario(Session& session, const std::string& name) {
  int code = 0;
  bool leaves = false;
  if (name == "last-rank-fails") leaves = rank() == ranks() - 1, code = 2;
  else if (name == "root-fails") leaves = is_root(), code = 1;
  else if (name == "last-rank-returns-0") leaves = rank() == ranks() - 1, code = 0;
  else if (name == "last-rank-crashes") {
    RoundOptions o;
    o.label = "crash";
    map_indexed<int>(100, [](int64_t i) {
      if (rank() == ranks() - 1 && i > 10) std::abort();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return int(i);
    }, o);
    return session.finish(0).exit_code;
  } else if (name == "last-rank-sanitizer-finding") {
    // The sanitizer build's test that a rank runs with the sanitizer options: the last rank
    // reads past a heap block in a round, which only ASan stops (with the exit code 99 of
    // ASAN_OPTIONS, not its default 1); mpirun must end with that code.
#if defined(__SANITIZE_ADDRESS__)
    RoundOptions o;
    o.label = "sanitizer finding";
    map_indexed<int>(100, [](int64_t i) {
      if (rank() == ranks() - 1 && i > 10) {
        std::vector<int> block(4, 1);
        volatile std::size_t past_the_end = block.size();  // volatile: no compile-time warning
        return block.data()[past_the_end];
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return int(i);
    }, o);
    return session.finish(0).exit_code;
#else
    std::fprintf(stderr, "scenario %s needs the sanitizer build\n", name.c_str());
    return session.finish(2).exit_code;
#endif
  } else {
    std::fprintf(stderr, "unknown scenario %s\n", name.c_str());
    return session.finish(2).exit_code;
  }
  if (!leaves) {
    try {
      RoundOptions o;
      o.label = "after";
      map_indexed<int>(20, [](int64_t i) { return int(i); }, o);
      std::fprintf(stderr, "rank %d: the round ran without the rank that left\n", rank());
      code = 4;
    } catch (const PeerStopped& e) {
      std::fprintf(stderr, "rank %d: %s\n", rank(), e.what());
      code = e.exit_code;
    }
  }
  const Finish f = session.finish(code);
  std::printf("rank %d: exit code %d\n", rank(), f.exit_code);
  return f.exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  Session session(argc, argv);
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--scenario") return play_scenario(session, argv[i + 1]);
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  return session.finish(failed ? 1 : 0).exit_code;
}
