// MPI only (built when CERTIMESH_HAVE_MPI): the session's communicator, the lock every MPI
// call of this layer holds (the session asks for MPI_THREAD_SERIALIZED) and the meeting
// of the ranks that starts a round or finishes the run.
#pragma once
#include <mpi.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace certimesh::parallel::mpi {

// What this rank did in its rounds (printed at finish when CERTIMESH_MPI_STATS is set).
struct RoundStats {
  int64_t rounds = 0;
  std::atomic<int64_t> items{0};  // computed on this rank
  double computing = 0;           // seconds between a round's start and this rank's share done
  double meeting = 0;             // seconds waiting for the others and exchanging results
  int64_t bytes_received = 0;
  // Per round label: rounds, and items computed on this rank (which rounds a run shared, and
  // whether this rank took part in them).
  std::map<std::string, std::pair<int64_t, int64_t>> by_label;
};

struct World {
  bool active = false;           // MPI initialized and not yet finalized
  MPI_Comm comm = MPI_COMM_NULL;  // a duplicate of MPI_COMM_WORLD
  int rank = 0, size = 1;
  int host_ranks = 1;             // ranks sharing this host (MPI_COMM_TYPE_SHARED)
  std::mutex lock;                // held around every MPI call of the layer
  MPI_Win counter_window = MPI_WIN_NULL;  // one int64_t on rank 0: the shared counter
  int64_t* counter = nullptr;             // its memory (on rank 0)
  // Set when a meeting found a rank finishing while others started a round: the run
  // stops with this code and finish() does not meet again.
  bool stopped = false;
  int stop_code = 0;
  RoundStats stats;
};
World& world();

// Where the ranks meet. Every rank passes what it is about to do; all of them learn
// whether they agree (the same kind, round size and key on every rank), the largest exit
// code, the root's and the highest finishing rank.
enum class Meeting : int64_t { Round = 0, Finish = 1 };
struct MeetingResult {
  bool same_kind = true, same_round = true;
  int exit_code = 0;       // the largest passed
  int root_exit_code = -1;  // the root's, if it was finishing
  int finishing_rank = -1;  // the highest rank that was finishing
};
MeetingResult meet(Meeting kind, int64_t n, uint64_t key, int exit_code);

// Completes a nonblocking MPI operation without spinning on a core: polls (under the
// world lock) and, after a few polls, sleeps between them (up to 0.5 ms), so that a
// waiting rank leaves its core to the ranks and threads still working. (Blocking MPI
// calls spin: Open MPI polls its queues at full speed.)
void wait(MPI_Request& request);

// Returns once every rank has called it (MPI_Ibarrier and wait): before a collective
// exchange, so that the ranks that arrive first sleep rather than spin, and the exchange
// itself, with everyone present, takes microseconds.
void wait_for_every_rank();

// The exit code when some ranks finished while others started a round: theirs, or 3 (an
// internal error) if they finished with 0 — the ranks no longer ran the same program.
inline int stop_code(const MeetingResult& m) { return m.exit_code > 0 ? m.exit_code : 3; }

// For what can no longer be agreed on (e.g. a rank failing inside a collective
// exchange): the message on stderr, then MPI_Abort ends every rank with exit code 3.
[[noreturn]] void abort_all(const std::string& why);

// 62-bit key of a round label and of this build (compiler, pointer size, byte order), so
// that ranks running another build or another program disagree at their first meeting.
uint64_t round_key(const std::string& label);

}  // namespace certimesh::parallel::mpi
