// The mesher's guarantee matrix: for sphere, torus and gyroid at three spacings, every
// row of Table 3.1 in the warping orders whose bounds it claims, with the quadruple-zero
// policies; every emitted angle must lie inside that row's Table 3.2 bounds (the published
// figures, until the proof engine's own table is the reference).
#include <gtest/gtest.h>

#include "support_stuffing.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

struct Cell {
  int row;
  bool ordered;
  QuadrupleZero qz;
  bool double_sided;
};

std::string name_of(const Cell& c) {
  const char* q[] = {"discard", "heuristic", "keep", "detect"};
  return "row" + std::to_string(c.row) + (c.ordered ? "_ordered" : "_anyorder") + "_" + q[int(c.qz)] + (c.double_sided ? "_double" : "");
}

std::vector<Cell> cells() {
  std::vector<Cell> out;
  for (int row = 1; row <= kAlphaRows; ++row) {  // the thesis's rows and certimesh's
    const bool needs_order = alpha_row(row).ordered_warping;
    for (bool ordered : {false, true}) {
      if (needs_order && !ordered) continue;
      for (QuadrupleZero q : {QuadrupleZero::Discard, QuadrupleZero::Heuristic}) out.push_back({row, ordered, q, false});
      if (alpha_row(row).double_sided) {  // rows 6-8 and 14
        out.push_back({row, ordered, QuadrupleZero::Keep, false});
        out.push_back({row, ordered, QuadrupleZero::Keep, true});
      }
    }
  }
  return out;
}

struct ShapeAt {
  const char* shape;
  double spacing;
};
const ShapeAt kShapes[] = {{"sphere", 0.21}, {"sphere", 0.13}, {"sphere", 0.083}, {"torus", 0.15}, {"torus", 0.1},
                           {"torus", 0.067}, {"gyroid", 0.11}, {"gyroid", 0.077}, {"gyroid", 0.051}};

using test_support::expect_angles_within;
using test_support::watertight;
using test_support::worst_boundary_value;

class StuffingMatrix : public ::testing::TestWithParam<Cell> {};

TEST_P(StuffingMatrix, AnglesStayInsideTheRowsBounds) {
  const Cell c = GetParam();
  const AlphaRow& row = alpha_row(c.row);
  const AngleBounds& b = published_bounds(c.row);
  for (const auto& s : kShapes) {
    const auto f = make_shape(s.shape);
    StuffingOptions o;
    o.spacing = s.spacing;
    o.alpha_long = row.alpha_long;
    o.alpha_short = row.alpha_short;
    o.alpha_row = c.row;
    o.ordered_warping = c.ordered;
    o.quadruple_zero = c.qz;
    if (c.double_sided) {
      o.double_sided = true;
      o.box = std::make_pair(Vec3d{-1.6, -1.6, -1.6}, Vec3d{1.6, 1.6, 1.6});
    }
    const auto r = stuff_uniform(*f, o);
    const MeshQuality q = measure_quality(r.mesh);
    SCOPED_TRACE(std::string(s.shape) + " H=" + std::to_string(s.spacing));
    ASSERT_GT(q.tetrahedra, 100);
    expect_angles_within(q, b, !c.double_sided);
    if (row.safe) { EXPECT_EQ(q.inverted_tetrahedra, 0); }
    EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
    EXPECT_EQ(r.stats.nonconforming_faces, 0);
    if (!c.double_sided) {
      EXPECT_EQ(q.boundary_mismatch, 0);
      // Sphere and torus are resolved: their boundary is a closed 2-manifold. The gyroid
      // clipped to a ball has a sharp crease the lattice does not always resolve, where two
      // sheets may touch along an edge; it is still watertight and consistently oriented.
      if (std::string(s.shape) != "gyroid") { EXPECT_TRUE(q.boundary_closed_manifold); }
      EXPECT_TRUE(watertight(r.mesh.boundary));
      // Every boundary vertex is on the zero-surface: within the bisection tolerance
      // (times the function's slope bound) for these functions.
      const double slope = std::string(s.shape) == "gyroid" ? 2.0 : 1.0;
      EXPECT_LE(worst_boundary_value(r.mesh, *f), slope * o.bisection_tolerance * o.spacing + 1e-15);
    }
    if (std::string(s.shape) == "sphere" && !c.double_sided) { EXPECT_EQ(q.boundary_euler_characteristic, 2); }
    if (std::string(s.shape) == "torus" && !c.double_sided) { EXPECT_EQ(q.boundary_euler_characteristic, 0); }
  }
}

INSTANTIATE_TEST_SUITE_P(AllRows, StuffingMatrix, ::testing::ValuesIn(cells()),
                         [](const ::testing::TestParamInfo<Cell>& i) { return name_of(i.param); });

}  // namespace
