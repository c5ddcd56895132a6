// One column over a point or a box of α (verifier/alpha/column_prover.hpp): at a row's α
// it is the Table 3.2 proof's column exactly; over a box its bound holds at every α inside,
// checked against the official point proof (verifier::prove_enumeration, the code path of
// `prove table-3.2`) at random α of the box.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "meshers/stuffing/stencil_table.hpp"
#include "support_sanitized_scale.hpp"
#include "verifier/alpha/column_prover.hpp"
#include "verifier/table32_prover.hpp"

using namespace certimesh;
using namespace certimesh::verifier;
using namespace certimesh::verifier::alpha;

namespace {

Setting setting_of(int row) {
  const auto s = cases::row_spec(row);
  Setting out;
  out.ordered_warping = s.ordered_warping;
  out.double_sided = s.double_sided;
  return out;
}

RowResult official(const Setting& s, double al, double as, double tol) {
  ProveOptions o;
  o.tolerance_deg = tol;
  o.count_rules = false;
  o.threads = 1;
  const cases::RowSpec spec = spec_at(s, al, as);
  return prove_enumeration(0, spec, cases::enumerate_cases(stuffing::StencilTable::standard(), spec, false), o);
}

}  // namespace

TEST(AlphaColumnProver, AtARowsAlphaItIsTheTable32Column) {
  for (int row : {2, 13}) {
    SCOPED_TRACE(row);
    const Setting s = setting_of(row);
    const auto spec = cases::row_spec(row);
    const RegimeModel m = build_regime_model(s, regime_of(spec.alpha_short));
    const RowResult ref = official(s, spec.alpha_long, spec.alpha_short, 1e-5);
    for (int c = 0; c < kColumns; ++c) {
      ColumnProofOptions o;
      o.tolerance_deg = 1e-5;
      o.decimal_threshold = true;
      const ColumnProof p = prove_column_over(m, AlphaBox::point(spec.alpha_long, spec.alpha_short), Column(c), o);
      ASSERT_EQ(p.bounded, ref.column[c].bounded) << column_name(Column(c));
      EXPECT_EQ(p.bound, ref.column[c].bound) << column_name(Column(c));
      EXPECT_EQ(p.witness.case_id, ref.column[c].case_id) << column_name(Column(c));
      EXPECT_EQ(p.witness_enclosure, ref.column[c].witness_enclosure) << column_name(Column(c));
      EXPECT_EQ(p.boxes, ref.column[c].boxes);
    }
  }
}

// Sanitized scale: row 5 alone (of 1, 5, 7), every column over its box and both random α.
TEST(AlphaColumnProver, ABoxBoundHoldsAtRandomAlphaInsideTheBox) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<int> rows = certimesh::test_support::kSanitizedScale ? std::vector<int>{5} : std::vector<int>{1, 5, 7};
  for (int row : rows) {
    SCOPED_TRACE(row);
    const Setting s = setting_of(row);
    const auto spec = cases::row_spec(row);
    const RegimeModel m = build_regime_model(s, Regime::Open);
    const AlphaBox box{{spec.alpha_long - 1e-3, spec.alpha_short - 1e-3}, {spec.alpha_long + 1e-3, spec.alpha_short + 1e-3}};
    std::array<ColumnProof, kColumns> over;
    for (int c = 0; c < kColumns; ++c) {
      ColumnProofOptions o;
      o.tolerance_deg = 1e-3;
      over[c] = prove_column_over(m, box, Column(c), o);
      const ColumnProof& p = over[c];
      ASSERT_TRUE(p.bounded);
      EXPECT_TRUE(box.contains(p.witness_alpha[0], p.witness_alpha[1]));
      // The witness lies on the right side of the bound, within the tolerance.
      if (is_min_column(Column(c))) EXPECT_GE(p.witness_enclosure[0], p.bound);
      else EXPECT_LE(p.witness_enclosure[1], p.bound);
      EXPECT_LE(std::fabs(0.5 * (p.witness_enclosure[0] + p.witness_enclosure[1]) - p.bound), 1e-3 * (1 + 1e-6));
    }
    for (int k = 0; k < 2; ++k) {
      const double al = box.lo[0] + u(rng) * box.width(0), as = box.lo[1] + u(rng) * box.width(1);
      const RowResult at = official(s, al, as, 1e-4);
      for (int c = 0; c < kColumns; ++c) {
        ASSERT_TRUE(at.column[c].bounded);
        if (is_min_column(Column(c))) EXPECT_LE(over[c].bound, at.column[c].bound) << column_name(Column(c)) << " at " << al << ", " << as;
        else EXPECT_GE(over[c].bound, at.column[c].bound) << column_name(Column(c)) << " at " << al << ", " << as;
      }
    }
  }
}

TEST(AlphaColumnProver, DihedralColumnsAreUnboundedWhereACaseMayFlatten) {
  const RegimeModel m = build_regime_model(Setting{}, Regime::Open);
  ColumnProofOptions o;
  const ColumnProof p = prove_column_over(m, AlphaBox::point(0.36378, 0.33951), Column::MinDihedral, o);  // row 11
  EXPECT_FALSE(p.bounded);
  EXPECT_EQ(p.bound, 0.0);
  ASSERT_TRUE(p.flat.has_value());
  EXPECT_LE(orient_range(*p.flat, AlphaBox::point(0.36378, 0.33951))[0], 0.0);
  // The plane columns stay bounded.
  EXPECT_TRUE(prove_column_over(m, AlphaBox::point(0.36378, 0.33951), Column::MinPlane, o).bounded);
}
