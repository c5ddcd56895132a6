// One `stuff` run: the options' checks, the cut function, the mesher, the statistics.
#include "api/stuff_run.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "api/improve_run.hpp"
#include "geometry/errors.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/domains/image_domain.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/stuffing/graded_background.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"

namespace certimesh::api {
namespace {

Vec3d vec3_of(const std::vector<double>& v, size_t at) { return {v[at], v[at + 1], v[at + 2]}; }

}  // namespace

stuffing::StuffingOptions stuffing_options(const StuffOptions& a) {
  using namespace stuffing;
  StuffingOptions o;
  o.spacing = a.spacing.value_or(0.1);
  const bool custom = a.alpha_long || a.alpha_short;
  if (custom && a.alpha_row) throw InputError("give either --alpha-row or --alpha-long/--alpha-short, not both");
  if (custom) {
    if (!a.alpha_long || !a.alpha_short) throw InputError("--alpha-long and --alpha-short go together");
    o.alpha_long = *a.alpha_long;
    o.alpha_short = *a.alpha_short;
    o.alpha_row.reset();
  } else {
    const AlphaRow& r = alpha_row(a.alpha_row ? a.alpha_row : 3);
    o.alpha_long = r.alpha_long;
    o.alpha_short = r.alpha_short;
    o.alpha_row = r.row;
  }
  o.ordered_warping = a.ordered_warping;
  if (a.cut == "bisection") o.cut = CutMethod::Bisection;
  else if (a.cut == "linear") o.cut = CutMethod::Linear;
  else throw InputError("--cut must be bisection or linear, got '" + a.cut + "'");
  o.bisection_tolerance = a.tolerance;
  if (a.search == "continuation") o.search = DomainSearch::Continuation;
  else if (a.search == "scan") o.search = DomainSearch::Scan;
  else throw InputError("--search must be continuation or scan, got '" + a.search + "'");
  if (a.quadruple_zero == "discard") o.quadruple_zero = QuadrupleZero::Discard;
  else if (a.quadruple_zero == "heuristic") o.quadruple_zero = QuadrupleZero::Heuristic;
  else if (a.quadruple_zero == "keep") o.quadruple_zero = QuadrupleZero::Keep;
  else if (a.quadruple_zero == "detect") o.quadruple_zero = QuadrupleZero::Detect;
  else throw InputError("--quadruple-zero must be discard, heuristic, keep or detect, got '" + a.quadruple_zero + "'");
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

CutFunctionPtr cut_function(const StuffOptions& a) {
  if (!a.surface.empty() && !a.image.empty()) throw InputError("--surface cannot be combined with --image or --lattice-config");
  if (a.image.empty() && (a.iso || a.label || a.invert)) throw InputError("--iso, --label and --invert need --image FILE");
  if (!a.surface.empty()) return load_triangle_surface(a.surface);
  if (!a.image.empty()) return make_image_cut_function(a.image, a.iso, a.label, a.invert);
  return make_shape(a.shape.empty() ? "torus" : a.shape);
}

void use_threads(const StuffOptions& a) {
  if (a.threads < 0) throw InputError("--threads must be at least 1");
  set_evaluation_threads(a.threads > 0 ? a.threads : hardware_threads());
}

stuffing::StuffingOptions resolve_spacing(const CutFunction& f, stuffing::StuffingOptions o, const StuffOptions& a) {
  if (a.cells_across) {
    if (a.spacing) throw InputError("give either --spacing or --cells-across, not both");
    if (!(*a.cells_across > 0) || !std::isfinite(*a.cells_across)) throw InputError("--cells-across must be a positive number");
    const auto* surf = dynamic_cast<const TriangleSurface*>(&f);
    const Box3 b = surf ? surf->box() : f.bounds();
    const Vec3d d = b.hi - b.lo;
    o.spacing = std::sqrt(dot(d, d)) / *a.cells_across;
  }
  return o;
}

StuffRun run_stuff(const CutFunction& f, stuffing::StuffingOptions o, const StuffOptions& a) {
  o = resolve_spacing(f, std::move(o), a);
  if (a.improve && a.double_sided) throw InputError("--improve works on single-sided meshes of a shape, surface or image");
  ImproveArgs improve_args;  // checked by run_improvement
  improve_args.goal = a.improve_goal;
  improve_args.max = a.improve_max.value_or(std::numeric_limits<double>::quiet_NaN());
  improve_args.seconds = a.improve_seconds;
  StuffRun run{o, a.graded ? stuffing::stuff_graded(f, o) : stuffing::stuff_uniform(f, o), {}, {}, true, {}};
  run.quality = measure_quality(run.result.mesh, evaluation_threads());  // --threads 1: one core, as the mesher
  // Improvement keeps the bounds --check-bounds tests and the cut points' tolerance.
  std::optional<ImproveRun> improved;
  if (a.improve) {
    const auto* bounds = !o.alpha_row ? nullptr
                         : !a.graded  ? &stuffing::published_bounds(*o.alpha_row)
                                      : &stuffing::graded_guaranteed_bounds(*o.alpha_row);
    improved = run_improvement(run.result.mesh, run.quality, &f, o.bisection_tolerance * o.spacing,
                               bounds ? *bounds : improve::kNoBounds, improve_args, evaluation_threads());
    run.result.mesh = std::move(improved->mesh);
    run.quality = improved->after;
    run.improvement_line = improvement_line(*improved);
  }
  const MeshQuality& q = run.quality;

  nlohmann::json& j = run.stats;
  j = quality_to_json(q);
  const auto& st = run.result.stats;
  j["shape"] = f.describe();
  j["spacing"] = o.spacing;
  j["alpha_long"] = o.alpha_long;
  j["alpha_short"] = o.alpha_short;
  j["alpha_row"] = o.alpha_row ? nlohmann::json(*o.alpha_row) : nlohmann::json(nullptr);
  j["ordered_warping"] = o.ordered_warping;
  j["double_sided"] = o.double_sided;
  j["quadruple_zero"] = a.quadruple_zero;
  j["domain_search"] = st.domain_search;
  j["lattice_points"] = st.lattice_points;
  j["cut_points"] = st.cut_points;
  j["warped_points"] = {{"positive", st.warped_positive}, {"negative", st.warped_negative}};
  j["quadruple_zero_tetrahedra"] = {{"total", st.quadruple_zero_total}, {"kept", st.quadruple_zero_kept}, {"good", st.quadruple_zero_good}};
  j["cut_function_evaluations"] = st.cut_function_evaluations;
  j["seconds"] = {{"cut_function", st.seconds_cut_function}, {"meshing", st.seconds_meshing}, {"total", st.seconds_total}};
  if (st.cpu_seconds_meshing) j["cpu_seconds"] = {{"meshing", *st.cpu_seconds_meshing}};
  j["stencil_fingerprint"] = st.stencil_fingerprint;
  j["notes"] = st.notes;
  j["mesher"] = a.graded ? "graded" : "uniform";
  if (improved) j["improvement"] = improvement_json(*improved, improve_args);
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
  if (o.alpha_row) {
    // Graded meshes: certimesh's proven graded bounds (diagonal octants; double-sided: proven
    // on the double-sided rows, which --check-bounds needs); with the thesis's extra octants
    // or none, the thesis's claims of §3.5.3 for reference (not guarantees).
    const bool alpha_row_is_double_sided = stuffing::alpha_row(*o.alpha_row).double_sided;
    const auto& b = !a.graded                    ? stuffing::published_bounds(*o.alpha_row)
                    : a.extra_octants != "diagonal" ? stuffing::published_graded_bounds(*o.alpha_row)
                    : a.double_sided && alpha_row_is_double_sided ? stuffing::graded_double_sided_bounds(*o.alpha_row)
                                                                  : stuffing::graded_guaranteed_bounds(*o.alpha_row);
    run.within_bounds = within_bounds(q, b);
    const auto num = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
    j["table_3_2_published"] = {{"min_dihedral", num(b.min_dihedral)}, {"max_dihedral", num(b.max_dihedral)},
                                {"min_plane", num(b.min_plane)},       {"max_plane", num(b.max_plane)},
                                {"min_exposed_plane", num(b.min_exposed_plane)}, {"max_exposed_plane", num(b.max_exposed_plane)},
                                {"mesh_within", run.within_bounds}};
  }
  return run;
}

}  // namespace certimesh::api
