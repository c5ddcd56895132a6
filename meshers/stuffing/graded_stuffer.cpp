#include "meshers/stuffing/graded_stuffer.hpp"

#include <algorithm>
#include <chrono>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_background.hpp"
#include "meshers/stuffing/graded_lattice.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/process_cpu_clock.hpp"
#include "meshers/stuffing/quadruple_zero.hpp"
#include "meshers/stuffing/stencil_output.hpp"

namespace certimesh::stuffing {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string where(const SparseLattice& g, int64_t i) {
  const Vec3d w = g.world(i);
  return "(" + std::to_string(w.x) + ", " + std::to_string(w.y) + ", " + std::to_string(w.z) + ")";
}

}  // namespace

StuffingResult stuff_graded(const CutFunction& f, const StuffingOptions& o, const StencilTable& table) {
  validate(o);
  if (o.box && !o.double_sided) throw InputError("the graded mesher clips to a box only double-sided: --graded --box needs --double-sided");
  const bool two_sides = o.double_sided;
  const auto t_start = std::chrono::steady_clock::now();
  StuffingResult result;
  StuffingStats& st = result.stats;
  GradedStats& gs = st.graded.emplace();
  TetMesh& mesh = result.mesh;
  st.stencil_fingerprint = table.fingerprint_hex();

  Evaluator eval(f);  // counts the cut points' evaluations; probes counts its own
  const double half = 0.5 * o.spacing;
  // The probes' values decide signs (octree, stencil digits, bisection) and, with --cut
  // linear alone, the cut points' positions: every other cut method takes f.sign(), which
  // has value()'s sign everywhere and skips a triangle surface's closest-point distance,
  // as the uniform mesher does.
  const bool signs_only = o.cut != CutMethod::Linear;
  const auto world = [&o, half](const Vec3i& p) { return Vec3d{o.origin.x + half * double(p.x), o.origin.y + half * double(p.y), o.origin.z + half * double(p.z)}; };
  ProbeValues::Along along;
  if (signs_only && f.has_sign_along())
    along = [&f, world](const Vec3i& a, double sign_a, const Vec3i& b) -> std::optional<double> {
      const Vec3d wb = world(b);
      const std::optional<double> v = f.sign_along(world(a), sign_a, wb);
      if (v) Evaluator::not_nan(f, wb, *v);
      return v;
    };
  // A function with a cost per call (a Python sdf) gets the probes' batches whole
  // (CutFunction::signs / values), without along's continuation.
  ProbeValues::Batch batch;
  if (f.preferred_batch() > 0)
    batch = [&f, world, signs_only](const Vec3i* p, double* out, size_t n) {
      std::vector<Vec3d> w(n);
      for (size_t k = 0; k < n; ++k) w[k] = world(p[k]);
      if (signs_only) f.signs(w.data(), out, n);
      else f.values(w.data(), out, n);
      for (size_t k = 0; k < n; ++k) Evaluator::not_nan(f, w[k], out[k]);
    };
  ProbeValues probes([&f, world, signs_only](const Vec3i& p) { return signs_only ? Evaluator::checked_sign(f, world(p)) : Evaluator::checked(f, world(p)); },
                     std::move(along), std::move(batch), std::max<int64_t>(64, f.preferred_batch()));
  LeafLattice leaves;
  const GradedOctree tree = GradedOctree::from_function(f, o, probes, eval, &leaves);
  const GradedOctreeStats& ts = tree.stats();
  st.domain_search = ts.domain_search;
  gs.octree_depth = tree.top_level();
  gs.leaves = tree.leaf_count();
  gs.octants = tree.octant_count();
  gs.crossing_cubes = ts.crossing_cubes;
  gs.continuation_added = ts.continuation_added;
  gs.extra_octants = ts.extra_octants;
  gs.balance_added = ts.balance_added;
  gs.max_level_added = ts.max_level_added;
  gs.grading_added = ts.grading_added;
  gs.seconds_octree = seconds_since(t_start);

  // The background grid; cut points and warping on its vertices with the leaf BCC edges
  // (graded_lattice.hpp).
  const auto t_bg = std::chrono::steady_clock::now();
  const double cpu_bg = process_cpu_seconds();
  const BackgroundGrid bg = graded_background(tree);
  for (BackgroundKind k : bg.kinds) ++gs.background_tets[size_t(k)];
  // The extra-octant rule's leaf lattice has these edges already; else the same lattice
  // (ids included: the points only gain ranks in between) from the leaves.
  const SparseLattice lat = leaves.lattice.size() > 0 ? SparseLattice(leaves.lattice, bg.vertices)
                                                      : SparseLattice(bg.vertices, leaf_neighbours(tree.level(0), bg.leaf_points, bg.vertices.size()), o.origin, o.spacing);
  const bool cuts_known = leaves.lattice.size() > 0;
  std::vector<int32_t> known_edge_cut = std::move(leaves.edge_cut);
  std::vector<CutPoint> known_cuts = std::move(leaves.cuts);
  CutCache known_fractions = std::move(leaves.cache);
  leaves = {};
  gs.background_vertices = lat.size();
  const double seconds_background = seconds_since(t_bg);
  const double cpu_background = process_cpu_seconds() - cpu_bg;

  // P: every background vertex, or double-sided those in the box (the uniform mesher's
  // region); a tetrahedron with a vertex outside P is not meshed.
  Vec3i box_lo{}, box_hi{};
  if (two_sides) std::tie(box_lo, box_hi) = snapped_box(o.box->first, o.box->second, o.origin, o.spacing);
  const auto in_p = [&](const Vec3i& p) {
    if (!two_sides) return true;
    for (int a = 0; a < 3; ++a)
      if (p[a] < box_lo[a] || p[a] > box_hi[a]) return false;
    return true;
  };
  // Double-sided: a tetrahedron with a vertex near the box's border may have a face on the
  // hull of the meshed box, where region 1's boundary runs too (as in the uniform mesher).
  const auto near_border = [&](const Vec3i& p) {
    for (int a = 0; a < 3; ++a)
      if (p[a] - 2 < box_lo[a] || p[a] + 2 > box_hi[a]) return true;
    return false;
  };
  // f at every vertex in P (most are known from the octree's probes).
  std::vector<Vec3i> in_region;
  in_region.reserve(bg.vertices.size());
  for (const Vec3i& p : bg.vertices)
    if (in_p(p)) in_region.push_back(p);
  std::vector<int32_t> region_ids;  // in_region[j]'s probe id
  probes.evaluate(in_region, &region_ids);
  in_region = {};
  PointState s;
  const size_t N = size_t(lat.size());
  s.value.assign(N, std::nan(""));
  s.digit.assign(N, kNotInP);
  for (size_t i = 0, j = 0; i < N; ++i) {
    if (!in_p(bg.vertices[i])) continue;
    s.value[i] = probes.value(region_ids[j++]);
    s.digit[i] = digit_of(s.value[i]);
    ++st.lattice_points;
  }
  s.edge_cut.assign(size_t(lat.edge_count()), -1);
  s.warped_to.assign(N, -1);
  // One-sided every vertex is in P (in_p), so every tetrahedron is meshed: no look-ups.
  const auto meshed = [&](const std::array<int32_t, 4>& T) {
    if (!two_sides) return true;
    for (int32_t v : T)
      if (s.digit[size_t(v)] == kNotInP) return false;
    return true;
  };
  // Only leaf BCC tetrahedra may meet the isosurface (§3.5.3; what the proof of the graded
  // bounds assumes): any other tetrahedron with a + and a − vertex means the surface has a
  // part the leaves do not resolve (too coarse a leaf width, or a component the
  // continuation did not reach); blue edges are never cut.
  for (size_t t = 0; t < bg.tets.size(); ++t) {
    if (bg.kinds[t] == BackgroundKind::BCC && bg.levels[t] == 0) continue;
    const auto& T = bg.tets[t];
    if (!meshed(T)) continue;
    bool pos = false, neg = false;
    for (int32_t v : T) {
      pos |= s.digit[size_t(v)] == 2;
      neg |= s.digit[size_t(v)] == 0;
    }
    if (!(pos && neg)) continue;
    std::string blue;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const Vec3i e = bg.vertices[size_t(T[j])] - bg.vertices[size_t(T[i])];
        const int axes = (e.x != 0) + (e.y != 0) + (e.z != 0);
        if (axes == 2 && s.has_cut(T[i], T[j])) blue = " (a blue edge is cut)";
      }
    throw InputError("graded stuffing: the isosurface of " + f.describe() + " crosses a level-" + std::to_string(bg.levels[t]) + " " +
                     std::string(kind_name(bg.kinds[t])) + " background tetrahedron" + blue + " at " + where(lat, T[0]) +
                     "; the leaves (spacing " + std::to_string(o.spacing) +
                     ") do not resolve the surface there: try a smaller spacing, or --search scan if the continuation from the seeds missed a part of it");
  }
  // lat is the extra-octant rule's leaf lattice with more points, none on an edge: its cut
  // points are that lattice's (graded_lattice.hpp), in the same order.
  if (cuts_known) {
    s.edge_cut = std::move(known_edge_cut);
    s.cuts = std::move(known_cuts);
  } else {
    compute_cut_points(s, lat, eval, o.cut == CutMethod::Linear, o.bisection_tolerance, known_fractions.t.empty() ? nullptr : &known_fractions);
  }
  st.cut_points = int64_t(s.cuts.size());
  st.seconds_cut_function = seconds_since(t_start) - seconds_background;
  const auto t_mesh = std::chrono::steady_clock::now();
  const double cpu_mesh = process_cpu_seconds();

  const WarpStats ws = warp_lattice(s, lat, warping_rule(o), o.order_first);
  st.warped_positive = ws.warped_positive;
  st.warped_negative = ws.warped_negative;

  // Stencils for the BCC tetrahedra (double-sided: the sign-swapped ones too, region 2);
  // every other kind whole in region 1 iff it has a + vertex, in region 2 iff it has a −
  // vertex; double-sided, one with four 0 vertices is a quadruple-zero tetrahedron, kept on
  // one side (resolve_quadruple_zero).
  // Sized up front (no regrowth copies): at most every point and cut point is an output
  // vertex; tetrahedra, a first size of one per background tetrahedron (one-sided meshes
  // keep about half; a double-sided one that needs more grows as usual).
  mesh.vertices.reserve(size_t(lat.size()) + s.cuts.size());
  mesh.tets.reserve(bg.tets.size());
  OutputVertices<SparseLattice> vmap(s, lat, mesh.vertices);
  std::vector<QuadrupleZeroCandidate> qz;
  std::vector<SurfaceFace> faces;
  // One-sided, the faces are the boundary triangles: fewer than the cut points on the bench's
  // inputs (150,110 of 235,310 on bunny00 at 200 cells), a first size that spares regrowth.
  if (!two_sides) faces.reserve(s.cuts.size());
  const auto emit = [&](const std::array<int32_t, 4>& ids, BackgroundKind kind, int8_t region, uint8_t face_mask) {
    const int32_t tid = int32_t(mesh.tets.size());
    mesh.tets.push_back(ids);
    if (two_sides) mesh.tet_region.push_back(region);
    ++gs.output_tets[size_t(kind)];
    for (int fc = 0; fc < 4; ++fc)
      if (face_mask >> fc & 1) faces.push_back(make_surface_face(ids, fc, tid, region));
  };
  // The 12 BCC roles at hand, not a call per tetrahedron.
  std::array<BccRole, 12> roles;
  for (size_t k = 0; k < roles.size(); ++k) roles[k] = bcc_role(uint8_t(k));
  for (size_t t = 0; t < bg.tets.size(); ++t) {
    const auto& T = bg.tets[t];
    if (!meshed(T)) continue;
    bool at_hull = false;
    if (two_sides)
      for (int k = 0; k < 4 && !at_hull; ++k) at_hull = near_border(bg.vertices[size_t(T[k])]);
    if (bg.kinds[t] == BackgroundKind::BCC) {
      // One-sided, no + or 0 vertex: no stencil tetrahedron, whatever the orientation.
      if (!two_sides && s.digit[size_t(T[0])] + s.digit[size_t(T[1])] + s.digit[size_t(T[2])] + s.digit[size_t(T[3])] == 0) continue;
      // Its orientation and vertex order from the background grid (graded_background.hpp).
      const uint8_t code = bg.bcc_roles[t];
      if (code >= roles.size()) throw std::logic_error("graded stuffing: a BCC background tetrahedron without its role");
      const BccRole& role = roles[code];
      const int o_id = role.orientation;
      int64_t v[4];
      for (int k = 0; k < 4; ++k) v[k] = T[size_t(role.order[size_t(k)])];
      const int pattern = s.digit[v[0]] + 3 * s.digit[v[1]] + 9 * s.digit[v[2]] + 27 * s.digit[v[3]];
      stencil_tets(
          table, o_id, pattern, two_sides, vmap, v,
          [&](int ed) {
            const SparseLattice::Edge* edge = lat.find_edge(v[bcc::kTetEdgeVertices[ed][0]], v[bcc::kTetEdgeVertices[ed][1]]);
            if (!edge) throw std::logic_error("graded stuffing: a BCC tetrahedron's edge is missing");
            return int64_t(edge->id);
          },
          qz, [&](const std::array<int32_t, 4>& ids, int8_t side, uint8_t surface_faces) { emit(ids, BackgroundKind::BCC, side, at_hull ? uint8_t(0xF) : surface_faces); });
    } else {
      bool positive = false, negative = false;
      for (int32_t v : T) {
        positive |= s.digit[size_t(v)] == 2;
        negative |= s.digit[size_t(v)] == 0;
      }
      if (!two_sides && !positive) continue;
      std::array<int32_t, 4> ids;
      for (int k = 0; k < 4; ++k) ids[k] = vmap.point(T[k]);
      if (!positive && !negative) {  // double-sided: four 0 vertices
        qz.push_back({ids});
        continue;
      }
      // A face whose three vertices lie on the zero-surface (all warped or zero) may be on
      // the boundary, exactly as a stencil's surface face.
      uint8_t mask = 0;
      for (int fc = 0; fc < 4; ++fc) {
        const auto& fv = kTetFaces[fc];
        if (s.digit[size_t(T[fv[0]])] == 1 && s.digit[size_t(T[fv[1]])] == 1 && s.digit[size_t(T[fv[2]])] == 1) mask |= uint8_t(1 << fc);
      }
      emit(ids, bg.kinds[t], positive ? 1 : 2, at_hull ? uint8_t(0xF) : mask);
    }
  }
  st.quadruple_zero_total = int64_t(qz.size());
  resolve_quadruple_zero(f, o, qz, faces, mesh, st);
  extract_boundary(faces, two_sides, mesh, st);
  st.seconds_meshing = seconds_since(t_mesh) + seconds_background;
  st.cpu_seconds_meshing = process_cpu_seconds() - cpu_mesh + cpu_background;
  st.cut_function_evaluations = eval.count() + int64_t(probes.size());
  st.seconds_total = seconds_since(t_start);
  return result;
}

}  // namespace certimesh::stuffing
