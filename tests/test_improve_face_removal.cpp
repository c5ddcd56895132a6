// The 2-3 flip: refused on a boundary face and when it does not pay; the new tets keep
// the boundary faces of the old ones.
#include <gtest/gtest.h>

#include "mesh/mesh_quality.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/improve/face_removal.hpp"

using namespace certimesh;
using namespace certimesh::improve;

namespace {

TetMesh bipyramid(double h) {
  TetMesh m;
  m.vertices = {{1, 0, 0}, {-0.5, 0.8660254037844386, 0}, {-0.5, -0.8660254037844386, 0}, {0, 0, h}, {0, 0, -h}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  m.boundary = boundary_faces(m);
  return m;
}

}  // namespace

TEST(ImproveFaceRemoval, FlipsOnlyWhenTheWorstTetGetsBetter) {
  const TetComplex flat = TetComplex::from_mesh(bipyramid(0.3), "flat");
  Operation op;
  ASSERT_TRUE(propose_flip23(flat, 0, flat.local_index(0, 3), OpSettings{}, op));
  EXPECT_EQ(op.new_tets.size(), 3u);
  EXPECT_GT(op.new_worst, op.old_worst);
  // Tall apexes: the two tets are better than any three around the long axis.
  const TetComplex tall = TetComplex::from_mesh(bipyramid(1.5), "tall");
  EXPECT_FALSE(propose_flip23(tall, 0, tall.local_index(0, 3), OpSettings{}, op));
  // A boundary face has no tet across it.
  EXPECT_FALSE(propose_flip23(flat, 0, flat.local_index(0, 0), OpSettings{}, op));
}

TEST(ImproveFaceRemoval, KeepsTheBoundaryAndTheVolume) {
  const TetMesh m = bipyramid(0.3);
  TetComplex c = TetComplex::from_mesh(m, "flat");
  Operation op;
  ASSERT_TRUE(propose_flip23(c, 0, c.local_index(0, 3), OpSettings{}, op));
  ASSERT_TRUE(commit(c, op, nullptr));
  EXPECT_EQ(c.check(), "");
  const MeshQuality before = measure_quality(m), after = measure_quality(c.to_mesh());
  EXPECT_NEAR(after.volume, before.volume, 1e-15);
  EXPECT_EQ(after.boundary_triangles, before.boundary_triangles);
  EXPECT_TRUE(after.boundary_closed_manifold);
  EXPECT_GT(after.dihedral_deg.min, before.dihedral_deg.min);
  // The limits bind: a floor above what the flip reaches refuses it.
  OpSettings strict;
  strict.limits.min_dihedral = after.dihedral_deg.min + 1;
  TetComplex d = TetComplex::from_mesh(m, "flat");
  EXPECT_FALSE(propose_flip23(d, 0, d.local_index(0, 3), strict, op));
}
