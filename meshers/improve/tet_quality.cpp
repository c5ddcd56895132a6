#include "meshers/improve/tet_quality.hpp"

#include <algorithm>

#include "geometry/exact_orientation.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh::improve {
namespace {

// Outward normals (length = twice the face area) of the faces opposite each corner.
std::array<Vec3d, 4> face_normals(const std::array<Vec3d, 4>& p) {
  std::array<Vec3d, 4> n;
  for (int i = 0; i < 4; ++i) {
    const auto& f = kTetFaces[size_t(i)];
    n[size_t(i)] = cross(p[size_t(f[1])] - p[size_t(f[0])], p[size_t(f[2])] - p[size_t(f[0])]);
  }
  return n;
}

bool within(double v, double lo, double hi) { return !(v < lo) && !(v > hi); }  // NaN limits do not bind

}  // namespace

DihedralRange dihedral_range(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) {
  const std::array<Vec3d, 4> p{a, b, c, d};
  if (!(orient6(a, b, c, d) > 0)) return {0, kPi};
  const auto n = face_normals(p);
  std::array<double, 4> inv;
  for (int i = 0; i < 4; ++i) inv[size_t(i)] = 1.0 / std::sqrt(dot(n[size_t(i)], n[size_t(i)]));
  double cmax = -1, cmin = 1;
  for (const auto& e : kTetEdges) {
    // The faces through edge (e0, e1) are those opposite e2 and e3.
    const double cs = -dot(n[size_t(e[2])], n[size_t(e[3])]) * inv[size_t(e[2])] * inv[size_t(e[3])];
    cmax = std::max(cmax, cs);
    cmin = std::min(cmin, cs);
  }
  return {std::acos(std::clamp(cmax, -1.0, 1.0)), std::acos(std::clamp(cmin, -1.0, 1.0))};
}

double tet_quality(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, double bias) {
  if (!(orient6(a, b, c, d) > 0)) return -1;
  return biased_quality(dihedral_range(a, b, c, d), bias);
}

void dihedral_gradients(const std::array<Vec3d, 4>& p, int moving, std::array<double, 6>& angle, std::array<Vec3d, 6>& grad) {
  const auto n = face_normals(p);
  std::array<double, 4> nn;
  for (int i = 0; i < 4; ++i) nn[size_t(i)] = dot(n[size_t(i)], n[size_t(i)]);
  for (size_t k = 0; k < 6; ++k) {
    const auto& e = kTetEdges[k];
    const int i = e[0], j = e[1], wc = e[2], wd = e[3];
    const double cs = -dot(n[size_t(wc)], n[size_t(wd)]) / std::sqrt(nn[size_t(wc)] * nn[size_t(wd)]);
    angle[k] = std::acos(std::clamp(cs, -1.0, 1.0));
    // Moving wing c off its face (i, j, c) — the face opposite d — turns that face about the
    // edge: dθ/dc = |e| N_d / |N_d|², N_d the face's outward normal (twice its area long).
    const Vec3d ev = p[size_t(j)] - p[size_t(i)];
    const double len = std::sqrt(dot(ev, ev));
    const Vec3d gc = (len / nn[size_t(wd)]) * n[size_t(wd)];
    const Vec3d gd = (len / nn[size_t(wc)]) * n[size_t(wc)];
    if (moving == wc) {
      grad[k] = gc;
    } else if (moving == wd) {
      grad[k] = gd;
    } else {
      // The edge's ends share the wings' gradients by where the wings project on the edge
      // (translations and rotations leave θ unchanged).
      const double l2 = dot(ev, ev);
      const double sc = dot(p[size_t(wc)] - p[size_t(i)], ev) / l2, sd = dot(p[size_t(wd)] - p[size_t(i)], ev) / l2;
      grad[k] = moving == i ? -1.0 * ((1 - sc) * gc + (1 - sd) * gd) : -1.0 * (sc * gc + sd * gd);
    }
  }
}

bool exposed_face_admissible(const Vec3d& a, const Vec3d& b, const Vec3d& c, const AngleBounds& l) {
  if (std::isnan(l.min_exposed_plane) && std::isnan(l.max_exposed_plane)) return true;
  const Vec3d v[3] = {a, b, c};
  for (int k = 0; k < 3; ++k)
    if (!within(plane_deg(v[k], v[(k + 1) % 3], v[(k + 2) % 3]), l.min_exposed_plane, l.max_exposed_plane)) return false;
  return true;
}

bool admissible(const std::array<Vec3d, 4>& p, unsigned boundary_faces, const AngleBounds& l) {
  if (orient3d_sign(p[0], p[1], p[2], p[3]) <= 0) return false;
  if (!std::isnan(l.min_dihedral) || !std::isnan(l.max_dihedral))
    for (const auto& e : kTetEdges)
      if (!within(dihedral_deg(p[size_t(e[0])], p[size_t(e[1])], p[size_t(e[2])], p[size_t(e[3])]), l.min_dihedral, l.max_dihedral)) return false;
  const bool plane = !std::isnan(l.min_plane) || !std::isnan(l.max_plane);
  for (int i = 0; i < 4; ++i) {
    const auto& f = kTetFaces[size_t(i)];
    const Vec3d& a = p[size_t(f[0])];
    const Vec3d& b = p[size_t(f[1])];
    const Vec3d& c = p[size_t(f[2])];
    if (plane) {
      const Vec3d v[3] = {a, b, c};
      for (int k = 0; k < 3; ++k)
        if (!within(plane_deg(v[k], v[(k + 1) % 3], v[(k + 2) % 3]), l.min_plane, l.max_plane)) return false;
    }
    if ((boundary_faces >> i & 1u) && !exposed_face_admissible(a, b, c, l)) return false;
  }
  return true;
}

}  // namespace certimesh::improve
