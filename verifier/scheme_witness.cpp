#include "verifier/scheme_witness.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/size_field.hpp"
#include "meshers/stuffing/surface_graded_classes.hpp"
#include "meshers/stuffing/surface_graded_edges.hpp"
#include "meshers/stuffing/surface_graded_grid.hpp"
#include "meshers/stuffing/surface_graded_stuffer.hpp"
#include "verifier/realizer.hpp"

namespace certimesh::verifier {
namespace {

using Key = std::array<int64_t, 3>;
Key key(const Vec3i& p) { return {p.x, p.y, p.z}; }

int64_t dot(const Vec3i& a, const Vec3i& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The class-to-grid congruence g = g0 + (M/64)·(v − v0), exact (M integer): the match maps
// class vertex k to grid point g[k]; a scale by a power of two and a signed permutation.
struct Congruence {
  Vec3i v0{}, g0{};
  std::array<std::array<int64_t, 3>, 3> M{};
  Vec3i apply64(const Vec3i& d) const {  // 64·(grid difference) of class difference d
    return {M[0][0] * d.x + M[0][1] * d.y + M[0][2] * d.z, M[1][0] * d.x + M[1][1] * d.y + M[1][2] * d.z, M[2][0] * d.x + M[2][1] * d.y + M[2][2] * d.z};
  }
  // A point in the class's scaled coordinates (scale·v) as world coordinates at H 1.
  Vec3d world(const Vec3d& X, int scale) const {
    const Vec3d d{X.x / double(scale) - double(v0.x), X.y / double(scale) - double(v0.y), X.z / double(scale) - double(v0.z)};
    Vec3d g;
    for (int a = 0; a < 3; ++a) g[a] = double(g0[a]) + (double(M[a][0]) * d.x + double(M[a][1]) * d.y + double(M[a][2]) * d.z) / 64.0;
    return 0.5 * g;
  }
};

bool congruence(const std::array<Vec3i, 4>& v, const std::array<Vec3i, 4>& g, Congruence* out) {
  // M = 64·Gm·adj(C)/det(C), C and Gm the edge vectors from vertex 0 as columns.
  std::array<std::array<int64_t, 3>, 3> C{}, G{};
  for (int k = 0; k < 3; ++k)
    for (int a = 0; a < 3; ++a) C[size_t(a)][size_t(k)] = (v[size_t(k + 1)] - v[0])[a], G[size_t(a)][size_t(k)] = (g[size_t(k + 1)] - g[0])[a];
  std::array<std::array<int64_t, 3>, 3> adj{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      adj[size_t(i)][size_t(j)] = C[size_t(i1)][size_t(j1)] * C[size_t(i2)][size_t(j2)] - C[size_t(i1)][size_t(j2)] * C[size_t(i2)][size_t(j1)];
    }
  const int64_t det = C[0][0] * adj[0][0] + C[0][1] * adj[1][0] + C[0][2] * adj[2][0];
  if (det == 0) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int64_t n = 0;
      for (int k = 0; k < 3; ++k) n += G[size_t(i)][size_t(k)] * adj[size_t(k)][size_t(j)];
      if ((64 * n) % det != 0) return false;
      out->M[size_t(i)][size_t(j)] = 64 * n / det;
    }
  out->v0 = v[0];
  out->g0 = g[0];
  for (int k = 1; k < 4; ++k)
    if (!(out->apply64(v[size_t(k)] - v[0]) == 64 * (g[size_t(k)] - g[0]))) return false;
  return true;
}

// The class's self-congruences: vertex permutations σ for which a signed axis permutation
// carries vertex k to σ(k), each warp of k (direction, α class, alpha_scale) to one of σ(k),
// and each class edge's α class, end thresholds and clamp along. Identity first.
std::vector<std::array<int, 4>> automorphisms(const cases::WholeClass& wc) {
  std::vector<std::array<int, 4>> out;
  std::array<int, 4> sg{0, 1, 2, 3};
  do {
    std::array<Vec3i, 4> img;
    for (int k = 0; k < 4; ++k) img[size_t(k)] = wc.v[size_t(sg[size_t(k)])];
    Congruence m;
    if (!congruence(wc.v, img, &m)) continue;
    bool ok = true;
    for (int a = 0; a < 3 && ok; ++a) {
      int nonzero = 0;
      for (int b = 0; b < 3; ++b) nonzero += m.M[size_t(a)][size_t(b)] != 0, ok = ok && (m.M[size_t(a)][size_t(b)] == 0 || std::llabs(m.M[size_t(a)][size_t(b)]) == 64);
      ok = ok && nonzero == 1;
    }
    for (int k = 0; k < 4 && ok; ++k) {
      const auto& from = wc.warps[size_t(k)];
      const auto& to = wc.warps[size_t(sg[size_t(k)])];
      ok = from.size() == to.size();
      for (const cases::Warp& w : from) {
        const Vec3i d64 = m.apply64(w.D);
        bool found = false;
        for (const cases::Warp& x : to)
          found |= 64 * x.D == d64 && x.color == w.color && x.scale_num * w.scale_den == w.scale_num * x.scale_den;
        ok = ok && found;
      }
    }
    for (int e = 0; e < 6 && ok && wc.cut; ++e) {
      const auto [i, j] = bcc::kTetEdgeVertices[size_t(e)];
      const int si = sg[size_t(i)], sj = sg[size_t(j)];
      const cases::CutEdge& a = wc.edges[size_t(e)];
      const cases::CutEdge& b = wc.edges[size_t(bcc::tet_edge_index(std::min(si, sj), std::max(si, sj)))];
      const int ai = si < sj ? 0 : 1;  // which end of b is the image of i
      ok = a.color == b.color && a.clamp == b.clamp && a.num[0] * b.den[size_t(ai)] == b.num[size_t(ai)] * a.den[0] &&
           a.num[1] * b.den[size_t(1 - ai)] == b.num[size_t(1 - ai)] * a.den[1];
    }
    if (ok) out.push_back(sg);
  } while (std::next_permutation(sg.begin(), sg.end()));
  return out;
}

// What a stencil tetrahedron covers on the grid: its vertices and cut edges as grid items
// (a vertex id, or the edge's two ids), sorted — the same tetrahedron whatever the refs.
using Items = std::array<std::pair<int32_t, int32_t>, 4>;
Items grid_items(const std::array<uint8_t, 4>& refs, const std::array<int32_t, 4>& G) {
  Items x;
  for (int k = 0; k < 4; ++k) {
    const uint8_t r = refs[size_t(k)];
    if (!stuffing::is_cut_ref(r)) {
      x[size_t(k)] = {G[r], -1};
      continue;
    }
    const auto [i, j] = bcc::kTetEdgeVertices[size_t(r - stuffing::kCutRef0)];
    x[size_t(k)] = {std::min(G[size_t(i)], G[size_t(j)]), std::max(G[size_t(i)], G[size_t(j)])};
  }
  std::sort(x.begin(), x.end());
  return x;
}

}  // namespace

std::vector<std::string> witness_size_fields() {
  std::vector<std::string> f;
  for (const char* n : {"0,0,1", "1,0,0", "0,1,0"})
    for (const char* d : {"1024", "-1024"}) f.push_back(std::string("plane:") + n + "," + d + ":0.9995:0.0009765625");
  return f;
}

ClassRealization realize_class_witness(const cases::Scheme& s, const cases::TetCase& c, const std::array<double, 4>& param, const cases::RowSpec& row) {
  ClassRealization r;
  int cls = -1;
  for (size_t k = 0; k < s.whole.size(); ++k)
    if (s.whole[k].tag == c.class_tag) cls = int(k);
  if (cls < 0) {
    r.unrealizable = "the case is not of a whole class of scheme " + s.name;
    return r;
  }
  if (row.ordered_warping || row.double_sided) {
    r.unrealizable = "the surface-graded mesher meshes one side with unordered warping; this row is " +
                     std::string(row.ordered_warping ? "ordered" : "double-sided");
    return r;
  }
  if (!(row.alpha_long < 0.5 && row.alpha_short < 0.5)) {
    r.unrealizable = "an alpha of 1/2 (midpoint cuts violate; not realized)";
    return r;
  }
  const cases::WholeClass& wc = s.whole[size_t(cls)];
  // The case's stencil (a cut case): the mesher must output its triangulation there.
  const cases::ClassStencil* st = nullptr;
  if (c.orientation >= 0) {
    for (const auto& x : wc.stencils)
      if (x.pattern == c.pattern) st = &x;
    if (!st || size_t(c.orientation) >= st->triangulations.size() || size_t(c.tet) >= st->triangulations[size_t(c.orientation)].size())
      throw std::logic_error("scheme witness: the case's stencil is not in its class");
  }
  // The class in the mesher's grid: for each transition orientation in turn, every grid
  // tetrahedron of the class, nearest the origin first.
  const stuffing::SchemeShapes shapes(s);
  const stuffing::SchemeClassMap classes(s);
  const int shape = shapes.classify(wc.v);
  const std::vector<std::array<int, 4>> autos = automorphisms(wc);
  stuffing::SurfaceGradedGridOptions go;
  go.family = s.grid;
  go.spacing = 1;
  go.top_level = 1;
  go.lo = {-1, -1, -1};  // the grid covers two level-1 black edges more: complete stars at the origin
  go.hi = {1, 1, 1};
  std::optional<stuffing::SurfaceGradedGrid> grid;
  std::optional<stuffing::SurfaceGradedEdges> grid_edges;
  int32_t best = -1, nearest = -1;
  int instances = 0;
  std::array<int32_t, 4> G{}, G_nearest{};  // class vertex k → grid vertex
  std::string field_nearest;
  for (const std::string& field_expr : witness_size_fields()) {
    const auto field = stuffing::parse_size_field(field_expr);
    grid.emplace(stuffing::surface_graded_grid(*field, go, shapes));
    grid_edges.emplace(grid->vertices, grid->tets, go.origin, go.spacing);
    std::vector<std::pair<int64_t, int32_t>> candidates;
    for (size_t t = 0; t < grid->tets.size(); ++t) {
      Vec3i sum{0, 0, 0};
      for (int32_t v : grid->tets[t]) sum = sum + grid->vertices[size_t(v)];
      candidates.push_back({dot(sum, sum), int32_t(t)});
    }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& [d, t] : candidates) {
      if (grid->shape[size_t(t)] != shape) continue;  // cheap: the class's shape first
      const stuffing::SchemeClassMap::Match m = classes.match(stuffing::star_class(*grid, *grid_edges, t));
      if (m.cls != cls) continue;
      ++instances;
      std::array<Vec3i, 4> P;
      for (int k = 0; k < 4; ++k) G[size_t(k)] = grid->tets[size_t(t)][size_t(m.vertex[size_t(k)])], P[size_t(k)] = grid->vertices[size_t(G[size_t(k)])];
      if (nearest < 0) nearest = t, G_nearest = G, field_nearest = field_expr;
      if (!st) {
        best = t;
        break;
      }
      // The mesher must output the case's tetrahedron there: under the class map's
      // correspondence or one composed with a self-congruence of the class (the same
      // configuration up to that symmetry), for the labels it then reads and the diagonals its
      // tie-break (by grid position) takes.
      const std::array<int32_t, 4> Gm = G;
      for (const auto& sg : autos) {
        std::array<int32_t, 4> Gs;
        for (int k = 0; k < 4; ++k) Gs[size_t(k)] = Gm[size_t(sg[size_t(k)])];
        std::array<stuffing::Sign, 4> read{};  // what the mesher reads at class vertex σ(k): the case's label of k
        for (int k = 0; k < 4; ++k) read[size_t(sg[size_t(k)])] = stuffing::pattern_sign(c.pattern, k);
        const int pattern = stuffing::pattern_of(read[0], read[1], read[2], read[3]);
        const cases::ClassStencil* sm = nullptr;
        for (const auto& x : wc.stencils)
          if (x.pattern == pattern) sm = &x;
        const int alt = sm ? stuffing::mesher_triangulation(*sm, P) : -1;
        if (alt < 0) continue;
        const Items want = grid_items(st->triangulations[size_t(c.orientation)][size_t(c.tet)], Gs);
        bool out = false;
        for (const auto& tet : sm->triangulations[size_t(alt)]) out |= grid_items(tet, Gm) == want;
        if (!out) continue;
        best = t, G = Gs, r.symmetry = sg;
        break;
      }
      if (best >= 0) break;
    }
    if (best >= 0) {
      r.config.graded_surface = {field_expr, 1, s.grid};
      break;
    }
  }
  if (best < 0 && instances == 0) {
    r.unrealizable = std::string("no tetrahedron of the mesher's ") + stuffing::grid_family_name(s.grid) + " grid at a planar level-0/1 transition is class " + wc.tag;
    return r;
  }
  if (best < 0) {
    // The nearest realizable configuration: the same labels and cuts at the first instance,
    // where the mesher outputs its own triangulation (the case's positions are not output).
    r.unrealizable = "at none of the " + std::to_string(instances) + " tetrahedra of class " + wc.tag +
                     " in the mesher's grids (six transition orientations), under any of its " + std::to_string(autos.size()) +
                     " self-congruences, does its diagonal rule output the case's tetrahedron (triangulation a" + std::to_string(c.orientation) + ")";
    r.nearest = true;
    best = nearest, G = G_nearest;
    r.config.graded_surface = {field_nearest, 1, s.grid};
    if (field_nearest != witness_size_fields().back()) {
      const auto field = stuffing::parse_size_field(field_nearest);
      grid.emplace(stuffing::surface_graded_grid(*field, go, shapes));
      grid_edges.emplace(grid->vertices, grid->tets, go.origin, go.spacing);
    }
  }
  const stuffing::SurfaceGradedGrid& g = *grid;
  const stuffing::SurfaceGradedEdges& edges = *grid_edges;
  std::array<Vec3i, 4> gv;
  for (int k = 0; k < 4; ++k) gv[size_t(k)] = g.vertices[size_t(G[size_t(k)])];
  Congruence cg;
  if (!congruence(wc.v, gv, &cg)) throw std::logic_error("scheme witness: the class map's correspondence is no congruence");
  r.background = gv;
  r.level = g.level[size_t(best)];
  r.closure = g.closure[size_t(best)];
  const int sc = wc.scale();

