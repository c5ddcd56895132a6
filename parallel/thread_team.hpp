// The threads of one process working through a round: each takes ranges from a
// WorkSource and computes their items.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>

#include "parallel/round_failure.hpp"
#include "parallel/work_source.hpp"

namespace certimesh::parallel {

// What a service (below) sees of the team.
class TeamState {
 public:
  bool done();  // every worker has stopped
  // Waits until every worker has stopped or `d` has passed; returns done().
  bool wait_done_for(std::chrono::microseconds d);
  int64_t finished_items() const;  // items computed so far (all workers)

 private:
  friend Failure run_team(int, WorkSource&, const std::function<void(int64_t, int)>&, const std::function<bool(TeamState&)>&);
  std::mutex m_;
  std::condition_variable cv_;
  int running_ = 0;
  std::atomic<int64_t> finished_items_{0};
};

// Runs `threads` workers (≥ 1) that take ranges from `source` and call item(i, worker)
// for each index, worker ∈ [0, threads) naming the thread (for per-thread buffers).
// An item that throws is kept and the items after it are skipped, but every smaller one
// is still computed, so the Failure returned is the round's smallest failing index, the
// same for every thread count and schedule. The workers still take every range, so that
// no other rank waits for ranges nobody takes.
// `service` (optional) runs on the calling thread meanwhile: it is called again and again
// until it returns true, each call returning within milliseconds (e.g. by waiting in
// wait_done_for); the team then joins its workers. Without a service the calling thread
// is one of the workers.
Failure run_team(int threads, WorkSource& source, const std::function<void(int64_t, int)>& item,
                 const std::function<bool(TeamState&)>& service = {});

}  // namespace certimesh::parallel
