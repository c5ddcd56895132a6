#include "parallel/mpi_world.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <thread>
#include <cstdio>
#include <cstdlib>

namespace certimesh::parallel::mpi {

World& world() {
  static World w;
  return w;
}

MeetingResult meet(Meeting kind, int64_t n, uint64_t key, int exit_code) {
  World& w = world();
  const int64_t k = int64_t(kind), finishing = kind == Meeting::Finish;
  // One MPI_MAX reduction carries both the largest and (negated) the smallest of each
  // value that must agree.
  std::array<int64_t, 9> v{k, -k, n, -n, int64_t(key), -int64_t(key), exit_code, (w.rank == 0 && finishing) ? exit_code : -1,
                           finishing ? w.rank : -1};
  wait_for_every_rank();
  {
    std::lock_guard<std::mutex> l(w.lock);
    MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_INT64_T, MPI_MAX, w.comm);
  }
  MeetingResult m;
  m.same_kind = v[0] == -v[1];
  m.same_round = m.same_kind && v[2] == -v[3] && v[4] == -v[5];
  m.exit_code = int(v[6]);
  m.root_exit_code = int(v[7]);
  m.finishing_rank = int(v[8]);
  return m;
}

void wait(MPI_Request& request) {
  World& w = world();
  for (int polls = 0;; ++polls) {
    int done = 0;
    {
      std::lock_guard<std::mutex> l(w.lock);
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    }
    if (done) return;
    if (polls < 50) std::this_thread::yield();
    else std::this_thread::sleep_for(std::chrono::microseconds(std::min(500, 10 << std::min(6, (polls - 50) / 10))));
  }
}

void wait_for_every_rank() {
  World& w = world();
  MPI_Request request;
  {
    std::lock_guard<std::mutex> l(w.lock);
    MPI_Ibarrier(w.comm, &request);
  }
  wait(request);
}

void abort_all(const std::string& why) {
  World& w = world();
  std::fprintf(stderr, "certimesh (rank %d): %s: stopping every rank\n", w.rank, why.c_str());
  std::fflush(stderr);
  MPI_Abort(w.comm == MPI_COMM_NULL ? MPI_COMM_WORLD : w.comm, 3);
  std::abort();  // not reached
}

uint64_t round_key(const std::string& label) {
  // FNV-1a over the label and the build's description.
  const uint32_t probe = 1;
  const std::string text = label + '\0' + __VERSION__ + '\0' + std::to_string(sizeof(void*)) + (*reinterpret_cast<const char*>(&probe) ? "le" : "be");
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h >> 2;
}

}  // namespace certimesh::parallel::mpi