  // The output tetrahedron's refs (class vertices 0..3, cut refs 4 + e) and every class
  // vertex's label.
  std::array<uint8_t, 4> refs{0, 1, 2, 3};
  std::array<int, 4> sigma{};  // +1 / −1 / 0 per class vertex; 2: warped, sign to decide
  if (st) {
    refs = st->triangulations[size_t(c.orientation)][size_t(c.tet)];
    for (int v = 0; v < 4; ++v) sigma[size_t(v)] = int(stuffing::pattern_sign(c.pattern, v));
  } else {
    for (int v = 0; v < 4; ++v) sigma[size_t(v)] = c.v[size_t(v)].kind == cases::PlacementKind::Plus ? 1 : 0;
  }
  std::map<Key, double>& val = r.config.values;
  struct WarpTo {
    int v;
    int32_t q;
    double t;
  };
  std::vector<WarpTo> warps;
  for (int k = 0; k < 4; ++k) {
    const cases::Segment& sg = c.v[size_t(k)].seg;
    const double sk = param[size_t(k)];
    r.position[size_t(k)] = cg.world(Vec3d(sg.P) + sk * Vec3d(sg.D), sc);
    if (stuffing::is_cut_ref(refs[size_t(k)])) {
      const auto [i, j] = bcc::kTetEdgeVertices[size_t(refs[size_t(k)] - stuffing::kCutRef0)];
      const Vec3i e = wc.v[size_t(j)] - wc.v[size_t(i)];
      const double t = sk * double(dot(sg.D, e)) / (double(sc) * double(dot(e, e)));
      r.config.set_cut(gv[size_t(i)], gv[size_t(j)], t);
      continue;
    }
    const int v = refs[size_t(k)];
    if (c.v[size_t(k)].kind != cases::PlacementKind::Zero || sk == 0) continue;
    // A warped 0 vertex: the grid neighbour along its segment, the cut at the witness fraction.
    const Vec3i D = sk > 0 ? sg.D : Vec3i{-sg.D.x, -sg.D.y, -sg.D.z};
    const Vec3i d64 = cg.apply64(D);
    int32_t q = -1;
    for (int n = 0; n < edges.degree(G[size_t(v)]); ++n) {
      const int64_t u = edges.neighbor_at(G[size_t(v)], n);
      const Vec3i e = edges.coords(u) - gv[size_t(v)];
      const Vec3i x{d64.y * e.z - d64.z * e.y, d64.z * e.x - d64.x * e.z, d64.x * e.y - d64.y * e.x};
      if (x == Vec3i{0, 0, 0} && dot(d64, e) > 0) q = int32_t(u);
    }
    if (q < 0) throw std::logic_error("scheme witness: a warp direction that is no grid edge of its vertex");
    const Vec3i e = edges.coords(q) - gv[size_t(v)];
    const double t = std::fabs(sk) * std::sqrt(double(dot(d64, d64))) / (64.0 * double(sc) * std::sqrt(double(dot(e, e))));
    warps.push_back({v, q, t});
    sigma[size_t(v)] = 2;
  }
  for (int v = 0; v < 4; ++v)
    if (sigma[size_t(v)] != 2) val[key(gv[size_t(v)])] = double(sigma[size_t(v)]);
  // Each warp's sign is the opposite of its target's, so a warp toward a class vertex that
  // warps too (unordered warping: it warps later) takes its sign after that vertex's: signs
  // resolved targets first, the warping order ("order") the reverse — the mesher warps the
  // listed vertices first, so each has its cut before its target warps and the cut is gone.
  std::vector<int> target(warps.size(), -1);  // the class vertex a warp aims at, or −1
  for (size_t k = 0; k < warps.size(); ++k)
    for (int u = 0; u < 4; ++u)
      if (gv[size_t(u)] == edges.coords(warps[k].q)) target[k] = u;
  std::vector<size_t> resolved;  // warps in sign-resolution order
  std::vector<char> done(warps.size(), 0);
  while (resolved.size() < warps.size()) {
    const size_t before = resolved.size();
    for (size_t k = 0; k < warps.size(); ++k) {
      if (done[k]) continue;
      const int u = target[k];
      if (u >= 0 && sigma[size_t(u)] == 0) {
        r.unrealizable = "vertex " + std::to_string(warps[k].v) + " warps toward a 0 vertex of the class that stays at its lattice point (no cut lies on that edge)";
        return r;
      }
      if (u >= 0 && sigma[size_t(u)] == 2) continue;  // its target's sign first
      const WarpTo& w = warps[k];
      const Vec3i Q = edges.coords(w.q);
      if (u < 0) {
        const auto it = val.find(key(Q));
        if (it != val.end() && it->second != -1.0) {
          r.unrealizable = "two warps meet at one grid neighbour with opposite signs";
          return r;
        }
        val[key(Q)] = -1.0;
      }
      const int sv = u >= 0 ? -int(val.at(key(Q))) : 1;
      val[key(gv[size_t(w.v)])] = double(sv);
      sigma[size_t(w.v)] = sv;
      r.config.set_cut(gv[size_t(w.v)], Q, w.t);
      done[k] = 1;
      resolved.push_back(k);
    }
    if (resolved.size() == before) {
      r.unrealizable = "the class's warped vertices warp toward each other in a cycle (no warping order has each before its target)";
      return r;
    }
  }
  bool chained = false;
  for (const int u : target) chained |= u >= 0 && std::any_of(warps.begin(), warps.end(), [&](const WarpTo& w) { return w.v == u; });
  if (chained)
    for (auto k = resolved.rbegin(); k != resolved.rend(); ++k) r.config.order.push_back(gv[size_t(warps[*k].v)]);
  return r;
}

