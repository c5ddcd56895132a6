// map_indexed(n, f, options): one round of n independent work items, shared over the
// threads of this process and, under mpirun, over every rank (parallel/session.hpp).
//
//   std::vector<T> out = parallel::map_indexed<T>(n, [&](int64_t i) { return g(i); }, options);
//
// Contract: f(i) is called exactly once for each i in [0, n), on some rank and thread,
// in no particular order. It must be a pure function of i and of inputs every rank holds
// identically (they all ran the same program on the same input up to here); it may read
// shared state but must not write any. The result is out[i] = f(i), in index order, on
// every rank (Gather::EveryRank) or on the root only (Gather::Root; elsewhere empty), so
// whatever is computed from it is the same bytes for every rank and thread count.
// T is default-constructible and encodable (parallel/codec.hpp).
//
// Items are handed out dynamically in ranges (parallel/work_source.hpp): a rank that
// draws cheap items simply asks for more. If some f(i) throws, every rank throws the
// error of the smallest such i (parallel/round_failure.hpp) once the round is over.
// Every rank must call the same rounds in the same order, with the same n and label; f
// must not start a round itself.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "parallel/codec.hpp"
#include "parallel/round_failure.hpp"
#include "parallel/session.hpp"

namespace certimesh::parallel {

enum class Gather : uint8_t { EveryRank, Root };

struct RoundOptions {
  int threads = 0;      // per rank; 0: default_threads()
  int64_t grain = 1;    // fewest items handed out at once (raise it when items take microseconds)
  std::string label;    // names the round in errors; the same on every rank
  Gather gather = Gather::EveryRank;
  // Called on the root only, about every 200 ms, with the items finished (one process) or
  // handed out (several ranks) so far.
  std::function<void(int64_t)> progress;
};

namespace detail {

// One process: item(i) for every i on o.threads threads; rethrows the first failure.
void run_local(int64_t n, const RoundOptions& o, const std::function<void(int64_t)>& item);

// Several ranks: item(i, writer) encodes f(i); returns, for every index, where its bytes
// lie (on every rank, or on the root only), in storage the next round reuses.
struct RoundBytes {
  const char* data = nullptr;
  std::vector<std::pair<int64_t, int64_t>> item;  // [i] = (offset, length) in data
};
RoundBytes run_distributed(int64_t n, const RoundOptions& o, const std::function<void(int64_t, ByteWriter&)>& item);

}  // namespace detail

template <class T, class F>
std::vector<T> map_indexed(int64_t n, const F& f, const RoundOptions& o = {}) {
  static_assert(!std::is_same_v<T, bool>, "std::vector<bool> cannot be written by index from threads: use uint8_t");
  std::vector<T> out;
  if (!distributed()) {
    out.resize(size_t(n));
    detail::run_local(n, o, [&](int64_t i) { out[size_t(i)] = f(i); });
    return out;
  }
  const detail::RoundBytes bytes = detail::run_distributed(n, o, [&](int64_t i, ByteWriter& w) {
    const T v = f(i);
    encode(w, v);
  });
  if (bytes.item.empty() && n > 0) return out;  // Gather::Root, not the root
  out.resize(size_t(n));
  for (int64_t i = 0; i < n; ++i) {
    ByteReader r(bytes.data + bytes.item[size_t(i)].first, size_t(bytes.item[size_t(i)].second));
    decode(r, out[size_t(i)]);
    if (!r.at_end()) throw RoundError("parallel: round '" + o.label + "': a result is longer than its type");
  }
  return out;
}

// The threads of this process only (no result exchange): f(i) for every i in [0, n), each
// exactly once, on `threads` threads (0: default_threads()); `progress` as above, with
// the items finished. For work every rank needs done on its own data.
void for_each_index(int64_t n, int threads, const std::function<void(int64_t)>& f, const std::function<void(int64_t)>& progress = {});

}  // namespace certimesh::parallel
