// The committed lattice reports (reports/table-4.1.*, reports/theorem-14.*,
// reports/lemmas-11-12.md) are regenerated in-process and must match exactly; the CLI's
// exit codes for the lattice statements are checked end to end.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "reports/lattice_report.hpp"
#include "reports/theorem14_report.hpp"
#include "verifier/lattice/theorem14.hpp"

namespace {
using namespace certimesh::verifier::lattice;
using namespace certimesh::reports;

std::string slurp(const std::string& rel) {
  std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/" + rel);
  EXPECT_TRUE(in.good()) << "missing committed report reports/" << rel;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LatticeReports, Table41MatchesCommitted) {
  const Table41 t = table41();
  EXPECT_EQ(nlohmann::json::parse(slurp("table-4.1.json")), table41_json(t)) << "regenerate: certimesh prove table-4.1 --json reports/table-4.1.json";
  EXPECT_EQ(slurp("table-4.1.md"), table41_markdown(t));
}

TEST(LatticeReports, LemmasMatchCommitted) {
  EXPECT_EQ(slurp("lemmas-11-12.md"), lemma11_markdown(prove_lemma11()) + lemma12_markdown(prove_lemma12()));
}

TEST(LatticeReports, Theorem14MatchesCommitted) {
  const auto r = prove_theorem14();
  EXPECT_EQ(nlohmann::json::parse(slurp("theorem-14.json")), theorem14_json(r)) << "regenerate: certimesh prove theorem-14 --json reports/theorem-14.json";
  EXPECT_EQ(slurp("theorem-14.md"), theorem14_markdown(r));
}

int run(const std::string& args) {
  const int s = std::system((std::string(CERTIMESH_CLI) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

TEST(LatticeReports, CliExitCodes) {
  EXPECT_EQ(run("prove lemma-11"), 0);
  EXPECT_EQ(run("prove lemma-12"), 0);
  EXPECT_EQ(run("prove table-4.1 --json -"), 0);
  EXPECT_EQ(run("prove table-4.1 --json /nonexistent-dir/x.json"), 2);
  EXPECT_EQ(run("prove lemma-11 --bogus"), 2);
  EXPECT_EQ(run("prove theorem-14 --max-depth 99"), 2);
}

}  // namespace
