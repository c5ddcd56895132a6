#include "meshers/stuffing/graded_lattice.hpp"

#include "meshers/stuffing/sorted_key_cursors.hpp"

#include <stdexcept>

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

LeafLattice leaf_lattice(const CubeSet& leaves, const ProbeValues& probes, const Vec3d& origin, double h, std::vector<int32_t>* probe_ids) {
  // A point's lattice id by its probe id (dense: every probe has one): no hash table, and
  // the look-ups are ProbeValues' brick reads, near one another for a leaf's probes.
  std::vector<int32_t> of_probe(probes.size(), -1);
  std::vector<Vec3i> points;
  std::vector<int32_t> ids;
  points.reserve(3 * leaves.size());
  ids.reserve(points.capacity());
  LeafPoints leaf_points(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i)
    for (int k = 0; k < kCubeProbes; ++k) {
      const Vec3i p = cube_probe(leaves[i], k);
      const int32_t pid = probes.id(p);
      if (pid < 0) throw std::logic_error("leaf_lattice: a leaf probe that was never evaluated");
      int32_t& id = of_probe[size_t(pid)];
      if (id < 0) {
        id = int32_t(points.size());
        points.push_back(p);
        ids.push_back(pid);
      }
      leaf_points[i][size_t(k)] = id;
    }
  of_probe = {};
  // The points in (z, y, x) order, their ids their ranks: the same lattice whatever order
  // the leaves' probes came in.
  LeafLattice out;
  out.leaf_points = std::move(leaf_points);
  const std::vector<int32_t> rank = zyx_ranks(points);
  std::vector<Vec3i> sorted(points.size());
  for (size_t id = 0; id < points.size(); ++id) sorted[size_t(rank[id])] = points[id];
  if (probe_ids) {
    probe_ids->assign(ids.size(), -1);
    for (size_t id = 0; id < ids.size(); ++id) (*probe_ids)[size_t(rank[id])] = ids[id];
  }
  for (auto& lp : out.leaf_points)
    for (int32_t& id : lp) id = rank[size_t(id)];
  const auto nb = leaf_neighbours(leaves, out.leaf_points, sorted.size());
  out.lattice = SparseLattice(std::move(sorted), nb, origin, h);
  return out;
}

}  // namespace certimesh::stuffing
