// The public API (certimesh/certimesh.hpp): a thin facade over the library. Every internal
// InputError leaves as certimesh::Error with the same message.
#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <utility>

#include "api/stuff_run.hpp"
#include "certimesh/certimesh.hpp"
#include "geometry/errors.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/io/mesh_io.hpp"
#include "reports/table32_report.hpp"
#include "verifier/interval/self_test.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh {
namespace {

// The user's BatchFunction as the mesher's CutFunction. Vec3d is three packed doubles, so
// a batch of points is passed to the user as the n×3 array it already is.
class UserCutFunction final : public CutFunction {
 public:
  explicit UserCutFunction(const BatchFunction& f) : f_(f) {
    static_assert(sizeof(Vec3d) == 3 * sizeof(double), "Vec3d must be three packed doubles");
    if (!f_.values) throw InputError("the cut function has no values callback");
    for (int a = 0; a < 3; ++a)
      if (!(f_.lo[a] < f_.hi[a]) || !std::isfinite(f_.lo[a]) || !std::isfinite(f_.hi[a]))
        throw InputError("the cut function's bounds must be a finite box with lo < hi");
  }
  double value(const Vec3d& p) const override {
    double v = 0;
    values(&p, &v, 1);
    return v;
  }
  // Values the callback leaves unwritten stay NaN, which the mesher reports as an error.
  void values(const Vec3d* p, double* out, size_t n) const override {
    std::fill(out, out + n, std::numeric_limits<double>::quiet_NaN());
    f_.values(&p->x, n, out);
  }
  // sign() is value() here, so signs() is values().
  void signs(const Vec3d* p, double* out, size_t n) const override { values(p, out, n); }
  int64_t preferred_batch() const override { return int64_t(f_.batch); }
  Box3 bounds() const override { return {{f_.lo[0], f_.lo[1], f_.lo[2]}, {f_.hi[0], f_.hi[1], f_.hi[2]}}; }
  std::vector<Vec3d> seeds() const override {
    std::vector<Vec3d> s;
    for (const Point& p : f_.seeds) s.push_back({p[0], p[1], p[2]});
    return s;
  }
  std::string describe() const override { return f_.name; }

 private:
  const BatchFunction& f_;
};

Mesh to_public(TetMesh&& m, std::string stats) {
  Mesh out;
  out.points.reserve(m.vertices.size());
  for (const Vec3d& v : m.vertices) out.points.push_back({v.x, v.y, v.z});
  out.tets = std::move(m.tets);
  out.boundary = std::move(m.boundary);
  out.regions = std::move(m.tet_region);
  out.stats_json = std::move(stats);
  return out;
}

TetMesh to_internal(const Mesh& m) {
  TetMesh t;
  t.vertices.reserve(m.points.size());
  for (const Point& p : m.points) t.vertices.push_back({p[0], p[1], p[2]});
  t.tets = m.tets;
  t.boundary = m.boundary;
  t.tet_region = m.regions;
  return t;
}

// Runs body, turning the library's InputError into the public Error.
template <class Body>
auto translated(Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    throw Error(e.what());
  }
}

Mesh stuff_function(const CutFunction& f, const StuffOptions& options, stuffing::StuffingOptions o) {
  api::StuffRun run = api::run_stuff(f, std::move(o), options);
  std::string stats = run.stats.dump();
  return to_public(std::move(run.result.mesh), std::move(stats));
}

}  // namespace

Mesh stuff(const StuffOptions& options) {
  return translated([&] {
    auto o = api::stuffing_options(options);
    api::use_threads(options);  // before the cut function: a surface's construction uses them
    const CutFunctionPtr f = api::cut_function(options);
    return stuff_function(*f, options, std::move(o));
  });
}

Mesh stuff(const BatchFunction& f, const StuffOptions& options) {
  return translated([&] {
    if (!options.shape.empty() || !options.surface.empty() || !options.image.empty())
      throw InputError("give either a cut function or a shape, surface or image, not both");
    auto o = api::stuffing_options(options);
    api::use_threads(options);
    const UserCutFunction fn(f);
    return stuff_function(fn, options, std::move(o));
  });
}

std::string quality(const Mesh& mesh) {
  return translated([&] {
    TetMesh t = to_internal(mesh);
    validate_indices(t, "mesh");
    if (t.boundary.empty()) t.boundary = boundary_faces(t);
    return quality_to_json(measure_quality(t)).dump();
  });
}

void write(const Mesh& mesh, const std::string& path) {
  translated([&] {
    const TetMesh t = to_internal(mesh);
    validate_indices(t, path);
    write_mesh(t, path);
    return 0;
  });
}

Mesh read(const std::string& path) {
  return translated([&] { return to_public(read_mesh(path), ""); });
}

std::string prove_table_3_2(const ProveOptions& options) {
  return translated([&] {
    // The checks and messages of `certimesh prove table-3.2`.
    if (!(options.tolerance_deg > 0) || options.tolerance_deg > 1) throw InputError("--tolerance must lie in (0, 1] degrees");
    verifier::ProveOptions o;
    o.tolerance_deg = options.tolerance_deg;
    if (options.arith == "double") o.backend = verifier::Backend::Double;
    else if (options.arith == "mpfr") o.backend = verifier::Backend::Mpfr;
    else throw InputError("--arith must be double or mpfr, got '" + options.arith + "'");
    if (options.precision < 53 || options.precision > 4096) throw InputError("--precision must lie in [53, 4096] bits");
    o.mpfr_precision = options.precision;
    if (options.threads < 0) throw InputError("--threads must be at least 1");
    o.threads = options.threads;
    std::vector<int> rows = options.rows;
    if (rows.empty())
      for (int r = 1; r <= 13; ++r) rows.push_back(r);
    for (int r : rows) stuffing::alpha_row(r);  // validates, with the CLI's message
    std::string why;
    if (!verifier::interval_self_test(&why)) throw InputError("the interval self-test failed (" + why + "): refusing to prove anything on this build");
    const auto& table = stuffing::StencilTable::standard();
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<verifier::RowResult> results;
    for (int row : rows) results.push_back(verifier::prove_row(row, cases::row_spec(row), table, o));
    reports::Table32Meta meta;
    meta.tolerance_deg = options.tolerance_deg;
    meta.arith = options.arith;
    meta.precision = o.backend == verifier::Backend::Mpfr ? options.precision : 53;
    meta.stencil_fingerprint = table.fingerprint_hex();
    meta.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return reports::table32_json(results, meta).dump();
  });
}

std::string version() { return CERTIMESH_VERSION; }

}  // namespace certimesh
