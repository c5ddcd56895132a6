// Time of each lattice check (thesis ch. 4). The thesis gives no timings for these
// computer checks ("the verification was carried out by a computer"), so no seed figure.
#include <benchmark/benchmark.h>

#include "verifier/lattice/lemma12.hpp"
#include "verifier/lattice/proposition2.hpp"
#include "verifier/lattice/table41.hpp"
#include "verifier/lattice/theorem14.hpp"

namespace {
namespace vl = certimesh::verifier::lattice;
namespace lat = certimesh::lattice;

void BM_LatticeProposition2(benchmark::State& st) {
  for (auto _ : st)
    for (auto L : {lat::SC(0), lat::BCC(0), lat::FCC(0)}) benchmark::DoNotOptimize(vl::lattice_constants(L));
}
void BM_LatticeLemma11(benchmark::State& st) {
  int64_t n = 0;
  for (auto _ : st) n = vl::prove_lemma11().stats.tetrahedra;
  st.counters["tetrahedra"] = double(n);
  st.counters["tets_per_ms"] = benchmark::Counter(double(n) / 1000.0, benchmark::Counter::kIsIterationInvariantRate);
}
void BM_LatticeLemma12(benchmark::State& st) {
  int64_t n = 0;
  for (auto _ : st) n = vl::prove_lemma12().stats.tetrahedra;
  st.counters["tetrahedra"] = double(n);
}
void BM_LatticeTable41(benchmark::State& st) {
  size_t rows = 0;
  for (auto _ : st) rows = vl::table41().row_count();
  st.counters["rows"] = double(rows);
}
void BM_LatticeTheorem14(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(vl::prove_theorem14());
}
// One Theorem 14 box per run (exact connectivity, lattice spheres, interval branch and bound).
void BM_LatticeTheorem14Case(benchmark::State& st) {
  vl::Theorem14Options o;
  o.only_case = int(st.range(0));
  long long boxes = 0;
  for (auto _ : st) boxes = vl::prove_theorem14(o).cases.at(0).boxes;
  st.counters["boxes"] = double(boxes);
}
BENCHMARK(BM_LatticeProposition2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatticeLemma11)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatticeLemma12)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatticeTable41)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatticeTheorem14)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LatticeTheorem14Case)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);
}  // namespace
