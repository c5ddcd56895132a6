#include "meshers/stuffing/graded_lattice.hpp"

#include "meshers/stuffing/sorted_key_cursors.hpp"

namespace certimesh::stuffing {

std::vector<std::array<int32_t, 14>> leaf_neighbours(const CubeSet& leaves, const LeafPoints& leaf_points, size_t points) {
  std::array<int32_t, 14> none;
  none.fill(-1);
  std::vector<std::array<int32_t, 14>> nb(points, none);
  const auto link = [&nb](int32_t a, int d, int32_t b) {
    nb[size_t(a)][size_t(d)] = b;
    nb[size_t(b)][size_t(bcc::opposite(d))] = a;
  };
  // The red direction from a leaf's centre to its corner k (cube_corner's bits).
  constexpr std::array<int, 8> kToCorner = [] {
    std::array<int, 8> t{};
    for (int k = 0; k < 8; ++k) t[size_t(k)] = bcc::direction_index({(k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1});
    return t;
  }();
  // Leaves in (z, y, x) order: a leaf's nine rows are then near the last leaf's, where by
  // CubeSet id (insertion order) they are scattered, a cache miss each. Every entry gets the
  // one point that way, so the table is the same in any order.
  const std::vector<int32_t> order = zyx_order(leaves.keys());
  std::vector<Vec3i> sorted(order.size());
  for (size_t r = 0; r < order.size(); ++r) sorted[r] = leaves[size_t(order[r])];
  SortedKeyCursors<3> face_neighbour(sorted);  // slot a: the leaf at K + e_a
  for (size_t r = 0; r < order.size(); ++r) {
    const size_t i = size_t(order[r]);
    const auto& p = leaf_points[i];
    for (int k = 0; k < 8; ++k) {
      link(p[8], kToCorner[size_t(k)], p[size_t(k)]);
      for (int a = 0; a < 3; ++a)
        if (!((k >> a) & 1)) link(p[size_t(k)], 2 * a, p[size_t(k | (1 << a))]);  // direction 2a: +2 along axis a
    }
    for (int a = 0; a < 3; ++a) {
      const int32_t n = face_neighbour.find(a, sorted[r] + axis_vector(a, 1));
      if (n >= 0) link(p[8], 2 * a, leaf_points[size_t(order[size_t(n)])][8]);
    }
  }
  return nb;
}

LeafLattice leaf_lattice(const CubeSet& leaves, const Vec3d& origin, double h) {
  PointIndex points;
  points.reserve(3 * leaves.size());
  LeafLattice out;
  out.leaf_points.resize(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i) {
    // The table slots of a leaf two ahead start loading (its misses overlap these).
    if (i + 2 < leaves.size())
      for (int k = 0; k < kCubeProbes; ++k) points.prefetch(cube_probe(leaves[i + 2], k));
    for (int k = 0; k < kCubeProbes; ++k) out.leaf_points[i][size_t(k)] = points.insert(cube_probe(leaves[i], k)).first;
  }
  const std::vector<int32_t> rank = zyx_ranks(points.keys());
  std::vector<Vec3i> sorted(points.size());
  for (size_t id = 0; id < points.size(); ++id) sorted[size_t(rank[id])] = points[id];
  for (auto& lp : out.leaf_points)
    for (int32_t& id : lp) id = rank[size_t(id)];
  const auto nb = leaf_neighbours(leaves, out.leaf_points, sorted.size());
  out.lattice = SparseLattice(std::move(sorted), nb, origin, h);
  return out;
}

}  // namespace certimesh::stuffing
