// Lattice refinement throughput (tetrahedra per millisecond of refinement) on the unit
// sphere, uniform and graded, without and with input vertices. The thesis gives no timing
// for lattice refinement, so there is no seed figure to print beside ours; the peers
// comparison (CGAL Mesh_3, TetGen) belongs in reports/refinement-vs-peers.md.
#include <benchmark/benchmark.h>

#include <random>

#include "meshers/domains/shapes.hpp"
#include "meshers/refinement/lattice_refinement.hpp"

using namespace certimesh;
using namespace certimesh::refinement;

namespace {

void run(benchmark::State& state, const RefineOptions& o) {
  const auto f = make_shape("sphere");
  int64_t tets = 0;
  double seconds = 0;
  for (auto _ : state) {
    const auto r = refine(*f, o);
    tets = int64_t(r.mesh.tets.size());
    seconds = r.stats.seconds_refine;
    benchmark::DoNotOptimize(r.mesh.tets.data());
  }
  state.counters["tetrahedra"] = double(tets);
  state.counters["tets_per_ms"] = seconds > 0 ? double(tets) / (seconds * 1e3) : 0;
}

void BM_RefineSphereUniform(benchmark::State& state) {
  RefineOptions o;
  o.sizing.size = 0.1;
  run(state, o);
}
BENCHMARK(BM_RefineSphereUniform)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_RefineSphereGraded(benchmark::State& state) {
  RefineOptions o;
  o.sizing.size = 0.03;
  o.sizing.rate = 0.5;
  o.sizing.source = Sizing::Source::Boundary;
  run(state, o);
}
BENCHMARK(BM_RefineSphereGraded)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_RefineSphereInputVertices(benchmark::State& state) {
  RefineOptions o;
  o.sizing.size = 0.2;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  while (o.input_vertices.size() < 50) {
    const Vec3d p{u(rng), u(rng), u(rng)};
    if (dot(p, p) < 0.81) o.input_vertices.push_back(p);
  }
  run(state, o);
}
BENCHMARK(BM_RefineSphereInputVertices)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
