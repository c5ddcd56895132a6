#include "meshers/stuffing/surface_graded_stuffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <tuple>

#include "cases/class_stencils.hpp"
#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_point_index.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/stencil_table.hpp"
#include "meshers/stuffing/surface_graded_classes.hpp"
#include "meshers/stuffing/surface_graded_edges.hpp"
#include "meshers/stuffing/surface_graded_pinches.hpp"
#include "meshers/stuffing/warping_order.hpp"

namespace certimesh::stuffing {
namespace {

// Why a cut background tetrahedron is refused; the text keys refused_by_reason.
enum class Refusal { Unmatched, NoStencils, EdgesDiffer, NoPatternStencil, NoTriangulation };

const char* refusal_text(Refusal why) {
  switch (why) {
    case Refusal::Unmatched: return "class with stars not in the scheme";
    case Refusal::NoStencils: return "class without stencils";
    case Refusal::EdgesDiffer: return "class edges' α or clamp differ from the mesher's";
    case Refusal::NoPatternStencil: return "sign pattern without a stencil";
    case Refusal::NoTriangulation: return "no proven triangulation with the neighbours' diagonals";
  }
  return "";
}

bcc::EdgeColor colour(const Vec3i& d) {
  const int64_t x = std::abs(d.x), y = std::abs(d.y), z = std::abs(d.z);
  return x == y && y == z ? bcc::EdgeColor::Red : bcc::EdgeColor::Black;
}

}  // namespace

cases::WholeClass star_class(const SurfaceGradedGrid& g, const SurfaceGradedEdges& edges, int32_t t) {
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
  if (!p.refused_tets.empty()) {
    std::string why;
    for (const auto& [reason, n] : p.refused_by_reason) why += (why.empty() ? "" : ", ") + reason + ": " + std::to_string(n);
    line = std::to_string(p.refused_tets.size()) + " cut background tetrahedra outside the scheme " + scheme_name + " (" + why + ")";
  }
  if (!p.uncovered_tets.empty())
    line += (line.empty() ? "" : "; ") + std::to_string(p.uncovered_tets.size()) + " warped uncut tetrahedra outside the scheme's case model (first: grid tetrahedron " +
            std::to_string(p.uncovered_tets[0]) + ")";
  if (line.empty() && p.open_faces > 0) line = std::to_string(p.open_faces) + " boundary faces off the cut surface (stencils that do not conform)";
  return line.empty() ? line : "surface-graded stuffing: " + line + "; no mesh written";
}

int mesher_triangulation(const cases::ClassStencil& st, const std::array<Vec3i, 4>& P) {
  // The diagonal on each (+, +, −) face, decided by the face alone so the tetrahedron
  // across it decides alike: the one adjoining the cut point of the longer cut edge
  // (the scheme's longer-cut-edge rule), on equal lengths the one leaving the + vertex
  // with the lexicographically smaller lattice point.
  std::vector<uint8_t> want;
  for (const auto& [a, b, c] : cases::quadrilateral_faces(st.pattern)) {
    const Vec3i pa = P[size_t(a)], pb = P[size_t(b)], pc = P[size_t(c)];
    const Vec3i da = pc - pa, db = pc - pb;
    const int64_t la = da.x * da.x + da.y * da.y + da.z * da.z, lb = db.x * db.x + db.y * db.y + db.z * db.z;
    const bool from_a = lb != la ? lb > la : std::tie(pa.x, pa.y, pa.z) < std::tie(pb.x, pb.y, pb.z);
    want.push_back(uint8_t(from_a ? a : b));
  }
  for (size_t k = 0; k < st.triangulations.size(); ++k)
    if (cases::face_diagonals(st.pattern, st.triangulations[k]) == want) return int(k);
  return -1;
}

namespace {

// The scheme as the rounds look it up: its shapes and classes, built once for every round
// (their memos of what the grid asked carry over).
struct SchemeLookup {
  explicit SchemeLookup(const cases::Scheme& s) : scheme(s), shapes(s), classes(s) {}
  const cases::Scheme& scheme;
  const SchemeShapes shapes;
  const SchemeClassMap classes;
};

// One round: the grid (refined at fine_at too, to fine_level), warping, the output and what
// was refused. The grid covers the domain's bounds grown by `margin` (world).
SurfaceGradedParts stuff_round(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const SchemeLookup& lookup,
                               const std::vector<Vec3i>& fine_at, const std::vector<int8_t>& fine_level, double margin) {
  if (o.stuffing.ordered_warping) throw InputError("--graded-surface warps unordered (§3.1.3); --ordered-warping is not supported with it");
  if (o.stuffing.double_sided || o.stuffing.box) throw InputError("--graded-surface meshes one side: --double-sided and --box are not supported with it");
  SurfaceGradedParts r;
  SurfaceGradedGridOptions& go = r.grid_options;
  go.family = o.grid;
  go.spacing = o.stuffing.spacing;
  go.origin = o.stuffing.origin;
  go.top_level = o.top_level;
  go.fine_at = fine_at;
  go.fine_at_level = fine_level;
  // The domain's bounds with a margin (one finest cell of the first round): every cut lies in the grid.
  const Box3 b = f.bounds();
  const double m = margin;
  go.lo = {b.lo.x - m, b.lo.y - m, b.lo.z - m};
  go.hi = {b.hi.x + m, b.hi.y + m, b.hi.z + m};
  const cases::Scheme& scheme = lookup.scheme;
  const SchemeShapes& shapes = lookup.shapes;
  r.grid = surface_graded_grid(h, go, shapes);
  const SurfaceGradedGrid& g = r.grid;
  const SurfaceGradedEdges edges(g.vertices, g.tets, go.origin, go.spacing);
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
  // warping_order lists each vertex once and none on the surface; only the vertex visited
  // warps, so a listed vertex is still off the surface when its turn comes.
  for (const int64_t listed : warping_order(s, edges, o.stuffing.order_first)) {
    const size_t i = size_t(listed);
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

  // Output. Every output tetrahedron comes from a class of the scheme matched with its
  // stars (SchemeClassMap): uncut ones with a + vertex whole, cut ones by their class's
  // stencil for their labels, through the class's vertex correspondence.
  const SchemeClassMap& classes = lookup.classes;
  std::vector<int32_t> out_id(N, -1);
  std::vector<int32_t> cut_id(s.cuts.size(), -1);
  std::vector<int8_t> cut_clamp(s.cuts.size(), -1);  // per cut point: the clamp flag of its classes
  std::vector<uint8_t> on_surface;                   // per output vertex: a cut point or 0 vertex
  TetMesh& mesh = r.mesh;
  const auto vertex_id = [&](int32_t v) {
    int32_t& id = out_id[size_t(v)];
    if (id < 0) {
      id = int32_t(mesh.vertices.size());
      mesh.vertices.push_back(r.position[size_t(v)]);
      on_surface.push_back(r.digit[size_t(v)] == 1);
    }
    return id;
  };
  const auto refuse = [&](int32_t t, Refusal why) {
    r.refused_tets.push_back(t);
    if (why == Refusal::Unmatched) r.unmatched_tets.push_back(t);  // the retries refine these away
    ++r.refused_by_reason[std::string(refusal_text(why)) + " (" + shapes.tag(g.shape[size_t(t)]) + ")"];
  };
  for (size_t t = 0; t < g.tets.size(); ++t) {
    const auto& T = g.tets[t];
    bool pos = false, neg = false, warped = false;
    for (int32_t v : T) {
      pos |= r.digit[size_t(v)] == 2;
      neg |= r.digit[size_t(v)] == 0;
      warped |= r.warped_along[size_t(v)] >= 0;
    }
    if (!pos) continue;
    if (!neg) {
      std::array<int32_t, 4> ids;
      for (int k = 0; k < 4; ++k) ids[size_t(k)] = vertex_id(T[size_t(k)]);
      mesh.tets.push_back(ids);
      r.source.push_back(int32_t(t));
      r.uncut_tets.push_back(int32_t(t));
      const int cls = warped ? classes.match(star_class(g, edges, int32_t(t))).cls : -1;
      r.source_class.push_back(cls);
      if (warped && cls < 0) r.uncovered_tets.push_back(int32_t(t));
      continue;
    }
    r.cut_tets.push_back(int32_t(t));
    ++r.cut_by_class[shapes.tag(g.shape[t])];
    const SchemeClassMap::Match m = classes.match(star_class(g, edges, int32_t(t)));
    if (m.cls < 0) {
      refuse(int32_t(t), Refusal::Unmatched);
      continue;
    }
    const cases::WholeClass& wc = scheme.whole[size_t(m.cls)];
    if (!wc.cut) {
      refuse(int32_t(t), Refusal::NoStencils);
      continue;
    }
    std::array<int32_t, 4> G;  // class vertex k → grid vertex
    for (int k = 0; k < 4; ++k) G[size_t(k)] = T[size_t(m.vertex[size_t(k)])];
    // The class's own edges: the same α class and end thresholds the mesher warped with
    // (one local-size rule), and each cut point moved by the class's clamp (one rule with
    // the prover's cut range, cases::clamp_cut).
    bool edges_agree = true;
    std::array<int32_t, 6> cut_ref{};
    cut_ref.fill(-1);
    for (int e = 0; e < 6; ++e) {
      const auto [i, j] = bcc::kTetEdgeVertices[size_t(e)];
      const int32_t a = G[size_t(i)], b = G[size_t(j)];
      const cases::CutEdge& ce = wc.edges[size_t(e)];
      const Vec3i d = edges.coords(b) - edges.coords(a);
      const int64_t len2 = d.x * d.x + d.y * d.y + d.z * d.z;
      const int qa = local_size_quarters(len2, edges.shortest2(a)), qb = local_size_quarters(len2, edges.shortest2(b));
      if (colour(d) != ce.color || qa * ce.den[0] != 4 * ce.num[0] || qb * ce.den[1] != 4 * ce.num[1]) edges_agree = false;
      if (!s.has_cut(a, b)) continue;
      const int32_t c = s.edge_cut[size_t(edges.edge_id(a, b))];
      if (cut_clamp[size_t(c)] >= 0 && cut_clamp[size_t(c)] != int8_t(ce.clamp)) edges_agree = false;
      if (cut_id[size_t(c)] < 0) {
        const CutPoint& cp = s.cuts[size_t(c)];
        const double ta = a < b ? cp.t : 1 - cp.t;
        const double tc = cases::clamp_cut(ce, ta, rule.alpha(ce.color));
        if (!ce.clamp && tc != ta) edges_agree = false;  // an unclamped cut outside its proven range
        const Vec3d pa = edges.world(a), pb = edges.world(b);
        cut_id[size_t(c)] = int32_t(mesh.vertices.size());
        cut_clamp[size_t(c)] = int8_t(ce.clamp);
        mesh.vertices.push_back(tc == ta ? cp.pos : pa + tc * (pb - pa));
        on_surface.push_back(1);
        if (tc != ta) ++r.clamped;
      }
      cut_ref[size_t(e)] = cut_id[size_t(c)];
    }
    if (!edges_agree) {
      refuse(int32_t(t), Refusal::EdgesDiffer);
      continue;
    }
    int pattern = 0;
    for (int k = 3; k >= 0; --k) pattern = 3 * pattern + r.digit[size_t(G[size_t(k)])];
    const cases::ClassStencil* st = nullptr;
    for (const auto& c : wc.stencils)
      if (c.pattern == pattern) st = &c;
    if (!st) {
      refuse(int32_t(t), Refusal::NoPatternStencil);
      continue;
    }
    std::array<Vec3i, 4> P;
    for (int k = 0; k < 4; ++k) P[size_t(k)] = edges.coords(G[size_t(k)]);
    const int alt = mesher_triangulation(*st, P);
    const cases::StencilTets* chosen = alt < 0 ? nullptr : &st->triangulations[size_t(alt)];
    if (!chosen) {
      refuse(int32_t(t), Refusal::NoTriangulation);
      continue;
    }
    // A reflection maps the class's positively oriented tetrahedra to negative ones.
    const bool reflected = orient6(edges.coords(G[0]), edges.coords(G[1]), edges.coords(G[2]), edges.coords(G[3])) < 0;
    for (const auto& refs : *chosen) {
      std::array<int32_t, 4> ids;
      for (int k = 0; k < 4; ++k) {
        const uint8_t ref = refs[size_t(k)];
        ids[size_t(k)] = is_cut_ref(ref) ? cut_ref[size_t(ref - kCutRef0)] : vertex_id(G[ref]);
      }
      if (reflected) std::swap(ids[2], ids[3]);
      mesh.tets.push_back(ids);
      r.source.push_back(int32_t(t));
      r.source_class.push_back(m.cls);
      ++r.stencil_tets;
    }
  }
  // Its boundary: the faces of one output tetrahedron (counter-clockwise from outside); a
  // face of one owner with a vertex off the cut surface would be a crack between stencils.
  struct FaceUse {
    int count = 0;
    std::array<int32_t, 3> tri{};
    int32_t tet = -1;
  };
  std::map<std::array<int32_t, 3>, FaceUse> faces;
  for (size_t k = 0; k < mesh.tets.size(); ++k) {
    const auto& T = mesh.tets[k];
    for (const auto& fv : kTetFaces) {
      const std::array<int32_t, 3> tri{T[size_t(fv[0])], T[size_t(fv[1])], T[size_t(fv[2])]};
      std::array<int32_t, 3> key = tri;
      std::sort(key.begin(), key.end());
      FaceUse& e = faces[key];
      ++e.count;
      e.tri = tri;
      e.tet = int32_t(k);
    }
  }
  for (const auto& [key, e] : faces)
    if (e.count == 1) {
      mesh.boundary.push_back(e.tri);
      r.boundary_tet.push_back(e.tet);
      if (!on_surface[size_t(key[0])] || !on_surface[size_t(key[1])] || !on_surface[size_t(key[2])]) ++r.open_faces;
    }
  return r;
}

// Rounds at one spacing while the scheme lacks stars (SurfaceGradedOptions::refine_rounds),
// from the fine_at points (with their levels) an earlier spacing left.
//
// Terminates: a round runs again only with fine_at strictly grown (a subset of the finite
// grid vertices of the box at the finest level), and stops with its refusal when its grid
// is the previous round's (it refined nothing: the next would repeat it) or at
// refine_rounds.
SurfaceGradedParts with_retries(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const SchemeLookup& lookup,
                                std::vector<Vec3i> fine_at, std::vector<int8_t> fine_level, double margin) {
  SurfaceGradedGrid previous;
  for (int round = 0;; ++round) {
    SurfaceGradedParts p = stuff_round(f, h, o, lookup, fine_at, fine_level, margin);
    p.rounds = round;
    if (round == o.refine_rounds) return p;
    if (round > 0 && p.grid.tets == previous.tets && p.grid.vertices == previous.vertices) return p;
    // The vertices of what the scheme lacks the stars of; a round that adds none changes nothing.
    std::vector<int32_t> lacking = p.unmatched_tets;
    lacking.insert(lacking.end(), p.uncovered_tets.begin(), p.uncovered_tets.end());
    const size_t before = fine_at.size();
    PointIndex seen(fine_at.begin(), fine_at.end());
    for (int32_t t : lacking)
      for (int32_t v : p.grid.tets[size_t(t)]) {
        const Vec3i& x = p.grid.vertices[size_t(v)];
        if (seen.insert(x).second) fine_at.push_back(x), fine_level.push_back(0);
      }
    if (fine_at.size() == before) return p;
    previous = std::move(p.grid);  // only compared with the next round's: moved, not copied
  }
}

}  // namespace

// Pinch repair. Why the proven bounds hold at H/2^k: the scheme's classes are matched up to
// translation, the 48 symmetries, vertex order and scaling by powers of two
// (cases::whole_class_key: differences divided by their largest common power of two), and
// the warps' local-size limits and the clamp are ratios of lengths — nothing the proof
// covers depends on H. The grid at H/2 with top level K + 1 has the same coarsest cubes
// (2^K·H) and every level-k class of the H grid as its level k + 1; the scheme names no
// level, so its classes cover the new finest level as they cover every other, and each
// round's output is matched and checked whole by the same code as the first round's.
//
// Why the mesh away from the pinches is the first round's: the lattices nest (doubled
// coordinates 2p at H/2 are p at H, world = origin + (H/4)·2p, the same doubles), the cover
// is the same cubes (the same box: margin of the first H), the size rule sees
// h' = max(h, H) there, so it refines level k + 1 exactly where it refined level k at H
// and never to the new level 0, and the cut points' tolerance is scaled by 2^k so it is
// the same length. Only the balls and the closure's transition band around them differ
// (the grid vertex order, hence the unordered warping's order, may shift locally).
// The retries' fine_at points carry over at the level they had (2p, level + 1: the old H),
// not forced to the new finest level, which would refine more than the scheme asked for.
SurfaceGradedParts stuff_surface_graded_parts(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme) {
  validate(o.stuffing);
  if (o.refine_rounds < 0) throw InputError("surface-graded stuffing: refine_rounds must be >= 0");
  if (o.pinch_rounds < 0 || o.pinch_rounds > kMaxPinchRounds)
    throw InputError("surface-graded stuffing: pinch_rounds must be in 0.." + std::to_string(kMaxPinchRounds));
  const double H = o.stuffing.spacing;
  const auto memo = memoized_size_field(h);  // every round asks at the same points again
  const SchemeLookup lookup(scheme);
  SurfaceGradedParts p = with_retries(f, *memo, o, lookup, {}, {}, H);
  std::vector<PinchBall> balls;
  std::vector<int64_t> repaired;
  for (int k = 1;; ++k) {
    if (!refusal(p, scheme.name).empty()) return p;  // the refusal's; pinches not looked for
    const std::vector<int32_t> pinches = boundary_pinches(p.mesh);
    for (int32_t v : pinches) p.pinches.push_back(p.mesh.vertices[size_t(v)]);
    p.pinches_repaired = repaired;
    if (pinches.empty() || k > o.pinch_rounds) return p;
    const double found_at = p.grid_options.spacing;
    for (const Vec3d& x : p.pinches) balls.push_back({x, kPinchRadius * found_at, 0.5 * found_at});
    SurfaceGradedOptions ok = o;
    ok.stuffing.spacing = std::ldexp(H, -k);
    ok.stuffing.bisection_tolerance = std::ldexp(o.stuffing.bisection_tolerance, k);  // the same length
    ok.top_level = o.top_level + k;  // the same coarsest cubes
    // The balls' transitions are curved, outside the scheme's planar ones: the retries grow
    // the fine region until its stars are the scheme's, within the same refine_rounds (on
    // bunny00 at 40 and 60 cells 8 do not suffice: reports/surface-grading.md, session 9a).
    const auto field = pinch_size_field(*memo, H, balls);
    std::vector<Vec3i> fine_at = p.grid_options.fine_at;
    std::vector<int8_t> fine_level = p.grid_options.fine_at_level;
    fine_level.resize(fine_at.size(), 0);
    for (size_t i = 0; i < fine_at.size(); ++i) fine_at[i] = int64_t(2) * fine_at[i], ++fine_level[i];
    SurfaceGradedParts next = with_retries(f, *field, ok, lookup, std::move(fine_at), std::move(fine_level), H);
    std::string next_refusal = refusal(next, scheme.name);
    if (!next_refusal.empty()) {
      // Refused at the finer spacing: the last sound round stands, still pinched (the caller's
      // "raise --cells-across"), with why the finer one was refused.
      p.pinch_refusal = std::move(next_refusal);
      return p;
    }
    repaired.push_back(int64_t(pinches.size()));
    p = std::move(next);
    p.pinch_rounds = k;
  }
}

TetMesh stuff_surface_graded(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme) {
  SurfaceGradedParts p = stuff_surface_graded_parts(f, h, o, scheme);
  const std::string line = refusal(p, scheme.name);
  if (!line.empty()) throw UnstenciledCut(line);
  return std::move(p.mesh);
}

}  // namespace certimesh::stuffing
