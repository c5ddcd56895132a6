// Face removal: the 2-3 flip refused on a boundary face and when it does not pay, the new
// tets keeping the old boundary faces; multi-face removal as the inverse of edge removal.
#include <gtest/gtest.h>

#include "mesh/mesh_quality.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/improve/edge_removal.hpp"
#include "meshers/improve/face_removal.hpp"
#include "support_improve.hpp"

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
  ASSERT_TRUE(propose_face_removal(flat, 0, flat.local_index(0, 3), OpSettings{}, op));
  EXPECT_EQ(op.new_tets.size(), 3u);
  EXPECT_GT(op.new_worst, op.old_worst);
  // Tall apexes: the two tets are better than any three around the long axis.
  const TetComplex tall = TetComplex::from_mesh(bipyramid(1.5), "tall");
  EXPECT_FALSE(propose_face_removal(tall, 0, tall.local_index(0, 3), OpSettings{}, op));
  // A boundary face has no tet across it.
  EXPECT_FALSE(propose_face_removal(flat, 0, flat.local_index(0, 0), OpSettings{}, op));
}

TEST(ImproveFaceRemoval, KeepsTheBoundaryAndTheVolume) {
  const TetMesh m = bipyramid(0.3);
  TetComplex c = TetComplex::from_mesh(m, "flat");
  Operation op;
  ASSERT_TRUE(propose_face_removal(c, 0, c.local_index(0, 3), OpSettings{}, op));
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
  EXPECT_FALSE(propose_face_removal(d, 0, d.local_index(0, 3), strict, op));
}

TEST(ImproveFaceRemoval, MultiFaceRemovalUndoesEdgeRemoval) {
  // Four tets around an axis; removing the axis leaves two faces sandwiched between its
  // ends, and removing those two faces brings the four tets back.
  const TetMesh m = [] {
    TetMesh r;
    r.vertices = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    r.tets = {{0, 1, 2, 3}, {0, 1, 3, 4}, {0, 1, 4, 5}, {0, 1, 5, 2}};
    for (auto& t : r.tets)
      if (orient6(r.vertices[size_t(t[0])], r.vertices[size_t(t[1])], r.vertices[size_t(t[2])], r.vertices[size_t(t[3])]) < 0) std::swap(t[2], t[3]);
    r.boundary = boundary_faces(r);
    return r;
  }();
  TetComplex c = TetComplex::from_mesh(m, "octahedron");
  OpSettings any;
  any.min_gain = -10;
  Operation op;
  ASSERT_TRUE(propose_edge_removal(c, 0, 1, c.tet_with_edge(0, 1), any, op));
  ASSERT_TRUE(commit(c, op, nullptr));
  ASSERT_EQ(c.num_tets(), 4);
  ASSERT_EQ(c.tet_with_edge(0, 1), kNone);
  // A tet with apex 0 whose face opposite 0 has vertex 1's tet across it.
  bool done = false;
  for (int32_t t = 0; t < c.num_slots() && !done; ++t) {
    if (!c.alive(t) || c.local_index(t, 0) < 0) continue;
    Operation back;
    ASSERT_TRUE(propose_face_removal(c, t, c.local_index(t, 0), any, back));
    EXPECT_EQ(back.kind, OpKind::MultiFaceRemoval);
    EXPECT_EQ(back.old_tets.size(), 4u);
    EXPECT_EQ(back.new_tets.size(), 4u);
    ASSERT_TRUE(commit(c, back, nullptr));
    done = true;
  }
  ASSERT_TRUE(done);
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(test_support::tet_geometry(c.to_mesh()), test_support::tet_geometry(m));
}
