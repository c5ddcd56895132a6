// The CI gate of the proof: every row of Table 3.2 is proven again on the double backend at
// the reference's tolerance and must equal the committed reports/table-3.2.json — printed
// bounds, full bounds (to kBoundFullRelTol, see tests/support_reference_compare.hpp), case
// and subproblem counts, safety, stencil and case fingerprints — and the thesis's printed
// values; every witness must replay through the real stuffing mesher.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "meshers/stuffing/alpha_table.hpp"
#include "tests/support_reference_compare.hpp"
#include "reports/table32_report.hpp"
#include "verifier/realizer.hpp"
#include "verifier/table32_prover.hpp"

using namespace certimesh;

namespace {

const nlohmann::json& reference() {
  static const nlohmann::json j = [] {
    std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

class Table32Row : public ::testing::TestWithParam<int> {};

TEST_P(Table32Row, MatchesTheReferenceAndTheThesisAndReplays) {
  const int row = GetParam();
  const auto& ref = reference();
  ASSERT_EQ(ref["stencil_fingerprint"], stuffing::StencilTable::standard().fingerprint_hex())
      << "the stencil table changed: regenerate reports/table-3.2.json with certimesh prove table-3.2";
  const auto& R = stuffing::alpha_row(row);
  const cases::RowSpec spec = cases::row_spec(row);
  verifier::ProveOptions o;
  o.tolerance_deg = ref["tolerance_deg"].get<double>();
  const auto r = verifier::prove_row(row, spec, stuffing::StencilTable::standard(), o);
  reports::Table32Meta meta;
  meta.tolerance_deg = o.tolerance_deg;
  meta.stencil_fingerprint = stuffing::StencilTable::standard().fingerprint_hex();
  const auto j = reports::table32_json({r}, meta)["rows"][0];
  const auto& jr = ref["rows"][row - 1];
  ASSERT_EQ(jr["row"], row);
  EXPECT_EQ(j["case_fingerprint"]["hash"], jr["case_fingerprint"]["hash"]) << "the case enumeration changed";
  EXPECT_EQ(j["case_fingerprint"]["cases"], jr["case_fingerprint"]["cases"]);
  EXPECT_EQ(j["case_fingerprint"]["per_class"], jr["case_fingerprint"]["per_class"]);
  EXPECT_EQ(j["subproblems"], jr["subproblems"]) << "the subproblem counts changed";
  EXPECT_EQ(j["safe"], jr["safe"]);
  EXPECT_EQ(j["safe"].get<bool>(), R.safe) << "Table 3.1's safe column";
  for (int c = 0; c < verifier::kColumns; ++c) {
    const char* name = verifier::column_name(verifier::Column(c));
    SCOPED_TRACE(name);
    test_support::expect_column_matches_reference(j[name], jr[name], name);
    EXPECT_TRUE(j[name]["matches_published"].get<bool>()) << "differs from the thesis: " << j[name].dump();
    const auto& col = r.column[c];
    if (!col.bounded) continue;
    EXPECT_LE(std::fabs(col.witness - col.bound), o.tolerance_deg * (1 + 1e-6));
    EXPECT_TRUE(c % 2 == 0 ? col.witness_enclosure[0] >= col.bound : col.witness_enclosure[1] <= col.bound) << "witness beyond its own bound";
    // The witness configuration, meshed by the real mesher, emits the witness tetrahedron.
    const auto s = verifier::witness_parameters(col.witness_problem, col.witness_case, col.lambda, spec);
    const auto real = verifier::realize(col.witness_case, s, spec);
    const auto rep = verifier::replay(real, col.witness_problem, spec, col.witness_case.tet < 0);
    ASSERT_TRUE(rep.found) << rep.why << " for " << col.case_id;
    EXPECT_NEAR(rep.angle_deg, col.witness, 1e-4);
  }
}

// The gate itself: a full bound moved by 1e-9 relative (far below the 4-decimal figure,
// which stays the same) or a subproblem dropped is a failure; the reference itself passes.
TEST(Table32ReferenceGate, CatchesFullBoundAndSubproblemChanges) {
  const auto& col = reference()["rows"][7]["max_exposed_plane"];
  test_support::expect_column_matches_reference(col, col, "unchanged");
  auto moved = col;
  moved["bound_full"] = col["bound_full"].get<double>() * (1 + 1e-9);
  ASSERT_EQ(reports::outward4(moved["bound_full"].get<double>(), false), reports::outward4(col["bound_full"].get<double>(), false));
  EXPECT_NONFATAL_FAILURE(test_support::expect_column_matches_reference(moved, col, "moved"), "full bound");
  auto fewer = col;
  fewer["subproblems"] = col["subproblems"].get<int64_t>() - 1;
  EXPECT_NONFATAL_FAILURE(test_support::expect_column_matches_reference(fewer, col, "fewer"), "subproblem count");
}

INSTANTIATE_TEST_SUITE_P(AllRows, Table32Row, ::testing::Range(1, stuffing::kAlphaRows + 1), [](const auto& i) { return "row" + std::to_string(i.param); });

}  // namespace
