// Test support: which tetrahedron of a mesh contains a point (bucket grid + barycentric
// test). Only for tests; O(1) expected per query on meshes of well-shaped tetrahedra.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "mesh/tet_mesh.hpp"

namespace certimesh::test_support {

class PointLocator {
 public:
  explicit PointLocator(const TetMesh& m) : m_(m) {
    if (m.tets.empty()) return;
    lo_ = hi_ = m.vertices[m.tets[0][0]];
    double edge = 0;
    for (const auto& t : m.tets)
      for (int k = 0; k < 4; ++k) {
        const Vec3d& p = m.vertices[t[k]];
        for (int a = 0; a < 3; ++a) lo_[a] = std::min(lo_[a], p[a]), hi_[a] = std::max(hi_[a], p[a]);
        const Vec3d d = p - m.vertices[t[(k + 1) % 4]];
        edge = std::max(edge, std::sqrt(dot(d, d)));
      }
    cell_ = std::max(edge, 1e-9);
    for (int a = 0; a < 3; ++a) n_[a] = std::max(1, int(std::ceil((hi_[a] - lo_[a]) / cell_)) + 1);
    buckets_.assign(size_t(n_[0]) * n_[1] * n_[2], {});
    for (size_t i = 0; i < m.tets.size(); ++i) {
      int blo[3], bhi[3];
      for (int a = 0; a < 3; ++a) {
        double l = 1e300, h = -1e300;
        for (int k = 0; k < 4; ++k) l = std::min(l, m.vertices[m.tets[i][k]][a]), h = std::max(h, m.vertices[m.tets[i][k]][a]);
        blo[a] = cell(a, l);
        bhi[a] = cell(a, h);
      }
      for (int x = blo[0]; x <= bhi[0]; ++x)
        for (int y = blo[1]; y <= bhi[1]; ++y)
          for (int z = blo[2]; z <= bhi[2]; ++z) buckets_[(size_t(z) * n_[1] + y) * n_[0] + x].push_back(int32_t(i));
    }
  }
  // True if p lies in (the closure of) some tetrahedron.
  bool inside(const Vec3d& p) const {
    if (m_.tets.empty()) return false;
    for (int a = 0; a < 3; ++a)
      if (p[a] < lo_[a] || p[a] > hi_[a]) return false;
    for (int32_t i : buckets_[(size_t(cell(2, p.z)) * n_[1] + cell(1, p.y)) * n_[0] + cell(0, p.x)]) {
      const auto& t = m_.tets[i];
      const Vec3d a = m_.vertices[t[0]], b = m_.vertices[t[1]], c = m_.vertices[t[2]], d = m_.vertices[t[3]];
      const double v = orient6(a, b, c, d);
      const double s0 = orient6(p, b, c, d), s1 = orient6(a, p, c, d), s2 = orient6(a, b, p, d), s3 = orient6(a, b, c, p);
      const double eps = -1e-12 * std::fabs(v);
      if (v > 0 ? (s0 >= eps && s1 >= eps && s2 >= eps && s3 >= eps) : (s0 <= -eps && s1 <= -eps && s2 <= -eps && s3 <= -eps)) return true;
    }
    return false;
  }

 private:
  int cell(int a, double v) const { return std::clamp(int((v - lo_[a]) / cell_), 0, n_[a] - 1); }
  const TetMesh& m_;
  Vec3d lo_{}, hi_{};
  double cell_ = 1;
  int n_[3] = {1, 1, 1};
  std::vector<std::vector<int32_t>> buckets_;
};

}  // namespace certimesh::test_support
