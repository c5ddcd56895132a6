// The improvement schedule: monotone over passes on random meshes (a perturbed lattice
// mesh, stuffed shapes), an optimal mesh left unchanged, the same output for every thread
// count, the boundary on the zero-surface with its topology, the row's bounds kept.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/errors.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/improve/improver.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_improve.hpp"
#include "support_sanitized_scale.hpp"
#include "support_stuffing.hpp"

using namespace certimesh;
using namespace certimesh::improve;

namespace {

// Worst quality and the dihedral extremes never get worse from one pass to the next.
void expect_monotone(const ImproveStats& s) {
  PassRecord prev = s.before;
  for (const PassRecord& r : s.history) {
    EXPECT_GE(r.worst_quality_deg, prev.worst_quality_deg);
    EXPECT_GE(r.min_dihedral_deg, prev.min_dihedral_deg);
    EXPECT_LE(r.max_dihedral_deg, prev.max_dihedral_deg);
    prev = r;
  }
}

struct Stuffed {
  CutFunctionPtr f;
  stuffing::StuffingOptions o;
  TetMesh mesh;
};

Stuffed stuffed(const std::string& shape, int row, double h) {
  Stuffed s{make_shape(shape), test_support::row_options(row, h), {}};
  s.mesh = stuffing::stuff_uniform(*s.f, s.o).mesh;
  return s;
}

ImproveOptions options_for(const Stuffed& s, double goal) {
  ImproveOptions o;
  o.goal_deg = goal;
  const auto& b = stuffing::published_bounds(*s.o.alpha_row);
  o.limits = b;
  o.surface = s.f.get();
  o.projection_tolerance = s.o.bisection_tolerance * s.o.spacing;
  o.check_each_operation = true;
  return o;
}

}  // namespace

// Sanitized scale: seed 1 alone (of 1, 2), every check on its mesh.
TEST(ImproveImprover, MonotoneOnAPerturbedLatticeMesh) {
  const std::vector<unsigned> seeds = certimesh::test_support::kSanitizedScale ? std::vector<unsigned>{1u} : std::vector<unsigned>{1u, 2u};
  for (unsigned seed : seeds) {
    const TetMesh m = test_support::perturbed_grid(6, 0.3, seed);
    const MeshQuality before = measure_quality(m);
    ImproveOptions o;
    o.goal_deg = 40;
    o.check_each_operation = true;
    const ImproveResult r = improve_mesh(m, o);  // no surface: boundary vertices stay
    expect_monotone(r.stats);
    EXPECT_GE(r.stats.history.size(), 2u);
    const MeshQuality after = measure_quality(r.mesh);
    EXPECT_GT(after.dihedral_deg.min, before.dihedral_deg.min + 5) << seed;
    EXPECT_LE(after.dihedral_deg.max, before.dihedral_deg.max);
    EXPECT_NEAR(after.dihedral_deg.min, r.stats.after.min_dihedral_deg, 1e-9);
    EXPECT_EQ(after.inverted_tetrahedra, 0);
    EXPECT_EQ(after.boundary_mismatch, 0);
    EXPECT_TRUE(after.boundary_closed_manifold);
    EXPECT_EQ(after.boundary_euler_characteristic, 2);
    EXPECT_NEAR(after.volume, 216.0, 1e-9);  // fixed boundary on flat faces: no volume change
  }
}

TEST(ImproveImprover, MonotoneOnAStuffedShapeWithinTheRowsBoundsAndOnTheSurface) {
  const Stuffed s = stuffed("torus(1,0.4)", 2, 0.12);
  const MeshQuality before = measure_quality(s.mesh);
  ASSERT_GT(before.tetrahedra, 5000);
  const ImproveOptions o = options_for(s, 28);
  const ImproveResult r = improve_mesh(s.mesh, o);
  expect_monotone(r.stats);
  const MeshQuality after = measure_quality(r.mesh);
  EXPECT_EQ(r.stats.stopped, "goal");
  EXPECT_GE(after.dihedral_deg.min, 28);
  EXPECT_LE(after.dihedral_deg.max, 180 - kDefaultBias * 28);
  test_support::expect_angles_within(after, stuffing::published_bounds(2), true);
  EXPECT_EQ(after.inverted_tetrahedra, 0);
  EXPECT_EQ(after.faces_with_more_than_two_owners, 0);
  EXPECT_EQ(after.boundary_mismatch, 0);
  EXPECT_TRUE(after.boundary_closed_manifold);
  EXPECT_EQ(after.boundary_euler_characteristic, before.boundary_euler_characteristic);
  EXPECT_EQ(after.nonmanifold_boundary_vertices, 0);
  // Boundary moves and flips change the volume by a fraction of the mesh's own error (the
  // torus encloses 2π²Rr²); on this coarse mesh 0.13%, on the 100 k–1 M meshes of the
  // benchmark a few 0.01%.
  const double exact = 2 * kPi * kPi * 1.0 * 0.4 * 0.4;
  EXPECT_LT(std::fabs(after.volume - before.volume), 0.25 * std::fabs(before.volume - exact));
  EXPECT_LT(std::fabs(after.volume - before.volume), 2e-3 * before.volume);
  EXPECT_NEAR(after.volume - before.volume, r.stats.volume_change, 1e-9);
  EXPECT_LT(std::fabs(double(after.tetrahedra - before.tetrahedra)), 0.25 * double(before.tetrahedra));
  // Every boundary vertex is on the zero-surface as tightly as a stuffed one.
  EXPECT_LE(test_support::worst_boundary_value(r.mesh, *s.f), std::max(1e-12, 2 * test_support::worst_boundary_value(s.mesh, *s.f)));
  EXPECT_GT(r.stats.operations[size_t(OpKind::Smoothing)], 0);
  EXPECT_GT(r.stats.cut_function_evaluations, 0);
}

