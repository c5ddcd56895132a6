// The improver's tet complex: adjacency from a mesh, stars and edge rings, replace() and
// its refusals, bad input.
#include <gtest/gtest.h>

#include "geometry/errors.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/improve/tet_complex.hpp"
#include "support_cube_grid_mesh.hpp"
#include "support_improve.hpp"

using namespace certimesh;
using namespace certimesh::improve;

TEST(ImproveTetComplex, BuildsAdjacencyAndRoundTrips) {
  const TetMesh m = cube_grid_mesh(3, 2, 2);
  const TetComplex c = TetComplex::from_mesh(m, "grid");
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(c.num_tets(), int64_t(m.tets.size()));
  const TetMesh back = c.to_mesh();
  EXPECT_EQ(back.tets, m.tets);
  EXPECT_EQ(back.vertices, m.vertices);
  EXPECT_EQ(test_support::tet_geometry(back), test_support::tet_geometry(m));
  const auto q = measure_quality(back);
  EXPECT_EQ(q.boundary_mismatch, 0);
  EXPECT_TRUE(q.boundary_closed_manifold);
  // Boundary flags: the grid's outer vertices exactly.
  for (int32_t v = 0; v < c.num_vertices(); ++v) {
    const Vec3d p = c.position(v);
    const bool outer = p.x == 0 || p.y == 0 || p.z == 0 || p.x == 3 || p.y == 2 || p.z == 2;
    EXPECT_EQ(c.on_boundary(v), outer) << v;
  }
}

TEST(ImproveTetComplex, StarAndEdgeRings) {
  const TetComplex c = TetComplex::from_mesh(test_support::edge_ring_mesh(6), "ring");
  std::vector<int32_t> st;
  c.star(0, st);
  EXPECT_EQ(st.size(), 6u);
  c.star(2, st);
  EXPECT_EQ(st.size(), 2u);
  EdgeRing r;
  // The axis ab lies on no boundary face: its ring is closed.
  ASSERT_TRUE(c.edge_ring(0, 1, c.tet_with_edge(0, 1), r));
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.ring.size(), 6u);
  for (size_t i = 0; i < r.tets.size(); ++i) {
    const Vec3d a = c.position(0), b = c.position(1);
    const Vec3d u = c.position(r.ring[i]), w = c.position(r.ring[(i + 1) % r.ring.size()]);
    EXPECT_GT(orient6(a, b, u, w), 0) << "ring order must make (a, b, u_i, u_i+1) positive";
  }
  // An edge a–u_0 lies on two boundary faces: open ring u_0 … u_m with m = 2 tets.
  ASSERT_TRUE(c.edge_ring(0, 2, c.tet_with_edge(0, 2), r));
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.tets.size(), 2u);
  EXPECT_EQ(r.ring.size(), 3u);
  EXPECT_EQ(c.tet_with_edge(2, 4), kNone);
}

TEST(ImproveTetComplex, ReplaceRetriangulatesAndRefusesMismatchedFaces) {
  // Three tets around the axis: the 3-2 flip by hand, then back.
  TetComplex c = TetComplex::from_mesh(test_support::edge_ring_mesh(3), "ring3");
  const std::vector<int32_t> old{0, 1, 2};
  // Wrong: only one of the two tets — the outer faces would not all be covered.
  const std::vector<Tet> half{{0, 2, 3, 4}};
  EXPECT_FALSE(c.replace(old, half, false));
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(c.num_tets(), 3);
  Tet up{0, 2, 3, 4}, down{1, 4, 3, 2};
  const auto& P = c.positions();
  if (orient6(P[0], P[2], P[3], P[4]) < 0) std::swap(up[2], up[3]), std::swap(down[2], down[3]);
  const std::vector<Tet> two{up, down};
  std::vector<int32_t> created;
  ASSERT_TRUE(c.replace(old, two, false, &created));
  EXPECT_EQ(created.size(), 2u);
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(c.num_tets(), 2);
  EXPECT_EQ(c.tet_with_edge(0, 1), kNone);
  // The generation tells a reused slot from the tet it held before.
  EXPECT_GE(c.generation(created[0]), 2u);
}

TEST(ImproveTetComplex, RejectsInvalidMeshesWithOneLine) {
  TetMesh inverted = cube_grid_mesh(1, 1, 1);
  std::swap(inverted.tets[2][0], inverted.tets[2][1]);
  EXPECT_THROW(TetComplex::from_mesh(inverted, "m"), InputError);
  TetMesh three = cube_grid_mesh(1, 1, 1);
  three.tets.push_back(three.tets[0]);
  try {
    TetComplex::from_mesh(three, "m.vtu");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.vtu"), std::string::npos);
  }
  TetMesh out_of_range = cube_grid_mesh(1, 1, 1);
  out_of_range.tets[0][1] = 99;
  EXPECT_THROW(TetComplex::from_mesh(out_of_range, "m"), InputError);
}
