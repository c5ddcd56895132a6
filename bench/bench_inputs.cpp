// Triangle-surface input (`certimesh stuff --surface`): the cut function's queries on CGAL's
// bunny00 (75,408 triangles, from libcgal-demo's data tarball) — value (signed distance), the
// sign alone, the sign continued along a lattice edge, the exact crossing — and uniform
// stuffing of it at about 1 M tetrahedra on 1 and 2 threads, with the cut-function share of
// the time. The whole-process figure is scripts/bench-inputs.sh's (reports/inputs-benchmark.md).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <unistd.h>

#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"

using namespace certimesh;

namespace {

const TriangleSurface* bunny00() {
  static std::shared_ptr<const CutFunction> f = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("certimesh-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string cmd = "tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C " + dir.string() + " data/meshes/bunny00.off";
    if (std::system(cmd.c_str()) != 0) return std::shared_ptr<const CutFunction>();
    auto s = load_triangle_surface((dir / "data/meshes/bunny00.off").string());
    std::filesystem::remove_all(dir);
    return s;
  }();
  return static_cast<const TriangleSurface*>(f.get());
}

std::vector<Vec3d> points_in_box(const Box3& b, int n) {
  std::mt19937_64 rng(7);
  std::vector<Vec3d> p(static_cast<size_t>(n));
  for (auto& x : p)
    for (int a = 0; a < 3; ++a) x[a] = std::uniform_real_distribution<double>(b.lo[a], b.hi[a])(rng);
  return p;
}

template <class Query>
void query_bench(benchmark::State& state, Query q) {
  const TriangleSurface* f = bunny00();
  if (!f) return state.SkipWithError("libcgal-demo's data.tar.gz is missing (scripts/install-deps.sh)");
  const auto pts = points_in_box(f->box(), 4096);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q(*f, pts[i]));
    i = (i + 1) % pts.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Bunny00WindingNumber(benchmark::State& s) { query_bench(s, [](const TriangleSurface& f, const Vec3d& p) { return f.winding_number(p); }); }
void BM_Bunny00UnsignedDistance(benchmark::State& s) { query_bench(s, [](const TriangleSurface& f, const Vec3d& p) { return f.unsigned_distance(p); }); }
void BM_Bunny00Value(benchmark::State& s) { query_bench(s, [](const TriangleSurface& f, const Vec3d& p) { return f.value(p); }); }
void BM_Bunny00Sign(benchmark::State& s) { query_bench(s, [](const TriangleSurface& f, const Vec3d& p) { return f.sign(p); }); }
// Along a black lattice edge at 119 cells across (H = 0.0135), from a point whose sign is
// known (computed beforehand).
void BM_Bunny00SignAlong(benchmark::State& state) {
  const TriangleSurface* f = bunny00();
  if (!f) return state.SkipWithError("libcgal-demo's data.tar.gz is missing (scripts/install-deps.sh)");
  const auto pts = points_in_box(f->box(), 4096);
  std::vector<double> sign(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) sign[k] = f->sign(pts[k]);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f->sign_along(pts[i], sign[i], pts[i] + Vec3d{0.0135, 0, 0}));
    i = (i + 1) % pts.size();
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_Bunny00Crossing(benchmark::State& s) {
  query_bench(s, [](const TriangleSurface& f, const Vec3d& p) { return f.crossing(p, p + Vec3d{0.0135, 0, 0}).value_or(-1); });
}

// H = diagonal / 119 gives 1,004,686 tetrahedra (Table 3.1 row 3).
void BM_Bunny00Stuffing1M(benchmark::State& state) {
  const TriangleSurface* f = bunny00();
  if (!f) return state.SkipWithError("libcgal-demo's data.tar.gz is missing (scripts/install-deps.sh)");
  stuffing::StuffingOptions o;
  const Vec3d d = f->box().hi - f->box().lo;
  o.spacing = std::sqrt(dot(d, d)) / 119;
  set_evaluation_threads(int(state.range(0)));
  double tets = 0, cut = 0, total = 0;
  for (auto _ : state) {
    const auto r = stuffing::stuff_uniform(*f, o);
    tets = double(r.mesh.tets.size());
    cut = r.stats.seconds_cut_function;
    total = r.stats.seconds_total;
  }
  set_evaluation_threads(1);
  state.counters["tetrahedra"] = tets;
  state.counters["cut_function_share"] = total > 0 ? cut / total : 0;
  state.counters["tets_per_ms"] = total > 0 ? tets / (1000 * total) : 0;
}

}  // namespace

BENCHMARK(BM_Bunny00WindingNumber);
BENCHMARK(BM_Bunny00UnsignedDistance);
BENCHMARK(BM_Bunny00Value);
BENCHMARK(BM_Bunny00Sign);
BENCHMARK(BM_Bunny00SignAlong);
BENCHMARK(BM_Bunny00Crossing);
BENCHMARK(BM_Bunny00Stuffing1M)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