TEST(ImproveImprover, ALowerMaxGoalLowersTheLargestAngleAndKeepsTheMinimum) {
  // The max-angle objective: the bias (180 − max) / goal weighs the largest angle. Bias 2
  // (max 124° at goal 28°) against max 118°: the lower max goal ends with a lower largest
  // angle, below the 120° an interior edge with three tets forces (flips with a vertex move
  // remove those edges), and never a smaller minimum than the input's. (Not every lower
  // max goal gets there: at 116° or 112° this mesh stalls at 120.0°, 114° reaches it.)
  const Stuffed s = stuffed("torus(1,0.4)", 2, 0.12);
  const MeshQuality before = measure_quality(s.mesh);
  ImproveOptions o = options_for(s, 28);
  o.check_each_operation = false;
  o.bias = 2;
  const ImproveResult loose = improve_mesh(s.mesh, o);
  o.bias = (180 - 118) / 28.0;
  const ImproveResult tight = improve_mesh(s.mesh, o);
  expect_monotone(loose.stats);
  expect_monotone(tight.stats);
  const MeshQuality a = measure_quality(loose.mesh), b = measure_quality(tight.mesh);
  EXPECT_LT(b.dihedral_deg.max, a.dihedral_deg.max);
  EXPECT_LT(b.dihedral_deg.max, 120);
  EXPECT_GT(b.dihedral_deg.min, before.dihedral_deg.min);
  EXPECT_GE(b.dihedral_deg.min, 26);
  EXPECT_GT(tight.stats.operations[size_t(OpKind::FlipWithMove)], 0);
  test_support::expect_angles_within(b, stuffing::published_bounds(2), true);
  EXPECT_EQ(b.inverted_tetrahedra, 0);
  EXPECT_TRUE(b.boundary_closed_manifold);
}

TEST(ImproveImprover, AnOptimalMeshIsLeftUnchanged) {
  // Every BCC tet has quality 45° (its two 90° angles count (180 − 90)/2); with the goal
  // above that, every tet is tried and no operation can beat it.
  const TetMesh m = test_support::bcc_block(4);
  ImproveOptions o;
  o.goal_deg = 80;
  const ImproveResult r = improve_mesh(m, o);
  EXPECT_EQ(r.stats.stopped, "no progress");
  EXPECT_EQ(r.stats.passes, 1);
  for (int64_t n : r.stats.operations) EXPECT_EQ(n, 0);
  EXPECT_EQ(r.mesh.tets, m.tets);
  EXPECT_EQ(r.mesh.vertices, m.vertices);
  EXPECT_EQ(r.mesh.boundary, m.boundary);
  // And a mesh already at the goal is not touched at all.
  o.goal_deg = 30;
  const ImproveResult g = improve_mesh(m, o);
  EXPECT_EQ(g.stats.stopped, "goal");
  EXPECT_EQ(g.stats.passes, 0);
  EXPECT_EQ(g.mesh.vertices, m.vertices);
}

TEST(ImproveImprover, SameOutputForEveryThreadCount) {
  const Stuffed s = stuffed("sphere(1)", 3, 0.2);
  ImproveOptions o = options_for(s, 33);
  o.check_each_operation = false;
  o.threads = 1;
  const ImproveResult one = improve_mesh(s.mesh, o);
  for (int t : {2, 3}) {
    o.threads = t;
    const ImproveResult many = improve_mesh(s.mesh, o);
    EXPECT_EQ(many.mesh.tets, one.mesh.tets) << t;
    EXPECT_EQ(many.mesh.vertices, one.mesh.vertices) << t;
    EXPECT_EQ(many.stats.operations, one.stats.operations) << t;
  }
}

TEST(ImproveImprover, RejectsBadInput) {
  TetMesh two = test_support::bcc_block(2);
  two.tet_region.assign(two.tets.size(), 1);
  two.tet_region[0] = 2;
  EXPECT_THROW(improve_mesh(two, ImproveOptions{}), InputError);
  ImproveOptions bad;
  bad.goal_deg = 95;
  EXPECT_THROW(improve_mesh(test_support::bcc_block(2), bad), InputError);
  TetMesh inverted = test_support::bcc_block(2);
  std::swap(inverted.tets[0][0], inverted.tets[0][1]);
  EXPECT_THROW(improve_mesh(inverted, ImproveOptions{}), InputError);
}
