// The case enumerator: it reads the mesher's own table, and each constraint rule is shown
// to remove what it says it removes.
#include <gtest/gtest.h>

#include "cases/enumerator.hpp"
#include "meshers/stuffing/alpha_table.hpp"

using namespace certimesh;
using namespace certimesh::cases;

namespace {

RowSpec spec(int row) { return row_spec(row); }

const Enumeration& enumerated(int row) {
  static std::map<int, Enumeration> cache;
  auto it = cache.find(row);
  if (it == cache.end()) it = cache.emplace(row, enumerate_cases(stuffing::StencilTable::standard(), spec(row))).first;
  return it->second;
}

}  // namespace

TEST(CaseEnumerator, PlacementsFollowTheLabels) {
  for (int row : {1, 5, 7, 13}) {
    const auto& en = enumerated(row);
    ASSERT_GT(en.cases.size(), 1000u);
    for (const auto& c : en.cases) {
      for (const auto& p : c.v) {
        switch (p.kind) {
          case PlacementKind::Plus:  // fixed at a lattice point
            EXPECT_TRUE(p.seg.is_point());
            EXPECT_TRUE(bcc::is_lattice_point(p.seg.P));
            break;
          case PlacementKind::Cut:  // the central part of a grid edge
            EXPECT_GE(bcc::direction_index(p.seg.D), 0);
            EXPECT_EQ(p.seg.lo, (AlphaAffine{0, 1}));
            EXPECT_EQ(p.seg.hi, (AlphaAffine{1, -1}));
            break;
          case PlacementKind::Zero:  // an asterisk line or half through a lattice point
            EXPECT_TRUE(bcc::is_lattice_point(p.seg.P));
            EXPECT_GE(bcc::direction_index(p.seg.D), 0);
            EXPECT_LE(p.seg.lo.a, 0);
            EXPECT_GE(p.seg.hi.b, 0);
            break;
        }
      }
    }
  }
}

TEST(CaseEnumerator, ReadsTheMeshersTable) {
  // A different table (a flipped truncated-edge diagonal) gives different cases.
  const stuffing::StencilTable flipped({false, true});
  const auto a = enumerate_cases(stuffing::StencilTable::standard(), spec(3), false);
  const auto b = enumerate_cases(flipped, spec(3), false);
  EXPECT_NE(a.fingerprint(), b.fingerprint());
  EXPECT_EQ(a.fingerprint(), enumerate_cases(stuffing::StencilTable::standard(), spec(3), false).fingerprint());
}

TEST(CaseEnumerator, SignedVerticesFixedRemovesWarpsOfPlusVertices) {
  // Counted with every other rule on: no-cut-beside-warped keeps the ± vertices beside a cut
  // fixed even without this rule (1,040,448 before it was implemented).
  EXPECT_EQ(enumerated(1).removed_by_rule.at("signed-vertices-fixed"), 876288);
}

TEST(CaseEnumerator, NoCutBesideWarpedIsImpliedByTheLabelsAndBindsWithoutThem) {
  // With signed-vertices-fixed every vertex beside a cut (a + or − end) is fixed already,
  // so the rule removes nothing ...
  for (int row : {1, 5, 13}) EXPECT_EQ(enumerated(row).removed_by_rule.at("no-cut-beside-warped"), 0) << row;
  // ... without it, a warped ± vertex beside a cut point is removed: fewer cases, none of
  // which has a BCC vertex off its lattice point beside a cut of the same stencil tetrahedron.
  RowSpec loose = spec(13);
  loose.rules &= ~uint32_t(kSignedVerticesFixed);
  const auto with_rule = enumerate_cases(stuffing::StencilTable::standard(), loose, false);
  loose.rules &= ~uint32_t(kNoCutBesideWarped);
  const auto without_rule = enumerate_cases(stuffing::StencilTable::standard(), loose, false);
  EXPECT_LT(with_rule.cases.size(), without_rule.cases.size());
  EXPECT_NE(with_rule.fingerprint(), without_rule.fingerprint());
  // With the rule, no BCC vertex off its lattice point is an end of a cut point's edge.
  for (const auto& c : with_rule.cases)
    for (int k = 0; k < 4; ++k) {
      if (c.v[k].kind == PlacementKind::Cut || c.v[k].seg.is_point()) continue;
      for (const auto& q : c.v)
        if (q.kind == PlacementKind::Cut) {
          EXPECT_NE(q.seg.P, c.v[k].seg.P) << c.id();
          EXPECT_NE(q.seg.P + q.seg.D, c.v[k].seg.P) << c.id();
        }
    }
}

