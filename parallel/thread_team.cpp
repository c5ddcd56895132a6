#include "parallel/thread_team.hpp"

#include <algorithm>
#include <climits>
#include <thread>
#include <vector>

namespace certimesh::parallel {

bool TeamState::done() {
  std::lock_guard<std::mutex> l(m_);
  return running_ == 0;
}

bool TeamState::wait_done_for(std::chrono::microseconds d) {
  std::unique_lock<std::mutex> l(m_);
  return cv_.wait_for(l, d, [&] { return running_ == 0; });
}

int64_t TeamState::finished_items() const { return finished_items_.load(std::memory_order_relaxed); }

Failure run_team(int threads, WorkSource& source, const std::function<void(int64_t, int)>& item,
                 const std::function<bool(TeamState&)>& service) {
  if (threads < 1) threads = 1;
  TeamState state;
  std::mutex failure_lock;
  Failure failure;
  // Items from the smallest failing index on are skipped: every smaller one is still
  // computed, so the failure kept is the smallest failing index of the whole round.
  std::atomic<int64_t> stop_at{INT64_MAX};
  const auto keep = [&](const Failure& f) {
    std::lock_guard<std::mutex> l(failure_lock);
    failure.keep_first(f);
    stop_at = std::min(stop_at.load(), f.index < 0 ? int64_t(-1) : f.index);
  };
  const auto work = [&](int worker) {
    try {
      IndexRange r;
      while (source.next(r))
        for (int64_t i = r.begin; i < std::min(r.end, stop_at.load(std::memory_order_relaxed)); ++i) {
          try {
            item(i, worker);
            state.finished_items_.fetch_add(1, std::memory_order_relaxed);
          } catch (...) {
            keep(Failure::current(i, ""));
          }
        }
    } catch (...) {
      keep(Failure::current(-1, "taking work: "));
    }
    {
      std::lock_guard<std::mutex> l(state.m_);
      --state.running_;
    }
    state.cv_.notify_all();
  };
  state.running_ = threads;
  std::vector<std::thread> pool;
  const int spawned = service ? threads : threads - 1;
  for (int t = 0; t < spawned; ++t) {
    try {
      pool.emplace_back(work, t);
    } catch (...) {
      keep(Failure::current(-1, "starting a thread: "));
      std::lock_guard<std::mutex> l(state.m_);
      state.running_ -= spawned - t;  // these never run
      break;
    }
  }
  if (service) {
    while (!service(state)) {
    }
  } else {
    work(threads - 1);
  }
  for (auto& t : pool) t.join();
  return failure;
}

}  // namespace certimesh::parallel