ClassReplay replay_class_witness(const ClassRealization& r, const AngleProblem& p, int column, const cases::Scheme& s, const cases::RowSpec& row) {
  ClassReplay out;
  const auto f = make_lattice_config_function(r.config, 1.0);
  const auto field = stuffing::parse_size_field(r.config.graded_surface.size_field);
  stuffing::SurfaceGradedOptions o;
  o.stuffing.spacing = 1.0;
  o.stuffing.alpha_long = row.alpha_long;
  o.stuffing.alpha_short = row.alpha_short;
  o.stuffing.alpha_row.reset();
  o.stuffing.ordered_warping = row.ordered_warping;
  o.stuffing.warping = row.warping;
  o.stuffing.order_first = r.config.order;
  o.top_level = r.config.graded_surface.top_level;
  o.grid = r.config.graded_surface.grid;
  o.refine_rounds = 0;
  const stuffing::SurfaceGradedParts parts = stuffing::stuff_surface_graded_parts(*f, *field, o, s);
  const std::string refused = stuffing::refusal(parts, s.name);
  if (!refused.empty()) {
    out.why = refused;
    return out;
  }
  // The column's extreme over what the class's background tetrahedron was meshed into.
  const auto is_background = [&](int32_t b) {
    for (const Vec3i& x : r.background) {
      bool there = false;
      for (int32_t v : parts.grid.tets[size_t(b)]) there |= parts.grid.vertices[size_t(v)] == x;
      if (!there) return false;
    }
    return true;
  };
  {
    std::vector<char> mine(parts.mesh.tets.size(), 0);
    for (size_t t = 0; t < parts.mesh.tets.size(); ++t) mine[t] = is_background(parts.source[t]);
    const bool lower = column % 2 == 0;
    double x = lower ? 1e300 : -1e300;
    const auto see = [&](double a) { x = lower ? std::min(x, a) : std::max(x, a); };
    const auto& V = parts.mesh.vertices;
    if (column / 2 < 2) {
      for (size_t t = 0; t < parts.mesh.tets.size(); ++t) {
        if (!mine[t]) continue;
        const auto& T = parts.mesh.tets[t];
        if (column / 2 == 0)
          for (const auto& e : kTetEdges) see(dihedral_deg(V[size_t(T[size_t(e[0])])], V[size_t(T[size_t(e[1])])], V[size_t(T[size_t(e[2])])], V[size_t(T[size_t(e[3])])]));
        else
          for (const auto& f : kTetFaces)
            for (int k = 0; k < 3; ++k) see(plane_deg(V[size_t(T[size_t(f[k])])], V[size_t(T[size_t(f[(k + 1) % 3])])], V[size_t(T[size_t(f[(k + 2) % 3])])]));
      }
    } else {
      for (size_t b = 0; b < parts.mesh.boundary.size(); ++b) {
        if (!mine[size_t(parts.boundary_tet[b])]) continue;
        const auto& tri = parts.mesh.boundary[b];
        for (int k = 0; k < 3; ++k) see(plane_deg(V[size_t(tri[size_t(k)])], V[size_t(tri[size_t((k + 1) % 3)])], V[size_t(tri[size_t((k + 2) % 3)])]));
      }
    }
    if (std::fabs(x) < 1e300) out.class_extreme_deg = x;
  }
  // The tetrahedron at the witness positions, from the class's background tetrahedron.
  std::array<Vec3d, 4> P;
  int64_t t = emitted_at(parts.mesh, r.position, &P);
  while (t >= 0 && !is_background(parts.source[size_t(t)])) t = emitted_at(parts.mesh, r.position, &P, t + 1);
  out.found = t >= 0;
  if (!out.found) out.why = "of " + std::to_string(parts.mesh.tets.size()) + " tetrahedra none from the class's background tetrahedron lies at the witness positions";
  else out.output_tet = int32_t(t), out.background_tet = parts.source[size_t(t)], out.angle_deg = witness_angle_deg(p, P);
  return out;
}

}  // namespace certimesh::verifier
