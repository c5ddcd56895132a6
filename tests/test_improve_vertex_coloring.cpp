// Colour classes for parallel smoothing: no two vertices of a class share a tetrahedron.
#include <gtest/gtest.h>

#include "meshers/improve/vertex_coloring.hpp"
#include "support_improve.hpp"

using namespace certimesh;
using namespace certimesh::improve;

TEST(ImproveVertexColoring, ClassesAreIndependentAndCoverEveryVertex) {
  const TetComplex c = TetComplex::from_mesh(test_support::bcc_block(4), "bcc");
  std::vector<int32_t> all;
  for (int32_t v = 0; v < c.num_vertices(); v += 1) all.push_back(v);
  const auto classes = color_vertices(c, all);
  std::vector<int> color(size_t(c.num_vertices()), -1);
  size_t covered = 0;
  for (size_t k = 0; k < classes.size(); ++k) {
    EXPECT_TRUE(std::is_sorted(classes[k].begin(), classes[k].end()));
    for (int32_t v : classes[k]) color[size_t(v)] = int(k), ++covered;
  }
  EXPECT_EQ(covered, all.size());
  for (int32_t t = 0; t < c.num_slots(); ++t) {
    const Tet& T = c.tet(t);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) EXPECT_NE(color[size_t(T[size_t(i)])], color[size_t(T[size_t(j)])]);
  }
  // The BCC grid's vertex graph has degree 14: greedy needs at most 15 colours.
  EXPECT_LE(classes.size(), 15u);
  EXPECT_EQ(color_vertices(c, all), classes);  // a function of its input
}
