// Where a worker thread takes the indices it computes next: a range of the round's items
// handed out once, to one worker, when it asks (dynamic load balancing: item costs vary by
// orders of magnitude, so nothing is split in advance).
//
// Range sizes follow guided self-scheduling: a worker takes about remaining / (8·workers)
// items, never fewer than `grain` (or what is left), so that the first ranges are long
// (few requests) and the last ones short (every worker finishes at about the same time).
// 8 rather than the classic 1 or 2: on a shared machine a worker's speed varies, and a
// long range taken by a worker that then gets little CPU holds the whole round up.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstdint>

namespace certimesh::parallel {

struct IndexRange {
  int64_t begin = 0, end = 0;  // [begin, end)
};

// The length of the next range when `remaining` items are left for `workers` workers.
inline int64_t guided_range_length(int64_t remaining, int64_t workers, int64_t grain) {
  return std::min(remaining, std::max(std::max<int64_t>(grain, 1), remaining / (8 * std::max<int64_t>(workers, 1))));
}

class WorkSource {
 public:
  virtual ~WorkSource() = default;
  // The calling worker's next range; false once the round has none left (and from then on).
  // Called concurrently by the workers of this process.
  virtual bool next(IndexRange& r) = 0;
};

// Items [0, n) handed out from a counter in this process.
class LocalCounter : public WorkSource {
 public:
  LocalCounter(int64_t n, int64_t workers, int64_t grain) : n_(n), workers_(workers), grain_(grain) {}
  bool next(IndexRange& r) override {
    int64_t at = next_.load();
    for (;;) {
      if (at >= n_) return false;
      const int64_t len = guided_range_length(n_ - at, workers_, grain_);
      if (next_.compare_exchange_weak(at, at + len)) {
        r = {at, at + len};
        return true;
      }
    }
  }
  int64_t handed_out() const { return std::min(next_.load(), n_); }

 private:
  const int64_t n_, workers_, grain_;
  std::atomic<int64_t> next_{0};
};

}  // namespace certimesh::parallel
