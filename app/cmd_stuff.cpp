// certimesh stuff: uniform isosurface stuffing of a built-in shape.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.hpp"
#include "app/improve_run.hpp"
#include "geometry/errors.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/image_domain.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/io/histogram_svg.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/stuffing/graded_background.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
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
  bool graded = false;             // --graded (§3.5)
  std::string extra_octants = "diagonal";
  int max_level = -1;              // --max-level N (graded): coarsest octant level
  int grading_rate = -1;           // --grading-rate N (graded): layers per octant size
  bool quiet = false;
  std::string image;              // --image FILE: a 3-D image (.nrrd .nhdr .mha .mhd)
  std::optional<double> iso;      // --iso V: scalar image, domain {I >= V}
  std::optional<int64_t> label;   // --label L: label image, domain {I == L}
  bool invert = false;            // --invert: the complement ({I <= V}, {I != L})
  std::string surface;          // --surface FILE: a triangle surface
  double cells_across = std::nan("");  // --cells-across N: H = bounding-box diagonal / N
  bool spacing_given = false;
  int threads = 0;              // --threads N (0: hardware concurrency)
  bool improve = false;         // --improve: improvement after stuffing (meshers/improve/)
  ImproveArgs improve_args;     // --improve-goal, --improve-seconds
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
  if (a.extra_octants == "diagonal") o.graded_extra_octants = ExtraOctants::Diagonal;
  else if (a.extra_octants == "thesis") o.graded_extra_octants = ExtraOctants::Thesis;
  else if (a.extra_octants == "none") o.graded_extra_octants = ExtraOctants::None;
  else throw InputError("--extra-octants must be diagonal, thesis or none, got '" + a.extra_octants + "'");
  if (a.extra_octants != "diagonal" && !a.graded) throw InputError("--extra-octants needs --graded");
  if (a.max_level != -1 && !a.graded) throw InputError("--max-level needs --graded");
  o.graded_max_level = a.max_level;
  if (a.grading_rate != -1 && !a.graded) throw InputError("--grading-rate needs --graded");
  o.graded_grading_rate = a.grading_rate;
  if (a.graded && a.check_bounds && a.extra_octants != "diagonal")
    throw InputError("--check-bounds: graded bounds are proven here for --extra-octants diagonal; see reports/table-3.2-graded.md for the others");
  if (a.graded && a.double_sided && a.check_bounds && o.alpha_row) graded_double_sided_bounds(*o.alpha_row);  // InputError off rows 6-8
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

