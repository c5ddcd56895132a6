// certimesh stuff: uniform isosurface stuffing of a built-in shape.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "api/stuff_run.hpp"
#include "app/commands.hpp"
#include "app/default_scheme.hpp"
#include "geometry/errors.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/io/histogram_svg.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/surface_graded_edges.hpp"
#include "meshers/stuffing/surface_graded_extremes.hpp"
#include "meshers/stuffing/surface_graded_sizes.hpp"
#include "meshers/stuffing/surface_graded_stuffer.hpp"
#include "verifier/scheme_prover.hpp"

namespace certimesh::app {
namespace {

// The public API's options (certimesh/certimesh.hpp) and what only the command line has.
struct StuffArgs : StuffOptions {
  std::vector<std::string> outputs;
  std::string json, histogram;
  bool check_bounds = false;
  std::string lattice_config;
  bool quiet = false;
  // --graded-surface (issue 17): the surface-graded mesher and its sizing field and scheme.
  bool graded_surface = false;
  std::string size_field;  // EXPR or FILE (meshers/stuffing/size_field.hpp); empty: curvature
  std::string grid = "kuhn";  // the background grid family (stuffing::grid_family): Kuhn, whose scheme is the best found
  std::string scheme;  // empty: the family's committed scheme (default_surface_scheme)
  int top_level = 4;  // the coarsest level: black (red-green) or cube (Kuhn) edge 2^N·H
  bool top_level_given = false;
  bool grid_given = false;  // with --lattice-config: the configuration's grid, --grid only to confirm it
  int pinch_rounds = stuffing::SurfaceGradedOptions{}.pinch_rounds;  // the pinch repair's cap (surface_graded_stuffer.hpp)
  bool pinch_rounds_given = false;
};

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// --check-bounds with --graded-surface: the scheme's six bounds at the mesher's α, from the
// proof this command runs (the prover's own enumeration and branch and bound, tolerance
// 0.01°): never a copied figure. A Table 3.1 row must be a single-sided unordered row the
// scheme lists (the double-sided rows leave out four-zero tetrahedra); a custom α is proven
// as `prove scheme --alpha-long A --alpha-short B` proves it (single-sided, unordered: this
// mesher's warping). Either way the row must be safe: no kept tetrahedron can invert.
std::array<verifier::ColumnResult, verifier::kColumns> proven_scheme_bounds(const cases::Scheme& scheme, const stuffing::StuffingOptions& options, int threads) {
  cases::RowSpec spec;
  std::string what;
  if (options.alpha_row) {
    const int row = *options.alpha_row;
    const stuffing::AlphaRow& r = stuffing::alpha_row(row);
    if (r.double_sided || r.ordered_warping || std::find(scheme.rows.begin(), scheme.rows.end(), row) == scheme.rows.end())
      throw InputError("--check-bounds --graded-surface: row " + std::to_string(row) + " is not a single-sided unordered row of scheme " + scheme.name +
                       " (use --alpha-row 9, or --alpha-long A --alpha-short B)");
    spec = cases::scheme_row_spec(scheme, row);
    what = "row " + std::to_string(row);
  } else {
    spec = cases::scheme_alpha_spec(scheme, options.alpha_long, options.alpha_short);
    what = "alpha_long " + fmt_g(options.alpha_long) + ", alpha_short " + fmt_g(options.alpha_short);
  }
  verifier::ProveOptions o;
  o.tolerance_deg = 1e-2;
  o.threads = threads;
  const verifier::SchemeRowResult p = verifier::prove_scheme_row(scheme, options.alpha_row.value_or(0), spec, o);
  const auto& v = p.variants.at(0);
  if (!v.safe) throw InputError("--check-bounds --graded-surface: scheme " + scheme.name + " is not safe at " + what);
  return v.combined;
}

// An empty mesh is no mesh of a non-empty domain: the domain is thinner than the lattice
// resolves (no lattice point, or too few to make a tetrahedron, inside it) or lies where the
// domain search did not look. One line on stderr, exit 1, nothing written (not a silently
// empty file that a user's pipeline takes for a result).
bool refused_empty(const TetMesh& mesh, const CutFunction& f, double spacing, Context& ctx) {
  if (!mesh.tets.empty()) return false;
  std::fprintf(stderr,
               "certimesh: the mesh of %s at H = %g is empty: no tetrahedron of the lattice lies inside (a domain thinner than the "
               "spacing, or one the domain search missed); use a smaller --spacing or more --cells-across; no mesh written\n",
               f.describe().c_str(), spacing);
  ctx.exit_code = 1;
  return true;
}

// --graded-surface: the grid of --grid (red-green or Kuhn), warping, the uncut tetrahedra whole and the cut ones
// by the scheme's stencils; anything outside the scheme ends the run with one line on
// stderr and exit 1 (no mesh).
// A lattice configuration (`cfg`, e.g. a scheme witness from `prove scheme --witness-dir`) is
// meshed on the grid its graded_surface names (family, sizing field and top level), without
// retries (the grid is the configuration's), and every listed cut must be an edge of that grid.
void run_graded_surface(const StuffArgs& a, const CutFunction& f, stuffing::StuffingOptions options, const LatticeConfig* cfg, Context& ctx) {
  if (a.graded || a.double_sided || a.improve) throw InputError("--graded-surface cannot be combined with --graded, --double-sided or --improve");
  if (cfg && !cfg->on_graded_surface())
    throw InputError(a.lattice_config + ": a configuration of the uniform BCC grid; --graded-surface needs one with a \"graded_surface\" grid");
  if (cfg && (!a.size_field.empty() || a.top_level_given))
    throw InputError("--size-field and --top-level come from the lattice configuration's graded_surface; do not give them");
  if (cfg && a.grid_given && stuffing::grid_family(a.grid) != cfg->graded_surface.grid)
    throw InputError("--grid " + a.grid + " contradicts " + a.lattice_config + "'s graded_surface grid " + stuffing::grid_family_name(cfg->graded_surface.grid));
  if (a.top_level < 0 || a.top_level > 12) throw InputError("--top-level must be in 0..12");
  // Before the proof and the sizing field are built (the stuffer checks it too, for its other callers).
  if (a.pinch_rounds < 0 || a.pinch_rounds > stuffing::kMaxPinchRounds)
    throw InputError("--pinch-rounds must be in 0.." + std::to_string(stuffing::kMaxPinchRounds));
  if (cfg && a.pinch_rounds_given && a.pinch_rounds != 0)
    throw InputError("--pinch-rounds: a lattice configuration is meshed on its own grid, without pinch rounds");
  const stuffing::GridFamily grid = cfg ? cfg->graded_surface.grid : stuffing::grid_family(a.grid);
  const cases::Scheme scheme =
      cases::read_scheme(!a.scheme.empty() ? a.scheme : default_surface_scheme(grid == stuffing::GridFamily::Kuhn ? "surface-graded.json" : "red-green-local-size-cut.json"));
  if (!a.scheme.empty() && scheme.grid != grid)
    throw InputError("--scheme " + a.scheme + ": its grid " + stuffing::grid_family_name(scheme.grid) + " contradicts --grid " + stuffing::grid_family_name(grid));
  if (!a.alpha_row && !a.alpha_long && !a.alpha_short) {
    if (scheme.alpha) {  // the scheme's own α (cases/scheme.hpp): data of the scheme, not of this command
      options.alpha_long = scheme.alpha->alpha_long;
      options.alpha_short = scheme.alpha->alpha_short;
      options.alpha_row.reset();
    } else {  // the single-sided unordered row every committed scheme lists
      const stuffing::AlphaRow& r = stuffing::alpha_row(9);
      options.alpha_long = r.alpha_long;
      options.alpha_short = r.alpha_short;
      options.alpha_row = r.row;
    }
  }
  for (const auto& out : a.outputs)
    if (!is_mesh_extension(mesh_extension(out))) throw InputError(out + ": unknown mesh extension (use .vtu .mesh .msh .node .ele .obj .stl .off)");
  options = api::resolve_spacing(f, options, a);
  stuffing::SurfaceGradedOptions so;
  so.stuffing = options;
  so.top_level = cfg ? cfg->graded_surface.top_level : a.top_level;
  so.grid = grid;
  so.pinch_rounds = a.pinch_rounds;
  if (cfg) so.refine_rounds = 0, so.pinch_rounds = 0;
  const double H = options.spacing;
  const auto field = cfg                   ? stuffing::parse_size_field(cfg->graded_surface.size_field)
                     : a.size_field.empty() ? stuffing::curvature_size_field(f, 1.0, H, H * double(int64_t(1) << so.top_level), 0.5 * H)
                                            : stuffing::parse_size_field(a.size_field);
  const auto bounds = a.check_bounds ? proven_scheme_bounds(scheme, options, a.threads)
                                     : std::array<verifier::ColumnResult, verifier::kColumns>{};
  const stuffing::SurfaceGradedParts p = stuffing::stuff_surface_graded_parts(f, *field, so, scheme);
  const MeshQuality q = measure_quality(p.mesh);
  const stuffing::SurfaceSizes sizes = stuffing::surface_sizes(p);
  if (!a.quiet) {
    int lo = 99, hi = -1;
    for (int32_t t : p.cut_tets) lo = std::min(lo, int(p.grid.level[size_t(t)])), hi = std::max(hi, int(p.grid.level[size_t(t)]));
    std::printf("%s, finest H = %g, %s grid, top level %d, size field %s, scheme %s, alpha_long = %g, alpha_short = %g%s\n", f.describe().c_str(), H,
                stuffing::grid_family_name(so.grid), so.top_level, field->describe().c_str(), scheme.name.c_str(), options.alpha_long, options.alpha_short,
                options.alpha_row ? (" (Table 3.1 row " + std::to_string(*options.alpha_row) + ")").c_str() : "");
    std::printf("grid: %zu background tetrahedra, %zu vertices (%lld size and %lld %s); %lld cut points (%lld clamped), %lld warped vertices\n",
                p.grid.tets.size(), p.grid.vertices.size(), (long long)p.grid.size_refinements, (long long)p.grid.balance_refinements,
                so.grid == stuffing::GridFamily::Kuhn ? "closure bisections" : "balance refinements",
                (long long)p.cut_points, (long long)p.clamped, (long long)p.warped);
    if (p.rounds > 0)
      std::printf("retries: %d rounds refined the grid to level 0 at %zu vertices of tetrahedra whose stars the scheme lacks\n", p.rounds,
                  p.grid_options.fine_at.size());
    if (stuffing::refusal(p, scheme.name).empty() && (p.pinch_rounds > 0 || !p.pinches.empty())) {
      std::string found;
      for (int64_t n : p.pinches_repaired) found += (found.empty() ? "" : ", ") + std::to_string(n);
      std::printf("pinch rounds: %d (non-manifold boundary vertices refined around: %s), finest spacing %g; boundary %s\n", p.pinch_rounds,
                  found.empty() ? "none" : found.c_str(), p.grid_options.spacing,
                  p.pinches.empty() ? "a 2-manifold" : (std::to_string(p.pinches.size()) + " non-manifold vertices").c_str());
    }
    std::printf("output: %zu uncut background tetrahedra whole, %zu cut ones (levels %d..%d) by stencils into %lld tetrahedra\n", p.uncut_tets.size(),
                p.cut_tets.size(), hi < 0 ? 0 : lo, hi, (long long)p.stencil_tets);
    std::printf("%s", quality_table(q).c_str());
    // The surface grading: boundary triangles by the level of their background tetrahedron.
    std::string per_level;
    for (const auto& l : sizes.levels)
      per_level += (per_level.empty() ? "" : ", ") + std::string("level ") + std::to_string(l.level) + " " + fmt_g(l.mean_longest_edge) + " (" +
                   std::to_string(l.triangles) + ")";
    if (!sizes.levels.empty())
      std::printf("surface grading: mean longest triangle edge by background level %s; coarsest/finest %.2fx; longest edges %g .. %g\n", per_level.c_str(),
                  sizes.ratio(), sizes.min_longest_edge, sizes.max_longest_edge);
  }
  if (cfg) {
    // Every listed cut on an edge of the grid, or the configuration does not say what it means.
    std::map<std::array<int64_t, 3>, int32_t> id;
    for (size_t v = 0; v < p.grid.vertices.size(); ++v) id[{p.grid.vertices[v].x, p.grid.vertices[v].y, p.grid.vertices[v].z}] = int32_t(v);
    const stuffing::SurfaceGradedEdges grid_edges(p.grid.vertices, p.grid.tets, p.grid_options.origin, p.grid_options.spacing);
    for (const auto& [e, t] : cfg->cuts) {
      const auto a0 = id.find(e.first), b0 = id.find(e.second);
      if (a0 == id.end() || b0 == id.end() || grid_edges.edge_id(a0->second, b0->second) < 0)
        throw InputError(a.lattice_config + ": a listed cut is not on an edge of the surface-graded grid its graded_surface builds");
    }
  }
  if (!a.quiet && !p.mesh.tets.empty()) {
    // The tetrahedron attaining each column, with its background tetrahedron and class.
    const auto x = stuffing::column_extremes(p);
    for (int c = 0; c < verifier::kColumns; ++c) {
      const auto& e = x[size_t(c)];
      if (e.output_tet < 0) continue;
      const auto& T = p.grid.tets[size_t(e.background_tet)];
      std::string at;
      for (int32_t v : T) {
        const Vec3i& q = p.grid.vertices[size_t(v)];
        at += (at.empty() ? "" : " ") + std::string("(") + std::to_string(q.x) + "," + std::to_string(q.y) + "," + std::to_string(q.z) + ")";
      }
      std::printf("attains %s %.6f: output tetrahedron %d, background tetrahedron %d [%s] (level %d %s, class %s)\n",
                  verifier::column_name(verifier::Column(c)), e.angle_deg, e.output_tet, e.background_tet, at.c_str(),
                  int(p.grid.level[size_t(e.background_tet)]), p.grid.closure[size_t(e.background_tet)].c_str(),
                  e.scheme_class >= 0 ? scheme.whole[size_t(e.scheme_class)].tag.c_str() : "unwarped, not looked up");
    }
  }
  const std::string refused = stuffing::refusal(p, scheme.name);
  if (!refused.empty()) {
    std::fprintf(stderr, "certimesh: %s\n", refused.c_str());
    ctx.exit_code = 1;
    return;
  }
  if (!p.pinches.empty() && so.pinch_rounds > 0) {
    // The pinch repair's cap reached (stuff_surface_graded_parts): a resolution limit the user raises.
    const Vec3d& x = p.pinches[0];
    std::fprintf(stderr,
                 "certimesh: the boundary still pinches after %d pinch rounds (finest spacing %g): %zu non-manifold vertices, the first at (%g, %g, %g)%s; "
                 "%s; no mesh written\n",
                 p.pinch_rounds, p.grid_options.spacing, p.pinches.size(), x.x, x.y, x.z,
                 p.pinch_refusal.empty() ? "" : ("; the next round was refused: " + p.pinch_refusal.substr(0, p.pinch_refusal.find(" ("))).c_str(),
                 // More rounds cannot help when the next one was refused; the other ways out, always.
                 (std::string(p.pinch_refusal.empty() ? "raise --cells-across or --pinch-rounds" : "raise --cells-across") +
                  ", use --grid red-green (finer vertex lattice, weaker proven bounds), or --pinch-rounds 0 to write it as it is").c_str());
    ctx.exit_code = 1;
    return;
  }
  if (refused_empty(p.mesh, f, H, ctx)) return;
  for (const auto& out : a.outputs) write_mesh(p.mesh, out);
  if (!a.json.empty()) {
    nlohmann::json j = quality_to_json(q);
    j["pinch_rounds"] = p.pinch_rounds;
    j["pinches_repaired"] = p.pinches_repaired;
    j["finest_spacing"] = p.grid_options.spacing;
    j["nonmanifold_boundary_vertices"] = p.pinches.size();
    j["background_tetrahedra"] = p.grid.tets.size();
    j["cut_background_tetrahedra"] = p.cut_tets.size();
    j["stencil_tetrahedra"] = p.stencil_tets;
    j["clamped_cut_points"] = p.clamped;
    j["retry_rounds"] = p.rounds;
    j["alpha_row"] = options.alpha_row ? nlohmann::json(*options.alpha_row) : nlohmann::json(nullptr);
    j["alpha_long"] = options.alpha_long;
    j["alpha_short"] = options.alpha_short;
    j["grid"] = stuffing::grid_family_name(so.grid);
    j["scheme"] = scheme.name;
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& l : sizes.levels)
      levels.push_back({{"level", l.level}, {"triangles", l.triangles}, {"mean_longest_edge", l.mean_longest_edge}, {"mean_area", l.mean_area}});
    j["surface_levels"] = levels;
    j["surface_size_ratio"] = sizes.ratio();
    write_json_file(a.json, j.dump(2));
  }
  if (a.check_bounds) {
    // The measured angles against the proof's (1e-9° for the measurement's rounding).
    const double m[verifier::kColumns] = {q.dihedral_deg.min, q.dihedral_deg.max, q.plane_deg.min, q.plane_deg.max, q.exposed_plane_deg.min, q.exposed_plane_deg.max};
    std::string out;
    for (int c = 0; c < verifier::kColumns; ++c) {
      const auto& b = bounds[size_t(c)];
      const bool lower = c % 2 == 0;
      const bool ok = b.bounded && (lower ? m[c] >= b.bound - 1e-9 : m[c] <= b.bound + 1e-9);
      if (!a.quiet) std::printf("check-bounds: %s %.4f, proven %s %.4f (%s)%s\n", verifier::column_name(verifier::Column(c)), m[c], lower ? ">=" : "<=", b.bound,
                                b.case_id.c_str(), ok ? "" : "  LEAVES THE BOUND");
      if (!ok) out += std::string(out.empty() ? "" : ", ") + verifier::column_name(verifier::Column(c));
    }
    if (q.inverted_tetrahedra > 0 || q.faces_with_more_than_two_owners > 0 || !q.boundary_closed_manifold) out += std::string(out.empty() ? "" : ", ") + "invalid mesh";
    if (!out.empty()) {
      std::fprintf(stderr, "certimesh: quality check failed: the mesh leaves scheme %s's proven bounds at %s or is not valid (%s)\n", scheme.name.c_str(),
                   options.alpha_row ? ("row " + std::to_string(*options.alpha_row)).c_str() : "its custom alpha", out.c_str());
      ctx.exit_code = 1;
    }
  }
}

void run_stuff(const StuffArgs& a, Context& ctx) {
  auto options = api::stuffing_options(a);
  if (a.graded && a.check_bounds && a.extra_octants != "diagonal")
    throw InputError("--check-bounds: graded bounds are proven here for --extra-octants diagonal; see reports/table-3.2-graded.md for the others");
  if (a.graded && a.double_sided && a.check_bounds && options.alpha_row) stuffing::graded_double_sided_bounds(*options.alpha_row);  // InputError off rows 6-8
  // Before loading: building a surface's winding-number expansions uses the threads too.
  api::use_threads(a);
  CutFunctionPtr f;
  std::optional<LatticeConfig> cfg;
  if (!a.surface.empty() && !a.lattice_config.empty()) throw InputError("--surface cannot be combined with --image or --lattice-config");
  if (!a.lattice_config.empty()) {
    if (!a.image.empty()) throw InputError("--surface cannot be combined with --image or --lattice-config");
    // A lattice configuration (e.g. a proof witness): its values live on the lattice of
    // spacing H with origin 0, and its order goes first when warping.
    cfg = read_lattice_config(a.lattice_config);
    if (cfg->on_graded_surface() && !a.graded_surface)
      throw InputError(a.lattice_config + ": a configuration on the surface-graded grid (\"graded_surface\"): mesh it with --graded-surface");
    f = make_lattice_config_function(*cfg, options.spacing);
    options.order_first = cfg->order;
    options.origin = {0, 0, 0};
  } else {
    f = api::cut_function(a);
  }
  if (a.image.empty() && (a.iso || a.label || a.invert)) throw InputError("--iso, --label and --invert need --image FILE");
  if (a.graded_surface) return run_graded_surface(a, *f, options, cfg ? &*cfg : nullptr, ctx);
  if (!a.size_field.empty() || a.top_level != 4 || !a.scheme.empty() || a.grid_given || a.pinch_rounds_given)
    throw InputError("--size-field, --top-level, --scheme, --grid and --pinch-rounds need --graded-surface");
  if (a.improve && !a.lattice_config.empty()) throw InputError("--improve works on single-sided meshes of a shape, surface or image");
  // Fail on an unwritable output before the work, not after.
  for (const auto& out : a.outputs)
    if (!is_mesh_extension(mesh_extension(out))) throw InputError(out + ": unknown mesh extension (use .vtu .mesh .msh .node .ele .obj .stl .off)");
  const api::StuffRun run = api::run_stuff(*f, options, a);
  const auto& result = run.result;
  const auto& q = run.quality;
  const auto& st = result.stats;
  const auto& j = run.stats;
  options = run.options;
  const bool inside_bounds = run.within_bounds;
  if (refused_empty(result.mesh, *f, options.spacing, ctx)) return;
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
    std::printf("%s", run.improvement_line.c_str());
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
  c->add_option("--shape", args->shape, "Shape expression (default torus): " + shape_help());
  c->add_option("--surface", args->surface, "Mesh the inside of a triangle surface (.off .obj .stl .ply, or a tet mesh's boundary)");
  c->add_option("--cells-across", args->cells_across, "Spacing H = bounding-box diagonal / N (instead of --spacing)");
  c->add_option("--threads", args->threads, "Threads for cut-function evaluations (default: all cores; the mesh does not depend on it)");
  c->add_option("--image", args->image, "Mesh a 3-D image (.nrrd .nhdr .mha .mhd) with --iso V or --label L");
  c->add_option("--iso", args->iso, "Image iso-value: the domain is {I >= V} (trilinear interpolation)");
  c->add_option("--label", args->label, "Image label: the domain is the voxels of label L (surface halfway to the others)");
  c->add_flag("--invert", args->invert, "Image: mesh the complement ({I <= V}, or everything but label L)");
  c->add_option("--lattice-config", args->lattice_config, "Mesh a lattice configuration (JSON: points, cuts, order; with graded_surface, on the surface-graded grid: --graded-surface) instead of a shape");
  c->add_option("--spacing,-H", args->spacing, "Black-edge length H of the BCC grid (default 0.1)");
  c->add_option("--alpha-row", args->alpha_row, "Row 1-13 of Table 3.1, or certimesh's row 14 (row 7's setting at the α search's better α) (default 3)");
  c->add_option("--alpha-long", args->alpha_long, "Custom alpha for black (long) edges, in (0, 0.5]");
  c->add_option("--alpha-short", args->alpha_short, "Custom alpha for red (short) edges, in (0, 0.5]");
  c->add_flag("--ordered-warping", args->ordered_warping, "Ordered warping (§3.1.3)");
  c->add_option("--cut", args->cut, "Cut points: bisection or linear")->capture_default_str();
  c->add_option("--tolerance", args->tolerance, "Bisection tolerance as a fraction of H")->capture_default_str();
  c->add_option("--search", args->search, "Domain search: continuation or scan")->capture_default_str();
  c->add_option("--quadruple-zero", args->quadruple_zero, "discard, heuristic, keep or detect")->capture_default_str();
  c->add_option("--qz-bounds", args->qz_bounds, "Heuristic bounds for custom alpha: six numbers")->delimiter(',');
  c->add_flag("--double-sided", args->double_sided, "Mesh both sides of the isosurface within --box");
  c->add_flag("--graded", args->graded, "Graded interior (§3.5): fine tetrahedra at the surface, coarse inside");
  c->add_flag("--graded-surface", args->graded_surface,
              "Surface-graded (issue 17): the --grid graded by --size-field, warped by the scheme's local-size limit, cut tetrahedra by its stencils (default α: the scheme's \"alpha\", else row 9); exits 1 on anything outside the scheme");
  auto* grid = c->add_option("--grid", args->grid,
                             "Graded surface: the background grid, kuhn (Kuhn cubes, longest-edge bisection; its scheme is the best found) or red-green (BCC, "
                             "Molino et al.); with --lattice-config, the configuration's (must agree)")
                   ->capture_default_str();
  c->add_option("--size-field", args->size_field,
                "Graded surface: sizing h(x) (const:H, point:X,Y,Z:H0:G, plane:NX,NY,NZ,D:H0:G, shell:X,Y,Z,R:H0:G, or a FILE holding one); default: curvature");
  CLI::Option* top_level = c->add_option("--top-level", args->top_level, "Graded surface: the coarsest level N in 0..12 (black or cube edge 2^N H)")->capture_default_str();
  c->add_option("--scheme", args->scheme,
                "Graded surface: the scheme whose classes the grid must use (default: the committed surface-graded.json, the best scheme found, for kuhn; red-green-local-size-cut.json for red-green)");
  CLI::Option* pinch_rounds = c->add_option(
      "--pinch-rounds", args->pinch_rounds,
      "Graded surface: where the boundary pinches (non-manifold vertices), mesh again with the finest spacing halved around them, at most N times "
      "(0.." + std::to_string(stuffing::kMaxPinchRounds) + "; 0: off, the mesh written as it is); still pinched after N: exit 1")->capture_default_str();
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
  c->add_flag("--check-bounds", args->check_bounds, "Exit 1 if the mesh leaves the row's Table 3.2 bounds (--graded-surface: the scheme's, proven in the run) or is invalid");
  c->add_flag("-q,--quiet", args->quiet, "No table on stdout");
  c->add_flag("--improve", args->improve, "Improve the mesh (smoothing, flips) without leaving the row's proven bounds");
  c->add_option("--improve-goal", args->improve_goal, "Improvement goal (degrees): every dihedral angle in [goal, --improve-max]")->capture_default_str();
  c->add_option("--improve-max", args->improve_max, "Improvement goal for the largest dihedral angle (degrees; default 180 - (32/15) goal: 116 at goal 30)");
  c->add_option("--improve-seconds", args->improve_seconds, "Stop improving after the pass that exceeds this many seconds (0: no limit)")->capture_default_str();
  c->callback([args, top_level, grid, pinch_rounds, &ctx]() {
    args->top_level_given = top_level->count() > 0;
    args->pinch_rounds_given = pinch_rounds->count() > 0;
    args->grid_given = grid->count() > 0;
    run_stuff(*args, ctx);
  });
}

}  // namespace certimesh::app
