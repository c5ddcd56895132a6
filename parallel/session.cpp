#include "parallel/session.hpp"

#include "parallel/on_this_process.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <thread>

#if defined(__linux__)
#include <sched.h>
#endif

#if CERTIMESH_HAVE_MPI
#include <sys/resource.h>

#include "parallel/mpi_world.hpp"
#endif

namespace certimesh::parallel {
namespace {

Schedule g_schedule = Schedule::SharedCounter;
thread_local int t_on_this_process = 0;  // OnThisProcess scopes alive on this thread

// Set by the launchers of Open MPI (mpirun), PMIx (srun --mpi=pmix) and PMI (MPICH's
// Hydra, srun --mpi=pmi2). Without them the run is one process and MPI is not started.
bool started_by_an_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

PeerStopped::PeerStopped(int r, int code)
    : std::runtime_error("rank " + std::to_string(r) + " stopped with exit code " + std::to_string(code) + "; every rank stops"),
      stopped_rank(r),
      exit_code(code) {}

const char* schedule_name(Schedule s) { return s == Schedule::Master ? "master" : "counter"; }
Schedule schedule() { return g_schedule; }
void set_schedule(Schedule s) { g_schedule = s; }

Session::Session(int& argc, char**& argv) {
  if (const char* s = std::getenv("CERTIMESH_MPI_SCHEDULE")) {
    if (std::strcmp(s, "counter") == 0) g_schedule = Schedule::SharedCounter;
    else if (std::strcmp(s, "master") == 0) g_schedule = Schedule::Master;
    else configuration_error_ = std::string("CERTIMESH_MPI_SCHEDULE must be counter or master, got '") + s + "'";
  }
#if CERTIMESH_HAVE_MPI
  if (!started_by_an_mpi_launcher()) return;
  mpi::World& w = mpi::world();
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  w.active = true;
  if (provided < MPI_THREAD_SERIALIZED) mpi::abort_all("this MPI library does not provide MPI_THREAD_SERIALIZED");
  MPI_Comm_dup(MPI_COMM_WORLD, &w.comm);
  MPI_Comm_rank(w.comm, &w.rank);
  MPI_Comm_size(w.comm, &w.size);
  MPI_Comm host;
  MPI_Comm_split_type(w.comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &host);
  MPI_Comm_size(host, &w.host_ranks);
  MPI_Comm_free(&host);
  MPI_Win_allocate(w.rank == 0 ? MPI_Aint(sizeof(int64_t)) : 0, int(sizeof(int64_t)), MPI_INFO_NULL, w.comm, &w.counter, &w.counter_window);
  if (w.rank == 0) *w.counter = 0;
  // An exception escaping a thread, or any other std::terminate, must not leave the
  // other ranks waiting for this one.
  std::set_terminate([] { mpi::abort_all("terminated (an uncaught exception?)"); });
#else
  (void)argc;
  (void)argv;
  (void)started_by_an_mpi_launcher;
#endif
}

Session::~Session() {
  if (!finished_) finish(0);
}

Finish Session::finish(int exit_code) {
  finished_ = true;
  Finish f{exit_code, exit_code};
#if CERTIMESH_HAVE_MPI
  mpi::World& w = mpi::world();
  if (!w.active) return f;
  if (w.stopped) {
    f = {w.stop_code, -1};
  } else {
    const mpi::MeetingResult m = mpi::meet(mpi::Meeting::Finish, 0, mpi::round_key(""), exit_code);
    f = m.same_kind ? Finish{m.exit_code, m.root_exit_code} : Finish{mpi::stop_code(m), m.root_exit_code};
  }
  if (std::getenv("CERTIMESH_MPI_STATS")) {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const double cpu = double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    std::fprintf(stderr, "certimesh (rank %d of %d, %s schedule): %lld rounds, %lld items computed here, %.2f s computing, %.2f s meeting, %.1f MB received, CPU %.2f s\n",
                 w.rank, w.size, schedule_name(g_schedule), (long long)w.stats.rounds, (long long)w.stats.items.load(), w.stats.computing,
                 w.stats.meeting, double(w.stats.bytes_received) / 1e6, cpu);
    for (const auto& [label, n] : w.stats.by_label)
      std::fprintf(stderr, "certimesh (rank %d of %d) round '%s': %lld rounds, %lld items computed here\n", w.rank, w.size, label.c_str(),
                   (long long)n.first, (long long)n.second);
  }
  std::set_terminate(nullptr);
  MPI_Win_free(&w.counter_window);
  MPI_Comm_free(&w.comm);
  MPI_Finalize();
  w.active = false;
#endif
  return f;
}

int rank() {
#if CERTIMESH_HAVE_MPI
  return mpi::world().rank;
#else
  return 0;
#endif
}

int ranks() {
#if CERTIMESH_HAVE_MPI
  return t_on_this_process > 0 ? 1 : mpi::world().size;
#else
  return 1;
#endif
}

OnThisProcess::OnThisProcess() { ++t_on_this_process; }
OnThisProcess::~OnThisProcess() { --t_on_this_process; }

int default_threads() {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
#if defined(__linux__)
  // Bound to fewer cores than the host has (mpirun's default binding, taskset, a cgroup
  // cpuset): those cores are this process's alone to use.
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof mask, &mask) == 0) {
    const int allowed = CPU_COUNT(&mask);
    if (allowed >= 1 && allowed < cores) return allowed;
  }
#endif
  int host_ranks = 1;
#if CERTIMESH_HAVE_MPI
  host_ranks = mpi::world().host_ranks;
#endif
  return std::max(1, cores / std::max(1, host_ranks));
}

}  // namespace certimesh::parallel
