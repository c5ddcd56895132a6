// Vertex insertion: proposed only when the worst new tet beats the cavity's, and the
// re-coned cavity is a valid complex with the same volume and one more vertex.
#include <gtest/gtest.h>

#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/improve/insertion.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_improve.hpp"
#include "support_stuffing.hpp"

using namespace certimesh;
using namespace certimesh::improve;

TEST(ImproveInsertion, PaysOnSomeBadTetsOfAStuffedMeshAndKeepsTheComplexValid) {
  const auto torus = make_shape("torus(1,0.4)");
  const TetMesh m = stuffing::stuff_uniform(*torus, test_support::row_options(2, 0.15)).mesh;
  TetComplex c = TetComplex::from_mesh(m, "torus");
  const MeshQuality before = measure_quality(m);
  int inserted = 0;
  for (int32_t t = 0; t < c.num_slots() && inserted < 20; ++t) {
    if (!c.alive(t) || tet_quality(c.corners(t), kDefaultBias) > 25 * kPi / 180) continue;
    Operation op;
    if (!propose_insertion(c, t, OpSettings{}, op)) continue;
    EXPECT_GT(op.new_worst, op.old_worst);
    EXPECT_EQ(op.kind, OpKind::Insertion);
    ASSERT_TRUE(commit(c, op, nullptr));
    ++inserted;
  }
  EXPECT_GT(inserted, 0);
  EXPECT_EQ(c.check(), "");
  const MeshQuality after = measure_quality(c.to_mesh());
  EXPECT_EQ(after.vertices, before.vertices + inserted);
  EXPECT_EQ(after.inverted_tetrahedra, 0);
  EXPECT_NEAR(after.volume, before.volume, 1e-12 * before.volume);
  EXPECT_EQ(after.boundary_triangles, before.boundary_triangles);
  EXPECT_TRUE(after.boundary_closed_manifold);
}
