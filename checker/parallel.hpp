// parallel_for(n, threads, f): f(i) for every i in [0, n) on `threads` threads (0: all
// cores), each index exactly once; results written by index keep the output independent of
// the thread count.
#pragma once
#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace certimesh::check {

inline int thread_count(int threads) { return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency())); }

inline void parallel_for(int64_t n, int threads, const std::function<void(int64_t)>& f) {
  threads = thread_count(threads);
  std::atomic<int64_t> next{0};
  std::exception_ptr error;
  std::mutex m;
  const auto work = [&]() {
    try {
      for (int64_t i; (i = next.fetch_add(1)) < n;) f(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      if (!error) error = std::current_exception();
      next = n;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace certimesh::check
