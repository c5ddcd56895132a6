#include "parallel/mpi_master.hpp"

#include <algorithm>
#include <array>
#include <thread>

namespace certimesh::parallel::mpi {
namespace {
constexpr int kRequestTag = 7301, kRangeTag = 7302;
}

bool MasterClientSource::next(IndexRange& r) {
  World& w = world();
  std::lock_guard<std::mutex> one_request_at_a_time(lock_);
  if (exhausted_) return false;
  const int64_t ask = 1;
  std::array<int64_t, 2> range{};
  MPI_Request answer;
  {
    std::lock_guard<std::mutex> l(w.lock);
    MPI_Irecv(range.data(), 2, MPI_INT64_T, 0, kRangeTag, w.comm, &answer);
    MPI_Send(&ask, 1, MPI_INT64_T, 0, kRequestTag, w.comm);
  }
  wait(answer);
  if (range[0] >= range[1]) {
    exhausted_ = true;
    return false;
  }
  r = {range[0], range[1]};
  return true;
}

MasterDispatcher::MasterDispatcher(LocalCounter& counter) : counter_(counter) {
  if (world().size > 1) post();
}

MasterDispatcher::~MasterDispatcher() {
  if (request_ != MPI_REQUEST_NULL) {  // only when leaving early: no rank will send
    std::lock_guard<std::mutex> l(world().lock);
    MPI_Cancel(&request_);
    MPI_Request_free(&request_);
  }
}

void MasterDispatcher::post() {
  World& w = world();
  std::lock_guard<std::mutex> l(w.lock);
  MPI_Irecv(&incoming_, 1, MPI_INT64_T, MPI_ANY_SOURCE, kRequestTag, w.comm, &request_);
}

bool MasterDispatcher::serve(TeamState& team) {
  World& w = world();
  if (released_ == w.size - 1) return team.wait_done_for(std::chrono::milliseconds(50));
  int arrived = 0;
  MPI_Status status;
  {
    std::lock_guard<std::mutex> l(w.lock);
    MPI_Test(&request_, &arrived, &status);
    if (arrived) {
      IndexRange r;
      const bool some = counter_.next(r);
      const std::array<int64_t, 2> range{some ? r.begin : 0, some ? r.end : 0};
      MPI_Send(range.data(), 2, MPI_INT64_T, status.MPI_SOURCE, kRangeTag, w.comm);
      released_ += !some;
    }
  }
  if (arrived) {
    idle_polls_ = 0;
    if (released_ < w.size - 1) post();
    return false;
  }
  // 20 µs for the first 50 idle polls, then doubling every 10 up to 1 ms.
  const int backoff = idle_polls_ < 50 ? 0 : std::min(6, (idle_polls_ - 50) / 10);
  ++idle_polls_;
  std::this_thread::sleep_for(std::chrono::microseconds(std::min(1000, 20 << backoff)));
  return false;
}

}  // namespace certimesh::parallel::mpi
