#include "meshers/domains/evaluation_threads.hpp"

#include <stdexcept>

namespace certimesh {
namespace {
std::atomic<int> g_threads{1};
std::atomic<int64_t> g_batch{0};
}  // namespace

void set_evaluation_threads(int n) {
  if (n < 1) throw std::invalid_argument("evaluation threads must be at least 1");
  g_threads = n;
}
int evaluation_threads() { return g_threads; }
int hardware_threads() { return int(std::max(1u, std::thread::hardware_concurrency())); }
int64_t batch_evaluations() { return g_batch; }
void add_batch_evaluations(int64_t n) { g_batch += n; }

}  // namespace certimesh
