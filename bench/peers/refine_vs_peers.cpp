// certimesh-refine-vs-peers (lattice refinement against CGAL Mesh_3 and TetGen): same domain (the unit sphere of
// make_shape("sphere")), same target size S: certimesh refine (uniform sizing S) vs CGAL
// Mesh_3 on the implicit sphere (cell_size = facet_size = S, facet_distance = S/10,
// cell_radius_edge_ratio = 2, facet_angle = 25°, then perturb_mesh_3 and exude_mesh_3 with
// their default bounds) vs TetGen -pq1.414a<vol> (Debian's `tetgen` binary through
// std::system, fed CGAL's boundary surface; skipped with a message when the binary is absent).
//
// For each mesh: tetrahedra, vertices, mean edge length, volume, min/max dihedral over all
// tetrahedra and over the interior ones (no vertex on the mesh boundary), and per round wall
// and CPU time, with each peer's ratio to ours in that round (the rounds run the three
// meshers one after the other, so a ratio compares runs under the same machine load). The
// peers conform to ∂Ω; ours is a superset mesh, so the like-for-like angle comparison is the
// peers' interior tetrahedra beside all of ours.
//
// Usage: certimesh-refine-vs-peers [REPORT.md [S [TETGEN_EDGE [ROUNDS]]]]
//   defaults reports/refinement-vs-peers.md, S = 0.1, TETGEN_EDGE = 2, ROUNDS = 1 (1..100;
//   the report gives every round and the medians). TetGen's volume bound
//   is that of a regular tetrahedron of edge TETGEN_EDGE·S (2S = the diameter of the empty
//   balls our sizing S allows). A volume bound is a maximum, so a = S³/(6√2) gives a far
//   finer mesh than the others (3.8× our tetrahedra, mean edge 0.065 at S = 0.1); TetGen's
//   density is then set mostly by -q1.414 near CGAL's input surface. The report prints the
//   mean edge length of every mesh.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/version.h>
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/refinement/lattice_refinement.hpp"

using namespace certimesh;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTetgenEdgeDefault = 2.0;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Row {
  std::string name;
  std::string settings;
  bool ran = false;
  std::string skipped;
  int64_t tets = 0, vertices = 0, interior_tets = 0, boundary_vertices = 0, inverted = 0;
  double dmin = NAN, dmax = NAN, imin = NAN, imax = NAN;
  double mean_edge = NAN, volume = NAN, seconds = NAN, cpu_seconds = NAN;  // median wall and CPU over the rounds
  std::string time_detail;
  std::string extra;
};

std::array<int32_t, 3> sorted3(int32_t a, int32_t b, int32_t c) {
  std::array<int32_t, 3> t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

// Faces with one owning tetrahedron (the mesh boundary), as index triples.
std::vector<std::array<int32_t, 3>> one_owner_faces(const TetMesh& m) {
  std::vector<std::array<int32_t, 3>> faces;
  faces.reserve(m.tets.size() * 4);
  for (const auto& t : m.tets) {
    faces.push_back(sorted3(t[1], t[2], t[3]));
    faces.push_back(sorted3(t[0], t[2], t[3]));
    faces.push_back(sorted3(t[0], t[1], t[3]));
    faces.push_back(sorted3(t[0], t[1], t[2]));
  }
  std::sort(faces.begin(), faces.end());
  std::vector<std::array<int32_t, 3>> once;
  for (size_t i = 0; i < faces.size();) {
    size_t j = i;
    while (j < faces.size() && faces[j] == faces[i]) ++j;
    if (j - i == 1) once.push_back(faces[i]);
    i = j;
  }
  return once;
}

// Swaps two corners of every negatively oriented tetrahedron (TetGen's .ele order), so
// measure_quality sees the TetMesh convention. Returns how many were flipped.
int64_t orient_positive(TetMesh& m) {
  int64_t flipped = 0;
  for (auto& t : m.tets) {
    const Vec3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]], d = m.vertices[t[3]];
    if (triple(b - a, c - a, d - a) < 0) {
      std::swap(t[2], t[3]);
      ++flipped;
    }
  }
  return flipped;
}

