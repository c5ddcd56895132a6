#include "parallel/mpi_shared_counter.hpp"

namespace certimesh::parallel::mpi {

bool SharedCounterSource::next(IndexRange& r) {
  World& w = world();
  std::lock_guard<std::mutex> l(w.lock);
  if (exhausted_) return false;
  // The length follows what is left now (read first: a value this rank saw long ago, when
  // it took its previous range, would make it take most of what others left).
  int64_t now = 0, begin = 0;
  MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, w.counter_window);
  MPI_Fetch_and_op(nullptr, &now, MPI_INT64_T, 0, 0, MPI_NO_OP, w.counter_window);
  MPI_Win_flush(0, w.counter_window);
  const int64_t len = guided_range_length(std::max<int64_t>(n_ - now, 1), workers_, grain_);
  MPI_Fetch_and_op(&len, &begin, MPI_INT64_T, 0, 0, MPI_SUM, w.counter_window);
  MPI_Win_unlock(0, w.counter_window);
  if (begin >= n_) {
    exhausted_ = true;
    return false;
  }
  r = {begin, std::min(begin + len, n_)};
  return true;
}

int64_t SharedCounterSource::handed_out() {
  World& w = world();
  std::lock_guard<std::mutex> l(w.lock);
  int64_t now = 0;
  MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, w.counter_window);
  MPI_Fetch_and_op(nullptr, &now, MPI_INT64_T, 0, 0, MPI_NO_OP, w.counter_window);
  MPI_Win_unlock(0, w.counter_window);
  return std::min(now, n_);
}

void reset_shared_counter() {
  World& w = world();
  std::lock_guard<std::mutex> l(w.lock);
  const int64_t zero = 0;
  MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, w.counter_window);
  MPI_Accumulate(&zero, 1, MPI_INT64_T, 0, 0, 1, MPI_INT64_T, MPI_REPLACE, w.counter_window);
  MPI_Win_unlock(0, w.counter_window);
}

}  // namespace certimesh::parallel::mpi
