#include "meshers/stuffing/graded_stuffer.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_background.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/quadruple_zero.hpp"

namespace certimesh::stuffing {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string where(const SparseLattice& g, int64_t i) {
  const Vec3d w = g.world(i);
  return "(" + std::to_string(w.x) + ", " + std::to_string(w.y) + ", " + std::to_string(w.z) + ")";
}

// A BCC background tetrahedron in the vertex order of its bcc::kOrientations entry: the
// orientation id and the four vertices (corners of the octants first, then the centres).
int bcc_orientation(const std::array<Vec3i, 4>& t, std::array<int, 4>& order) {
  // The two pairs differing along one axis are the black edges; the pair of corners is the
  // one whose coordinates are multiples of the octant width (the Z³ role).
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const Vec3i v = t[j] - t[i];
      int axis = -1, nonzero = 0;
      for (int a = 0; a < 3; ++a)
        if (v[a] != 0) {
          ++nonzero;
          axis = a;
        }
      if (nonzero != 1) continue;
      const int64_t W = v[axis] < 0 ? -v[axis] : v[axis];  // octant width (doubled units)
      const int lo = v[axis] > 0 ? i : j, hi = lo == i ? j : i;
      const Vec3i& anchor = t[lo];
      bool corner = true;
      for (int a = 0; a < 3; ++a) corner &= ((anchor[a] % W) + W) % W == 0;
      if (!corner) continue;
      int rest[2], n = 0;
      for (int k = 0; k < 4; ++k)
        if (k != i && k != j) rest[n++] = k;
      const int64_t s = W / 2;
      for (int q = 0; q < 4; ++q) {
        const auto& off = bcc::kOrientations[4 * axis + q].offset;
        for (int sw = 0; sw < 2; ++sw) {
          const int r2 = rest[sw], r3 = rest[1 - sw];
          if (t[r2] - anchor == s * off[2] && t[r3] - anchor == s * off[3]) {
            order = {lo, hi, r2, r3};
            return 4 * axis + q;
          }
        }
      }
    }
  throw std::logic_error("graded stuffing: a BCC background tetrahedron matches no orientation");
}

}  // namespace

