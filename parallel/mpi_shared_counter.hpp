// MPI only: the shared-counter schedule. The round's next unassigned index is an int64_t
// in an MPI window on rank 0; a worker of any rank reads it and takes its next range with
// an atomic MPI_Fetch_and_op (MPI_SUM of the range length), one-sided: on one host (osc/sm) rank 0
// does nothing for it; across hosts MPI may need rank 0 to enter the library, which its
// service thread does every millisecond (serve_progress).
#pragma once
#include "parallel/mpi_world.hpp"
#include "parallel/thread_team.hpp"
#include "parallel/work_source.hpp"

namespace certimesh::parallel::mpi {

class SharedCounterSource : public WorkSource {
 public:
  // workers: every worker of every rank (for the range lengths).
  SharedCounterSource(int64_t n, int64_t workers, int64_t grain) : n_(n), workers_(workers), grain_(grain) {}
  bool next(IndexRange& r) override;
  // The indices handed out so far (rank 0's view; for progress).
  int64_t handed_out();

 private:
  const int64_t n_, workers_, grain_;
  bool exhausted_ = false;
};

// On rank 0, between rounds: sets the counter back to 0. Every rank has stopped taking
// from it once the previous round's results were exchanged.
void reset_shared_counter();

}  // namespace certimesh::parallel::mpi
