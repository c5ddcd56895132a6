// Edge removal: the ring DP finds the best triangulation (checked against every
// triangulation of the ring polygon), the 3-2 flip undoes the 2-3 flip, the boundary 2-2
// flip keeps the surface's topology.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "mesh/mesh_quality.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/improve/edge_removal.hpp"
#include "meshers/improve/face_removal.hpp"
#include "support_cube_grid_mesh.hpp"
#include "support_improve.hpp"

using namespace certimesh;
using namespace certimesh::improve;

namespace {

using Triangulation = std::vector<std::array<int, 3>>;

// Every triangulation of the polygon i..k (closed by the chord ik).
std::vector<Triangulation> triangulations(int i, int k) {
  if (k - i < 2) return {Triangulation{}};
  std::vector<Triangulation> out;
  for (int j = i + 1; j < k; ++j)
    for (const auto& l : triangulations(i, j))
      for (const auto& r : triangulations(j, k)) {
        Triangulation t = l;
        t.insert(t.end(), r.begin(), r.end());
        t.push_back({i, j, k});
        out.push_back(t);
      }
  return out;
}

// OpSettings that accept any valid retriangulation, better or not: the DP then returns the
// best of all of them.
OpSettings any_change() {
  OpSettings s;
  s.min_gain = -10;
  return s;
}

}  // namespace

TEST(ImproveEdgeRemoval, RingDynamicProgramFindsTheBestTriangulation) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  for (int m = 3; m <= 8; ++m)
    for (int trial = 0; trial < 6; ++trial) {
      TetMesh mesh = test_support::edge_ring_mesh(m, 1.0, 0.8 + 0.1 * trial, 0.3 * trial);
      for (size_t v = 2; v < mesh.vertices.size(); ++v) mesh.vertices[v].z += jitter(rng) * 0.5, mesh.vertices[v].x += jitter(rng) * 0.3;
      bool valid = true;
      for (const auto& t : mesh.tets)
        valid = valid && orient6(mesh.vertices[size_t(t[0])], mesh.vertices[size_t(t[1])], mesh.vertices[size_t(t[2])], mesh.vertices[size_t(t[3])]) > 0;
      if (!valid) continue;
      const TetComplex c = TetComplex::from_mesh(mesh, "ring");
      EdgeRing r;
      ASSERT_TRUE(c.edge_ring(0, 1, c.tet_with_edge(0, 1), r));
      // Brute force: the best worst-quality over all triangulations whose tets are valid.
      const Vec3d a = c.position(0), b = c.position(1);
      double best = -INFINITY;
      for (const auto& tri : triangulations(0, m - 1)) {
        double worst = INFINITY;
        for (const auto& t : tri) {
          const std::array<Vec3d, 4> ta{a, c.position(r.ring[size_t(t[0])]), c.position(r.ring[size_t(t[1])]), c.position(r.ring[size_t(t[2])])};
          const std::array<Vec3d, 4> tb{b, c.position(r.ring[size_t(t[2])]), c.position(r.ring[size_t(t[1])]), c.position(r.ring[size_t(t[0])])};
          worst = std::min({worst, admissible(ta, 0, kNoBounds) ? tet_quality(ta, kDefaultBias) : -INFINITY,
                            admissible(tb, 0, kNoBounds) ? tet_quality(tb, kDefaultBias) : -INFINITY});
        }
        best = std::max(best, worst);
      }
      Operation op;
      const bool found = propose_edge_removal(c, 0, 1, c.tet_with_edge(0, 1), any_change(), op);
      if (!(best > -INFINITY)) {
        EXPECT_FALSE(found) << "m " << m;
        continue;
      }
      ASSERT_TRUE(found) << "m " << m << " trial " << trial;
      EXPECT_NEAR(op.new_worst, best, 1e-12) << "m " << m;
      EXPECT_EQ(op.new_tets.size(), size_t(2 * (m - 2)));
      EXPECT_EQ(op.kind, m == 3 ? OpKind::Flip32 : m == 4 ? OpKind::Flip44 : OpKind::EdgeRemoval);
      TetComplex d = c;
      ASSERT_TRUE(commit(d, op, nullptr));
      EXPECT_EQ(d.check(), "");
      EXPECT_NEAR(measure_quality(d.to_mesh()).volume, measure_quality(mesh).volume, 1e-12);
      EXPECT_EQ(d.tet_with_edge(0, 1), kNone);
    }
}