TEST(CaseEnumerator, NoMutualWarpRemovesFacingHalves) {
  // Any-order rows: pairs of 0 vertices warping toward each other are removed ...
  EXPECT_EQ(enumerated(1).removed_by_rule.at("no-mutual-warp"), 1512);
  for (const auto& c : enumerated(1).cases)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        if (a != b && c.v[a].toward_vertex >= 0 && c.v[b].toward_vertex >= 0) {
          // ... never both toward each other.
          const auto& e = stuffing::StencilTable::standard().entry(c.orientation, c.pattern);
          const int va = c.tet < 0 ? a : e.tets[c.tet].ref[a], vb = c.tet < 0 ? b : e.tets[c.tet].ref[b];
          EXPECT_FALSE(c.v[a].toward_vertex == vb && c.v[b].toward_vertex == va) << c.id();
        }
  // ... and under ordered warping the stronger rule has already removed them.
  EXPECT_EQ(enumerated(5).removed_by_rule.at("no-mutual-warp"), 0);
}

TEST(CaseEnumerator, OrderedWarpingRemovesWarpsTowardZeroVertices) {
  EXPECT_EQ(enumerated(1).removed_by_rule.at("ordered-warping"), 0);  // not an ordered row
  EXPECT_EQ(enumerated(5).removed_by_rule.at("ordered-warping"), 20256);
  for (const auto& c : enumerated(5).cases)
    for (const auto& p : c.v) EXPECT_LT(p.toward_vertex, 0) << c.id();
}

TEST(CaseEnumerator, QuadrupleZeroTetrahedraOnlyOnDoubleSidedRows) {
  EXPECT_EQ(enumerated(1).per_class.count("0+4z0-"), 0u);
  EXPECT_GT(enumerated(1).removed_by_rule.at("quadruple-zero-excluded"), 100000);
  EXPECT_GT(enumerated(7).per_class.at("0+4z0-"), 100000);
  EXPECT_EQ(enumerated(7).removed_by_rule.at("quadruple-zero-excluded"), 0);
}

TEST(CaseEnumerator, MidpointConventionRemovesRedCutsOnRow13) {
  const auto& pc = enumerated(13).per_class;  // a 1+ 3- stencil needs a red cut: none survive
  EXPECT_TRUE(pc.count("1+0z3-") == 0 || pc.at("1+0z3-") == 0);
  EXPECT_GT(enumerated(13).removed_by_rule.at("midpoint-convention"), 0);
  for (const auto& c : enumerated(13).cases)
    for (const auto& p : c.v) EXPECT_FALSE(p.kind == PlacementKind::Cut && p.seg.color == bcc::EdgeColor::Red) << c.id();
  EXPECT_EQ(enumerated(12).removed_by_rule.at("midpoint-convention"), 0);
}

TEST(CaseEnumerator, NoCutBesideWarpedIsImpliedByTheStencils) {
  // The stencils put cut points only on edges labelled + and −, whose ends are not warped:
  // the rule binds nowhere, and no cut placement adjoins a 0 vertex.
  for (int row : {1, 5, 7, 13}) EXPECT_EQ(enumerated(row).removed_by_rule.at("no-cut-beside-warped"), 0);
  for (const auto& c : enumerated(1).cases)
    for (const auto& p : c.v)
      if (p.kind == PlacementKind::Cut)
        for (const auto& q : c.v)
          if (q.kind == PlacementKind::Zero) { EXPECT_FALSE(q.seg.P == p.seg.P || q.seg.P == p.seg.P + p.seg.D) << c.id(); }
}

TEST(CaseEnumerator, WarpedBccPlacementsCoverEveryLabelling) {
  const auto pl = warped_bcc_placements(0, spec(3));
  EXPECT_GT(pl.size(), 1000u);
  bool all_fixed = false, all_zero = false;
  for (const auto& p : pl) {
    int fixed = 0;
    for (const auto& v : p) fixed += v.kind == PlacementKind::Plus;
    all_fixed |= fixed == 4;
    all_zero |= fixed == 0;
  }
  EXPECT_TRUE(all_fixed);
  EXPECT_TRUE(all_zero);
}