void run_stuff(const StuffArgs& a, Context& ctx) {
  auto options = to_options(a);
  // Before loading: building a surface's winding-number expansions uses the threads too.
  if (a.threads < 0) throw InputError("--threads must be at least 1");
  set_evaluation_threads(a.threads > 0 ? a.threads : hardware_threads());
  CutFunctionPtr f;
  if (!a.surface.empty() && (!a.image.empty() || !a.lattice_config.empty()))
    throw InputError("--surface cannot be combined with --image or --lattice-config");
  if (!a.lattice_config.empty()) {
    // A lattice configuration (e.g. a proof witness): its values live on the lattice of
    // spacing H with origin 0, and its order goes first when warping.
    const LatticeConfig cfg = read_lattice_config(a.lattice_config);
    f = make_lattice_config_function(cfg, options.spacing);
    options.order_first = cfg.order;
    options.origin = {0, 0, 0};
  } else if (!a.surface.empty()) {
    f = load_triangle_surface(a.surface);
  } else if (!a.image.empty()) {
    f = make_image_cut_function(a.image, a.iso, a.label, a.invert);
  } else {
    f = make_shape(a.shape);
  }
  if (a.image.empty() && (a.iso || a.label || a.invert)) throw InputError("--iso, --label and --invert need --image FILE");
  if (!std::isnan(a.cells_across)) {
    if (a.spacing_given) throw InputError("give either --spacing or --cells-across, not both");
    if (!(a.cells_across > 0) || !std::isfinite(a.cells_across)) throw InputError("--cells-across must be a positive number");
    const auto* surf = dynamic_cast<const TriangleSurface*>(f.get());
    const Box3 b = surf ? surf->box() : f->bounds();
    const Vec3d d = b.hi - b.lo;
    options.spacing = std::sqrt(dot(d, d)) / a.cells_across;
  }
  if (a.improve && (a.double_sided || !a.lattice_config.empty())) throw InputError("--improve works on single-sided meshes of a shape, surface or image");
  // Fail on an unwritable output before the work, not after.
  for (const auto& out : a.outputs)
    if (!is_mesh_extension(mesh_extension(out))) throw InputError(out + ": unknown mesh extension (use .vtu .mesh .msh .node .ele .obj .stl .off)");
  auto result = a.graded ? stuffing::stuff_graded(*f, options) : stuffing::stuff_uniform(*f, options);
  MeshQuality q = measure_quality(result.mesh);
  // Improvement keeps the bounds --check-bounds tests and the cut points' tolerance.
  std::optional<ImproveRun> improved;
  if (a.improve) {
    const auto* bounds = !options.alpha_row ? nullptr
                         : !a.graded        ? &stuffing::published_bounds(*options.alpha_row)
                                            : &stuffing::graded_guaranteed_bounds(*options.alpha_row);
    improved = run_improvement(result.mesh, q, f.get(), options.bisection_tolerance * options.spacing,
                               bounds ? *bounds : improve::kNoBounds, a.improve_args, evaluation_threads());
    result.mesh = std::move(improved->mesh);
    q = improved->after;
  }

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
  j["mesher"] = a.graded ? "graded" : "uniform";
  if (improved) j["improvement"] = improvement_json(*improved, a.improve_args);
  if (st.graded) {
    const auto& g = *st.graded;
    nlohmann::json bg, out;
    for (int k = 0; k < stuffing::kBackgroundKinds; ++k) {
      const std::string name(stuffing::kind_name(stuffing::BackgroundKind(k)));
      bg[name] = g.background_tets[size_t(k)];
      out[name] = g.output_tets[size_t(k)];
    }
    j["graded"] = {{"octree_depth", g.octree_depth}, {"leaves", g.leaves}, {"octants", g.octants}, {"crossing_cubes", g.crossing_cubes},
                   {"continuation_added", g.continuation_added}, {"extra_octants", g.extra_octants},
                   {"extra_octants_rule", a.extra_octants}, {"balance_added", g.balance_added},
                   {"max_level", a.max_level < 0 ? nlohmann::json(nullptr) : nlohmann::json(a.max_level)}, {"max_level_added", g.max_level_added},
                   {"grading_rate", a.grading_rate < 0 ? nlohmann::json(nullptr) : nlohmann::json(a.grading_rate)}, {"grading_added", g.grading_added},
                   {"background_vertices", g.background_vertices}, {"background_tetrahedra", bg}, {"output_tetrahedra", out},
                   {"seconds_octree", g.seconds_octree}};
  }
  bool inside_bounds = true;
  if (options.alpha_row) {
    // Graded meshes: certimesh's proven graded bounds (diagonal octants; double-sided: proven
    // on the double-sided rows, which --check-bounds needs); with the thesis's extra octants
    // or none, the thesis's claims of §3.5.3 for reference (not guarantees).
    const bool alpha_row_is_double_sided = stuffing::alpha_row(*options.alpha_row).double_sided;
    const auto& b = !a.graded                    ? stuffing::published_bounds(*options.alpha_row)
                    : a.extra_octants != "diagonal" ? stuffing::published_graded_bounds(*options.alpha_row)
                    : a.double_sided && alpha_row_is_double_sided ? stuffing::graded_double_sided_bounds(*options.alpha_row)
                                                                  : stuffing::graded_guaranteed_bounds(*options.alpha_row);
    inside_bounds = within_bounds(q, b);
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
    if (st.graded)
      std::printf("graded: octree depth %d, %lld leaves (%lld extra), output tetrahedra BCC %lld, bisected %lld, quadrisected %lld, half-pyramid %lld\n",
                  st.graded->octree_depth, (long long)st.graded->leaves, (long long)st.graded->extra_octants, (long long)st.graded->output_tets[0],
                  (long long)st.graded->output_tets[1], (long long)st.graded->output_tets[2], (long long)st.graded->output_tets[3]);
    for (const auto& n : st.notes) std::printf("note: %s\n", n.c_str());
    if (improved) std::printf("%s", improvement_line(*improved).c_str());
  }
  if (a.check_bounds && (!inside_bounds || q.inverted_tetrahedra > 0 || q.faces_with_more_than_two_owners > 0)) {
    std::fprintf(stderr, "certimesh: quality check failed: the mesh leaves the row's Table 3.2 bounds or is not valid\n");
    ctx.exit_code = 1;
  }
}

}  // namespace

