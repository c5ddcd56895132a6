// certimesh refine: lattice refinement (thesis §4.4–4.5) of a built-in shape, optionally
// with input vertices (Algorithm 3).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "geometry/errors.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/io/points_file.hpp"
#include "meshers/refinement/lattice_refinement.hpp"

namespace certimesh::app {
namespace {

struct RefineArgs {
  std::string shape = "sphere";
  double size = std::nan("");
  std::string points;
  double grade = 0;
  std::vector<double> grade_point;
  bool grade_boundary = false;
  double max_size = INFINITY;
  double lipschitz = std::nan("");  // from the shape unless given
  int64_t max_vertices = 5'000'000;
  bool no_voronoi_edges = false;
  std::vector<std::string> outputs;
  std::string json;
  bool check = false;
  bool quiet = false;
};

void run_refine(const RefineArgs& a, Context& ctx) {
  using namespace refinement;
  if (std::isnan(a.size)) throw InputError("--size is required");
  RefineOptions o;
  o.sizing.size = a.size;
  o.sizing.rate = a.grade;
  o.sizing.max_size = a.max_size;
  if (!a.grade_point.empty() && a.grade_boundary) throw InputError("give either --grade-point or --grade-boundary, not both");
  if (!a.grade_point.empty()) {
    if (a.grade_point.size() != 3) throw InputError("--grade-point takes three numbers X,Y,Z");
    o.sizing.source = Sizing::Source::Point;
    o.sizing.point = {a.grade_point[0], a.grade_point[1], a.grade_point[2]};
  } else if (a.grade_boundary) {
    o.sizing.source = Sizing::Source::Boundary;
  }
  if (a.grade != 0 && o.sizing.source == Sizing::Source::None) throw InputError("--grade needs --grade-point or --grade-boundary");
  if (a.grade == 0 && o.sizing.source != Sizing::Source::None) throw InputError("--grade-point/--grade-boundary need --grade RATE > 0");
  o.max_vertices = a.max_vertices;
  o.check_voronoi_edges = !a.no_voronoi_edges;
  for (const auto& out : a.outputs)
    if (!is_mesh_extension(mesh_extension(out))) throw InputError(out + ": unknown mesh extension (use .vtu .mesh .msh .node .ele .obj .stl .off)");
  if (!a.points.empty()) {
    o.input_vertices = read_points_file(a.points);
    if (o.input_vertices.empty()) throw InputError(a.points + ": no points");
  }
  const auto f = make_shape(a.shape);
  // Tetrahedra are dropped only where the Lipschitz bound proves f < 0: take the shape's own
  // constant (+∞, never drop, when it has none) unless the user gives one.
  o.lipschitz = std::isnan(a.lipschitz) ? f->lipschitz() : a.lipschitz;
  const RefineResult r = refine(*f, o);
  const MeshQuality q = measure_quality(r.mesh);
  const RefineStats& st = r.stats;
  const bool inputs = !o.input_vertices.empty();
  const double beta = inputs ? kBetaInput : kBetaLattice;

  nlohmann::json j = quality_to_json(q);
  j["shape"] = f->describe();
  j["algorithm"] = inputs ? "3 (input vertices; Algorithms 4-6)" : "1 (lattice vertices only)";
  j["size"] = a.size;
  j["sizing"] = {{"rate", a.grade},
                 {"source", o.sizing.source == Sizing::Source::Point ? "point" : o.sizing.source == Sizing::Source::Boundary ? "boundary" : "none"},
                 {"max_size", std::isfinite(a.max_size) ? nlohmann::json(a.max_size) : nlohmann::json(nullptr)}};
  j["radius_edge"] = {{"max", st.max_radius_edge}, {"bound", beta}};
  j["dihedral_bound_deg"] = {{"min", 30.0}, {"max", 135.0}};
  j["input_vertices"] = st.input_vertices;
  j["lattice_vertices"] = st.lattice_vertices;
  j["insertions"] = {{"size", st.insertions_size},
                     {"quality", st.insertions_quality},
                     {"hull", st.insertions_hull},
                     {"voronoi_edge", st.insertions_voronoi_edge},
                     {"by_type", {{"0", st.insertions_type[0]}, {"1", st.insertions_type[1]}, {"2", st.insertions_type[2]},
                                  {"3", st.insertions_type[3]}, {"1.1", st.insertions_type[4]}, {"1.2", st.insertions_type[5]}}},
                     {"algorithm5_calls", st.algorithm5_calls},
                     {"algorithm6_calls", st.algorithm6_calls}};
  const double bound_nn = inputs ? 1 / 53.086 : 1 / 6.701;
  j["min_nn_over_lfs"] = std::isfinite(st.min_nn_over_lfs) ? nlohmann::json(st.min_nn_over_lfs) : nlohmann::json(nullptr);
  j["min_nn_over_lfs_bound"] = bound_nn;
  j["max_circumradius_over_sizing"] = st.max_circumradius_over_sizing;
  j["lattice_levels"] = {{"finest", st.finest_level}, {"coarsest", st.coarsest_level}};
  j["triangulation"] = {{"vertices", st.triangulation_vertices}, {"cells", st.triangulation_cells}, {"dropped_outside", st.dropped_tetrahedra}};
  j["quality_tests"] = {{"integer", st.quality_tests_integer}, {"filter", st.quality_tests_filter}, {"rational", st.exact_fallbacks}};
  j["exact_quality_fallbacks"] = st.exact_fallbacks;
  j["hit_vertex_limit"] = st.hit_vertex_limit;
  j["seconds"] = {{"refinement", st.seconds_refine}, {"total", st.seconds_total}};
  j["notes"] = st.notes;
  const bool within = !st.hit_vertex_limit && q.inverted_tetrahedra == 0 && q.dihedral_deg.min >= 30.0 - 1e-9 &&
                      q.dihedral_deg.max <= 135.0 + 1e-9 && st.max_radius_edge <= beta + 1e-12;
  j["mesh_within_bounds"] = within;
  for (const auto& out : a.outputs) write_mesh(r.mesh, out);
  if (!a.json.empty()) write_json_file(a.json, j.dump(2));
  if (!a.quiet) {
    std::printf("%s, size %g%s: %lld tetrahedra, %lld lattice + %lld input vertices, %.3f s\n", f->describe().c_str(), a.size,
                a.grade > 0 ? (", graded at rate " + std::to_string(a.grade)).c_str() : "", (long long)q.tetrahedra,
                (long long)st.lattice_vertices, (long long)st.input_vertices, st.seconds_total);
    std::printf("%s", quality_table(q).c_str());
    std::printf("max radius-edge %.4f (bound %.4f), min nn/lfs %.4f (bound %.4f)\n", st.max_radius_edge, beta, st.min_nn_over_lfs, bound_nn);
    for (const auto& n : st.notes) std::printf("note: %s\n", n.c_str());
  }
  if (a.check && !within) {
    std::fprintf(stderr, "certimesh: quality check failed: the mesh leaves [30°, 135°] or the radius-edge bound\n");
    ctx.exit_code = 1;
  }
}

}  // namespace

void add_refine_command(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<RefineArgs>();
  CLI::App* c = app.add_subcommand("refine", "Lattice refinement: Delaunay refinement with SC/BCC lattice points (thesis §4.4-4.5)");
  c->add_option("--shape", args->shape, "Shape expression: " + shape_help())->capture_default_str();
  c->add_option("--size,-s", args->size, "Sizing S: every closed ball of radius s(p), p in the domain, holds a vertex")->required();
  c->add_option("--points", args->points, "Input vertices: one 'x y z' per line, '#' starts a comment (Algorithm 3)");
  c->add_option("--grade", args->grade, "Graded sizing: s(p) = S + RATE * distance to the grading source (RATE in [0, 1])");
  c->add_option("--grade-point", args->grade_point, "X,Y,Z: grade away from this point")->delimiter(',');
  c->add_flag("--grade-boundary", args->grade_boundary, "Grade away from the domain boundary (distance ~ |f| / Lipschitz)");
  c->add_option("--max-size", args->max_size, "Cap on the graded sizing");
  c->add_option("--lipschitz", args->lipschitz, "Lipschitz constant of the cut function (default: the shape's own, e.g. 1 for sphere/torus/box, 2√3 for gyroid, none for torture)");
  c->add_option("--max-vertices", args->max_vertices, "Safety stop")->capture_default_str();
  c->add_flag("--no-voronoi-edges", args->no_voronoi_edges, "Skip the Voronoi-edge/boundary size candidates");
  c->add_option("-o,--output", args->outputs, "Mesh file(s): .vtu .mesh .msh .node .ele, surface .obj .stl .off");
  c->add_option("--json", args->json, "Write statistics as JSON ('-' for stdout)");
  c->add_flag("--check", args->check, "Exit 1 if the mesh leaves the proven angle / radius-edge bounds");
  c->add_flag("-q,--quiet", args->quiet, "No table on stdout");
  c->callback([args, &ctx]() { run_refine(*args, ctx); });
}

}  // namespace certimesh::app
