// Uniform stuffing throughput on a sphere of more than a million tetrahedra, with and
// without the cut-function time, beside the thesis's 510 tetrahedra/ms (2.66 GHz Xeon,
// 2007) and beside a baseline measured in the same run: one pass that reads the four signs
// of every BCC tetrahedron the mesher visits (the least any stencil mesher must do); and
// graded-interior stuffing of the unit sphere at H = 2/80 beside the uniform mesher in the same run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

constexpr double kThesisTetsPerMs = 510;

StuffingOptions sphere_options() {
  StuffingOptions o;
  o.spacing = 0.0345;  // ≈ 1.2 M tetrahedra in the unit sphere
  const auto& r = alpha_row(2);
  o.alpha_long = r.alpha_long;
  o.alpha_short = r.alpha_short;
  o.alpha_row = 2;
  return o;
}

// Baseline: form the sign pattern of every BCC tetrahedron of a grid of the same size
// (12 tetrahedra per even point, 4 sign loads each) and look each up in the stencil table,
// emitting nothing: the floor under any stencil mesher on this machine. Returns BCC
// tetrahedra per millisecond.
double baseline_sign_pass(double spacing) {
  const int n = int(2.0 / spacing) + 8;
  const StencilTable& table = StencilTable::standard();
  std::vector<uint8_t> digit(size_t(2) * n * n * n);
  for (size_t i = 0; i < digit.size(); ++i) digit[i] = uint8_t((i * 2654435761u >> 7) % 3);
  const int64_t per = int64_t(n) * n * n;
  int64_t visited = 0, sum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int64_t z = 1; z < n - 1; ++z)
    for (int64_t y = 1; y < n - 1; ++y)
      for (int64_t x = 1; x < n - 1; ++x) {
        const int64_t a = (z * n + y) * n + x;
        for (int t = 0; t < 12; ++t) {
          const int64_t off = (t & 3) == 0 ? 1 : ((t & 3) == 1 ? n : ((t & 3) == 2 ? n * n : -1));
          const int p = digit[a] + 3 * digit[a + off] + 9 * digit[per + a - (t >> 2)] + 27 * digit[per + a - n * (t >> 2)];
          sum += table.entry(t, p).count;
          ++visited;
        }
      }
  benchmark::DoNotOptimize(sum);
  return double(visited) / std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void BM_StuffSphere(benchmark::State& state) {
  const auto f = make_shape("sphere");
  const auto o = sphere_options();
  double tets = 0, meshing = 0, total = 0, baseline = 0;
  for (auto _ : state) {
    const auto r = stuff_uniform(*f, o);
    tets = double(r.mesh.tets.size());
    meshing += r.stats.seconds_meshing;
    total += r.stats.seconds_total;
    benchmark::DoNotOptimize(r.mesh.tets.data());
    state.PauseTiming();
    baseline += baseline_sign_pass(o.spacing);
    state.ResumeTiming();
  }
  const double n = double(state.iterations());
  const double meshing_rate = tets / (meshing / n) / 1000;
  state.counters["tetrahedra"] = tets;
  state.counters["tets_per_ms_meshing"] = meshing_rate;
  state.counters["tets_per_ms_total"] = tets / (total / n) / 1000;
  state.counters["x_thesis_510"] = meshing_rate / kThesisTetsPerMs;
  state.counters["baseline_bcc_tets_per_ms"] = baseline / n;
  state.counters["x_baseline"] = meshing_rate / (baseline / n);
}
BENCHMARK(BM_StuffSphere)->Unit(benchmark::kMillisecond)->Iterations(5);

// Graded-interior stuffing (§3.5) of the unit sphere at H = 2/80 (row 2, issue 14's
// configuration), on one thread, beside the uniform mesher at the same leaf width measured
// in the same run (untimed passes). "Meshing" is the background grid, warping, stencils and
// boundary for graded; warping, stencils and boundary for uniform; the octree (continuation,
// conditions, balance) counts as cut-function time. The whole process (with the stencil
// table and the quality pass of `certimesh stuff`) is measured by bench/graded-vs-uniform.sh.
void BM_StuffSphereGraded(benchmark::State& state) {
  const auto f = make_shape("sphere");
  auto o = sphere_options();
  o.spacing = 2.0 / 80;
  set_evaluation_threads(1);
  double tets = 0, meshing = 0, total = 0, octree = 0, u_tets = 0, u_meshing = 0, u_total = 0;
  for (auto _ : state) {
    const auto r = stuff_graded(*f, o);
    tets = double(r.mesh.tets.size());
    meshing += r.stats.seconds_meshing;
    total += r.stats.seconds_total;
    octree += r.stats.graded->seconds_octree;
    benchmark::DoNotOptimize(r.mesh.tets.data());
    state.PauseTiming();
    const auto u = stuff_uniform(*f, o);
    u_tets = double(u.mesh.tets.size());
    u_meshing += u.stats.seconds_meshing;
    u_total += u.stats.seconds_total;
    state.ResumeTiming();
  }
  const double n = double(state.iterations());
  state.counters["tetrahedra"] = tets;
  state.counters["uniform_tetrahedra"] = u_tets;
  state.counters["x_fewer_tetrahedra"] = u_tets / tets;
  state.counters["tets_per_ms_meshing"] = tets / (meshing / n) / 1000;
  state.counters["uniform_tets_per_ms_meshing"] = u_tets / (u_meshing / n) / 1000;
  state.counters["tets_per_ms_total"] = tets / (total / n) / 1000;
  state.counters["uniform_tets_per_ms_total"] = u_tets / (u_total / n) / 1000;
  state.counters["ms_octree"] = octree / n * 1000;
  state.counters["ms_total"] = total / n * 1000;
  state.counters["uniform_ms_total"] = u_total / n * 1000;
  state.counters["x_total_vs_uniform"] = total / u_total;
  set_evaluation_threads(hardware_threads());
}
BENCHMARK(BM_StuffSphereGraded)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
