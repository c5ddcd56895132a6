#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "meshers/stuffing/graded_lattice.hpp"
#include "meshers/stuffing/graded_octree.hpp"

namespace certimesh::stuffing {
namespace {

// The crossing cubes of a sphere of radius 4.3 leaf widths (doubled coordinates), in scan
// order, their probes evaluated in `probes`.
CubeSet sphere_leaves(ProbeValues& probes) {
  CubeSet leaves;
  for (int64_t z = -6; z <= 5; ++z)
    for (int64_t y = -6; y <= 5; ++y)
      for (int64_t x = -6; x <= 5; ++x)
        if (crossing_cube({x, y, z}, probes)) leaves.insert({x, y, z});
  return leaves;
}

// The reference: the leaves' probes numbered in a hash table of their own as they come,
// ranked by (z, y, x) (what leaf_lattice built before it read ProbeValues' ids).
LeafLattice hash_table_lattice(const CubeSet& leaves, const Vec3d& origin, double h) {
  PointIndex points;
  LeafLattice out;
  out.leaf_points.resize(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i)
    for (int k = 0; k < kCubeProbes; ++k) out.leaf_points[i][size_t(k)] = points.insert(cube_probe(leaves[i], k)).first;
  const std::vector<int32_t> rank = zyx_ranks(points.keys());
  std::vector<Vec3i> sorted(points.size());
  for (size_t id = 0; id < points.size(); ++id) sorted[size_t(rank[id])] = points[id];
  for (auto& lp : out.leaf_points)
    for (int32_t& id : lp) id = rank[size_t(id)];
  const auto nb = leaf_neighbours(leaves, out.leaf_points, sorted.size());
  out.lattice = SparseLattice(std::move(sorted), nb, origin, h);
  return out;
}

double sphere(const Vec3i& p) { return double(p.x * p.x + p.y * p.y + p.z * p.z) - 74.0; }

TEST(GradedLattice, LeafLatticeFromProbeIdsIsTheHashTablesLattice) {
  ProbeValues probes(sphere);
  probes.at({40, 40, 40});  // a probe of no leaf: ids among probes and lattice ids differ
  const CubeSet leaves = sphere_leaves(probes);
  ASSERT_GT(leaves.size(), 100u);
  const Vec3d origin{0.25, -0.5, 1.0};
  const LeafLattice a = hash_table_lattice(leaves, origin, 0.1);
  std::vector<int32_t> probe_ids;
  const LeafLattice b = leaf_lattice(leaves, probes, origin, 0.1, &probe_ids);
  ASSERT_EQ(b.lattice.size(), a.lattice.size());
  ASSERT_EQ(b.lattice.edge_count(), a.lattice.edge_count());
  EXPECT_EQ(b.leaf_points, a.leaf_points);
  ASSERT_EQ(probe_ids.size(), size_t(a.lattice.size()));
  for (int64_t i = 0; i < a.lattice.size(); ++i) {
    ASSERT_EQ(b.lattice.coords(i), a.lattice.coords(i)) << i;
    EXPECT_EQ(probes.id(a.lattice.coords(i)), probe_ids[size_t(i)]) << i;
    ASSERT_EQ(b.lattice.degree(i), a.lattice.degree(i)) << i;
    for (int k = 0; k < a.lattice.degree(i); ++k) {
      bool oa = false, ob = false;
      EXPECT_EQ(b.lattice.neighbor_at(i, k), a.lattice.neighbor_at(i, k));
      EXPECT_EQ(b.lattice.edge_at(i, k, &ob), a.lattice.edge_at(i, k, &oa));
      EXPECT_EQ(ob, oa);
    }
  }
}

TEST(GradedLattice, LeafLatticeFromProbeIdsRejectsAProbeNeverEvaluated) {
  ProbeValues probes(sphere);
  CubeSet leaves = sphere_leaves(probes);
  leaves.insert({30, 30, 30});  // its probes were never evaluated
  EXPECT_THROW(leaf_lattice(leaves, probes, {0, 0, 0}, 0.1), std::logic_error);
}

}  // namespace
}  // namespace certimesh::stuffing
