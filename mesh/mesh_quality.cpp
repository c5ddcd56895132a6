#include "mesh/mesh_quality.hpp"

#include "geometry/exact_orientation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "mesh/mesh_topology.hpp"

namespace certimesh {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr size_t kChunk = 1 << 15;  // tets per work item; fixed so sums are reproducible

// The histogram's bins as cosine thresholds, so that a dihedral angle far from every bin
// edge is binned without atan2. Bin k >= 1 starts where d/2 + 1e-7 reaches k (d in
// degrees, as the exact path below bins it), i.e. at cos((2k - 2e-7)°) as a cosine.
// The cosine c = x/sqrt(x² + y²) of the angle's atan2 arguments is within a few ulps of
// cos(atan2(y, x)), and atan2, the degree conversion and the thresholds' cos add a few ulps
// more: under 1e-14 in all, so a cosine more than kBinMargin = 1e-12 from each threshold
// lies on the same side of it as the exactly computed angle, and bin() is that angle's bin.
// (Exact 60° angles sit 2e-7° below a bin edge, 3e-9 in cosine: far outside the margin.)
class CosineBins {
 public:
  static constexpr double kBinMargin = 1e-12;
  CosineBins() {
    t_.fill(-INFINITY);
    t_[0] = INFINITY;
    for (size_t k = 1; k < 90; ++k) t_[k] = std::cos((2.0 * double(k) - 2e-7) * (kPi / 180.0));
    // Cell j of [-1, 1] (width 1/1024, under the thresholds' smallest gap, cos 2° − cos 4°
    // = 0.0018) starts from the thresholds above its top end (1e-6 of slack): at most one
    // more lies above any cosine in the cell.
    for (size_t j = 0; j < kCells; ++j) {
      const double top = double(j + 1) / (kCells / 2) - 1 + 1e-6;
      uint8_t above = 0;
      for (size_t k = 1; k < 90; ++k) above += t_[k] > top;
      first_[j] = above;
    }
  }
  // The bin of cosine c in [-1.5, 1.5], or -1 when c is within the margin of a threshold.
  int bin(double c) const {
    const double cell = (c + 1) * (kCells / 2);
    size_t i = first_[cell <= 0 ? 0 : std::min(kCells - 1, size_t(cell))];
    i += t_[i + 1] > c;  // i counts the thresholds above c
    const bool near = !(t_[i] - c > kBinMargin) || !(c - t_[i + 1] > kBinMargin);
    return near ? -1 : int(i);
  }

