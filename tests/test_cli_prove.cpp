// The one exit-code tail of the `prove` commands (app/prove_common): a proof whose checks
// hold exits 0 with nothing on stderr; each failed check is one "certimesh: ..." line on
// stderr and exit 1 — a reference that differs, an undecided Theorem 14.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support_cli.hpp"

using certimesh::test_support::run_cli;
using certimesh::test_support::temp_path;

namespace {

std::string reference_path() { return std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2.json"; }

TEST(CliProve, Table32RowAgreeingWithReferenceAndThesisExitsZero) {
  const auto r = run_cli("prove table-3.2 --rows 1 --check-published --check-against " + reference_path());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(CliProve, Table32DifferingReferenceIsOneLinePerDifferenceAndExitOne) {
  std::ifstream in(reference_path());
  nlohmann::json ref = nlohmann::json::parse(in);
  ref["rows"][0]["min_dihedral"]["bound"] = 9.5;
  ref["rows"][0]["case_fingerprint"]["hash"] = "0000000000000000";
  const std::string tampered = temp_path("tampered-table-3.2.json");
  std::ofstream(tampered) << ref.dump();
  const auto r = run_cli("prove table-3.2 --rows 1 --check-against " + tampered);
  std::filesystem::remove(tampered);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "certimesh: differs from " + tampered + ": row 1 case fingerprint: \"b4935f5d9c0c9311\" != reference \"0000000000000000\"\n" +
                       "certimesh: differs from " + tampered + ": row 1 min_dihedral bound: 8.9716 != reference 9.5\n");
}

// The graded table's comparer reads every variant: a changed diagonal-variant fingerprint and
// bound are each one line (the run's loose-entry warnings come first and are not failures).
TEST(CliProve, GradedDifferingReferenceNamesTheVariant) {
  std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2-graded.json");
  nlohmann::json ref = nlohmann::json::parse(in);
  ref["rows"][12]["min_dihedral"]["diagonal"]["bound"] = 1.0;
  ref["rows"][12]["case_fingerprint"]["diagonal"]["hash"] = "0000000000000000";
  const std::string tampered = temp_path("tampered-table-3.2-graded.json");
  std::ofstream(tampered) << ref.dump();
  const auto r = run_cli("prove table-3.2-graded --rows 13 --tolerance 1e-5 --json /dev/null --check-against " + tampered);
  std::filesystem::remove(tampered);
  EXPECT_EQ(r.code, 1);
  const std::string head = "certimesh: differs from " + tampered + ": row 13 ";
  EXPECT_NE(r.err.find(head + "case fingerprint (diagonal): \"57bd9b64e319c07d\" != reference \"0000000000000000\"\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(head + "min_dihedral (diagonal) bound: 7.4904 != reference 1.0\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("(none) bound"), std::string::npos) << r.err;  // the other variants agree
}

// Row 13's minimum exposed plane angle at 1e-5° (the committed reference's tolerance) is
// loose: a subproblem reaches the minimum box width. The bound is proven, so the run passes,
// but stderr names the entry and its gap, the Markdown marks it, and --strict fails.
TEST(CliProve, LooseEntryIsAWarningAndFailsUnderStrict) {
  const auto r = run_cli("prove table-3.2 --rows 13 --tolerance 1e-5 --markdown -");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("certimesh: warning: row 13 min_exposed_plane: loose"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gap |witness - bound| = 1e-05°"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("max_exposed_plane"), std::string::npos) << r.err;  // row 13's other entries meet the tolerance
  EXPECT_NE(r.out.find("16.4299 ✓ ‡"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("‡ loose:"), std::string::npos);
  const auto s = run_cli("prove table-3.2 --rows 13 --tolerance 1e-5 --strict");
  EXPECT_EQ(s.code, 1) << s.err;
  EXPECT_NE(s.err.find("certimesh: row 13 min_exposed_plane: loose"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("(--strict)"), std::string::npos) << s.err;
}

TEST(CliProve, UndecidedTheorem14SaysSoFirstAndExitsOne) {
  const auto r = run_cli("prove theorem-14 --max-depth 3");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind("certimesh: Theorem 14: undecided\ncertimesh: Theorem 14: case ", 0), 0u) << r.err;
}

}  // namespace
