#include "parallel/distributed_round.hpp"

#include <chrono>
#include <climits>
#include <cstring>
#include <memory>

#include "parallel/mpi_master.hpp"
#include "parallel/mpi_shared_counter.hpp"
#include "parallel/mpi_world.hpp"
#include "parallel/thread_team.hpp"

namespace certimesh::parallel::mpi {
namespace {

// What each rank tells the others once it has computed its share.
struct Header {
  int64_t bytes = 0;  // its encoded results
  int64_t failure_index = 0;
  int32_t failure_kind = 0;  // Failure::Kind
  int32_t message_length = 0;
  char message[496] = {};
};

Header header_of(int64_t bytes, const Failure& f) {
  Header h;
  h.bytes = bytes;
  h.failure_index = f.index;
  h.failure_kind = int32_t(f.kind);
  h.message_length = int32_t(std::min(f.message.size(), sizeof h.message));
  std::memcpy(h.message, f.message.data(), size_t(h.message_length));
  return h;
}

// What a round's results travel in, kept from round to round: fresh pages are slow to
// touch (page faults), and rounds follow each other by the hundred.
struct Buffers {
  std::vector<std::vector<char>> per_worker;  // the items each worker thread computed
  std::vector<char> mine;                     // this rank's share, as sent
  std::vector<char> all;                      // every rank's, as received
};
Buffers& buffers() {
  static Buffers b;
  return b;
}

// Calls `progress` at most every 200 ms.
struct ProgressClock {
  const std::function<void(int64_t)>& progress;
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  template <class Count>
  void tick(const Count& handed_out) {
    if (!progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(200)) return;
    last = now;
    progress(handed_out());
  }
};

// Computes this rank's share of the round into one buffer per worker thread, each item
// as [index][length][bytes]. Returns the first failure.
Failure compute_share(int64_t n, const RoundOptions& o, int threads, const std::function<void(int64_t, ByteWriter&)>& item,
                      std::vector<std::vector<char>>& buffers) {
  World& w = world();
  const int64_t workers = int64_t(w.size) * threads;
  const auto compute = [&](int64_t i, int worker) {
    std::vector<char>& b = buffers[size_t(worker)];
    ByteWriter out(b);
    encode(out, i);
    const size_t at = b.size();
    encode(out, int64_t(0));
    item(i, out);
    w.stats.items.fetch_add(1, std::memory_order_relaxed);
    const int64_t length = int64_t(b.size() - at - sizeof(int64_t));
    std::memcpy(b.data() + at, &length, sizeof length);
  };
  ProgressClock clock{o.progress};
  if (schedule() == Schedule::SharedCounter) {
    SharedCounterSource source(n, workers, o.grain);
    if (w.rank != 0) return run_team(threads, source, compute);
    // Rank 0's calling thread enters MPI every millisecond: across hosts the one-sided
    // operations on its window may need it to make progress.
    return run_team(threads, source, compute, [&](TeamState& team) {
      {
        std::lock_guard<std::mutex> l(w.lock);
        int flag = 0;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, w.comm, &flag, MPI_STATUS_IGNORE);
      }
      clock.tick([&] { return source.handed_out(); });
      return team.wait_done_for(std::chrono::milliseconds(1));
    });
  }
  if (w.rank != 0) {
    MasterClientSource source;
    return run_team(threads, source, compute);
  }
  LocalCounter counter(n, workers, o.grain);
  MasterDispatcher dispatcher(counter);
  return run_team(threads, counter, compute, [&](TeamState& team) {
    clock.tick([&] { return counter.handed_out(); });
    return dispatcher.serve(team);
  });
}

}  // namespace

