// Stencils for cut classes of any shape (cases/class_stencils.*): on the BCC lattice the
// allowed triangulations contain the meshers' own table's (so the rule generalizes it),
// the longer-cut-edge rule is the table's rule where the table's is forced, and the exact
// triangulation check rejects what is not one.
#include <gtest/gtest.h>

#include <algorithm>

#include "cases/class_stencils.hpp"
#include "geometry/bcc_lattice.hpp"
#include "meshers/stuffing/stencil_table.hpp"

using namespace certimesh;

namespace {

std::vector<std::array<uint8_t, 4>> canonical(cases::StencilTets t) {
  for (auto& x : t) std::sort(x.begin(), x.end());
  std::sort(t.begin(), t.end());
  return t;
}

std::array<Vec3i, 4> bcc_tet(int o) {
  std::array<Vec3i, 4> v;
  for (int k = 0; k < 4; ++k) v[k] = bcc::kOrientations[o].offset[k];
  return v;
}

}  // namespace

TEST(ClassStencils, FiftyCutPatternsWithTheirKeptPoints) {
  EXPECT_EQ(cases::cut_patterns().size(), 50u);
  using S = stuffing::Sign;
  // + − − −: the + vertex and three cut points.
  EXPECT_EQ(cases::kept_refs(stuffing::pattern_of(S::Plus, S::Minus, S::Minus, S::Minus)), (std::vector<uint8_t>{0, 4, 5, 6}));
  // + + − −: a prism, two vertices and four cut points.
  EXPECT_EQ(cases::kept_refs(stuffing::pattern_of(S::Plus, S::Plus, S::Minus, S::Minus)).size(), 6u);
}

TEST(ClassStencils, TheMeshersBccTableIsAmongTheAllowedTriangulations) {
  const auto& table = stuffing::StencilTable::standard();
  for (int o = 0; o < 12; ++o) {
    const auto v = bcc_tet(o);
    for (int p : cases::cut_patterns()) {
      const auto& e = table.entry(o, p);
      cases::StencilTets mine;
      for (int i = 0; i < e.count; ++i) mine.push_back(e.tets[size_t(i)].ref);
      ASSERT_EQ(cases::triangulation_error(v, p, mine), "") << "orientation " << o << " pattern " << p;
      bool found = false, found_any = false;
      for (const auto& t : cases::allowed_triangulations(v, p, cases::DiagonalRule::LongerCutEdge)) found |= canonical(t) == canonical(mine);
      for (const auto& t : cases::allowed_triangulations(v, p, cases::DiagonalRule::Any)) found_any |= canonical(t) == canonical(mine);
      EXPECT_TRUE(found) << "orientation " << o << " pattern " << p;
      EXPECT_TRUE(found_any);
    }
  }
}

TEST(ClassStencils, LongerCutEdgeForcesTheTruncatedBlackEdgeDiagonal) {
  // + + − with the red edge between the + vertices: one cut edge is black (longer), so the
  // rule leaves exactly the table's choice; with a black edge between them the two cut edges
  // are red (a tie) and both diagonals stay.
  using S = stuffing::Sign;
  const auto v = bcc_tet(0);  // edge (0,1) black, (2,3) black, the others red
  const int red_between = stuffing::pattern_of(S::Plus, S::Minus, S::Plus, S::Zero);   // + on 0, 2 (red edge), − on 1 (cut 0–1 black)
  const int black_between = stuffing::pattern_of(S::Plus, S::Plus, S::Minus, S::Zero);  // + on 0, 1 (black edge), − on 2 (cuts red)
  EXPECT_EQ(cases::allowed_triangulations(v, red_between, cases::DiagonalRule::LongerCutEdge).size(), 1u);
  EXPECT_EQ(cases::allowed_triangulations(v, red_between, cases::DiagonalRule::Any).size(), 2u);
  EXPECT_EQ(cases::allowed_triangulations(v, black_between, cases::DiagonalRule::LongerCutEdge).size(), 2u);
  // + + + −: three quadrilaterals, 6 of the 8 diagonal choices triangulate (no cyclic one).
  EXPECT_EQ(cases::allowed_triangulations(v, stuffing::pattern_of(S::Plus, S::Plus, S::Plus, S::Minus), cases::DiagonalRule::Any).size(), 6u);
}

TEST(ClassStencils, TheCheckRejectsWhatIsNotATriangulation) {
  using S = stuffing::Sign;
  const auto v = bcc_tet(0);
  const int p = stuffing::pattern_of(S::Plus, S::Plus, S::Minus, S::Zero);  // pyramid: 0, 1, 3, cut(0,2)=5, cut(1,2)=7
  const auto ok = cases::allowed_triangulations(v, p, cases::DiagonalRule::Any);
  ASSERT_FALSE(ok.empty());
  cases::StencilTets half = {ok[0][0]};
  EXPECT_NE(cases::triangulation_error(v, p, half), "");  // misses a kept point / the volume
  cases::StencilTets flipped = ok[0];
  std::swap(flipped[0][2], flipped[0][3]);
  EXPECT_NE(cases::triangulation_error(v, p, flipped), "");  // negatively oriented
  cases::StencilTets minus_vertex = ok[0];
  minus_vertex[0][0] = 2;
  EXPECT_NE(cases::triangulation_error(v, p, minus_vertex), "");  // a − vertex is not kept
  EXPECT_EQ(cases::triangulation_error(v, p, cases::StencilTets{{0, 1, 2, 3}}), "ref 2 is not a kept point of the pattern");
}
