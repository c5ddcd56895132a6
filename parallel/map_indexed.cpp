#include "parallel/map_indexed.hpp"

#include <chrono>
#include <stdexcept>

#include "parallel/thread_team.hpp"
#include "parallel/work_source.hpp"

#if CERTIMESH_HAVE_MPI
#include "parallel/distributed_round.hpp"
#endif

namespace certimesh::parallel {
namespace detail {

void run_local(int64_t n, const RoundOptions& o, const std::function<void(int64_t)>& item) {
  const int threads = o.threads > 0 ? o.threads : default_threads();
  LocalCounter counter(n, threads, o.grain);
  std::function<bool(TeamState&)> service;
  if (o.progress)
    service = [&](TeamState& team) {
      const bool done = team.wait_done_for(std::chrono::milliseconds(200));
      o.progress(team.finished_items());
      return done;
    };
  const Failure f = run_team(threads, counter, [&](int64_t i, int) { item(i); }, service);
  if (f) f.rethrow();
}

RoundBytes run_distributed(int64_t n, const RoundOptions& o, const std::function<void(int64_t, ByteWriter&)>& item) {
#if CERTIMESH_HAVE_MPI
  return mpi::run_round(n, o, item);
#else
  (void)n, (void)o, (void)item;
  throw std::logic_error("parallel: several ranks in a build without MPI");
#endif
}

}  // namespace detail

void for_each_index(int64_t n, int threads, const std::function<void(int64_t)>& f, const std::function<void(int64_t)>& progress) {
  RoundOptions o;
  o.threads = threads;
  o.progress = progress;
  detail::run_local(n, o, f);
}

}  // namespace certimesh::parallel
