// The α search's throughput (verifier/alpha/search.hpp): candidates proven per minute at
// 1e-5° (prove_point, prove table-3.2's code path, on 2 threads), the cheap screens per
// minute at the search's coarse tolerance, and a whole small global run (around row 4).
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "verifier/alpha/column_prover.hpp"
#include "verifier/alpha/search.hpp"

using namespace certimesh::verifier;
using namespace certimesh::verifier::alpha;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU seconds of the whole process (every thread): the figure a loaded, shared machine does
// not distort the way wall time is.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Candidates around row 2's α (unsafe, single-sided), each proven as a Table 3.2 row.
void BM_CandidatesProvenPerMinute(benchmark::State& state) {
  const Setting s;
  int n = 0;
  double secs = 0, cpu = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_seconds();
    for (int k = 0; k < 4; ++k, ++n) benchmark::DoNotOptimize(prove_point(s, 0.28511 + 1e-4 * k, 0.39882 - 1e-4 * k, 1e-5, 2));
    secs += seconds_since(t0);
    cpu += process_cpu_seconds() - c0;
  }
  state.counters["candidates_per_minute"] = 60.0 * n / secs;           // wall, 2 threads
  state.counters["candidates_per_cpu_minute"] = 60.0 * n / cpu;        // per CPU minute (all threads)
}
BENCHMARK(BM_CandidatesProvenPerMinute)->Unit(benchmark::kSecond)->Iterations(1);

// One column screened at the search's default coarse tolerance (gap 0.01° / 4).
void BM_ScreensPerMinute(benchmark::State& state) {
  const RegimeModel m = build_regime_model(Setting{}, Regime::Open);
  ColumnProofOptions o;
  o.tolerance_deg = 0.0025;
  int n = 0;
  double secs = 0, cpu = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_seconds();
    for (int k = 0; k < 4; ++k, ++n) benchmark::DoNotOptimize(prove_column_over(m, AlphaBox::point(0.28 + 1e-3 * k, 0.4), Column::MinDihedral, o));
    secs += seconds_since(t0);
    cpu += process_cpu_seconds() - c0;
  }
  state.counters["screens_per_minute_1_thread"] = 60.0 * n / secs;
  state.counters["screens_per_cpu_minute"] = 60.0 * n / cpu;
}
BENCHMARK(BM_ScreensPerMinute)->Unit(benchmark::kSecond)->Iterations(1);

// The certificate of tests/test_alpha_search.cpp (row 4's region) end to end, 2 threads.
void BM_GlobalRunAroundRow4(benchmark::State& state) {
  SearchOptions o;
  o.setting.safe = true;
  o.region = {{0.2485, 0.4105}, {0.2500, 0.4135}};
  o.threads = 2;
  SearchResult r;
  for (auto _ : state) r = search_alpha(o);
  state.counters["screens"] = double(r.screens);
  state.counters["gap_deg"] = r.gap;
}
BENCHMARK(BM_GlobalRunAroundRow4)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
