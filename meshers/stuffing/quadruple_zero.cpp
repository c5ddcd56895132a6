#include "meshers/stuffing/quadruple_zero.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"

namespace certimesh::stuffing {
namespace {

bool within(double v, double lo, double hi) {
  return (std::isnan(lo) || v >= lo) && (std::isnan(hi) || v <= hi);
}

// Per region, the owners of the face `key` among faces[0, n_sorted) (sorted by key: the
// regular, non-quadruple-zero tetrahedra's faces).
std::array<int, 3> owners(const std::vector<SurfaceFace>& faces, size_t n_sorted, const std::array<int32_t, 3>& key) {
  std::array<int, 3> count{0, 0, 0};
  SurfaceFace probe{};
  probe.key = key;
  const auto end = faces.begin() + ptrdiff_t(n_sorted);
  for (auto it = std::lower_bound(faces.begin(), end, probe); it != end && it->key == key; ++it) ++count[it->region];
  return count;
}

}  // namespace

SurfaceFace make_surface_face(const std::array<int32_t, 4>& t, int face, int32_t tet_id, int8_t region) {
  const auto& f = kTetFaces[face];
  SurfaceFace s;
  s.oriented = {t[f[0]], t[f[1]], t[f[2]]};
  s.key = s.oriented;
  std::sort(s.key.begin(), s.key.end());
  s.tet = tet_id;
  s.region = region;
  return s;
}

void resolve_quadruple_zero(const CutFunction& f, const StuffingOptions& o, const std::vector<QuadrupleZeroCandidate>& qz,
                            std::vector<SurfaceFace>& faces, TetMesh& mesh, StuffingStats& st) {
  if (qz.empty()) return;
  // The regular tetrahedra's faces, sorted, stay the front of `faces` (the kept ones are
  // appended after them and merged in at the end), so no copy of them is made.
  std::sort(faces.begin(), faces.end());
  const size_t n_regular = faces.size();

  std::optional<AngleBounds> bounds = o.heuristic_bounds;
  if (!bounds && o.alpha_row) bounds = published_bounds(*o.alpha_row);

  const auto& P = mesh.vertices;
  const auto keep = [&](const QuadrupleZeroCandidate& c, int8_t region) {
    const int32_t tid = int32_t(mesh.tets.size());
    mesh.tets.push_back(c.v);
    if (o.double_sided) mesh.tet_region.push_back(region);
    for (int fc = 0; fc < 4; ++fc) faces.push_back(make_surface_face(c.v, fc, tid, region));
    ++st.quadruple_zero_kept;
  };
  // Positively oriented, dihedral and plane angles within the bounds, and the plane angles
  // of every face that no regular tetrahedron covers (it would be exposed) within the
  // exposed bounds.
  const auto good = [&](const QuadrupleZeroCandidate& c, const std::array<int, 4>& covered) {
    if (!bounds) return false;
    const Vec3d a = P[c.v[0]], b = P[c.v[1]], cc = P[c.v[2]], d = P[c.v[3]];
    if (!(orient6(a, b, cc, d) > 0)) return false;
    const std::array<Vec3d, 4> p{a, b, cc, d};
    for (const auto& e : kTetEdges)
      if (!within(dihedral_deg(p[e[0]], p[e[1]], p[e[2]], p[e[3]]), bounds->min_dihedral, bounds->max_dihedral)) return false;
    for (int fc = 0; fc < 4; ++fc) {
      const auto& fv = kTetFaces[fc];
      for (int k = 0; k < 3; ++k) {
        const double ang = plane_deg(p[fv[k]], p[fv[(k + 1) % 3]], p[fv[(k + 2) % 3]]);
        if (!within(ang, bounds->min_plane, bounds->max_plane)) return false;
        if (!covered[fc] && !within(ang, bounds->min_exposed_plane, bounds->max_exposed_plane)) return false;
      }
    }
    return true;
  };
  const auto centroid_inside = [&](const QuadrupleZeroCandidate& c) {
    const Vec3d m = 0.25 * (P[c.v[0]] + P[c.v[1]] + P[c.v[2]] + P[c.v[3]]);
    return f.value(m) >= 0;
  };

  for (const auto& c : qz) {
    std::array<int, 4> inside{}, outside{};
    for (int fc = 0; fc < 4; ++fc) {
      const SurfaceFace sf = make_surface_face(c.v, fc, 0, 0);
      const auto cnt = owners(faces, n_regular, sf.key);
      inside[fc] = cnt[1];
      outside[fc] = cnt[2];
    }
    const int n_in = int(std::count_if(inside.begin(), inside.end(), [](int v) { return v > 0; }));
    const int n_out = int(std::count_if(outside.begin(), outside.end(), [](int v) { return v > 0; }));
    if (o.double_sided) {
      // Every one is kept, on exactly one side.
      int8_t side = n_out == 0 && n_in > 0 ? 1 : (n_in == 0 && n_out > 0 ? 2 : (centroid_inside(c) ? 1 : 2));
      keep(c, side);
      continue;
    }
    switch (o.quadruple_zero) {
      case QuadrupleZero::Discard:
        break;
      case QuadrupleZero::Keep:
        keep(c, 1);
        break;
      case QuadrupleZero::Detect:
        if (good(c, inside)) ++st.quadruple_zero_good;
        break;
      case QuadrupleZero::Heuristic:
        if (!good(c, inside)) break;
        ++st.quadruple_zero_good;
        if (n_in == 4 || (n_in > 0 && centroid_inside(c))) keep(c, 1);
        break;
    }
  }
  // Sorted as a whole again (extract_boundary then needs no sort of its own).
  std::sort(faces.begin() + ptrdiff_t(n_regular), faces.end());
  std::inplace_merge(faces.begin(), faces.begin() + ptrdiff_t(n_regular), faces.end());
  if (o.quadruple_zero == QuadrupleZero::Heuristic && !bounds && !o.double_sided)
    st.notes.push_back("quadruple-zero heuristic: no angle bounds for custom alpha (pass --qz-bounds); all discarded");
  if (o.quadruple_zero == QuadrupleZero::Detect && st.quadruple_zero_good > 0)
    st.notes.push_back(std::to_string(st.quadruple_zero_good) +
                       " quadruple-zero tetrahedra of good quality were discarded: the lattice is too coarse to resolve the surface; try a smaller spacing");
}

void extract_boundary(std::vector<SurfaceFace>& faces, bool two_sides, TetMesh& mesh, StuffingStats& st) {
  // Sorted by key (resolve_quadruple_zero leaves them so). What follows reads of a group
  // of equal keys only its size and its one region-1 face, so the order within a group
  // (which std::sort leaves open) does not matter.
  if (!std::is_sorted(faces.begin(), faces.end())) std::sort(faces.begin(), faces.end());
  for (size_t i = 0; i < faces.size();) {
    size_t j = i;
    int in_region1 = 0;
    size_t last1 = i;
    while (j < faces.size() && faces[j].key == faces[i].key) {
      if (faces[j].region == 1) {
        ++in_region1;
        last1 = j;
      }
      ++j;
    }
    if (j - i > 2) ++st.nonconforming_faces;
    if (in_region1 == 1 && (two_sides || j - i == 1)) mesh.boundary.push_back(faces[last1].oriented);
    i = j;
  }
}

}  // namespace certimesh::stuffing
