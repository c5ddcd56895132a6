// The one exit-code tail of the `prove` commands (app/prove_common): a proof whose checks
// hold exits 0 with nothing on stderr; each failed check is one "certimesh: ..." line on
// stderr and exit 1 — a reference that differs, an undecided Theorem 14.
#include <gtest/gtest.h>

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
  EXPECT_EQ(r.err, "certimesh: differs from " + tampered + ": row 1: case fingerprint changed\n" +
                       "certimesh: differs from " + tampered + ": row 1 min_dihedral: bound 8.9716 != reference 9.5\n");
}

TEST(CliProve, UndecidedTheorem14SaysSoFirstAndExitsOne) {
  const auto r = run_cli("prove theorem-14 --max-depth 3");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind("certimesh: Theorem 14: undecided\ncertimesh: Theorem 14: case ", 0), 0u) << r.err;
}

}  // namespace