void add_stuff_command(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<StuffArgs>();
  CLI::App* c = app.add_subcommand("stuff", "Isosurface stuffing: uniform (thesis §3.1), or graded interior with --graded (§3.5)");
  c->add_option("--shape", args->shape, "Shape expression: " + shape_help())->capture_default_str();
  c->add_option("--surface", args->surface, "Mesh the inside of a triangle surface (.off .obj .stl .ply, or a tet mesh's boundary)");
  c->add_option("--cells-across", args->cells_across, "Spacing H = bounding-box diagonal / N (instead of --spacing)");
  c->add_option("--threads", args->threads, "Threads for cut-function evaluations (default: all cores; the mesh does not depend on it)");
  c->add_option("--image", args->image, "Mesh a 3-D image (.nrrd .nhdr .mha .mhd) with --iso V or --label L");
  c->add_option("--iso", args->iso, "Image iso-value: the domain is {I >= V} (trilinear interpolation)");
  c->add_option("--label", args->label, "Image label: the domain is the voxels of label L (surface halfway to the others)");
  c->add_flag("--invert", args->invert, "Image: mesh the complement ({I <= V}, or everything but label L)");
  c->add_option("--lattice-config", args->lattice_config, "Mesh a lattice configuration (JSON: points, cuts, order) instead of a shape");
  c->add_option("--spacing,-H", args->spacing, "Black-edge length H of the BCC grid")->capture_default_str()->each([args](const std::string&) { args->spacing_given = true; });
  c->add_option("--alpha-row", args->alpha_row, "Row 1-13 of Table 3.1, or certimesh's row 14 (row 7's setting at the α search's better α) (default 3)");
  c->add_option("--alpha-long", args->alpha_long, "Custom alpha for black (long) edges, in (0, 0.5]");
  c->add_option("--alpha-short", args->alpha_short, "Custom alpha for red (short) edges, in (0, 0.5]");
  c->add_flag("--ordered-warping", args->ordered, "Ordered warping (§3.1.3)");
  c->add_option("--cut", args->cut, "Cut points: bisection or linear")->capture_default_str();
  c->add_option("--tolerance", args->tolerance, "Bisection tolerance as a fraction of H")->capture_default_str();
  c->add_option("--search", args->search, "Domain search: continuation or scan")->capture_default_str();
  c->add_option("--quadruple-zero", args->qz, "discard, heuristic, keep or detect")->capture_default_str();
  c->add_option("--qz-bounds", args->qz_bounds, "Heuristic bounds for custom alpha: six numbers")->delimiter(',');
  c->add_flag("--double-sided", args->double_sided, "Mesh both sides of the isosurface within --box");
  c->add_flag("--graded", args->graded, "Graded interior (§3.5): fine tetrahedra at the surface, coarse inside");
  c->add_option("--extra-octants", args->extra_octants, "Graded: leaves that protect half-pyramids: diagonal (certimesh), thesis (§3.5.3) or none")->capture_default_str();
  c->add_option("--max-level", args->max_level, "Graded: the coarsest octant level N >= 1 (no tetrahedron wider than 2^N H); default: no limit");
  c->add_option("--grading-rate", args->grading_rate,
                "Graded: layers per octant size, N in 1..64: every octant of level >= 2 within N of its own widths from one holding a leaf is split, "
                "so sizes double at most once per N layers (larger N: gentler grading, more tetrahedra); default: as fast as Weak Balance allows");
  c->add_option("--box", args->box, "X0,Y0,Z0,X1,Y1,Z1: lattice box (clip region)")->delimiter(',');
  c->add_option("--origin", args->origin, "X,Y,Z: world position of lattice point (0,0,0)")->delimiter(',');
  c->add_option("-o,--output", args->outputs, "Mesh file(s): .vtu .mesh .msh .node .ele, surface .obj .stl .off");
  c->add_option("--json", args->json, "Write statistics as JSON ('-' for stdout)");
  c->add_option("--histogram", args->histogram, "Write a 2-degree dihedral histogram SVG");
  c->add_flag("--check-bounds", args->check_bounds, "Exit 1 if the mesh leaves the row's Table 3.2 bounds or is invalid");
  c->add_flag("-q,--quiet", args->quiet, "No table on stdout");
  c->add_flag("--improve", args->improve, "Improve the mesh (smoothing, flips) without leaving the row's proven bounds");
  c->add_option("--improve-goal", args->improve_args.goal, "Improvement goal (degrees): every dihedral angle in [goal, --improve-max]")->capture_default_str();
  c->add_option("--improve-max", args->improve_args.max, "Improvement goal for the largest dihedral angle (degrees; default 180 - (32/15) goal: 116 at goal 30)");
  c->add_option("--improve-seconds", args->improve_args.seconds, "Stop improving after the pass that exceeds this many seconds (0: no limit)")->capture_default_str();
  c->callback([args, &ctx]() { run_stuff(*args, ctx); });
}

}  // namespace certimesh::app
