// The processes one certimesh run is shared over. Without an MPI launcher (or in a build
// without MPI) that is this one process. Under `mpirun -np K certimesh ...` it is the K
// ranks of MPI_COMM_WORLD: every rank runs the same program on the same inputs, and each
// round of independent work items (parallel/map_indexed.hpp) is shared over all of them,
// so the results, and every report made of them, are the same bytes for every rank and
// thread count. Only the root (rank 0) prints and writes files.
//
// Exactly one Session exists, created first thing in main and finished last. Whatever
// happens on one rank, no rank waits forever: the ranks meet only at the start of a round,
// at its end and at finish(), each meeting says which of the three it is, and a rank that
// arrives at finish() while the others start a round stops them all (PeerStopped).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace certimesh::parallel {

// How the items of a round are handed out over the ranks (both dynamic: a worker takes
// the next range of indices when it is free; range sizes shrink as the round empties).
enum class Schedule : uint8_t {
  SharedCounter,  // MPI_Fetch_and_op on a counter in an MPI window on rank 0 (one-sided)
  Master,         // rank 0 answers every other rank's request for its next range
};

// The outcome of finish(): the run's exit code agreed over all ranks (the largest), and
// the code the root finished with (-1 if the root was stopped at the start of a round).
struct Finish {
  int exit_code = 0;
  int root_exit_code = 0;
};

class Session {
 public:
  // Initializes MPI (MPI_Init_thread, MPI_THREAD_SERIALIZED) when the process was started
  // by an MPI launcher and certimesh was built with MPI; otherwise a one-process session.
  // The schedule comes from CERTIMESH_MPI_SCHEDULE (counter | master; default counter).
  Session(int& argc, char**& argv);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  // finish(0) if finish() was not called.
  ~Session();
  // Every rank calls it once, last: agrees on the exit code and finalizes MPI.
  Finish finish(int exit_code);
  // Not empty when CERTIMESH_MPI_SCHEDULE holds something else than counter or master.
  const std::string& configuration_error() const { return configuration_error_; }

 private:
  std::string configuration_error_;
  bool finished_ = false;
};

int rank();              // 0 in a one-process session; inside an OnThisProcess scope still the process's rank
int ranks();             // 1 in a one-process session, and on a thread inside an OnThisProcess scope (on_this_process.hpp)
inline bool is_root() { return rank() == 0; }
inline bool distributed() { return ranks() > 1; }
// Threads per rank when the user asks for 0 ("all cores"), at least 1: the cores this
// process may run on (its CPU affinity, e.g. the one core Open MPI binds a rank to by
// default for <= 2 ranks), or, when it may run on all of them, this host's cores shared
// by the ranks on this host. Results never depend on it (every round is thread-count
// independent); it only avoids threads sharing a core.
int default_threads();
Schedule schedule();
void set_schedule(Schedule s);  // every rank must set the same, between rounds
const char* schedule_name(Schedule s);  // "counter", "master"

// Thrown on every rank still working when another rank finished early (an error that
// only it saw, e.g. a file only it could not write): the run stops with that exit code.
struct PeerStopped : std::runtime_error {
  PeerStopped(int stopped_rank, int exit_code);
  int stopped_rank, exit_code;
};

// Thrown on every rank when the ranks do not run the same program on the same inputs
// (a round of another size or name, or a different build, on some rank).
struct RanksDiverged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace certimesh::parallel