TEST(ImproveEdgeRemoval, ImprovesOnlyWhenTheWorstTetGetsBetter) {
  // Three tets around a long axis: the 3-2 flip pays. With the axis short it does not.
  const TetComplex good = TetComplex::from_mesh(test_support::edge_ring_mesh(3, 1.0, 1.0), "ring");
  Operation op;
  ASSERT_TRUE(propose_edge_removal(good, 0, 1, good.tet_with_edge(0, 1), OpSettings{}, op));
  EXPECT_GT(op.new_worst, op.old_worst);
  const TetComplex flat = TetComplex::from_mesh(test_support::edge_ring_mesh(3, 1.0, 0.15), "flat ring");
  EXPECT_FALSE(propose_edge_removal(flat, 0, 1, flat.tet_with_edge(0, 1), OpSettings{}, op));
}

TEST(ImproveEdgeRemoval, ThreeTwoFlipUndoesTwoThreeFlip) {
  // Two flat tets on an equilateral face: the 2-3 flip makes three better ones.
  TetMesh m;
  m.vertices = {{1, 0, 0}, {-0.5, 0.8660254037844386, 0}, {-0.5, -0.8660254037844386, 0}, {0.05, 0.02, 0.3}, {-0.03, 0.01, -0.3}};
  m.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}};
  m.boundary = boundary_faces(m);
  TetComplex c = TetComplex::from_mesh(m, "bipyramid");
  Operation op;
  int face = c.local_index(0, 3);
  ASSERT_TRUE(propose_face_removal(c, 0, face, OpSettings{}, op));
  EXPECT_EQ(op.kind, OpKind::Flip23);
  EXPECT_GT(op.new_worst, op.old_worst);
  ASSERT_TRUE(commit(c, op, nullptr));
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(c.num_tets(), 3);
  const int32_t t = c.tet_with_edge(3, 4);
  ASSERT_NE(t, kNone);
  // Back: the ring of 3-4 has one triangulation, the original face.
  Operation back;
  ASSERT_TRUE(propose_edge_removal(c, 3, 4, t, any_change(), back));
  EXPECT_EQ(back.kind, OpKind::Flip32);
  EXPECT_NEAR(back.new_worst, op.old_worst, 1e-12);
  ASSERT_TRUE(commit(c, back, nullptr));
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(test_support::tet_geometry(c.to_mesh()), test_support::tet_geometry(m));
}

TEST(ImproveEdgeRemoval, BoundaryTwoTwoFlipKeepsTheSurfaceTopology) {
  const TetMesh m = cube_grid_mesh(1, 1, 1);
  TetComplex c = TetComplex::from_mesh(m, "cube");
  // The bottom face's diagonal (0,0,0)–(1,1,0): two tets, two boundary triangles.
  const int32_t a = 0, b = 3;
  ASSERT_EQ(c.position(b), (Vec3d{1, 1, 0}));
  Operation op;
  ASSERT_TRUE(propose_edge_removal(c, a, b, c.tet_with_edge(a, b), any_change(), op));
  EXPECT_EQ(op.kind, OpKind::BoundaryFlip22);
  EXPECT_TRUE(op.boundary_changes);
  EXPECT_EQ(op.volume_change, 0);  // the four corners are coplanar
  ASSERT_TRUE(commit(c, op, nullptr));
  EXPECT_EQ(c.check(), "");
  EXPECT_EQ(c.tet_with_edge(a, b), kNone);
  EXPECT_NE(c.tet_with_edge(1, 2), kNone);  // the other diagonal
  const MeshQuality q = measure_quality(c.to_mesh());
  EXPECT_TRUE(q.boundary_closed_manifold);
  EXPECT_EQ(q.boundary_euler_characteristic, 2);
  EXPECT_EQ(q.boundary_mismatch, 0);
  EXPECT_NEAR(q.volume, 1.0, 1e-15);
  // Refused where the surface bends (a cube edge): the edge (0,0,0)–(1,0,0) is on two faces at 90°.
  EXPECT_FALSE(propose_edge_removal(c, 0, 1, c.tet_with_edge(0, 1), any_change(), op));
}
