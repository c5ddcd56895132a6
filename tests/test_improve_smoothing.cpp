// Optimization-based smoothing: the least-norm point of a convex hull, an interior vertex
// pulled back to the optimum of its star, an optimal vertex left alone, a boundary vertex
// kept on the zero-surface.
#include <gtest/gtest.h>

#include <cmath>

#include "meshers/domains/shapes.hpp"
#include "meshers/improve/smoothing.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_improve.hpp"
#include "support_stuffing.hpp"

using namespace certimesh;
using namespace certimesh::improve;

namespace {

double star_worst(const TetComplex& c, int32_t v, double bias) {
  std::vector<int32_t> st;
  c.star(v, st);
  double w = INFINITY;
  for (int32_t t : st) w = std::min(w, tet_quality(c.corners(t), bias));
  return w;
}

// The interior vertex of a BCC block nearest its centre.
int32_t central_vertex(const TetComplex& c, const Vec3d& centre) {
  int32_t best = kNone;
  double bd = INFINITY;
  for (int32_t v = 0; v < c.num_vertices(); ++v) {
    const Vec3d d = c.position(v) - centre;
    if (!c.on_boundary(v) && dot(d, d) < bd) bd = dot(d, d), best = v;
  }
  return best;
}

}  // namespace

TEST(ImproveSmoothing, LeastNormPointOfAConvexHull) {
  const auto near = [](const Vec3d& a, const Vec3d& b) { return std::sqrt(dot(a - b, a - b)) < 1e-12; };
  EXPECT_TRUE(near(min_norm_in_hull({{1, 0, 0}}), {1, 0, 0}));
  EXPECT_TRUE(near(min_norm_in_hull({{1, 0, 0}, {0, 1, 0}}), {0.5, 0.5, 0}));
  EXPECT_TRUE(near(min_norm_in_hull({{1, 1, 0}, {1, -1, 0}, {2, 0, 0}}), {1, 0, 0}));
  EXPECT_TRUE(near(min_norm_in_hull({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}), {1.0 / 3, 1.0 / 3, 1.0 / 3}));
  EXPECT_TRUE(near(min_norm_in_hull({{1, 0, 0}, {-1, 0, 0}}), {0, 0, 0}));
  EXPECT_TRUE(near(min_norm_in_hull({{1, 0, 0}, {-1, 1, 0}, {-1, -1, 1}, {-1, -1, -1}}), {0, 0, 0}));
}

TEST(ImproveSmoothing, AnInteriorVertexReturnsToTheBestPointOfItsStar) {
  TetComplex c = TetComplex::from_mesh(test_support::bcc_block(3), "bcc");
  const int32_t v = central_vertex(c, {1.5, 1.5, 1.5});
  ASSERT_NE(v, kNone);
  const Vec3d home = c.position(v);
  c.set_position(v, home + Vec3d{0.11, -0.07, 0.05});
  // Bias 1.4: the star's optimum is the BCC position, limited by its 60° angles.
  SmoothSettings s;
  s.bias = 1.4;
  const double before = star_worst(c, v, s.bias);
  SmoothScratch scratch;
  const SmoothOutcome r = smooth_vertex(c, v, s, scratch);
  ASSERT_TRUE(r.moved);
  EXPECT_NEAR(r.old_worst, before, 1e-12);
  EXPECT_GT(r.new_worst, before + 0.1);
  EXPECT_NEAR(r.new_worst, star_worst(c, v, s.bias), 1e-12);
  EXPECT_GT(r.new_worst * 180 / kPi, 59);  // the BCC star's optimum: 60°
  const Vec3d d = c.position(v) - home;
  EXPECT_LT(std::sqrt(dot(d, d)), 0.02);
  EXPECT_EQ(r.volume_change, 0);
}

TEST(ImproveSmoothing, AVertexAtItsOptimumStays) {
  TetComplex c = TetComplex::from_mesh(test_support::bcc_block(3), "bcc");
  const int32_t v = central_vertex(c, {1.5, 1.5, 1.5});
  const Vec3d home = c.position(v);
  SmoothScratch scratch;
  SmoothSettings s;
  EXPECT_FALSE(smooth_vertex(c, v, s, scratch).moved);
  s.bias = 1.4;
  EXPECT_FALSE(smooth_vertex(c, v, s, scratch).moved);
  EXPECT_EQ(c.position(v), home);
}

TEST(ImproveSmoothing, BoundaryVerticesStayOnTheZeroSurface) {
  const auto sphere = make_shape("sphere(1)");
  auto o = test_support::row_options(2, 0.25);
  const TetMesh m = stuffing::stuff_uniform(*sphere, o).mesh;
  TetComplex c = TetComplex::from_mesh(m, "sphere");
  const SurfaceProjector proj(*sphere, 1e-12 * o.spacing);
  SmoothSettings s;
  s.surface = &proj;
  SmoothScratch scratch;
  int moved = 0;
  for (int32_t v = 0; v < c.num_vertices(); ++v) {
    if (!c.on_boundary(v)) continue;
    const double before = star_worst(c, v, s.bias);
    const SmoothOutcome r = smooth_vertex(c, v, s, scratch);
    if (!r.moved) {
      EXPECT_EQ(star_worst(c, v, s.bias), before);
      continue;
    }
    ++moved;
    EXPECT_GT(r.new_worst, before);
    EXPECT_GT(r.evaluations, 0);
    EXPECT_LT(std::fabs(sphere->value(c.position(v))), 1e-12) << v;
  }
  EXPECT_GT(moved, 10);
  EXPECT_EQ(c.check(), "");
}
