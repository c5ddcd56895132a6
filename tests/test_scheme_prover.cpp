// The CI gate of the general scheme prover (verifier/scheme_prover.*): the two committed
// schemes that model the existing meshers, run through the one general code path, give the
// committed reports' results for every row — uniform-bcc.json reports/table-3.2.json,
// interior-graded.json reports/table-3.2-graded.json (every protection) — bounds, case
// fingerprints and safety.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "reports/table32_report.hpp"
#include "verifier/scheme_prover.hpp"

using namespace certimesh;

namespace {

const nlohmann::json& committed(const std::string& name) {
  static std::map<std::string, nlohmann::json> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/" + name);
    it = cache.emplace(name, nlohmann::json::parse(in)).first;
  }
  return it->second;
}

cases::Scheme scheme(const std::string& file) { return cases::read_scheme(std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/" + file); }

double bound_of(const verifier::ColumnResult& col, int c) { return std::stod(reports::outward4(col.bound, c % 2 == 0)); }

}  // namespace

class SchemeRow : public ::testing::TestWithParam<int> {};

TEST_P(SchemeRow, UniformBccReproducesTable32) {
  const int row = GetParam();
  const auto& ref = committed("table-3.2.json");
  const auto s = scheme("uniform-bcc.json");
  verifier::ProveOptions o;
  o.tolerance_deg = ref["tolerance_deg"].get<double>();
  const auto r = verifier::prove_scheme_row(s, row, cases::scheme_row_spec(s, row), o);
  const auto& jr = ref["rows"][row - 1];
  ASSERT_EQ(jr["row"], row);
  ASSERT_TRUE(r.has_stuffed);
  EXPECT_EQ(r.stuffed.case_fingerprint, jr["case_fingerprint"]["hash"].get<std::string>());
  EXPECT_EQ(r.stuffed.cases, jr["case_fingerprint"]["cases"].get<int64_t>());
  EXPECT_EQ(r.stuffed.safety.safe, jr["safe"].get<bool>());
  ASSERT_EQ(r.variants.size(), 1u);
  for (int c = 0; c < verifier::kColumns; ++c) {
    const char* name = verifier::column_name(verifier::Column(c));
    const auto& col = r.variants[0].combined[c];
    const auto& jc = jr[name];
    EXPECT_FALSE(r.variants[0].from_whole[c]);
    if (jc["bound"].is_null()) {
      EXPECT_FALSE(col.bounded) << name;
      continue;
    }
    ASSERT_TRUE(col.bounded) << name;
    EXPECT_EQ(bound_of(col, c), jc["bound"].get<double>()) << name;
    EXPECT_EQ(col.case_id, jc["case"].get<std::string>()) << name;
  }
}

TEST_P(SchemeRow, InteriorGradedReproducesTheGradedTable) {
  const int row = GetParam();
  const auto& ref = committed("table-3.2-graded.json");
  const auto s = scheme("interior-graded.json");
  verifier::ProveOptions o;
  o.tolerance_deg = ref["tolerance_deg"].get<double>();
  const auto r = verifier::prove_scheme_row(s, row, cases::scheme_row_spec(s, row), o);
  const auto& jr = ref["rows"][row - 1];
  ASSERT_EQ(jr["row"], row);
  EXPECT_EQ(r.stuffed.case_fingerprint, jr["case_fingerprint"]["uniform"].get<std::string>());
  ASSERT_EQ(r.variants.size(), 3u);
  for (const auto& v : r.variants) {
    SCOPED_TRACE(v.name);
    ASSERT_TRUE(v.has_whole);
    EXPECT_EQ(v.whole.case_fingerprint, jr["case_fingerprint"][v.name]["hash"].get<std::string>());
    EXPECT_EQ(v.whole.degenerate_cases, jr["case_fingerprint"][v.name]["subproblems"]["degenerate_cases"].get<int64_t>());
    for (int c = 0; c < verifier::kColumns; ++c) {
      const char* name = verifier::column_name(verifier::Column(c));
      const auto& jc = jr[name][v.name];
      const auto& col = v.combined[c];
      if (jc["bound"].is_null()) {
        EXPECT_FALSE(col.bounded) << name;
        continue;
      }
      ASSERT_TRUE(col.bounded) << name;
      EXPECT_EQ(bound_of(col, c), jc["bound"].get<double>()) << name;
      EXPECT_EQ(col.case_id, jc["case"].get<std::string>()) << name;
      EXPECT_EQ(v.from_whole[c] ? col.witness_case.class_tag : std::string("leaf BCC"), jc["attained_by"].get<std::string>()) << name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllRows, SchemeRow, ::testing::Range(1, 14), [](const auto& i) { return "row" + std::to_string(i.param); });
