// certimesh improve: mesh improvement (meshers/improve/) of a mesh read from a file, with
// the domain that keeps its boundary vertices on the zero-surface.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/improve_run.hpp"
#include "geometry/errors.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/domains/image_domain.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/io/histogram_svg.hpp"
#include "meshers/io/mesh_io.hpp"

namespace certimesh::app {
namespace {

struct Args {
  std::string file;
  std::string shape, surface, image;  // the domain
  std::optional<double> iso;
  std::optional<int64_t> label;
  bool invert = false;
  bool fixed_boundary = false;
  int alpha_row = 0;
  bool graded = false;
  ImproveArgs improve;
  double spacing = std::nan("");
  double tolerance = 1e-12;
  int threads = 0;
  std::vector<std::string> outputs;
  std::string json, histogram, histogram_before;
  bool check_bounds = false;
  bool quiet = false;
};

CutFunctionPtr domain(const Args& a) {
  const int given = !a.shape.empty() + !a.surface.empty() + !a.image.empty();
  if (given > 1) throw InputError("give one domain: --shape, --surface or --image");
  if (a.image.empty() && (a.iso || a.label || a.invert)) throw InputError("--iso, --label and --invert need --image FILE");
  if (given == 0) {
    if (!a.fixed_boundary) throw InputError("improve needs the domain (--shape, --surface or --image) to keep the boundary on its surface, or --fixed-boundary");
    return nullptr;
  }
  if (a.fixed_boundary) throw InputError("--fixed-boundary and a domain exclude each other");
  if (!a.shape.empty()) return make_shape(a.shape);
  if (!a.surface.empty()) return load_triangle_surface(a.surface);
  return make_image_cut_function(a.image, a.iso, a.label, a.invert);
}

// The mean boundary edge length: the H the tolerance is relative to when --spacing is not given.
double mean_boundary_edge(const TetMesh& m) {
  double sum = 0;
  int64_t n = 0;
  for (const auto& t : m.boundary)
    for (int k = 0; k < 3; ++k) {
      const Vec3d d = m.vertices[size_t(t[size_t(k)])] - m.vertices[size_t(t[size_t((k + 1) % 3)])];
      sum += std::sqrt(dot(d, d));
      ++n;
    }
  return n ? sum / double(n) : 1.0;
}

void run(const Args& a, Context& ctx) {
  for (const auto& out : a.outputs)
    if (!is_mesh_extension(mesh_extension(out))) throw InputError(out + ": unknown mesh extension (use .vtu .mesh .msh .node .ele .obj .stl .off)");
  if (a.threads < 0) throw InputError("--threads must be at least 1");
  if (a.graded && !a.alpha_row) throw InputError("--graded needs --alpha-row N (the graded bounds of that row)");
  if (!std::isnan(a.spacing) && !(a.spacing > 0)) throw InputError("--spacing must be positive");
  if (!(a.tolerance > 0)) throw InputError("--tolerance must be positive");
  const int threads = a.threads > 0 ? a.threads : hardware_threads();
  set_evaluation_threads(threads);
  const CutFunctionPtr f = domain(a);
  const TetMesh mesh = read_mesh(a.file);
  if (mesh.tets.empty()) throw InputError(a.file + ": no tetrahedra to improve");
  const MeshQuality before = measure_quality(mesh);
  std::optional<stuffing::AngleBounds> bounds;
  if (a.alpha_row) bounds = a.graded ? stuffing::graded_guaranteed_bounds(a.alpha_row) : stuffing::published_bounds(a.alpha_row);
  const double h = std::isnan(a.spacing) ? mean_boundary_edge(mesh) : a.spacing;
  const ImproveRun r = run_improvement(mesh, before, f.get(), a.tolerance * h, bounds ? *bounds : improve::kNoBounds, a.improve, threads);
  const MeshQuality& q = r.after;

  nlohmann::json j = quality_to_json(q);
  j["file"] = a.file;
  j["shape"] = f ? f->describe() : "fixed boundary";
  j["improvement"] = improvement_json(r, a.improve);
  const bool topology_kept = q.boundary_closed_manifold == before.boundary_closed_manifold &&
                             q.boundary_euler_characteristic == before.boundary_euler_characteristic;
  bool inside = true;
  if (bounds) {
    inside = within_bounds(q, *bounds);
    j["alpha_row"] = a.alpha_row;
    j["bounds_within"] = inside;
  }
  j["boundary_topology_kept"] = topology_kept;
  for (const auto& out : a.outputs) write_mesh(r.mesh, out);
  if (!a.histogram.empty()) write_dihedral_histogram_svg(q, a.histogram, a.file + ", improved");
  if (!a.histogram_before.empty()) write_dihedral_histogram_svg(before, a.histogram_before, a.file);
  if (!a.json.empty()) write_json_file(a.json, j.dump(2));
  if (!a.quiet && a.json != "-") {
    std::printf("%s: improved\n%s", a.file.c_str(), quality_table(q).c_str());
    std::printf("%s", improvement_line(r).c_str());
  }
  if (a.check_bounds && (!inside || !topology_kept || q.inverted_tetrahedra > 0 || q.faces_with_more_than_two_owners > 0)) {
    std::fprintf(stderr, "certimesh: quality check failed: the improved mesh leaves the row's bounds, changed its boundary topology or is not valid\n");
    ctx.exit_code = 1;
  }
}

}  // namespace

void add_improve_command(CLI::App& app, Context& ctx) {
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("improve", "Improve a mesh's dihedral angles (smoothing, flips) without leaving its proven bounds");
  c->add_option("mesh", a->file, "Mesh file (.vtu .mesh .msh .node/.ele)")->required();
  c->add_option("--shape", a->shape, "Domain: a shape expression (" + shape_help() + ")");
  c->add_option("--surface", a->surface, "Domain: the inside of a triangle surface (.off .obj .stl .ply)");
  c->add_option("--image", a->image, "Domain: a 3-D image (.nrrd .nhdr .mha .mhd) with --iso V or --label L");
  c->add_option("--iso", a->iso, "Image iso-value: the domain is {I >= V}");
  c->add_option("--label", a->label, "Image label: the domain is the voxels of label L");
  c->add_flag("--invert", a->invert, "Image: the complement");
  c->add_flag("--fixed-boundary", a->fixed_boundary, "No domain: boundary vertices do not move");
  c->add_option("--alpha-row", a->alpha_row, "The mesh was stuffed with row N of Table 3.1: keep its Table 3.2 bounds");
  c->add_flag("--graded", a->graded, "With --alpha-row: the graded mesher's proven bounds");
  c->add_option("--goal", a->improve.goal, "Goal (degrees): every dihedral angle in [goal, max]")->capture_default_str();
  c->add_option("--max", a->improve.max, "Goal for the largest dihedral angle (degrees; default 180 - (32/15) goal: 116 at goal 30)");
  c->add_option("--seconds", a->improve.seconds, "Stop after the pass that exceeds this many seconds (0: no limit)")->capture_default_str();
  c->add_option("--spacing,-H", a->spacing, "Length the projection tolerance is relative to (default: the mean boundary edge)");
  c->add_option("--tolerance", a->tolerance, "Projection bisection tolerance as a fraction of the spacing")->capture_default_str();
  c->add_option("--threads", a->threads, "Threads (default: all cores; the mesh does not depend on it)");
  c->add_option("-o,--output", a->outputs, "Mesh file(s): .vtu .mesh .msh .node .ele, surface .obj .stl .off");
  c->add_option("--json", a->json, "Write statistics as JSON ('-' for stdout)");
  c->add_option("--histogram", a->histogram, "Write the improved mesh's 2-degree dihedral histogram SVG");
  c->add_option("--histogram-before", a->histogram_before, "Write the input mesh's histogram SVG");
  c->add_flag("--check-bounds", a->check_bounds, "Exit 1 if the result leaves the row's bounds, changed its boundary topology or is invalid");
  c->add_flag("-q,--quiet", a->quiet, "No table on stdout");
  c->callback([a, &ctx]() { run(*a, ctx); });
}

}  // namespace certimesh::app