 private:
  static constexpr size_t kCells = 2048;
  std::array<double, 91> t_{};  // +inf, the 89 thresholds (descending), -inf
  std::array<uint8_t, kCells> first_{};
};

const CosineBins& cosine_bins() {
  static const CosineBins bins;
  return bins;
}

struct Partial {
  double dmin = INFINITY, dmax = -INFINITY, pmin = INFINITY, pmax = -INFINITY;
  // Dihedral screening, as for the plane angles below: an angle whose cosine is below
  // dcmin_screen cannot beat dmin, one above dcmax_screen cannot beat dmax.
  double dcmin_screen = -INFINITY, dcmax_screen = INFINITY;
  // Plane-angle screening: a corner whose cosine is below cmin_screen cannot beat pmin,
  // one above cmax_screen cannot beat pmax, so only near-extreme corners pay for atan2.
  double cmin_screen = -INFINITY, cmax_screen = INFINITY;
  double volume = 0;
  int64_t inverted = 0;
  std::array<int64_t, 90> hist{};
};

// Whether dt/√n ≥ s (n > 0), decided by comparing squares: to a few ulps of dt² and s²n,
// far inside the screens' 1e-9 margin. An infinite s (a screen not yet set) works too.
bool cosine_at_least(double dt, double n, double s) {
  if (dt >= 0) return s <= 0 || dt * dt >= s * s * n;
  return s < 0 && dt * dt <= s * s * n;
}

void tet_chunk(const TetMesh& m, size_t begin, size_t end, Partial& p) {
  const CosineBins& bins = cosine_bins();
  for (size_t t = begin; t < end; ++t) {
    const auto& T = m.tets[t];
    const Vec3d v[4] = {m.vertices[size_t(T[0])], m.vertices[size_t(T[1])], m.vertices[size_t(T[2])],
                        m.vertices[size_t(T[3])]};
    const double o6 = orient6(v[0], v[1], v[2], v[3]);
    p.volume += o6 / 6.0;
    // Inversion by the exact predicate (a filter decides almost every tetrahedron).
    p.inverted += orient3d_sign(v[0], v[1], v[2], v[3]) <= 0;
    for (const auto& e : kTetEdges) {
      // The cosine of dihedral_args's angle atan2(|y|, x): its x, and y² = (u·u)[u,v,w]²
      // without the square root.
      const Vec3d u = v[e[1]] - v[e[0]], s = v[e[2]] - v[e[0]], w = v[e[3]] - v[e[0]];
      const double uu = dot(u, u), x = uu * dot(s, w) - dot(u, s) * dot(u, w), vol6 = triple(u, s, w);
      const double r2 = x * x + uu * (vol6 * vol6);
      // Outside this range (or NaN) the cosine may lose its accuracy: the exact path.
      const double c = x / std::sqrt(r2);
      const int bin = r2 >= 0x1p-1000 && r2 <= 0x1p1000 ? bins.bin(c) : -1;
      if (bin >= 0 && c < p.dcmin_screen && c > p.dcmax_screen) {
        ++p.hist[size_t(bin)];
        continue;
      }
      const double d = dihedral_deg(v[e[0]], v[e[1]], v[e[2]], v[e[3]]);
      if (d < p.dmin) p.dmin = d, p.dcmin_screen = std::cos(d * (kPi / 180.0)) - 1e-9;
      if (d > p.dmax) p.dmax = d, p.dcmax_screen = std::cos(d * (kPi / 180.0)) + 1e-9;
      // An angle of exactly 60° computes as 59.99999999999999 or 60.00000000000001; the
      // 1e-7 nudge keeps such angles in one bin (the one starting at that value).
      if (d >= 0) ++p.hist[std::min<size_t>(89, size_t(d / 2.0 + 1e-7))];
    }
    for (const auto& f : kTetFaces)
      for (int c = 0; c < 3; ++c) {
        const Vec3d& a = v[f[size_t(c)]];
        const Vec3d& b = v[f[size_t((c + 1) % 3)]];
        const Vec3d& d = v[f[size_t((c + 2) % 3)]];
        const Vec3d e1 = b - a, e2 = d - a;
        const double dt = dot(e1, e2), n = dot(e1, e1) * dot(e2, e2);
        // The corner's cosine dt/√n against the screens by squares (no root, no division).
        // The 1e-9 margin dwarfs the ~1e-15 disagreement between that test and (3.2), so
        // the reported extremes are exactly the min/max of plane_deg over all corners.
        const bool in_range = n >= 0x1p-900 && n <= 0x1p900 && std::fabs(dt) <= 0x1p450;
        if (!in_range || cosine_at_least(dt, n, p.cmin_screen) || cosine_at_least(-dt, n, -p.cmax_screen)) {
          const double ang = plane_deg(a, b, d);
          if (ang < p.pmin) p.pmin = ang, p.cmin_screen = std::cos(ang * (kPi / 180.0)) - 1e-9;
          if (ang > p.pmax) p.pmax = ang, p.cmax_screen = std::cos(ang * (kPi / 180.0)) + 1e-9;
        }
      }
  }
}

AngleRange range(double lo, double hi) { return lo <= hi ? AngleRange{lo, hi} : AngleRange{kNaN, kNaN}; }

nlohmann::json num(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

}  // namespace

MeshQuality measure_quality(const TetMesh& mesh, int threads) {
  validate_indices(mesh, "measure_quality");
  MeshQuality q;
  q.tetrahedra = int64_t(mesh.tets.size());
  q.vertices = int64_t(mesh.vertices.size());
  q.boundary_triangles = int64_t(mesh.boundary.size());

  // Angles: fixed chunks shared out to worker threads, combined in chunk order. The calling
  // thread does the topology meanwhile, then joins in on the chunks.
  const size_t chunks = (mesh.tets.size() + kChunk - 1) / kChunk;
  std::vector<Partial> parts(chunks);
  std::atomic<size_t> next{0};
  const auto work = [&] {
    for (size_t c; (c = next.fetch_add(1)) < chunks;)
      tet_chunk(mesh, c * kChunk, std::min(mesh.tets.size(), (c + 1) * kChunk), parts[c]);
  };
  std::vector<std::thread> pool;
  const unsigned workers = threads > 0 ? unsigned(threads - 1) : std::max(1u, std::thread::hardware_concurrency());
  for (unsigned i = 0; i < std::min<size_t>(workers, chunks); ++i) pool.emplace_back(work);

  FaceCensus census;
  SurfaceTopology topo;
  std::exception_ptr error;  // rethrown only after the workers are joined
  try {
    census = face_census(mesh);
    topo = surface_topology(mesh.vertices.size(), mesh.boundary);
  } catch (...) {
    error = std::current_exception();
  }
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  Partial all;
  for (const Partial& p : parts) {
    all.dmin = std::min(all.dmin, p.dmin);
    all.dmax = std::max(all.dmax, p.dmax);
    all.pmin = std::min(all.pmin, p.pmin);
    all.pmax = std::max(all.pmax, p.pmax);
    all.volume += p.volume;
    all.inverted += p.inverted;
    for (size_t i = 0; i < 90; ++i) all.hist[i] += p.hist[i];
  }
  q.dihedral_deg = range(all.dmin, all.dmax);
  q.plane_deg = range(all.pmin, all.pmax);
  q.volume = all.volume;
  q.inverted_tetrahedra = all.inverted;
  q.dihedral_histogram_2deg = all.hist;

  double emin = INFINITY, emax = -INFINITY;
  for (const auto& b : mesh.boundary)
    for (int c = 0; c < 3; ++c) {
      const double a = plane_deg(mesh.vertices[size_t(b[size_t(c)])], mesh.vertices[size_t(b[size_t((c + 1) % 3)])],
                                 mesh.vertices[size_t(b[size_t((c + 2) % 3)])]);
      emin = std::min(emin, a);
      emax = std::max(emax, a);
    }
  q.exposed_plane_deg = range(emin, emax);

  q.faces_with_more_than_two_owners = census.faces_with_more_than_two_owners;
  q.boundary_mismatch = census.boundary_mismatch;
  q.boundary_closed_manifold = topo.closed_manifold;
  q.boundary_euler_characteristic = topo.euler_characteristic;
  q.boundary_edges = topo.edges;
  q.nonmanifold_boundary_vertices = topo.nonmanifold_vertices;
  return q;
}

nlohmann::json quality_to_json(const MeshQuality& q) {
  const auto rng = [](const AngleRange& r) { return nlohmann::json{{"min", num(r.min)}, {"max", num(r.max)}}; };
  nlohmann::json j;
  j["tetrahedra"] = q.tetrahedra;
  j["vertices"] = q.vertices;
  j["boundary_triangles"] = q.boundary_triangles;
  j["dihedral_deg"] = rng(q.dihedral_deg);
  j["plane_deg"] = rng(q.plane_deg);
  j["exposed_plane_deg"] = rng(q.exposed_plane_deg);
  j["volume"] = q.volume;
  j["boundary_closed_manifold"] = q.boundary_closed_manifold;
  j["boundary_euler_characteristic"] = q.boundary_euler_characteristic;
  j["inverted_tetrahedra"] = q.inverted_tetrahedra;
  j["faces_with_more_than_two_owners"] = q.faces_with_more_than_two_owners;
  j["boundary_mismatch"] = q.boundary_mismatch;
  j["nonmanifold_boundary_vertices"] = q.nonmanifold_boundary_vertices;
  j["dihedral_histogram_2deg"] = q.dihedral_histogram_2deg;
  return j;
}

std::string quality_table(const MeshQuality& q) {
  const auto deg = [](double v) { return std::isnan(v) ? std::string("-") : fmt::format("{:.4f}", v); };
  const auto rng = [&](const AngleRange& r) { return fmt::format("{} .. {}", deg(r.min), deg(r.max)); };
  std::string s;
  const auto row = [&](const char* k, const std::string& v) { s += fmt::format("  {:<32} {}\n", k, v); };
  row("tetrahedra", std::to_string(q.tetrahedra));
  row("vertices", std::to_string(q.vertices));
  row("boundary triangles", std::to_string(q.boundary_triangles));
  row("dihedral angles (deg)", rng(q.dihedral_deg));
  row("plane angles (deg)", rng(q.plane_deg));
  row("exposed plane angles (deg)", rng(q.exposed_plane_deg));
  row("volume", fmt::format("{:.10g}", q.volume));
  row("inverted tetrahedra", std::to_string(q.inverted_tetrahedra));
  row("faces with > 2 tetrahedra", std::to_string(q.faces_with_more_than_two_owners));
  row("boundary mismatch (faces)", std::to_string(q.boundary_mismatch));
  row("boundary closed 2-manifold", q.boundary_closed_manifold ? "yes" : "no");
  row("boundary Euler characteristic", std::to_string(q.boundary_euler_characteristic));
  row("non-manifold boundary vertices", std::to_string(q.nonmanifold_boundary_vertices));
  return s;
}

}  // namespace certimesh
