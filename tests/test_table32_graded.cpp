// The CI gate of the graded proof: every row of the graded Table 3.2 is proven again (the
// uniform proof plus the graded extension under each protection of half-pyramids) and must
// equal the committed reports/table-3.2-graded.json — printed bounds, full bounds (to
// kBoundFullRelTol, see tests/support_reference_compare.hpp), subproblem counts, case
// fingerprints and counts — and keep what the report claims about the thesis.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "geometry/errors.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "reports/table32_graded_report.hpp"
#include "tests/support_reference_compare.hpp"
#include "verifier/graded_prover.hpp"

using namespace certimesh;

namespace {

const nlohmann::json& reference() {
  static const nlohmann::json j = [] {
    std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2-graded.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

class GradedRow : public ::testing::TestWithParam<int> {};

TEST_P(GradedRow, MatchesTheReference) {
  const int row = GetParam();
  const auto& ref = reference();
  ASSERT_EQ(ref["stencil_fingerprint"], stuffing::StencilTable::standard().fingerprint_hex())
      << "the stencil table changed: regenerate reports/table-3.2-graded.json with certimesh prove table-3.2-graded";
  verifier::ProveOptions o;
  o.tolerance_deg = ref["tolerance_deg"].get<double>();
  const auto r = verifier::prove_graded_row(row, cases::row_spec(row), stuffing::StencilTable::standard(), o);
  reports::Table32Meta meta;
  meta.tolerance_deg = o.tolerance_deg;
  meta.stencil_fingerprint = stuffing::StencilTable::standard().fingerprint_hex();
  const auto j = reports::graded_table32_json({r}, meta)["rows"][0];
  const auto& jr = ref["rows"][row - 1];
  ASSERT_EQ(jr["row"], row);
  EXPECT_EQ(j["case_fingerprint"], jr["case_fingerprint"]) << "the graded case enumeration changed";
  for (int c = 0; c < verifier::kColumns; ++c) {
    const char* name = verifier::column_name(verifier::Column(c));
    SCOPED_TRACE(name);
    for (const auto& v : r.variants) {
      test_support::expect_column_matches_reference(j[name][v.name], jr[name][v.name], v.name);
      const auto& col = v.combined[c];
      if (!col.bounded) continue;
      EXPECT_LE(std::fabs(col.witness - col.bound), o.tolerance_deg * (1 + 1e-6)) << v.name;
      EXPECT_TRUE(c % 2 == 0 ? col.witness_enclosure[0] >= col.bound : col.witness_enclosure[1] <= col.bound) << "witness beyond its own bound";
    }
    // A graded bound is never better than the uniform one: the leaf BCC tetrahedra are there.
    const auto& u = r.uniform.column[c];
    for (const auto& v : r.variants)
      if (u.bounded && v.combined[c].bounded) { EXPECT_TRUE(c % 2 == 0 ? v.combined[c].bound <= u.bound : v.combined[c].bound >= u.bound); }
    // The protections are ordered: diagonal ⊂ thesis ⊂ none (as case sets).
    const auto& th = r.variant("thesis").combined[c];
    const auto& no = r.variant("none").combined[c];
    const auto& di = r.variant("diagonal").combined[c];
    if (th.bounded && no.bounded) { EXPECT_TRUE(c % 2 == 0 ? no.bound <= th.bound : no.bound >= th.bound); }
    if (th.bounded && di.bounded) { EXPECT_TRUE(c % 2 == 0 ? di.bound >= th.bound : di.bound <= th.bound); }
  }
}

INSTANTIATE_TEST_SUITE_P(AllRows, GradedRow, ::testing::Range(1, 14), [](const auto& i) { return "row" + std::to_string(i.param); });

// The report's statements about the thesis, read from the committed reference.
TEST(GradedTable, ReproducesTheDaggeredRow11AndTable33) {
  const auto& ref = reference();
  const auto& r11 = ref["rows"][10]["max_plane"];
  EXPECT_EQ(r11["thesis"]["bound"].get<double>(), 158.1918) << "§3.5.3's first daggered value";
  EXPECT_TRUE(r11["thesis"]["matches_published"].get<bool>());
  for (const auto& k : ref["table_3_3"]) EXPECT_TRUE(k["matches_published"].get<bool>()) << k.dump();
}

TEST(GradedTable, TheMeshersThresholdsAreTheProvenDiagonalBounds) {
  for (const auto& r : reference()["rows"]) {
    const auto& b = stuffing::graded_guaranteed_bounds(r["row"].get<int>());
    for (int c = 0; c < verifier::kColumns; ++c) {
      const double v = stuffing::column_bound(b, c);
      const auto& x = r[verifier::column_name(verifier::Column(c))]["diagonal"]["bound"];
      if (x.is_null()) EXPECT_TRUE(std::isnan(v));
      else EXPECT_EQ(x.get<double>(), v) << "row " << r["row"] << " " << verifier::column_name(verifier::Column(c));
    }
  }
}

// `stuff --graded --double-sided --check-bounds` checks graded_double_sided_bounds: they must
// be the proven double-sided variant, on exactly the double-sided rows.
TEST(GradedTable, TheDoubleSidedThresholdsAreTheProvenDoubleSidedBounds) {
  int rows = 0;
  for (const auto& r : reference()["rows"]) {
    const int row = r["row"].get<int>();
    const bool two = r["min_dihedral"].contains("double-sided");
    EXPECT_EQ(two, stuffing::alpha_row(row).double_sided) << "row " << row;
    if (!two) {
      EXPECT_THROW(stuffing::graded_double_sided_bounds(row), InputError);
      continue;
    }
    ++rows;
    const auto& b = stuffing::graded_double_sided_bounds(row);
    for (int c = 0; c < verifier::kColumns; ++c) {
      const double v = stuffing::column_bound(b, c);
      const auto& x = r[verifier::column_name(verifier::Column(c))]["double-sided"]["bound"];
      if (x.is_null()) EXPECT_TRUE(std::isnan(v));
      else EXPECT_EQ(x.get<double>(), v) << "row " << row << " " << verifier::column_name(verifier::Column(c));
    }
  }
  EXPECT_EQ(rows, 3);
}

TEST(GradedTable, DiagonalOctantsKeepTheUniformDihedralAndPlaneBounds) {
  for (const auto& r : reference()["rows"])
    for (const char* c : {"min_dihedral", "max_dihedral", "min_plane", "max_plane"})
      EXPECT_TRUE(r[c]["diagonal"]["matches_uniform_table"].get<bool>()) << "row " << r["row"] << " " << c;
}

}  // namespace
