// parallel/round_failure.hpp: the exception types survive a failure record (an InputError
// stays one, so the CLI still exits 2), and of several failures the smallest index wins.
#include <gtest/gtest.h>

#include <functional>
#include <new>

#include "geometry/errors.hpp"
#include "parallel/round_failure.hpp"

using certimesh::InputError;
using certimesh::parallel::Failure;
using certimesh::parallel::RoundError;

namespace {

Failure failure_of(int64_t index, const std::function<void()>& thrower) {
  try {
    thrower();
  } catch (...) {
    return Failure::current(index, "rank 1: ");
  }
  return {};
}

}  // namespace

TEST(ParallelRoundFailure, KindsSurvive) {
  const Failure input = failure_of(3, [] { throw InputError("--box: empty"); });
  EXPECT_EQ(input.kind, Failure::Kind::Input);
  EXPECT_EQ(input.message, "--box: empty");  // the same on every rank: no rank named
  EXPECT_THROW(input.rethrow(), InputError);
  const Failure oom = failure_of(4, [] { throw std::bad_alloc(); });
  EXPECT_THROW(oom.rethrow(), std::bad_alloc);
  const Failure other = failure_of(5, [] { throw std::logic_error("broken"); });
  EXPECT_EQ(other.message, "rank 1: broken");
  EXPECT_THROW(other.rethrow(), RoundError);
  const Failure odd = failure_of(6, [] { throw 42; });
  EXPECT_EQ(odd.kind, Failure::Kind::Other);
  EXPECT_FALSE(failure_of(7, [] {}));
}

TEST(ParallelRoundFailure, TheSmallestIndexIsKept) {
  Failure f;
  f.keep_first(failure_of(9, [] { throw std::runtime_error("nine"); }));
  f.keep_first(failure_of(2, [] { throw std::runtime_error("two"); }));
  f.keep_first(failure_of(5, [] { throw std::runtime_error("five"); }));
  f.keep_first(Failure{});
  EXPECT_EQ(f.index, 2);
  EXPECT_EQ(f.message, "rank 1: two");
}
