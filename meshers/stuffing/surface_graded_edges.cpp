#include "meshers/stuffing/surface_graded_edges.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/tet_measures.hpp"

namespace certimesh::stuffing {

SurfaceGradedEdges::SurfaceGradedEdges(std::vector<Vec3i> vertices, const std::vector<std::array<int32_t, 4>>& tets, const Vec3d& origin, double h)
    : points_(std::move(vertices)), origin_(origin), h_(h) {
  const size_t n = points_.size();
  std::vector<std::vector<int32_t>> nb(n);
  for (const auto& t : tets)
    for (const auto& e : kTetEdges) {
      nb[size_t(t[size_t(e[0])])].push_back(t[size_t(e[1])]);
      nb[size_t(t[size_t(e[1])])].push_back(t[size_t(e[0])]);
    }
  shortest2_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    auto& l = nb[i];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    first_.push_back(first_.back() + int64_t(l.size()));
    int64_t m = -1;
    for (int32_t j : l) {
      const Vec3i d = points_[size_t(j)] - points_[i];
      const int64_t q = d.x * d.x + d.y * d.y + d.z * d.z;
      if (m < 0 || q < m) m = q;
    }
    shortest2_[i] = m;
  }
  to_.resize(size_t(first_.back()));
  id_.assign(to_.size(), -1);
  for (size_t i = 0; i < n; ++i)
    std::copy(nb[i].begin(), nb[i].end(), to_.begin() + first_[i]);
  for (size_t i = 0; i < n; ++i)
    for (int64_t k = first_[i]; k < first_[i + 1]; ++k) {
      const int32_t j = to_[size_t(k)];
      if (size_t(j) < i) continue;
      id_[size_t(k)] = int32_t(edge_count_++);
      const auto b = to_.begin() + first_[size_t(j)], e = to_.begin() + first_[size_t(j) + 1];
      id_[size_t(std::lower_bound(b, e, int32_t(i)) - to_.begin())] = id_[size_t(k)];
    }
}

double SurfaceGradedEdges::length_at(int64_t i, int k) const {
  const Vec3i d = points_[size_t(neighbor_at(i, k))] - points_[size_t(i)];
  return 0.5 * h_ * std::sqrt(double(d.x * d.x + d.y * d.y + d.z * d.z));
}

int64_t SurfaceGradedEdges::edge_id(int64_t i, int64_t j) const {
  const auto b = to_.begin() + first_[size_t(i)], e = to_.begin() + first_[size_t(i) + 1];
  const auto it = std::lower_bound(b, e, int32_t(j));
  return it != e && *it == j ? id_[size_t(it - to_.begin())] : -1;
}

int64_t SurfaceGradedEdges::lookup(const Vec3i& p) const {
  if (index_.size() == 0 && !points_.empty()) index_ = PointIndex(points_.begin(), points_.end());
  return index_.find(p);
}

}  // namespace certimesh::stuffing