void fill_stats(Row& r, const TetMesh& m) {
  const MeshQuality q = measure_quality(m);
  r.ran = true;
  r.tets = q.tetrahedra;
  r.vertices = int64_t(m.vertices.size());
  r.dmin = q.dihedral_deg.min;
  r.dmax = q.dihedral_deg.max;
  r.volume = q.volume;
  r.inverted = q.inverted_tetrahedra;
  // Mean length over the distinct edges.
  std::vector<std::pair<int32_t, int32_t>> edges;
  edges.reserve(m.tets.size() * 6);
  for (const auto& t : m.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.emplace_back(std::min(t[i], t[j]), std::max(t[i], t[j]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  double sum = 0;
  for (const auto& [a, b] : edges) {
    const Vec3d d = m.vertices[b] - m.vertices[a];
    sum += std::sqrt(dot(d, d));
  }
  r.mean_edge = edges.empty() ? NAN : sum / double(edges.size());
  // Interior: no vertex on the mesh boundary (the one-owner faces).
  std::vector<char> on_boundary(m.vertices.size(), 0);
  for (const auto& f : one_owner_faces(m))
    for (int32_t v : f) on_boundary[v] = 1;
  r.boundary_vertices = std::count(on_boundary.begin(), on_boundary.end(), 1);
  TetMesh inner;
  inner.vertices = m.vertices;
  for (const auto& t : m.tets)
    if (!on_boundary[t[0]] && !on_boundary[t[1]] && !on_boundary[t[2]] && !on_boundary[t[3]]) inner.tets.push_back(t);
  r.interior_tets = int64_t(inner.tets.size());
  if (!inner.tets.empty()) {
    const MeshQuality qi = measure_quality(inner);
    r.imin = qi.dihedral_deg.min;
    r.imax = qi.dihedral_deg.max;
  }
}

// ---- CGAL Mesh_3 ------------------------------------------------------------------------
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh_domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Mesh_criteria = CGAL::Mesh_criteria_3<Tr>;
namespace params = CGAL::parameters;

TetMesh c3t3_to_mesh(const C3t3& c3t3) {
  TetMesh m;
  std::map<Tr::Vertex_handle, int32_t> index;
  auto idx = [&](Tr::Vertex_handle v) {
    auto [it, fresh] = index.emplace(v, int32_t(m.vertices.size()));
    if (fresh) {
      const Point p = v->point().point();
      m.vertices.push_back({p.x(), p.y(), p.z()});
    }
    return it->second;
  };
  for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
    m.tets.push_back({idx(c->vertex(0)), idx(c->vertex(1)), idx(c->vertex(2)), idx(c->vertex(3))});
  return m;
}

// ---- TetGen -----------------------------------------------------------------------------
bool tetgen_available() { return std::system("command -v tetgen > /dev/null 2>&1") == 0; }

void write_smesh(const TetMesh& surface_of, const std::string& path) {
  const auto faces = one_owner_faces(surface_of);
  std::vector<int32_t> remap(surface_of.vertices.size(), -1);
  std::vector<Vec3d> pts;
  for (const auto& f : faces)
    for (int32_t v : f)
      if (remap[v] < 0) {
        remap[v] = int32_t(pts.size());
        pts.push_back(surface_of.vertices[v]);
      }
  std::ofstream out(path);
  out.precision(17);
  out << pts.size() << " 3 0 0\n";
  for (size_t i = 0; i < pts.size(); ++i) out << i << ' ' << pts[i].x << ' ' << pts[i].y << ' ' << pts[i].z << '\n';
  out << faces.size() << " 0\n";
  for (const auto& f : faces) out << "3 " << remap[f[0]] << ' ' << remap[f[1]] << ' ' << remap[f[2]] << '\n';
  out << "0\n0\n";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fmt(double x, int prec = 2) {
  if (std::isnan(x)) return "—";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

// The line from which an existing report is hand-written and kept when the report is regenerated.
constexpr const char* kHandWritten = "<!-- hand-written below: kept by certimesh-refine-vs-peers -->";

// Process CPU time (user + system, every thread) and that of finished child processes.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
double children_cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}
// Median of the finite values (a skipped peer's NaN times are left out; NaN if none).
double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One timed run of each mesher (wall and CPU seconds); the first round also measures the meshes.
struct Timing {
  double wall = NAN, cpu = NAN;
};
struct Round {
  double load1 = NAN;  // 1-minute load average before the round
  Timing t[3];         // ours, CGAL, TetGen
};

Timing run_ours(const CutFunction& shape, double S, Row* r) {
  refinement::RefineOptions o;
  o.sizing.size = S;
  const double c0 = cpu_seconds();
  const auto t0 = Clock::now();
  const auto res = refinement::refine(shape, o);
  const Timing t{seconds_since(t0), cpu_seconds() - c0};
  if (r) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "uniform sizing S = %g (Algorithm 1, lattice vertices only)", S);
    r->settings = buf;
    fill_stats(*r, res.mesh);
    int64_t all_in = 0, centroid_in = 0;
    for (const auto& tet : res.mesh.tets) {
      int in = 0;
      Vec3d c{0, 0, 0};
      for (int32_t v : tet) {
        in += shape.value(res.mesh.vertices[v]) >= 0;
        c = c + res.mesh.vertices[v];
      }
      all_in += in == 4;
      centroid_in += shape.value(0.25 * c) >= 0;
    }
    std::snprintf(buf, sizeof buf,
                  "Of our %lld tetrahedra, %lld have all four vertices in Ω and %lld have their centroid in Ω; the rest "
                  "cover the part of Ω near ∂Ω and stick out of it (the superset).",
                  (long long)r->tets, (long long)all_in, (long long)centroid_in);
    r->extra = buf;
    std::snprintf(buf, sizeof buf, "refine() (first round: wall %.3f s, its own seconds_refine %.3f s)", t.wall, res.stats.seconds_refine);
    r->time_detail = buf;
  }
  return t;
}

// CGAL Mesh_3 on the same implicit sphere (CGAL wants negative inside: −f); its mesh goes to *mesh.
Timing run_cgal(const CutFunction& shape, double S, Row* r, TetMesh* mesh) {
  std::function<K::FT(const Point&)> fun = [&shape](const Point& p) { return -shape.value({p.x(), p.y(), p.z()}); };
  const double c0 = cpu_seconds();
  const auto t0 = Clock::now();
  Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(fun, K::Sphere_3(CGAL::ORIGIN, K::FT(4)),
                                                                params::relative_error_bound = 1e-6);
  Mesh_criteria criteria(params::facet_angle = 25, params::facet_size = S, params::facet_distance = S / 10,
                         params::cell_radius_edge_ratio = 2, params::cell_size = S);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  const double t_refine = seconds_since(t0);
  const auto t1 = Clock::now();
  CGAL::perturb_mesh_3(c3t3, domain);
  const double t_perturb = seconds_since(t1);
  const auto t2 = Clock::now();
  CGAL::exude_mesh_3(c3t3);
  const double t_exude = seconds_since(t2);
  const Timing t{seconds_since(t0), cpu_seconds() - c0};
  *mesh = c3t3_to_mesh(c3t3);
  orient_positive(*mesh);  // CGAL cells are already positive; a no-op kept for symmetry
  if (r) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "cell_size = facet_size = %g, facet_distance = %g, cell_radius_edge_ratio = 2, facet_angle = 25; "
                  "perturb_mesh_3 + exude_mesh_3 (defaults: no time limit, default sliver bounds); sequential",
                  S, S / 10);
    r->settings = buf;
    fill_stats(*r, *mesh);
    std::snprintf(buf, sizeof buf, "first round: make_mesh_3 %.3f s + perturb %.3f s + exude %.3f s", t_refine, t_perturb, t_exude);
    r->time_detail = buf;
  }
  return t;
}

