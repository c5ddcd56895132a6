#include "app/improve_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/errors.hpp"

namespace certimesh::app {

bool within_bounds(const MeshQuality& q, const stuffing::AngleBounds& b) {
  const auto in = [](double v, double lo, double hi) { return (std::isnan(lo) || v >= lo) && (std::isnan(hi) || v <= hi); };
  return in(q.dihedral_deg.min, b.min_dihedral, b.max_dihedral) && in(q.dihedral_deg.max, b.min_dihedral, b.max_dihedral) &&
         in(q.plane_deg.min, b.min_plane, b.max_plane) && in(q.plane_deg.max, b.min_plane, b.max_plane) &&
         (q.boundary_triangles == 0 || (in(q.exposed_plane_deg.min, b.min_exposed_plane, b.max_exposed_plane) &&
                                        in(q.exposed_plane_deg.max, b.min_exposed_plane, b.max_exposed_plane)));
}

namespace {

double boundary_max_abs_value(const TetMesh& m, const CutFunction& f) {
  std::vector<int32_t> verts;
  for (const auto& t : m.boundary) verts.insert(verts.end(), t.begin(), t.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  double worst = 0;
  for (int32_t v : verts) worst = std::max(worst, std::fabs(f.value(m.vertices[size_t(v)])));
  return worst;
}

}  // namespace

ImproveRun run_improvement(const TetMesh& mesh, const MeshQuality& before, const CutFunction* f, double tolerance,
                           const stuffing::AngleBounds& limits, const ImproveArgs& a, int threads) {
  if (!(a.goal > 0 && a.goal < 90)) throw InputError("--improve-goal must be between 0 and 90 degrees");
  if (a.seconds < 0 || !std::isfinite(a.seconds)) throw InputError("--improve-seconds must be a non-negative number");
  if (!std::isnan(a.max) && !(a.max > 90 && a.max < 180)) throw InputError("--improve-max must be between 90 and 180 degrees");
  improve::ImproveOptions o;
  o.goal_deg = a.goal;
  if (!std::isnan(a.max)) o.bias = (180 - a.max) / a.goal;
  o.max_seconds = a.seconds;
  o.threads = threads;
  o.limits = limits;
  o.surface = f;
  o.projection_tolerance = tolerance;
  o.progress = isatty(STDERR_FILENO) != 0;
  auto r = improve::improve_mesh(mesh, o);
  ImproveRun out;
  if (f) {
    out.boundary_max_abs_f_before = boundary_max_abs_value(mesh, *f);
    out.boundary_max_abs_f_after = boundary_max_abs_value(r.mesh, *f);
  }
  out.mesh = std::move(r.mesh);
  out.stats = std::move(r.stats);
  out.before = before;
  out.after = measure_quality(out.mesh);
  return out;
}

namespace {

nlohmann::json angles(const MeshQuality& q) {
  const nlohmann::json j = quality_to_json(q);
  return {{"tetrahedra", j["tetrahedra"]}, {"dihedral_deg", j["dihedral_deg"]}, {"plane_deg", j["plane_deg"]},
          {"exposed_plane_deg", j["exposed_plane_deg"]}, {"volume", j["volume"]},
          {"dihedral_histogram_2deg", j["dihedral_histogram_2deg"]}};
}

}  // namespace

nlohmann::json improvement_json(const ImproveRun& r, const ImproveArgs& a) {
  improve::ImproveOptions o;
  o.goal_deg = a.goal;
  if (!std::isnan(a.max)) o.bias = (180 - a.max) / a.goal;
  nlohmann::json j = improve::improvement_to_json(r.stats, o);
  j["goal_max_deg"] = 180 - o.bias * a.goal;
  j["before"]["mesh"] = angles(r.before);
  j["after"]["mesh"] = angles(r.after);
  j["max_seconds"] = a.seconds;
  if (!std::isnan(r.boundary_max_abs_f_before))
    j["boundary_max_abs_cut_value"] = {{"before", r.boundary_max_abs_f_before}, {"after", r.boundary_max_abs_f_after}};
  return j;
}

std::string improvement_line(const ImproveRun& r) {
  int64_t ops = 0;
  for (size_t k = 1; k < r.stats.operations.size(); ++k) ops += r.stats.operations[k];
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "improvement: %d passes, %lld vertex moves, %lld topological operations, %.2f s (%s); dihedral %.4f..%.4f -> %.4f..%.4f deg\n",
                r.stats.passes, (long long)r.stats.operations[0], (long long)ops, r.stats.seconds, r.stats.stopped.c_str(),
                r.before.dihedral_deg.min, r.before.dihedral_deg.max, r.after.dihedral_deg.min, r.after.dihedral_deg.max);
  return buf;
}

}  // namespace certimesh::app
