// The process's CPU time (every thread's, user + system): a phase's CPU cost beside its wall
// time. On a shared machine a short phase's wall time follows the load; its CPU time much
// less (the meshing rate a benchmark reports from it is stable where the wall clock's is not).
#pragma once
#include <ctime>

namespace certimesh::stuffing {

inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace certimesh::stuffing
