// MPI only: one round of map_indexed over every rank. The ranks meet (the same round
// everywhere?), compute with the session's schedule, then exchange a fixed-size header
// (bytes of results, or the failure) and, if no rank failed, the results themselves.
#pragma once
#include "parallel/map_indexed.hpp"

namespace certimesh::parallel::mpi {

detail::RoundBytes run_round(int64_t n, const RoundOptions& o, const std::function<void(int64_t, ByteWriter&)>& item);

}  // namespace certimesh::parallel::mpi
