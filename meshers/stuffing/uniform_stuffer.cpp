#include "meshers/stuffing/uniform_stuffer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <unistd.h>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/process_cpu_clock.hpp"
#include "meshers/stuffing/quadruple_zero.hpp"
#include "meshers/stuffing/stencil_output.hpp"

namespace certimesh::stuffing {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 8e9;
}

// The grid: the function's bounds (or the user's box), in doubled coordinates, padded so
// that every point of the region is at least kMargin from the border.
LatticeState make_state(const CutFunction& f, const StuffingOptions& o) {
  const Box3 b = o.box ? Box3{o.box->first, o.box->second} : f.bounds();
  const auto [lo, hi] = snapped_box(b.lo, b.hi, o.origin, o.spacing);
  LatticeState s;
  const int64_t pad = 2 * (LatticeGrid::kMargin + 1);
  Vec3i glo{lo.x - pad, lo.y - pad, lo.z - pad}, n;
  for (int a = 0; a < 3; ++a) n[a] = (hi[a] + pad - glo[a]) / 2 + 1;
  const double points = 2.0 * double(n.x) * double(n.y) * double(n.z);
  const double bytes = points * (8 + 1 + 4 + 4 + 4 * bcc::kOwnedDirections);
  const double limit = o.memory_limit_bytes > 0 ? o.memory_limit_bytes : 0.8 * physical_memory();
  if (bytes > limit || points > 2e9)
    throw InputError("a grid of " + std::to_string(int64_t(points)) + " lattice points (" + std::to_string(n.x) + "×" +
                     std::to_string(n.y) + "×" + std::to_string(n.z) + " cells at spacing " + std::to_string(o.spacing) +
                     ") needs about " + std::to_string(int64_t(bytes / 1e6)) + " MB, more than the " +
                     std::to_string(int64_t(limit / 1e6)) + " MB this machine allows");
  s.grid = LatticeGrid(glo, n, o.origin, o.spacing);
  s.region_is_clip = o.box.has_value();
  s.region_lo = lo;
  s.region_hi = hi;
  if (!o.box) {  // the whole interior: positive points must stay inside the bounds
    for (int a = 0; a < 3; ++a) {
      s.region_lo[a] = glo[a] + 2 * LatticeGrid::kMargin;
      s.region_hi[a] = glo[a] + 2 * (n[a] - 1 - LatticeGrid::kMargin);
    }
  }
  const size_t N = size_t(s.grid.size());
  s.value.assign(N, std::nan(""));
  s.digit.assign(N, kNotInP);
  s.edge_cut.assign(N * bcc::kOwnedDirections, -1);
  s.warped_to.assign(N, -1);
  return s;
}

// A point with a grid neighbour outside the evaluated region: tetrahedra through it can
// have faces on the hull of the meshed box.
bool near_region_border(const LatticeState& s, int64_t i) {
  const Vec3i p = s.grid.coords(i);
  for (int a = 0; a < 3; ++a)
    if (p[a] - 2 < s.region_lo[a] || p[a] + 2 > s.region_hi[a]) return true;
  return false;
}

}  // namespace

StuffingResult stuff_uniform(const CutFunction& f, const StuffingOptions& o, const StencilTable& table) {
  validate(o);
  const auto t_start = std::chrono::steady_clock::now();
  StuffingResult result;
  StuffingStats& st = result.stats;
  TetMesh& mesh = result.mesh;
  st.stencil_fingerprint = table.fingerprint_hex();

  LatticeState s = make_state(f, o);
  Evaluator eval(f);
  st.domain_search = find_domain(s, eval, o.search == DomainSearch::Scan || o.double_sided, o.cut != CutMethod::Linear);
  compute_cut_points(s, eval, o.cut == CutMethod::Linear, o.bisection_tolerance);
  st.cut_points = int64_t(s.cuts.size());
  for (int64_t i = 0; i < s.grid.size(); ++i) st.lattice_points += s.in_p(i);
  st.seconds_cut_function = seconds_since(t_start);
  const auto t_mesh = std::chrono::steady_clock::now();
  const double cpu_mesh = process_cpu_seconds();

  const WarpStats ws = warp_lattice(s, warping_rule(o), o.order_first);
  st.warped_positive = ws.warped_positive;
  st.warped_negative = ws.warped_negative;

  // Step 4: stencils for every BCC tetrahedron with a + vertex (with double_sided, the
  // sign-swapped stencils for every one with a − vertex too).
  OutputVertices<LatticeGrid> vmap(s, s.grid, mesh.vertices);
  std::vector<QuadrupleZeroCandidate> qz;
  std::vector<SurfaceFace> faces;  // faces whose vertices all lie on the zero-surface
  const LatticeGrid& g = s.grid;
  const Vec3i n = g.dims();
  const bool two_sides = o.double_sided;
  for (int64_t z = 1; z < n.z - 1; ++z)
    for (int64_t y = 1; y < n.y - 1; ++y)
      for (int64_t x = 1; x < n.x - 1; ++x) {
        const int64_t anchor = (z * n.y + y) * n.x + x;
        if (!s.in_p(anchor)) continue;  // vertex 0 of all 12 tetrahedra
        for (int o_id = 0; o_id < 12; ++o_id) {
          const LatticeGrid::TetLookup& L = g.tet(o_id);
          int64_t v[4];
          uint8_t d[4];
          bool complete = true;
          for (int k = 0; k < 4; ++k) {
            v[k] = anchor + L.vertex[k];
            d[k] = s.digit[v[k]];
            complete &= d[k] != kNotInP;
          }
          if (!complete) continue;
          const int pattern = d[0] + 3 * d[1] + 9 * d[2] + 27 * d[3];
          bool at_hull = false;
          if (two_sides)
            for (int k = 0; k < 4 && !at_hull; ++k) at_hull = near_region_border(s, v[k]);
          stencil_tets(
              table, o_id, pattern, two_sides, vmap, v, [&](int ed) { return v[L.edge_owner[ed]] * bcc::kOwnedDirections + L.edge_slot[ed]; }, qz,
              [&](const std::array<int32_t, 4>& ids, int8_t side, uint8_t surface_faces) {
                const int32_t tid = int32_t(mesh.tets.size());
                mesh.tets.push_back(ids);
                if (two_sides) mesh.tet_region.push_back(side);
                // Double-sided: region 1's boundary also runs along the box, so tetrahedra
                // at the box's hull contribute every face.
                const uint8_t mask = at_hull ? uint8_t(0xF) : surface_faces;
                for (int fc = 0; fc < 4; ++fc)
                  if (mask >> fc & 1) faces.push_back(make_surface_face(ids, fc, tid, side));
              });
        }
      }
  st.quadruple_zero_total = int64_t(qz.size());
  resolve_quadruple_zero(f, o, qz, faces, mesh, st);
  extract_boundary(faces, two_sides, mesh, st);
  st.seconds_meshing = seconds_since(t_mesh);
  st.cpu_seconds_meshing = process_cpu_seconds() - cpu_mesh;
  st.cut_function_evaluations = eval.count();
  st.seconds_total = seconds_since(t_start);
  return result;
}

}  // namespace certimesh::stuffing
