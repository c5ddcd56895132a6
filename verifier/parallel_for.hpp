// parallel_for(n, threads, f): calls f(i) for every i in [0, n) on `threads` threads,
// each index exactly once; results written by index make the output independent of the
// thread count and of scheduling. `tick` (if set) is called from the calling thread
// about every 200 ms with the number of finished indices.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

namespace certimesh::verifier {

inline void parallel_for(int64_t n, int threads, const std::function<void(int64_t)>& f,
                         const std::function<void(int64_t)>& tick = {}) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<int64_t> next{0}, done{0};
  const auto work = [&]() {
    for (int64_t i; (i = next.fetch_add(1)) < n;) {
      f(i);
      done.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  if (!tick) {
    work();
  } else {
    std::thread last(work);
    while (done.load() < n) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      tick(done.load());
    }
    last.join();
  }
  for (auto& t : pool) t.join();
}

}  // namespace certimesh::verifier
