// MPFR's per-thread caches, freed when their thread exits.
//
// MPFR (built thread-safe, as Debian's is) caches per thread: the constants it has computed
// (π, log 2, ...), the tables of mpfr_atan (and so of mpfr_atan2u) and a pool of mpz_t.
// Only mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE) called BY that thread frees them; a thread
// that exits without the call leaves them allocated for good (LeakSanitizer reported them at
// the exit of every proof whose worker threads computed angle bounds).
#pragma once

namespace certimesh::verifier {

// Frees the calling thread's MPFR caches when the thread exits (a thread_local object's
// destructor). Call it in a thread before an MPFR function that caches; after the first
// call in a thread it costs a thread-local guard check.
void free_mpfr_caches_at_thread_exit();

}  // namespace certimesh::verifier