StuffingResult stuff_graded(const CutFunction& f, const StuffingOptions& o, const StencilTable& table) {
  validate(o);
  if (o.double_sided) throw InputError("the graded mesher meshes one side only: --graded cannot be combined with --double-sided");
  if (o.box) throw InputError("the graded mesher does not clip to a box: --graded cannot be combined with --box");
  const auto t_start = std::chrono::steady_clock::now();
  StuffingResult result;
  StuffingStats& st = result.stats;
  GradedStats& gs = st.graded.emplace();
  TetMesh& mesh = result.mesh;
  st.stencil_fingerprint = table.fingerprint_hex();

  Evaluator eval(f);
  const double half = 0.5 * o.spacing;
  ProbeValues probes([&](const Vec3i& p) {
    return eval(Vec3d{o.origin.x + half * double(p.x), o.origin.y + half * double(p.y), o.origin.z + half * double(p.z)});
  });
  CutCache cut_cache;
  const GradedOctree tree = GradedOctree::from_function(f, o, probes, eval, &cut_cache);
  const GradedOctreeStats& ts = tree.stats();
  st.domain_search = ts.domain_search;
  gs.octree_depth = tree.top_level();
  gs.leaves = tree.leaf_count();
  gs.octants = tree.octant_count();
  gs.crossing_cubes = ts.crossing_cubes;
  gs.continuation_added = ts.continuation_added;
  gs.extra_octants = ts.extra_octants;
  gs.balance_added = ts.balance_added;
  gs.seconds_octree = seconds_since(t_start);

  // The background grid as a sparse lattice: vertices in (z, y, x) order, the tetrahedra's
  // edges.
  const auto t_bg = std::chrono::steady_clock::now();
  const std::vector<BackgroundTet> bg = background_grid(tree);
  std::vector<Vec3i> corners;
  corners.reserve(bg.size() * 4);
  for (const auto& t : bg)
    for (const Vec3i& v : t.v) corners.push_back(v);
  std::vector<int32_t> index;
  std::vector<Vec3i> pts = sorted_unique_points(corners, index);
  corners = {};
  std::vector<std::array<int32_t, 4>> tv(bg.size());
  std::vector<std::pair<int32_t, int32_t>> edges;
  edges.reserve(bg.size() * 6);
  for (size_t t = 0; t < bg.size(); ++t) {
    for (int k = 0; k < 4; ++k) tv[t][k] = index[4 * t + size_t(k)];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.push_back({tv[t][i], tv[t][j]});
    ++gs.background_tets[size_t(bg[t].kind)];
  }
  index = {};
  const SparseLattice lat(pts, std::move(edges), o.origin, o.spacing);
  gs.background_vertices = lat.size();
  const double seconds_background = seconds_since(t_bg);

  // f at every background vertex (most are known from the octree's probes).
  PointState s;
  const size_t N = size_t(lat.size());
  s.value.resize(N);
  s.digit.resize(N);
  for (size_t i = 0; i < N; ++i) {
    s.value[i] = probes.at(pts[i]);
    s.digit[i] = digit_of(s.value[i]);
  }
  s.edge_cut.assign(size_t(lat.edge_count()), -1);
  s.warped_to.assign(N, -1);
  st.lattice_points = int64_t(N);
  // Only leaf BCC tetrahedra may meet the isosurface (§3.5.3; what the proof of the graded
  // bounds assumes): any other tetrahedron with a + and a − vertex means the surface has a
  // part the leaves do not resolve (too coarse a leaf width, or a component the
  // continuation did not reach); blue edges are never cut.
  for (size_t t = 0; t < bg.size(); ++t) {
    if (bg[t].kind == BackgroundKind::BCC && bg[t].level == 0) continue;
    bool pos = false, neg = false;
    for (int32_t v : tv[t]) {
      pos |= s.digit[size_t(v)] == 2;
      neg |= s.digit[size_t(v)] == 0;
    }
    if (!(pos && neg)) continue;
    std::string blue;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const auto* e = lat.find_edge(tv[t][i], tv[t][j]);
        if (e && e->color == 2 && s.has_cut(tv[t][i], tv[t][j])) blue = " (a blue edge is cut)";
      }
    throw InputError("graded stuffing: the isosurface of " + f.describe() + " crosses a level-" + std::to_string(bg[t].level) + " " +
                     std::string(kind_name(bg[t].kind)) + " background tetrahedron" + blue + " at " + where(lat, tv[t][0]) +
                     "; the leaves (spacing " + std::to_string(o.spacing) +
                     ") do not resolve the surface there: try a smaller spacing, or --search scan if the continuation from the seeds missed a part of it");
  }
  compute_cut_points(s, lat, eval, o.cut == CutMethod::Linear, o.bisection_tolerance, &cut_cache);
  st.cut_points = int64_t(s.cuts.size());
  st.seconds_cut_function = seconds_since(t_start) - seconds_background;
  const auto t_mesh = std::chrono::steady_clock::now();

  const WarpStats ws = warp_lattice(s, lat, warping_rule(o), o.order_first);
  st.warped_positive = ws.warped_positive;
  st.warped_negative = ws.warped_negative;

  // Stencils for the BCC tetrahedra; every other kind whole iff it has a + vertex.
  OutputVertices<SparseLattice> vmap(s, lat, mesh.vertices);
  std::vector<QuadrupleZeroCandidate> qz;
  std::vector<SurfaceFace> faces;
  for (size_t t = 0; t < bg.size(); ++t) {
    const auto& T = tv[t];
    if (bg[t].kind == BackgroundKind::BCC) {
      std::array<int, 4> ord;
      const int o_id = bcc_orientation(bg[t].v, ord);
      int64_t v[4];
      for (int k = 0; k < 4; ++k) v[k] = T[size_t(ord[k])];
      const int pattern = s.digit[v[0]] + 3 * s.digit[v[1]] + 9 * s.digit[v[2]] + 27 * s.digit[v[3]];
      const StencilEntry& e = table.entry(o_id, pattern);
      if (e.count == 0) continue;
      if (e.quadruple_zero) {
        qz.push_back({{vmap.point(v[0]), vmap.point(v[1]), vmap.point(v[2]), vmap.point(v[3])}});
        continue;
      }
      for (int k = 0; k < e.count; ++k) {
        const std::array<int32_t, 4> ids = vmap.stencil_tet(e.tets[k], v, [&](int ed) {
          const SparseLattice::Edge* edge = lat.find_edge(v[bcc::kTetEdgeVertices[ed][0]], v[bcc::kTetEdgeVertices[ed][1]]);
          if (!edge) throw std::logic_error("graded stuffing: a BCC tetrahedron's edge is missing");
          return int64_t(edge->id);
        });
        const int32_t tid = int32_t(mesh.tets.size());
        mesh.tets.push_back(ids);
        ++gs.output_tets[size_t(BackgroundKind::BCC)];
        for (int fc = 0; fc < 4; ++fc)
          if (e.tets[k].surface_faces >> fc & 1) faces.push_back(make_surface_face(ids, fc, tid, 1));
      }
    } else {
      bool positive = false;
      for (int32_t v : T) positive |= s.digit[size_t(v)] == 2;
      if (!positive) continue;
      std::array<int32_t, 4> ids;
      for (int k = 0; k < 4; ++k) ids[k] = vmap.point(T[k]);
      const int32_t tid = int32_t(mesh.tets.size());
      mesh.tets.push_back(ids);
      ++gs.output_tets[size_t(bg[t].kind)];
      // A face whose three vertices lie on the zero-surface (all warped or zero) may be on
      // the boundary, exactly as a stencil's surface face.
      for (int fc = 0; fc < 4; ++fc) {
        const auto& fv = kTetFaces[fc];
        if (s.digit[size_t(T[fv[0]])] == 1 && s.digit[size_t(T[fv[1]])] == 1 && s.digit[size_t(T[fv[2]])] == 1)
          faces.push_back(make_surface_face(ids, fc, tid, 1));
      }
    }
  }
  st.quadruple_zero_total = int64_t(qz.size());
  resolve_quadruple_zero(f, o, qz, faces, mesh, st);
  extract_boundary(faces, false, mesh, st);
  st.seconds_meshing = seconds_since(t_mesh) + seconds_background;
  st.cut_function_evaluations = eval.count();
  st.seconds_total = seconds_since(t_start);
  return result;
}

}  // namespace certimesh::stuffing
