#include "verifier/interval/mpfr_thread_caches.hpp"

#include <mpfr.h>

namespace certimesh::verifier {

namespace {

struct ThreadCaches {
  ThreadCaches() = default;
  ThreadCaches(const ThreadCaches&) = delete;
  ThreadCaches& operator=(const ThreadCaches&) = delete;
  ~ThreadCaches() { mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE); }
};

}  // namespace

void free_mpfr_caches_at_thread_exit() {
  thread_local ThreadCaches caches;
  (void)caches;
}

}  // namespace certimesh::verifier
