// The whole of Table 3.2 on the double backend (wall time, boxes per second) beside a
// subset on the MPFR backend, in the same run; the target is under 60 s on 2 cores. And
// the cost of observing the branch and bound's leaves (what a certificate writer pays).
#include <benchmark/benchmark.h>

#include <chrono>
#include <limits>

#include "meshers/stuffing/alpha_table.hpp"
#include "verifier/angle_bnb.hpp"
#include "verifier/angle_problem.hpp"
#include "verifier/table32_prover.hpp"

using namespace certimesh;

namespace {

double run_rows(const std::vector<int>& rows, verifier::Backend backend, int64_t* boxes) {
  const auto t0 = std::chrono::steady_clock::now();
  *boxes = 0;
  for (int row : rows) {
    const cases::RowSpec s = cases::row_spec(row);
    verifier::ProveOptions o;
    o.tolerance_deg = 1e-5;
    o.backend = backend;
    o.mpfr_precision = 64;
    const auto r = verifier::prove_row(row, s, stuffing::StencilTable::standard(), o);
    for (const auto& c : r.column) *boxes += c.boxes;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_Table32Double(benchmark::State& state) {
  std::vector<int> all;
  for (int r = 1; r <= 13; ++r) all.push_back(r);
  double secs = 0;
  int64_t boxes = 0;
  for (auto _ : state) secs += run_rows(all, verifier::Backend::Double, &boxes);
  const double n = double(state.iterations());
  state.counters["table_seconds"] = secs / n;
  state.counters["boxes_per_second"] = double(boxes) / (secs / n);
  state.counters["x_target_60s"] = 60.0 / (secs / n);
}
BENCHMARK(BM_Table32Double)->Unit(benchmark::kSecond)->Iterations(1);

// Rows 13 and 5 on both backends: the MPFR backend's cost relative to double.
void BM_Table32MpfrVsDouble(benchmark::State& state) {
  double d = 0, m = 0;
  int64_t bd = 0, bm = 0;
  for (auto _ : state) {
    d += run_rows({13, 5}, verifier::Backend::Double, &bd);
    m += run_rows({13, 5}, verifier::Backend::Mpfr, &bm);
  }
  state.counters["double_seconds"] = d;
  state.counters["mpfr_seconds"] = m;
  state.counters["mpfr_over_double"] = m / d;
}
BENCHMARK(BM_Table32MpfrVsDouble)->Unit(benchmark::kSecond)->Iterations(1);

struct CountLeaves : verifier::AngleLeafObserver {
  int64_t leaves = 0;
  void closed(const verifier::bnb::Leaf<3>&) override { ++leaves; }
};

// Row 13's minimum dihedral angle, subproblem by subproblem on one thread, without an
// observer (the proof's path: no leaf is built) and with one that counts the leaves.
void BM_AngleSearchObserverCost(benchmark::State& state) {
  const cases::RowSpec spec = cases::row_spec(13);
  const auto ps = verifier::build_problems(cases::enumerate_cases(stuffing::StencilTable::standard(), spec, false), spec);
  double seed = std::numeric_limits<double>::infinity();
  for (const auto& p : ps.dihedral) seed = std::min(seed, verifier::sample_angle(p, spec, true, nullptr));
  verifier::BnbSettings st;
  st.tolerance_deg = 1e-5;
  const auto run_all = [&](CountLeaves* obs) {
    const auto t0 = std::chrono::steady_clock::now();
    int64_t boxes = 0;
    for (const auto& p : ps.dihedral) boxes += verifier::solve_angle(p, spec, true, seed, st, verifier::Backend::Double, obs).boxes;
    benchmark::DoNotOptimize(boxes);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double plain = 0, observed = 0;
  CountLeaves count;
  for (auto _ : state) {
    plain += run_all(nullptr);
    observed += run_all(&count);
  }
  state.counters["plain_seconds"] = plain;
  state.counters["observed_seconds"] = observed;
  state.counters["observed_over_plain"] = observed / plain;
  state.counters["leaves"] = double(count.leaves);
}
BENCHMARK(BM_AngleSearchObserverCost)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