detail::RoundBytes run_round(int64_t n, const RoundOptions& o, const std::function<void(int64_t, ByteWriter&)>& item) {
  World& w = world();
  const auto t_meet = std::chrono::steady_clock::now();
  if (w.rank == 0 && schedule() == Schedule::SharedCounter) reset_shared_counter();
  const MeetingResult m = meet(Meeting::Round, n, round_key(o.label), 0);
  if (!m.same_kind) {
    w.stopped = true;
    w.stop_code = stop_code(m);
    throw PeerStopped(m.finishing_rank, w.stop_code);
  }
  if (!m.same_round) throw RanksDiverged("round '" + o.label + "' is not the same on every rank (another input, program or build on some rank)");

  const int threads = o.threads > 0 ? o.threads : default_threads();
  const auto t_compute = std::chrono::steady_clock::now();
  const int64_t items_before = w.stats.items.load();
  Buffers& buf = buffers();
  std::vector<char>& mine = buf.mine;
  mine.clear();
  Failure failure;
  try {
    if (buf.per_worker.size() < size_t(threads)) buf.per_worker.resize(size_t(threads));
    for (auto& b : buf.per_worker) b.clear();
    failure = compute_share(n, o, threads, item, buf.per_worker);
    for (const auto& b : buf.per_worker) mine.insert(mine.end(), b.begin(), b.end());
  } catch (...) {
    failure.keep_first(Failure::current(-1, ""));
  }
  if (failure && failure.kind != Failure::Kind::Input) failure.message = "rank " + std::to_string(w.rank) + ": " + failure.message;
  if (mine.size() > size_t(INT_MAX) && !failure) {
    failure.kind = Failure::Kind::Other;
    failure.index = -1;
    failure.message = "rank " + std::to_string(w.rank) + ": round '" + o.label + "': more than 2 GiB of results";
  }

  const auto t_exchange = std::chrono::steady_clock::now();
  // Everything below either completes on every rank or ends them all.
  std::vector<Header> headers(size_t(w.size));
  {
    const Header h = header_of(int64_t(mine.size()), failure);
    wait_for_every_rank();
    std::lock_guard<std::mutex> l(w.lock);
    MPI_Allgather(&h, int(sizeof h), MPI_BYTE, headers.data(), int(sizeof h), MPI_BYTE, w.comm);
  }
  Failure first;
  int64_t total = 0;
  for (const Header& h : headers) {
    total += h.bytes;
    if (h.failure_kind == 0) continue;
    Failure f;
    f.kind = Failure::Kind(h.failure_kind);
    f.index = h.failure_index;
    f.message.assign(h.message, size_t(h.message_length));
    first.keep_first(f);
  }
  if (first) first.rethrow();
  if (total > int64_t(INT_MAX)) throw RoundError("parallel: round '" + o.label + "': more than 2 GiB of results");

  detail::RoundBytes out;
  const bool here = o.gather == Gather::EveryRank || w.rank == 0;
  try {
    std::vector<int> counts(size_t(w.size)), displs(size_t(w.size));
    for (int r = 0, at = 0; r < w.size; ++r) {
      counts[size_t(r)] = int(headers[size_t(r)].bytes);
      displs[size_t(r)] = at;
      at += counts[size_t(r)];
    }
    if (here) buf.all.resize(size_t(total));
    std::lock_guard<std::mutex> l(w.lock);  // every rank is here: no long wait
    if (o.gather == Gather::EveryRank)
      MPI_Allgatherv(mine.data(), int(mine.size()), MPI_BYTE, buf.all.data(), counts.data(), displs.data(), MPI_BYTE, w.comm);
    else
      MPI_Gatherv(mine.data(), int(mine.size()), MPI_BYTE, buf.all.data(), counts.data(), displs.data(), MPI_BYTE, 0, w.comm);
  } catch (const std::exception& e) {
    abort_all(std::string("exchanging the results of round '") + o.label + "': " + e.what());
  }
  const auto t_end = std::chrono::steady_clock::now();
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  w.stats.rounds += 1;
  w.stats.computing += seconds(t_compute, t_exchange);
  w.stats.meeting += seconds(t_meet, t_compute) + seconds(t_exchange, t_end);
  w.stats.bytes_received += total;
  auto& label = w.stats.by_label[o.label];
  label.first += 1;
  label.second += w.stats.items.load() - items_before;
  if (!here) return out;

  // Every index exactly once.
  out.item.assign(size_t(n), {-1, 0});
  const auto bad = [&] { return RoundError("parallel: round '" + o.label + "': the ranks' results do not cover every index exactly once"); };
  out.data = buf.all.data();
  const size_t size = size_t(total);
  for (size_t at = 0; at < size;) {
    int64_t i = 0, length = 0;
    if (size - at < 2 * sizeof(int64_t)) throw bad();
    std::memcpy(&i, out.data + at, sizeof i);
    std::memcpy(&length, out.data + at + sizeof i, sizeof length);
    at += 2 * sizeof(int64_t);
    if (i < 0 || i >= n || length < 0 || out.item[size_t(i)].first >= 0 || size_t(length) > size - at) throw bad();
    out.item[size_t(i)] = {int64_t(at), length};
    at += size_t(length);
  }
  for (const auto& it : out.item)
    if (it.first < 0) throw bad();
  return out;
}

}  // namespace certimesh::parallel::mpi
