// How many threads meshers may use to evaluate a cut function in batches, and a small
// chunked parallel-for. Cut functions are pure (value(p) depends on p alone), so a batch
// evaluated in parallel gives the same values as one evaluated in order: only timing
// changes, never the mesh.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

namespace certimesh {

// n ≥ 1; the default is 1 (serial).
void set_evaluation_threads(int n);
int evaluation_threads();
// std::thread::hardware_concurrency(), at least 1.
int hardware_threads();

// How many evaluations ran in parallel batches so far (diagnostics: tests check that the
// parallel path ran). Meshers still count every evaluation in their own statistics.
int64_t batch_evaluations();
void add_batch_evaluations(int64_t n);


// Calls body(begin, end) over [0, n) in chunks of `grain`, on up to `threads` threads. The
// first exception (by chunk order) is rethrown after every thread has finished.
template <class Body>
void parallel_chunks(int64_t n, int threads, int64_t grain, Body&& body) {
  if (n <= 0) return;
  const int64_t chunks = (n + grain - 1) / grain;
  threads = int(std::max<int64_t>(1, std::min<int64_t>(threads, chunks)));
  if (threads == 1) {
    body(int64_t(0), n);
    return;
  }
  std::atomic<int64_t> next{0};
  std::vector<std::exception_ptr> errors(static_cast<size_t>(chunks));
  auto work = [&] {
    for (int64_t c; (c = next.fetch_add(1)) < chunks;) {
      try {
        body(c * grain, std::min(n, (c + 1) * grain));
      } catch (...) {
        errors[size_t(c)] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace certimesh
