// Edge contraction: the link condition (an interior edge between two boundary vertices
// would pinch the domain), interior and boundary contractions that keep the complex valid,
// the volume and the boundary topology.
#include <gtest/gtest.h>

#include "mesh/mesh_quality.hpp"
#include "meshers/improve/contraction.hpp"
#include "support_cube_grid_mesh.hpp"
#include "support_improve.hpp"

using namespace certimesh;
using namespace certimesh::improve;

namespace {

OpSettings any_change() {
  OpSettings s;
  s.min_gain = -10;
  return s;
}

int32_t vertex_at(const TetComplex& c, const Vec3d& p) {
  for (int32_t v = 0; v < c.num_vertices(); ++v)
    if (c.position(v) == p) return v;
  return kNone;
}

}  // namespace

TEST(ImproveContraction, LinkConditionRefusesPinches) {
  const TetComplex cube = TetComplex::from_mesh(cube_grid_mesh(1, 1, 1), "cube");
  // The main diagonal joins two boundary vertices through the inside.
  const int32_t a = vertex_at(cube, {0, 0, 0}), b = vertex_at(cube, {1, 1, 1});
  ASSERT_NE(cube.tet_with_edge(a, b), kNone);
  EXPECT_FALSE(link_condition(cube, a, b));
  Operation op;
  int64_t evals = 0;
  EXPECT_FALSE(propose_contraction(cube, a, b, any_change(), nullptr, op, &evals));
  // A boundary edge of the same cube satisfies it... but contracting it would flatten the
  // cube's corner: the surface bends 90° there.
  const int32_t e = vertex_at(cube, {1, 0, 0});
  EXPECT_TRUE(link_condition(cube, a, e));
  EXPECT_FALSE(propose_contraction(cube, a, e, any_change(), nullptr, op, &evals));
  // Interior edges of a grid satisfy it.
  const TetComplex grid = TetComplex::from_mesh(cube_grid_mesh(3, 3, 3), "grid");
  EXPECT_TRUE(link_condition(grid, vertex_at(grid, {1, 1, 1}), vertex_at(grid, {2, 2, 2})));
}

TEST(ImproveContraction, InteriorContractionKeepsTheComplexAndTheVolume) {
  const TetMesh m = test_support::perturbed_grid(4, 0.2, 3);
  TetComplex c = TetComplex::from_mesh(m, "grid");
  const int32_t a = vertex_at(c, m.vertices[size_t(1 + 5 * (1 + 5 * 1))]);  // grid vertex (1,1,1)
  const int32_t b = vertex_at(c, m.vertices[size_t(2 + 5 * (1 + 5 * 1))]);  // (2,1,1)
  ASSERT_NE(c.tet_with_edge(a, b), kNone);
  EdgeRing r;
  ASSERT_TRUE(c.edge_ring(a, b, c.tet_with_edge(a, b), r));
  Operation op;
  int64_t evals = 0;
  ASSERT_TRUE(propose_contraction(c, a, b, any_change(), nullptr, op, &evals));
  EXPECT_EQ(op.kind, OpKind::Contraction);
  ASSERT_TRUE(commit(c, op, nullptr));
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(c.num_tets(), int64_t(m.tets.size() - r.tets.size()));
  EXPECT_FALSE(c.vertex_alive(b));
  const TetMesh out = c.to_mesh();
  EXPECT_EQ(out.vertices.size(), m.vertices.size() - 1);
  const MeshQuality q = measure_quality(out);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_NEAR(q.volume, 64.0, 1e-9);
  EXPECT_TRUE(q.boundary_closed_manifold);
}

TEST(ImproveContraction, BoundaryContractionOnAFlatFaceKeepsTheSurfaceTopology) {
  TetComplex c = TetComplex::from_mesh(cube_grid_mesh(2, 2, 2), "grid");
  const int32_t a = vertex_at(c, {1, 1, 0}), b = vertex_at(c, {1, 0, 0});
  ASSERT_NE(c.tet_with_edge(a, b), kNone);
  Operation op;
  int64_t evals = 0;
  ASSERT_TRUE(propose_contraction(c, a, b, any_change(), nullptr, op, &evals));
  EXPECT_TRUE(op.boundary_changes);
  ASSERT_TRUE(commit(c, op, nullptr));
  EXPECT_EQ(c.check(), "");
  const MeshQuality q = measure_quality(c.to_mesh());
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_TRUE(q.boundary_closed_manifold);
  EXPECT_EQ(q.boundary_euler_characteristic, 2);
  EXPECT_EQ(q.boundary_mismatch, 0);
  EXPECT_NEAR(q.volume, 8.0, 1e-12);
}
