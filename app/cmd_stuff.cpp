// certimesh stuff: uniform isosurface stuffing of a built-in shape.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.hpp"
#include "geometry/errors.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/io/histogram_svg.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/io/mesh_quality.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"

namespace certimesh::app {
namespace {

struct StuffArgs {
  std::string shape = "torus";
  double spacing = 0.1;
  int alpha_row = 0;
  double alpha_long = std::nan(""), alpha_short = std::nan("");
  bool ordered = false;
  std::string cut = "bisection";
  double tolerance = 1e-12;
  std::string search = "continuation";
  std::string qz = "discard";
  std::vector<double> qz_bounds;
  bool double_sided = false;
  std::vector<double> box, origin;
  std::vector<std::string> outputs;
  std::string json, histogram;
  bool check_bounds = false;
  std::string lattice_config;
  bool quiet = false;
};

Vec3d vec3_of(const std::vector<double>& v, size_t at) { return {v[at], v[at + 1], v[at + 2]}; }

stuffing::StuffingOptions to_options(const StuffArgs& a) {
  using namespace stuffing;
  StuffingOptions o;
  o.spacing = a.spacing;
  const bool custom = !std::isnan(a.alpha_long) || !std::isnan(a.alpha_short);
  if (custom && a.alpha_row) throw InputError("give either --alpha-row or --alpha-long/--alpha-short, not both");
  if (custom) {
    if (std::isnan(a.alpha_long) || std::isnan(a.alpha_short)) throw InputError("--alpha-long and --alpha-short go together");
    o.alpha_long = a.alpha_long;
    o.alpha_short = a.alpha_short;
    o.alpha_row.reset();
  } else {
    const AlphaRow& r = alpha_row(a.alpha_row ? a.alpha_row : 3);
    o.alpha_long = r.alpha_long;
    o.alpha_short = r.alpha_short;
    o.alpha_row = r.row;
  }
  o.ordered_warping = a.ordered;
  if (a.cut == "bisection") o.cut = CutMethod::Bisection;
  else if (a.cut == "linear") o.cut = CutMethod::Linear;
  else throw InputError("--cut must be bisection or linear, got '" + a.cut + "'");
  o.bisection_tolerance = a.tolerance;
  if (a.search == "continuation") o.search = DomainSearch::Continuation;
  else if (a.search == "scan") o.search = DomainSearch::Scan;
  else throw InputError("--search must be continuation or scan, got '" + a.search + "'");
  if (a.qz == "discard") o.quadruple_zero = QuadrupleZero::Discard;
  else if (a.qz == "heuristic") o.quadruple_zero = QuadrupleZero::Heuristic;
  else if (a.qz == "keep") o.quadruple_zero = QuadrupleZero::Keep;
  else if (a.qz == "detect") o.quadruple_zero = QuadrupleZero::Detect;
  else throw InputError("--quadruple-zero must be discard, heuristic, keep or detect, got '" + a.qz + "'");
  if (!a.qz_bounds.empty()) {
    if (a.qz_bounds.size() != 6) throw InputError("--qz-bounds takes six numbers: min/max dihedral, min/max plane, min/max exposed plane");
    const auto& q = a.qz_bounds;
    o.heuristic_bounds = AngleBounds{q[0], q[1], q[2], q[3], q[4], q[5]};
  }
  o.double_sided = a.double_sided;
  if (!a.box.empty()) {
    if (a.box.size() != 6) throw InputError("--box takes six numbers X0,Y0,Z0,X1,Y1,Z1");
    o.box = std::make_pair(vec3_of(a.box, 0), vec3_of(a.box, 3));
  }
  if (!a.origin.empty()) {
    if (a.origin.size() != 3) throw InputError("--origin takes three numbers X,Y,Z");
    o.origin = vec3_of(a.origin, 0);
  }
  return o;
}

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool within(double v, double lo, double hi) { return (std::isnan(lo) || v >= lo) && (std::isnan(hi) || v <= hi); }

void run_stuff(const StuffArgs& a, Context& ctx) {
  auto options = to_options(a);
  CutFunctionPtr f;
  if (!a.lattice_config.empty()) {
    // A lattice configuration (e.g. a proof witness): its values live on the lattice of
    // spacing H with origin 0, and its order goes first when warping.
    const LatticeConfig cfg = read_lattice_config(a.lattice_config);
    f = make_lattice_config_function(cfg, options.spacing);
    options.order_first = cfg.order;
    options.origin = {0, 0, 0};
  } else {
    f = make_shape(a.shape);
  }
  // Fail on an unwritable output before the work, not after.
  for (const auto& out : a.outputs)
    if (!is_mesh_extension(mesh_extension(out))) throw InputError(out + ": unknown mesh extension (use .vtu .mesh .msh .node .ele .obj .stl .off)");
  const auto result = stuffing::stuff_uniform(*f, options);
  const MeshQuality q = measure_quality(result.mesh);

  nlohmann::json j = quality_to_json(q);
  const auto& st = result.stats;
  j["shape"] = f->describe();
  j["spacing"] = options.spacing;
  j["alpha_long"] = options.alpha_long;
  j["alpha_short"] = options.alpha_short;
  j["alpha_row"] = options.alpha_row ? nlohmann::json(*options.alpha_row) : nlohmann::json(nullptr);
  j["ordered_warping"] = options.ordered_warping;
  j["double_sided"] = options.double_sided;
  j["quadruple_zero"] = a.qz;
  j["domain_search"] = st.domain_search;
  j["lattice_points"] = st.lattice_points;
  j["cut_points"] = st.cut_points;
  j["warped_points"] = {{"positive", st.warped_positive}, {"negative", st.warped_negative}};
  j["quadruple_zero_tetrahedra"] = {{"total", st.quadruple_zero_total}, {"kept", st.quadruple_zero_kept}, {"good", st.quadruple_zero_good}};
  j["cut_function_evaluations"] = st.cut_function_evaluations;
  j["seconds"] = {{"cut_function", st.seconds_cut_function}, {"meshing", st.seconds_meshing}, {"total", st.seconds_total}};
  j["stencil_fingerprint"] = st.stencil_fingerprint;
  j["notes"] = st.notes;
  bool inside_bounds = true;
  if (options.alpha_row) {
    const auto& b = stuffing::published_bounds(*options.alpha_row);
    inside_bounds = within(q.dihedral_deg.min, b.min_dihedral, b.max_dihedral) && within(q.dihedral_deg.max, b.min_dihedral, b.max_dihedral) &&
                    within(q.plane_deg.min, b.min_plane, b.max_plane) && within(q.plane_deg.max, b.min_plane, b.max_plane) &&
                    (q.boundary_triangles == 0 || (within(q.exposed_plane_deg.min, b.min_exposed_plane, b.max_exposed_plane) &&
                                                   within(q.exposed_plane_deg.max, b.min_exposed_plane, b.max_exposed_plane)));
    const auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    j["table_3_2_published"] = {{"min_dihedral", num(b.min_dihedral)}, {"max_dihedral", num(b.max_dihedral)},
                                {"min_plane", num(b.min_plane)},       {"max_plane", num(b.max_plane)},
                                {"min_exposed_plane", num(b.min_exposed_plane)}, {"max_exposed_plane", num(b.max_exposed_plane)},
                                {"mesh_within", inside_bounds}};
  }
  for (const auto& out : a.outputs) write_mesh(result.mesh, out);
  if (!a.histogram.empty()) write_dihedral_histogram_svg(q, a.histogram, f->describe() + ", H = " + fmt_g(options.spacing));
  if (!a.json.empty()) write_json_file(a.json, j.dump(2));
  if (!a.quiet) {
    std::printf("%s, H = %g, alpha_long = %g, alpha_short = %g%s%s\n", f->describe().c_str(), options.spacing, options.alpha_long,
                options.alpha_short, options.alpha_row ? (" (Table 3.1 row " + std::to_string(*options.alpha_row) + ")").c_str() : "",
                options.ordered_warping ? ", ordered warping" : "");
    std::printf("%s", quality_table(q).c_str());
    std::printf("domain search: %s; %lld cut-function evaluations; %.3f s cut function, %.3f s meshing, %.3f s total\n",
                st.domain_search.c_str(), (long long)st.cut_function_evaluations, st.seconds_cut_function, st.seconds_meshing, st.seconds_total);
    for (const auto& n : st.notes) std::printf("note: %s\n", n.c_str());
  }
  if (a.check_bounds && (!inside_bounds || q.inverted_tetrahedra > 0 || q.faces_with_more_than_two_owners > 0)) {
    std::fprintf(stderr, "certimesh: quality check failed: the mesh leaves the row's Table 3.2 bounds or is not valid\n");
    ctx.exit_code = 1;
  }
}

}  // namespace

void add_stuff_command(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<StuffArgs>();
  CLI::App* c = app.add_subcommand("stuff", "Uniform isosurface stuffing (thesis §3.1)");
  c->add_option("--shape", args->shape, "Shape expression: " + shape_help())->capture_default_str();
  c->add_option("--lattice-config", args->lattice_config, "Mesh a lattice configuration (JSON: points, cuts, order) instead of a shape");
  c->add_option("--spacing,-H", args->spacing, "Black-edge length H of the BCC grid")->capture_default_str();
  c->add_option("--alpha-row", args->alpha_row, "Row 1-13 of Table 3.1 (default 3)");
  c->add_option("--alpha-long", args->alpha_long, "Custom alpha for black (long) edges, in (0, 0.5]");
  c->add_option("--alpha-short", args->alpha_short, "Custom alpha for red (short) edges, in (0, 0.5]");
  c->add_flag("--ordered-warping", args->ordered, "Ordered warping (§3.1.3)");
  c->add_option("--cut", args->cut, "Cut points: bisection or linear")->capture_default_str();
  c->add_option("--tolerance", args->tolerance, "Bisection tolerance as a fraction of H")->capture_default_str();
  c->add_option("--search", args->search, "Domain search: continuation or scan")->capture_default_str();
  c->add_option("--quadruple-zero", args->qz, "discard, heuristic, keep or detect")->capture_default_str();
  c->add_option("--qz-bounds", args->qz_bounds, "Heuristic bounds for custom alpha: six numbers")->delimiter(',');
  c->add_flag("--double-sided", args->double_sided, "Mesh both sides of the isosurface within --box");
  c->add_option("--box", args->box, "X0,Y0,Z0,X1,Y1,Z1: lattice box (clip region)")->delimiter(',');
  c->add_option("--origin", args->origin, "X,Y,Z: world position of lattice point (0,0,0)")->delimiter(',');
  c->add_option("-o,--output", args->outputs, "Mesh file(s): .vtu .mesh .msh .node .ele, surface .obj .stl .off");
  c->add_option("--json", args->json, "Write statistics as JSON ('-' for stdout)");
  c->add_option("--histogram", args->histogram, "Write a 2-degree dihedral histogram SVG");
  c->add_flag("--check-bounds", args->check_bounds, "Exit 1 if the mesh leaves the row's Table 3.2 bounds or is invalid");
  c->add_flag("-q,--quiet", args->quiet, "No table on stdout");
  c->callback([args, &ctx]() { run_stuff(*args, ctx); });
}

}  // namespace certimesh::app