// TetGen -q on CGAL's boundary surface (an external process: wall and the child's CPU time).
Timing run_tetgen(const TetMesh& cgal_mesh, double S, double tetgen_edge, Row* r) {
  const double edge = tetgen_edge * S;
  const double vol = edge * edge * edge / (6 * std::sqrt(2.0));  // a regular tetrahedron of edge `edge`
  char a_opt[64];
  std::snprintf(a_opt, sizeof a_opt, "%.6g", vol);
  const std::string switches = std::string("-pq1.414a") + a_opt;
  char edge_note[160];
  std::snprintf(edge_note, sizeof edge_note, "a = e³/(6√2), the volume of a regular tetrahedron of edge e = %g·S = %g", tetgen_edge, edge);
  Row dummy;
  Row& row = r ? *r : dummy;
  row.settings = "`tetgen " + switches + "` (" + edge_note + ") on CGAL's boundary surface above";
  if (!tetgen_available()) {
    row.skipped = "the `tetgen` binary is not on PATH (Debian: apt-get install tetgen); TetGen skipped";
    return {};
  }
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("certimesh-peers-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string in = (dir / "sphere.smesh").string();
  write_smesh(cgal_mesh, in);
  const std::string log = (dir / "tetgen.log").string();
  const std::string cmd = "tetgen " + switches + " " + shell_quote(in) + " > " + shell_quote(log) + " 2>&1";
  const double c0 = children_cpu_seconds();
  const auto t0 = Clock::now();
  const int rc = std::system(cmd.c_str());
  Timing t{seconds_since(t0), children_cpu_seconds() - c0};
  if (rc != 0) {
    row.skipped = "tetgen exited with status " + std::to_string(rc) + ": " + slurp(log).substr(0, 400);
    t = {};
  } else if (r) {
    TetMesh m = read_mesh((dir / "sphere.1.ele").string());
    m.boundary.clear();
    orient_positive(m);
    fill_stats(row, m);
    std::string own;
    const std::string text = slurp(log);
    const auto pos = text.find("Total running seconds:");
    if (pos != std::string::npos) own = text.substr(pos + 22, text.find('\n', pos) - pos - 22);
    while (!own.empty() && own.front() == ' ') own.erase(own.begin());
    row.time_detail = "std::system wall incl. process start and .node/.ele output, CPU of the child (shell + tetgen); first round: TetGen's own total " +
                      (own.empty() ? "?" : own + " s") + "; excludes the CGAL surface meshing that produced its input";
  }
  fs::remove_all(dir);
  return t;
}

int main(int argc, char** argv) {
  const std::string report = argc > 1 ? argv[1] : "reports/refinement-vs-peers.md";
  const double S = argc > 2 ? std::atof(argv[2]) : 0.1;
  // TetGen's volume bound is that of a regular tetrahedron of edge TETGEN_EDGE·S.
  const double tetgen_edge = argc > 3 ? std::atof(argv[3]) : kTetgenEdgeDefault;
  const int rounds = argc > 4 ? std::atoi(argv[4]) : 1;
  if (!(S > 0) || !std::isfinite(S) || !(tetgen_edge > 0) || !std::isfinite(tetgen_edge) || rounds < 1 || rounds > 100) {
    std::fprintf(stderr, "usage: certimesh-refine-vs-peers [REPORT.md [S [TETGEN_EDGE [ROUNDS]]]]  (S, TETGEN_EDGE > 0; ROUNDS in 1..100)\n");
    return 2;
  }
  std::string command = "build/bench/peers/certimesh-refine-vs-peers";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];

  const auto shape = make_shape("sphere");
  std::vector<Row> rows(3);
  rows[0].name = "certimesh refine";
  rows[1].name = "CGAL Mesh_3 " CGAL_VERSION_STR;
  rows[2].name = "TetGen 1.5 -q";
  // Rounds: the three meshers one after the other, so each round's ratios compare runs made
  // under the same load; the meshes are deterministic and measured in the first round.
  std::vector<Round> log;
  for (int k = 0; k < rounds; ++k) {
    Round rd;
    double la[1] = {NAN};
    if (getloadavg(la, 1) == 1) rd.load1 = la[0];
    const bool first = k == 0;
    TetMesh cgal_mesh;
    rd.t[0] = run_ours(*shape, S, first ? &rows[0] : nullptr);
    rd.t[1] = run_cgal(*shape, S, first ? &rows[1] : nullptr, &cgal_mesh);
    rd.t[2] = run_tetgen(cgal_mesh, S, tetgen_edge, first ? &rows[2] : nullptr);
    std::printf("round %d (load %.2f): ours %.3f s (CPU %.3f), CGAL %.3f s (CPU %.3f), TetGen %.3f s (CPU %.3f)\n", k + 1, rd.load1, rd.t[0].wall,
                rd.t[0].cpu, rd.t[1].wall, rd.t[1].cpu, rd.t[2].wall, rd.t[2].cpu);
    log.push_back(rd);
  }
  // Per mesher: median wall and CPU over the rounds, and the median of the per-round ratios to ours.
  std::vector<double> ratio_wall[3], ratio_cpu[3];
  for (int i = 0; i < 3; ++i) {
    std::vector<double> w, c;
    for (const Round& rd : log) {
      w.push_back(rd.t[i].wall), c.push_back(rd.t[i].cpu);
      ratio_wall[i].push_back(rd.t[i].wall / rd.t[0].wall);
      ratio_cpu[i].push_back(rd.t[i].cpu / rd.t[0].cpu);
    }
    rows[size_t(i)].seconds = median(w);
    rows[size_t(i)].cpu_seconds = median(c);
  }

  // ---- report ----
  const Row& ours = rows[0];
  std::ostringstream md;
  md << "# Lattice refinement vs peers (CGAL Mesh_3, TetGen)\n\n";
  md << "Unit sphere (`make_shape(\"sphere\")`, f = 1 − |p|), target size S = " << S << ", " << rounds << (rounds == 1 ? " round" : " rounds")
     << " of\n\n";
  md << "    " << command << "    # from the repository root, after building target certimesh-refine-vs-peers\n\n";
  md << "(built from `bench/peers/`, Release, g++ " << __GNUC__ << "." << __GNUC_MINOR__ << ", CGAL " << CGAL_VERSION_STR
     << "). Machine: a shared 2-core VM (" << std::thread::hardware_concurrency()
     << " hardware threads reported). In each round the three meshers ran one after the other in this process, timed by "
        "`std::chrono::steady_clock` (wall) and by CPU time (`CLOCK_PROCESS_CPUTIME_ID`; TetGen: `RUSAGE_CHILDREN`); the meshes are "
        "deterministic and were measured once, after the first round's runs (not timed). The VM is shared with other jobs: wall "
        "times grow with its load (the 1-minute load average before each round is listed below), CPU times much less; each "
        "ratio compares runs of the same round, and the tables give the medians.\n\n";
  md << "## Settings\n\n";
  for (const auto& r : rows) md << "- **" << r.name << "**: " << r.settings << "\n";
  md << "\n## Results\n\n";
  md << "| mesher | tetrahedra | vertices | mean edge | volume | dihedral min / max, all tets (°) | interior tets | dihedral min / max, interior (°) | wall (s) | wall / ours | CPU (s) | CPU / ours | tets / ours | interior tets / ours |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (!r.ran) {
      md << "| " << r.name << " | skipped: " << r.skipped << " | | | | | | | | | | | | |\n";
      continue;
    }
    const bool is_ours = i == 0;
    md << "| " << r.name << " | " << r.tets << " | " << r.vertices << " | " << fmt(r.mean_edge, 4) << " | " << fmt(r.volume, 4) << " | "
       << (is_ours ? "**" : "") << fmt(r.dmin) << " / " << fmt(r.dmax) << (is_ours ? "**" : "") << " | " << r.interior_tets << " | "
       << (is_ours ? "" : "**") << fmt(r.imin) << " / " << fmt(r.imax) << (is_ours ? "" : "**") << " | " << fmt(r.seconds, 3) << " | "
       << fmt(median(ratio_wall[i]), 2) << "× | " << fmt(r.cpu_seconds, 3) << " | " << fmt(median(ratio_cpu[i]), 2) << "× | "
       << fmt(double(r.tets) / double(ours.tets), 2) << "× | " << fmt(double(r.interior_tets) / double(ours.tets), 2) << "× |\n";
  }
  md << "\nWall and CPU: medians over the rounds; wall / ours and CPU / ours: medians of the per-round ratios.\n\n";
  md << "Rounds (wall s / CPU s; ratio = peer ÷ ours in the same round):\n\n";
  md << "| round | load (1 min) | ours | " << rows[1].name << " | " << rows[2].name << " | CGAL / ours, wall | CGAL / ours, CPU | TetGen / ours, wall | TetGen / ours, CPU |\n";
  md << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (size_t k = 0; k < log.size(); ++k) {
    const Round& rd = log[k];
    md << "| " << k + 1 << " | " << fmt(rd.load1, 2);
    for (const Timing& t : rd.t) md << " | " << fmt(t.wall, 3) << " / " << fmt(t.cpu, 3);
    md << " | " << fmt(ratio_wall[1][k], 2) << "× | " << fmt(ratio_cpu[1][k], 2) << "× | " << fmt(ratio_wall[2][k], 2) << "× | " << fmt(ratio_cpu[2][k], 2)
       << "× |\n";
  }
  md << "| median | | " << fmt(rows[0].seconds, 3) << " / " << fmt(rows[0].cpu_seconds, 3) << " | " << fmt(rows[1].seconds, 3) << " / "
     << fmt(rows[1].cpu_seconds, 3) << " | " << fmt(rows[2].seconds, 3) << " / " << fmt(rows[2].cpu_seconds, 3) << " | "
     << fmt(median(ratio_wall[1]), 2) << "× | " << fmt(median(ratio_cpu[1]), 2) << "× | " << fmt(median(ratio_wall[2]), 2) << "× | "
     << fmt(median(ratio_cpu[2]), 2) << "× |\n";
  md << "\nBold: the like-for-like angle comparison — all of our tetrahedra beside the peers' interior tetrahedra. "
        "\"Interior\" = no vertex on the mesh boundary (the faces with one owning tetrahedron); "
        "ratios are peer ÷ certimesh (tets / ours and interior tets / ours both divide by *all* of our tetrahedra). "
        "The exact orientation check found "
     << ours.inverted << " inverted tetrahedra in ours";
  for (size_t i = 1; i < rows.size(); ++i)
    if (rows[i].ran) md << ", " << rows[i].inverted << " in " << rows[i].name;
  md << ". " << ours.extra << "\n\nTime breakdown:\n\n";
  for (const auto& r : rows)
    if (r.ran) md << "- " << r.name << ": " << r.time_detail << "\n";
  md << "\n## What differs\n\n";
  md << "- **Different meshes of different sets.** certimesh refine outputs a *superset mesh* (thesis §4.2): its tetrahedra cover "
        "Ω = {f ≥ 0} and stick out past ∂Ω (volume "
     << fmt(ours.volume, 4) << " against 4π/3 ≈ 4.1888); its vertices are lattice points (none is placed on ∂Ω) "
        "and its boundary is made of Delaunay faces between lattice points outside Ω, not an approximation of the sphere. CGAL Mesh_3 and TetGen produce meshes that *conform* to ∂Ω: "
        "their boundary vertices lie on the (approximated) sphere and their volume is close to 4π/3 from inside. "
        "Turning our superset mesh into a conforming one (cutting/snapping at ∂Ω) is not part of this comparison, "
        "so our time does not include any boundary-recovery work while the peers' does.\n";
  md << "- **Guarantee vs heuristics.** Every certimesh tetrahedron is *proven* to have dihedral angles in [30°, 135°] and "
        "radius-edge ratio ≤ √5/2 (thesis Table 4.1; the quality test is exact). CGAL's criteria bound the radius-edge ratio (2 here) "
        "and facet quality only; the 3D Delaunay refinement guarantees no dihedral bound, and perturbation + exudation are heuristics "
        "that raise the minimum dihedral angle as far as they can in the time allowed. TetGen -q1.414 bounds the radius-edge ratio "
        "(1.414) and likewise gives no dihedral guarantee (slivers have small radius-edge ratio). "
        "So a peer's minimum above is what it happened to reach on this input, not a bound.\n";
  md << "- **Boundary tetrahedra.** The peers' worst angles sit at the boundary, where they must fit the curved surface; "
        "comparing their interior tetrahedra with all of ours removes that handicap from the peers, which makes the angle comparison "
        "favourable to them, not to us.\n";
  md << "- **Size semantics differ.** Our S is the sizing radius (every ball of radius S centred in Ω holds a vertex); CGAL's "
        "cell_size bounds circumradii and facet_size surface Delaunay ball radii; TetGen's a bounds volumes. The same S therefore "
        "gives different densities — compare the mean edge lengths and tetrahedron counts, and read the time ratio together with the "
        "tet-count ratio (time per tetrahedron).\n";
  md << "- **TetGen's input** is CGAL's boundary surface from row 2 (its time excludes that surface meshing), TetGen -q may add "
        "Steiner points on that polyhedral surface (which lie on the facets, not on the sphere). TetGen is a benchmark-only "
        "dependency (Debian `tetgen`, called as an external process); certimesh does not link it.\n";
  md << "\nMedian wall time per 1000 tetrahedra: ";
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].ran) md << (i ? ", " : "") << rows[i].name << " " << fmt(1000 * rows[i].seconds / double(rows[i].tets), 4) << " s";
  md << ".\n";

  // A hand-written part of an existing report (from kHandWritten on: profiles, notes) is kept.
  std::string text = md.str();
  {
    std::ifstream prev(report);
    const std::string old((std::istreambuf_iterator<char>(prev)), std::istreambuf_iterator<char>());
    const auto pos = old.find(kHandWritten);
    if (pos != std::string::npos) text += "\n" + old.substr(pos);
  }
  std::printf("\n%s", text.c_str());
  std::filesystem::path rp(report);
  if (rp.has_parent_path()) std::filesystem::create_directories(rp.parent_path());
  std::ofstream out(report);
  if (!out) {
    std::fprintf(stderr, "certimesh-refine-vs-peers: cannot write %s\n", report.c_str());
    return 1;
  }
  out << text;
  std::printf("\nwrote %s\n", report.c_str());
  return 0;
}
