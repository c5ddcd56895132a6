#include "meshers/stuffing/graded_lattice.hpp"

namespace certimesh::stuffing {

std::vector<std::pair<int32_t, int32_t>> leaf_edges(const CubeSet& leaves, const LeafPoints& leaf_points) {
  std::vector<std::pair<int32_t, int32_t>> edges;
  edges.reserve(23 * leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i) {
    const auto& p = leaf_points[i];
    for (int k = 0; k < 8; ++k) {
      edges.push_back({p[8], p[size_t(k)]});
      for (int a = 0; a < 3; ++a)
        if (!((k >> a) & 1)) edges.push_back({p[size_t(k)], p[size_t(k | (1 << a))]});
    }
    for (int a = 0; a < 3; ++a) {
      const int32_t n = leaves.find(leaves[i] + axis_vector(a, 1));
      if (n >= 0) edges.push_back({p[8], leaf_points[size_t(n)][8]});
    }
  }
  return edges;
}

LeafLattice leaf_lattice(const CubeSet& leaves, const Vec3d& origin, double h) {
  PointIndex points;
  points.reserve(3 * leaves.size());
  LeafLattice out;
  out.leaf_points.resize(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i)
    for (int k = 0; k < kCubeProbes; ++k) out.leaf_points[i][size_t(k)] = points.insert(cube_probe(leaves[i], k)).first;
  const std::vector<int32_t> rank = zyx_ranks(points.keys());
  std::vector<Vec3i> sorted(points.size());
  for (size_t id = 0; id < points.size(); ++id) sorted[size_t(rank[id])] = points[id];
  for (auto& lp : out.leaf_points)
    for (int32_t& id : lp) id = rank[size_t(id)];
  std::vector<std::pair<int32_t, int32_t>> edges = leaf_edges(leaves, out.leaf_points);
  out.lattice = SparseLattice(std::move(sorted), std::move(edges), origin, h);
  return out;
}

}  // namespace certimesh::stuffing
