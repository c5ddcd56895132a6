// MPI only: the master schedule. Rank 0 holds the round's counter (a LocalCounter its own
// workers take from directly); every other rank asks it for its next range with a message
// and waits for the answer. Rank 0's calling thread answers (serve), polling every 20 µs
// after a request and backing off to 1 ms while none comes (so that it leaves its core to
// the workers: on 2 cores a 20 µs poll cost a worker's share); a rank whose request is
// answered with an empty range asks no more.
#pragma once
#include "parallel/mpi_world.hpp"
#include "parallel/thread_team.hpp"
#include "parallel/work_source.hpp"

namespace certimesh::parallel::mpi {

// On ranks other than 0: ranges requested from rank 0, one request at a time.
class MasterClientSource : public WorkSource {
 public:
  bool next(IndexRange& r) override;

 private:
  std::mutex lock_;
  bool exhausted_ = false;
};

// On rank 0: answers the other ranks' requests from `counter` until each of them got its
// empty range. serve() is a TeamState service (thread_team.hpp): true once every other
// rank is answered empty and rank 0's own workers are done.
class MasterDispatcher {
 public:
  explicit MasterDispatcher(LocalCounter& counter);
  ~MasterDispatcher();
  bool serve(TeamState& team);

 private:
  void post();
  LocalCounter& counter_;
  MPI_Request request_ = MPI_REQUEST_NULL;
  int64_t incoming_ = 0;
  int released_ = 0;  // ranks answered with an empty range
  int idle_polls_ = 0;  // polls since the last request
};

}  // namespace certimesh::parallel::mpi
