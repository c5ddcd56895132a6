// parallel_for(n, threads, f, tick): calls f(i) for every i in [0, n) on `threads` threads
// of this process (0: all cores), each index exactly once; results written by index make
// the output independent of the thread count and of scheduling. `tick` (if set) is called
// from the calling thread about every 200 ms with the number of finished indices. An
// exception from f is rethrown here (the smallest failing index's).
// This is parallel::for_each_index (parallel/map_indexed.hpp); work that should also be
// shared over MPI ranks uses parallel::map_indexed, which returns the results instead.
#pragma once
#include <cstdint>
#include <functional>

#include "parallel/map_indexed.hpp"

namespace certimesh::verifier {

inline void parallel_for(int64_t n, int threads, const std::function<void(int64_t)>& f, const std::function<void(int64_t)>& tick = {}) {
  parallel::for_each_index(n, threads, f, tick);
}

}  // namespace certimesh::verifier
