// A flip with a vertex move: proposed only when the worst tet of the whole change beats the
// worst of everything it removes, and committed it leaves a valid complex with the same
// vertices, volume and boundary; on a stuffed mesh it pays where the plain flips do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/improve/edge_removal.hpp"
#include "meshers/improve/face_removal.hpp"
#include "meshers/improve/flip_with_move.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_stuffing.hpp"

using namespace certimesh;
using namespace certimesh::improve;

TEST(ImproveFlipWithMove, PaysWherePlainFlipsDoNotAndKeepsTheComplexValid) {
  const auto sphere = make_shape("sphere(1)");
  const TetMesh m = stuffing::stuff_uniform(*sphere, test_support::row_options(2, 0.15)).mesh;
  TetComplex c = TetComplex::from_mesh(m, "sphere");
  const MeshQuality before = measure_quality(m);
  const OpSettings s;
  const OpSettings raw = raw_settings(s);
  EXPECT_EQ(raw.limits.min_dihedral != raw.limits.min_dihedral, true);  // NaN: unconstrained
  int applied = 0, where_plain_fails = 0;
  for (int32_t t = 0; t < c.num_slots() && applied < 40; ++t) {
    if (!c.alive(t) || tet_quality(c.corners(t), s.bias) > 28 * kPi / 180) continue;
    const Tet T = c.tet(t);
    for (const auto& e : kTetEdges) {
      Operation flip, plain, op;
      if (!c.alive(t) || c.tet(t) != T) break;
      if (!propose_edge_removal(c, T[size_t(e[0])], T[size_t(e[1])], t, raw, flip)) continue;
      if (!propose_flip_with_move(c, flip, s, op)) continue;
      EXPECT_EQ(op.kind, OpKind::FlipWithMove);
      EXPECT_GT(op.new_worst, op.old_worst + s.min_gain);
      EXPECT_FALSE(c.on_boundary(op.moved));
      where_plain_fails += !propose_edge_removal(c, T[size_t(e[0])], T[size_t(e[1])], t, s, plain);
      // The old worst is over everything removed: the flip's tets and the moved vertex's.
      double old_worst = INFINITY;
      for (int32_t q : op.old_tets) old_worst = std::min(old_worst, tet_quality(c.corners(q), s.bias));
      EXPECT_DOUBLE_EQ(op.old_worst, old_worst);
      std::vector<int32_t> created;
      ASSERT_TRUE(commit(c, op, &created));
      double new_worst = INFINITY;
      for (int32_t q : created) new_worst = std::min(new_worst, tet_quality(c.corners(q), s.bias));
      EXPECT_DOUBLE_EQ(new_worst, op.new_worst);
      std::vector<int32_t> star;
      c.star(op.moved, star);
      for (int32_t q : star) EXPECT_NE(std::find(created.begin(), created.end(), q), created.end());  // every moved tet is new
      ++applied;
      break;
    }
  }
  EXPECT_GT(applied, 0);
  EXPECT_GT(where_plain_fails, 0);
  EXPECT_EQ(c.check(), "");
  const MeshQuality after = measure_quality(c.to_mesh());
  EXPECT_EQ(after.vertices, before.vertices);
  EXPECT_EQ(after.inverted_tetrahedra, 0);
  EXPECT_NEAR(after.volume, before.volume, 1e-12 * before.volume);
  EXPECT_EQ(after.boundary_triangles, before.boundary_triangles);
  EXPECT_TRUE(after.boundary_closed_manifold);
}

TEST(ImproveFlipWithMove, RefusesBoundaryChanges) {
  Operation flip;
  flip.boundary_changes = true;
  const TetComplex c = TetComplex::from_mesh(stuffing::stuff_uniform(*make_shape("sphere(1)"), test_support::row_options(2, 0.5)).mesh, "sphere");
  Operation op;
  EXPECT_FALSE(propose_flip_with_move(c, flip, OpSettings{}, op));
}
