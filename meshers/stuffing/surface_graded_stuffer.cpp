#include "meshers/stuffing/surface_graded_stuffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <set>

#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/surface_graded_edges.hpp"

namespace certimesh::stuffing {
namespace {

bcc::EdgeColor colour(const Vec3i& d) {
  const int64_t x = std::abs(d.x), y = std::abs(d.y), z = std::abs(d.z);
  return x == y && y == z ? bcc::EdgeColor::Red : bcc::EdgeColor::Black;
}

}  // namespace

cases::WholeClass star_class(const SurfaceGradedGrid& g, const RedGreenEdges& edges, int32_t t) {
  cases::WholeClass w;
  const auto& T = g.tets[size_t(t)];
  for (int k = 0; k < 4; ++k) {
    const int64_t v = T[size_t(k)];
    w.v[size_t(k)] = edges.coords(v);
    for (int n = 0; n < edges.degree(v); ++n) {
      const int64_t u = edges.neighbor_at(v, n);
      if (std::find(T.begin(), T.end(), int32_t(u)) != T.end()) continue;
      cases::Warp wp;
      wp.D = edges.coords(u) - edges.coords(v);
      wp.color = colour(wp.D);
      const int q = local_size_quarters(wp.D.x * wp.D.x + wp.D.y * wp.D.y + wp.D.z * wp.D.z, edges.shortest2(v));
      const int d = std::gcd(q, 4);
      wp.scale_num = q / d;
      wp.scale_den = 4 / d;
      w.warps[size_t(k)].push_back(wp);
    }
  }
  return w;
}

std::string refusal(const SurfaceGradedParts& p, const std::string& scheme_name) {
  std::string line;
  if (!p.cut_tets.empty()) {
    std::string classes;
    for (const auto& [tag, n] : p.cut_by_class) classes += (classes.empty() ? "" : ", ") + tag + " (" + std::to_string(n) + ")";
    line = std::to_string(p.cut_tets.size()) + " cut background tetrahedra of classes without stencils in the mesher (scheme " + scheme_name + "): " + classes;
  }
  if (!p.uncovered_tets.empty())
    line += (line.empty() ? "" : "; ") + std::to_string(p.uncovered_tets.size()) + " warped uncut tetrahedra outside the scheme's case model (first: grid tetrahedron " +
            std::to_string(p.uncovered_tets[0]) + ")";
  return line.empty() ? line : "surface-graded stuffing: " + line + "; no mesh written";
}

SurfaceGradedParts stuff_surface_graded_parts(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme) {
  validate(o.stuffing);
  if (o.stuffing.ordered_warping) throw InputError("--graded-surface warps unordered (§3.1.3); --ordered-warping is not supported with it");
  if (o.stuffing.double_sided || o.stuffing.box) throw InputError("--graded-surface meshes one side: --double-sided and --box are not supported with it");
  SurfaceGradedParts r;
  SurfaceGradedGridOptions& go = r.grid_options;
  go.spacing = o.stuffing.spacing;
  go.origin = o.stuffing.origin;
  go.top_level = o.top_level;
  // The domain's bounds with a margin of one finest cell: every cut lies in the grid.
  const Box3 b = f.bounds();
  const double m = o.stuffing.spacing;
  go.lo = {b.lo.x - m, b.lo.y - m, b.lo.z - m};
  go.hi = {b.hi.x + m, b.hi.y + m, b.hi.z + m};
  const SchemeShapes shapes(scheme);
  r.grid = red_green_grid(h, go, shapes);
  const SurfaceGradedGrid& g = r.grid;
  const RedGreenEdges edges(g.vertices, g.tets, go.origin, go.spacing);
  const size_t N = size_t(edges.size());

  // Step 1: f at every vertex (the grid covers the domain's bounds; no continuation).
  Evaluator eval(f);
  const bool signs_only = o.stuffing.cut != CutMethod::Linear;
  PointState s;
  s.value.resize(N);
  s.digit.resize(N);
  for (size_t i = 0; i < N; ++i) {
    const Vec3d w = edges.world(int64_t(i));
    s.value[i] = signs_only ? Evaluator::checked_sign(f, w) : eval(w);
    s.digit[i] = digit_of(s.value[i]);
  }
  eval.add_count(signs_only ? int64_t(N) : 0);
  s.edge_cut.assign(size_t(edges.edge_count()), -1);
  s.warped_to.assign(N, -1);
  // Step 2: cut points, by the one implementation.
  compute_cut_points(s, edges, eval, o.stuffing.cut == CutMethod::Linear, o.stuffing.bisection_tolerance);
  r.cut_points = int64_t(s.cuts.size());

  // Step 3: warping under the local-size limit.
  const WarpingRule rule = warping_rule(o.stuffing);
  r.warped_along.assign(N, -1);
  r.warp_quarters.assign(N, 0);
  for (size_t i = 0; i < N; ++i) {
    if (s.digit[i] == 1) continue;
    double best = WarpingRule::kNone;
    int32_t best_cut = -1, best_to = -1;
    int8_t best_q = 0;
    const Vec3i& p = edges.coords(int64_t(i));
    for (int k = 0; k < edges.degree(int64_t(i)); ++k) {
      const int64_t j = edges.neighbor_at(int64_t(i), k);
      if (!s.has_cut(int64_t(i), j)) continue;
      bool owner = false;
      const int64_t e = edges.edge_at(int64_t(i), k, &owner);
      const CutPoint& c = s.cuts[size_t(s.edge_cut[size_t(e)])];
      const double t = owner ? c.t : 1 - c.t;
      const Vec3i d = edges.coords(j) - p;
      const int q = local_size_quarters(d.x * d.x + d.y * d.y + d.z * d.z, edges.shortest2(int64_t(i)));
      if (!rule.violates_quarters(t, colour(d), bcc::parity(p) == 1, q)) continue;
      const double dist = t * edges.length_at(int64_t(i), k);
      if (rule.replaces(dist, best)) {
        best = dist;
        best_cut = s.edge_cut[size_t(e)];
        best_to = int32_t(j);
        best_q = int8_t(q);
      }
    }
    if (best_cut < 0) continue;
    s.warped_to[i] = best_cut;
    s.digit[i] = 1;
    r.warped_along[i] = best_to;
    r.warp_quarters[i] = best_q;
    ++r.warped;
  }
  r.digit = s.digit;
  r.position.resize(N);
  for (size_t i = 0; i < N; ++i) r.position[i] = s.warped_to[i] >= 0 ? s.cuts[size_t(s.warped_to[i])].pos : edges.world(int64_t(i));
  r.evaluations = eval.count();

  // Output: uncut tetrahedra with a + vertex whole; cut ones refused (no stencils).
  std::set<std::vector<int64_t>> model;
  for (const auto& w : scheme.whole) model.insert(cases::whole_class_key(w));
  std::vector<int32_t> out_id(N, -1);
  for (size_t t = 0; t < g.tets.size(); ++t) {
    bool pos = false, neg = false;
    for (int32_t v : g.tets[t]) {
      pos |= r.digit[size_t(v)] == 2;
      neg |= r.digit[size_t(v)] == 0;
    }
    if (!pos) continue;
    if (neg) {
      r.cut_tets.push_back(int32_t(t));
      ++r.cut_by_class[shapes.tag(g.shape[t])];
      continue;
    }
    std::array<int32_t, 4> ids;
    for (int k = 0; k < 4; ++k) {
      int32_t& id = out_id[size_t(g.tets[t][size_t(k)])];
      if (id < 0) {
        id = int32_t(r.uncut.vertices.size());
        r.uncut.vertices.push_back(r.position[size_t(g.tets[t][size_t(k)])]);
      }
      ids[size_t(k)] = id;
    }
    r.uncut.tets.push_back(ids);
    r.uncut_tets.push_back(int32_t(t));
    bool warped = false;
    for (int32_t v : g.tets[t]) warped |= r.warped_along[size_t(v)] >= 0;
    if (warped && !model.count(cases::whole_class_key(star_class(g, edges, int32_t(t))))) r.uncovered_tets.push_back(int32_t(t));
  }
  // Its boundary: the faces of one output tetrahedron (counter-clockwise from outside).
  std::map<std::array<int32_t, 3>, std::pair<int, std::array<int32_t, 3>>> faces;
  for (const auto& T : r.uncut.tets)
    for (const auto& fv : kTetFaces) {
      const std::array<int32_t, 3> tri{T[size_t(fv[0])], T[size_t(fv[1])], T[size_t(fv[2])]};
      std::array<int32_t, 3> key = tri;
      std::sort(key.begin(), key.end());
      auto& e = faces[key];
      ++e.first;
      e.second = tri;
    }
  for (const auto& [key, e] : faces)
    if (e.first == 1) r.uncut.boundary.push_back(e.second);
  return r;
}

TetMesh stuff_surface_graded(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme) {
  SurfaceGradedParts p = stuff_surface_graded_parts(f, h, o, scheme);
  const std::string line = refusal(p, scheme.name);
  if (!line.empty()) throw UnstenciledCut(line);
  return std::move(p.uncut);
}

}  // namespace certimesh::stuffing
