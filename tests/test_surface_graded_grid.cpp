// The surface-graded mesher's background grid (meshers/stuffing/surface_graded_grid.hpp):
// a conforming red-green refinement of the BCC lattice, graded by the sizing field, whose
// every tetrahedron is a class of the red-green local-size scheme.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "cases/scheme.hpp"
#include "cases/surface_patches.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/size_field.hpp"
#include "meshers/stuffing/surface_graded_edges.hpp"
#include "meshers/stuffing/surface_graded_grid.hpp"
#include "support_surface_graded.hpp"

namespace certimesh::stuffing {
namespace {

using test_support::red_green_scheme;

SurfaceGradedGridOptions box_options(int top) {
  SurfaceGradedGridOptions o;
  o.spacing = 0.25;
  o.top_level = top;
  o.lo = {-1, -1, -1};
  o.hi = {1, 1, 1};
  return o;
}

TEST(SurfaceGradedGrid, ConformingFilledAndGradedByTheField) {
  // With the green-2 shapes: the committed scheme alone over-refines (next test).
  const SchemeShapes shapes(test_support::with_green_two_shapes());
  const SurfaceGradedGridOptions o = box_options(3);
  const auto field = parse_size_field("point:0.3,0.1,-0.2:0.1:0.5");
  const SurfaceGradedGrid g = red_green_grid(*field, o, shapes);
  EXPECT_LT(g.balance_refinements, g.size_refinements);
  ASSERT_FALSE(g.tets.empty());
  // Positively oriented; the same total volume as the top-level tetrahedra (the count of
  // those is the grid's size for a constant coarse field).
  int64_t vol6 = 0;
  std::map<std::array<int32_t, 3>, int> faces;
  std::set<int> levels;
  std::set<std::string> closures;
  for (size_t t = 0; t < g.tets.size(); ++t) {
    const auto& T = g.tets[t];
    const int64_t v = orient6(g.vertices[size_t(T[0])], g.vertices[size_t(T[1])], g.vertices[size_t(T[2])], g.vertices[size_t(T[3])]);
    ASSERT_GT(v, 0);
    vol6 += v;
    for (const auto& fv : kTetFaces) {
      std::array<int32_t, 3> k{T[size_t(fv[0])], T[size_t(fv[1])], T[size_t(fv[2])]};
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
    levels.insert(g.level[t]);
    closures.insert(g.closure[t]);
    ASSERT_GE(g.shape[t], 0);
  }
  const auto coarse = parse_size_field("const:100");
  const SurfaceGradedGrid c = red_green_grid(*coarse, o, shapes);
  int64_t coarse6 = 0;
  for (const auto& T : c.tets) coarse6 += orient6(c.vertices[size_t(T[0])], c.vertices[size_t(T[1])], c.vertices[size_t(T[2])], c.vertices[size_t(T[3])]);
  EXPECT_EQ(vol6, coarse6);
  EXPECT_EQ(c.size_refinements, 0);
  // Conforming: no face is shared by more than two tetrahedra, and no vertex is the
  // midpoint of an edge (no hanging node).
  for (const auto& [k, n] : faces) ASSERT_LE(n, 2);
  std::set<std::array<int64_t, 3>> verts;
  for (const auto& p : g.vertices) verts.insert({p.x, p.y, p.z});
  for (const auto& T : g.tets)
    for (const auto& e : kTetEdges) {
      const Vec3i a = g.vertices[size_t(T[size_t(e[0])])], b = g.vertices[size_t(T[size_t(e[1])])];
      if ((a.x + b.x) % 2 || (a.y + b.y) % 2 || (a.z + b.z) % 2) continue;
      ASSERT_FALSE(verts.count({(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2})) << "hanging node";
    }
  // Graded: every level from the finest to the top, green closures between them.
  EXPECT_EQ(*levels.begin(), 0);
  EXPECT_EQ(*levels.rbegin(), 3);
  EXPECT_TRUE(closures.count("red"));
  EXPECT_TRUE(closures.count("green-1 L1"));
  EXPECT_TRUE(closures.count("green-3 L1"));
  // The size rule: every red tetrahedron above the finest level has a vertex where h is at
  // least its black edge (it is refined when h is below at all four).
  for (size_t t = 0; t < g.tets.size(); ++t) {
    if (g.closure[t] != "red" || g.level[t] == 0) continue;
    double most = 0;
    for (int32_t v : g.tets[t]) most = std::max(most, field->at(g.world(v, o)));
    EXPECT_GE(most, o.spacing * double(1 << g.level[t]));
  }
}

// The scheme's red-green classes come from one planar transition (green-1 and green-3
// closures only). Around a point a coarse tetrahedron gets two split edges; without a
// green-2 class the grid must red-refine it, and that cascades: balance refines (nearly)
// everything to the finest level. With the shapes of the green-2 closures added, balance
// stays local. (A measured limitation of the scheme, here
// so that it shows when the scheme gains those classes.)
TEST(SurfaceGradedGrid, PointGradingCascadesWithoutGreenTwoClasses) {
  const SurfaceGradedGridOptions o = box_options(3);
  const auto field = parse_size_field("point:0.3,0.1,-0.2:0.1:0.5");
  const SurfaceGradedGrid g = red_green_grid(*field, o, SchemeShapes(red_green_scheme()));
  EXPECT_GT(g.balance_refinements, 10 * g.size_refinements);
  for (size_t t = 0; t < g.tets.size(); ++t) ASSERT_NE(g.closure[t], "green-2o L1");
  const cases::Scheme with_green2 = test_support::with_green_two_shapes();
  const SurfaceGradedGrid local = red_green_grid(*field, o, SchemeShapes(with_green2));
  EXPECT_LT(local.balance_refinements, local.size_refinements);
  EXPECT_LT(local.tets.size() * 10, g.tets.size());
}

// A field graded along an axis gives the patch's planar transitions exactly (the size rule
// refines a tetrahedron when h is fine at all its vertices): no balance refinement, only
// green-1 and green-3 closures, every level from the finest to the top — with the committed
// classes alone. (With "any vertex or the centroid" the same fields cascaded: session 4.)
TEST(SurfaceGradedGrid, AxisGradedFieldNeedsNoBalance) {
  const SurfaceGradedGridOptions o = box_options(3);
  for (const char* expr : {"plane:0,0,1,0.1:0.25:0.25", "plane:1,0,0,-0.6:0.25:0.25", "plane:0,-1,0,0.37:0.2:0.2"}) {
    const auto field = parse_size_field(expr);
    const SurfaceGradedGrid g = red_green_grid(*field, o, SchemeShapes(red_green_scheme()));
    EXPECT_GT(g.size_refinements, 0) << expr;
    EXPECT_EQ(g.balance_refinements, 0) << expr;
    std::set<int> levels;
    std::set<std::string> closures;
    for (size_t t = 0; t < g.tets.size(); ++t) levels.insert(g.level[t]), closures.insert(g.closure[t]);
    EXPECT_EQ(*levels.begin(), 0) << expr;
    EXPECT_EQ(*levels.rbegin(), 3) << expr;
    EXPECT_EQ(closures, (std::set<std::string>{"red", "green-1 L1", "green-3 L1"})) << expr;
  }
}

TEST(SurfaceGradedGrid, FinestLevelIsTheUniformBccLattice) {
  const SchemeShapes shapes(red_green_scheme());
  const SurfaceGradedGridOptions o = box_options(2);
  const auto fine = parse_size_field("const:0.1");
  const SurfaceGradedGrid g = red_green_grid(*fine, o, shapes);
  for (size_t t = 0; t < g.tets.size(); ++t) {
    ASSERT_EQ(g.level[t], 0);
    ASSERT_EQ(g.closure[t], "red");
    // Corners on 2Z³, centres on 2Z³ + (1,1,1), black edges of length 2: a uniform mesher's
    // BCC tetrahedron.
    int odd = 0;
    for (int32_t v : g.tets[t]) {
      const Vec3i p = g.vertices[size_t(v)];
      const int par = int(p.x & 1);
      ASSERT_EQ(int(p.y & 1), par);
      ASSERT_EQ(int(p.z & 1), par);
      odd += par;
    }
    ASSERT_EQ(odd, 2);
  }
  // 6 tetrahedra per lattice cell.
  EXPECT_EQ(g.tets.size() % 6, 0u);
}

TEST(SurfaceGradedGrid, ATetrahedronOfNoSchemeClassIsAnError) {
  // A scheme with only the green classes: the red (BCC) tetrahedra match none of them.
  cases::Scheme only_green = red_green_scheme();
  std::erase_if(only_green.whole, [](const cases::WholeClass& w) { return w.kind.rfind("green", 0) != 0; });
  const SchemeShapes shapes(only_green);
  const auto field = parse_size_field("point:0,0,0:0.2:0.6");
  try {
    red_green_grid(*field, box_options(2), shapes);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("matches no class of scheme " + only_green.name), std::string::npos) << e.what();
  }
}

TEST(SurfaceGradedGrid, EdgesAreEachOnceWithShortestLengths) {
  const SchemeShapes shapes(red_green_scheme());
  const SurfaceGradedGridOptions o = box_options(2);
  const auto field = parse_size_field("plane:0,0,1,0:0.25:1");
  const SurfaceGradedGrid g = red_green_grid(*field, o, shapes);
  const SurfaceGradedEdges e(g.vertices, g.tets, o.origin, o.spacing);
  std::set<int64_t> ids;
  for (int64_t i = 0; i < e.size(); ++i)
    for (int k = 0; k < e.degree(i); ++k) {
      bool owner = false;
      const int64_t id = e.edge_at(i, k, &owner);
      const int64_t j = e.neighbor_at(i, k);
      ASSERT_EQ(e.edge_id(i, j), id);
      ASSERT_EQ(e.edge_id(j, i), id);
      ASSERT_EQ(owner, i < j);
      ids.insert(id);
      const Vec3i d = e.coords(j) - e.coords(i);
      ASSERT_LE(e.shortest2(i), d.x * d.x + d.y * d.y + d.z * d.z);
    }
  EXPECT_EQ(int64_t(ids.size()), e.edge_count());
  EXPECT_EQ(*ids.rbegin(), e.edge_count() - 1);
}

}  // namespace
}  // namespace certimesh::stuffing
