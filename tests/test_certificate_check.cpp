// certimesh-check on real certificates: a whole Table 3.2 row is accepted, and every
// mutation of it (certimesh-cert-mutate) is rejected by the check that should catch it
// (reports/trust.md). The certificate of the row is written once per build (cached under the
// build directory, keyed by the prover binary) and shared by the test processes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <fstream>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "support_cli.hpp"
#include "support_sanitized_scale.hpp"

namespace {

using certimesh::test_support::CliRun;
using certimesh::test_support::run_program;

// Row 13 has the fewest cases of Table 3.1 (22692): the smallest whole-row certificate.
constexpr int kRow = 13;

std::string cache_dir() {
  struct stat s {};
  ::stat(CERTIMESH_CLI, &s);
  const std::filesystem::path d = std::filesystem::path(CERTIMESH_TEST_CACHE) / ("certificates-" + std::to_string(s.st_mtime) + "-" + std::to_string(s.st_size));
  std::filesystem::create_directories(d);
  return d.string();
}

// The certificate `name` of `prove args`, written once (to a temporary name, then renamed,
// so that concurrent test processes never read half a file).
std::string certificate(const std::string& name, const std::string& prove_args) {
  const std::string path = cache_dir() + "/" + name;
  if (std::filesystem::exists(path)) return path;
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  const CliRun r = run_program(CERTIMESH_CLI, "prove " + prove_args + " --certificate " + tmp);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  std::filesystem::rename(tmp, path);
  return path;
}

std::string row_certificate() { return certificate("table-3.2-row" + std::to_string(kRow) + ".cert", "table-3.2 --rows " + std::to_string(kRow)); }

CliRun check(const std::string& path) { return run_program(CERTIMESH_CHECK, path + " --threads 2"); }

TEST(CertificateCheck, AcceptsAWholeRow) {
  const CliRun r = check(row_certificate());
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ACCEPTED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("row 13: 22692 cases (the placement rules give the same)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sealed content intact"), std::string::npos) << r.out;
}

TEST(CertificateCheck, BadUsageExitsTwo) {
  EXPECT_EQ(run_program(CERTIMESH_CHECK, "").code, 2);
  EXPECT_EQ(run_program(CERTIMESH_CHECK, "/nonexistent/certificate").code, 2);
  const std::string junk = certimesh::test_support::temp_path("junk.cert");
  { std::ofstream(junk) << "not a certificate"; }
  const CliRun r = run_program(CERTIMESH_CHECK, junk);
  std::filesystem::remove(junk);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("CMSHCERT"), std::string::npos) << r.err;
}

struct Mutation {
  const char* kind;
  const char* check;  // the one check that must reject it
};

void PrintTo(const Mutation& m, std::ostream* os) { *os << m.kind << " -> " << m.check; }

class CertificateMutation : public ::testing::TestWithParam<Mutation> {};

TEST_P(CertificateMutation, IsRejectedByItsCheck) {
  const Mutation m = GetParam();
  const std::string in = row_certificate();
  const std::string out = certimesh::test_support::temp_path(std::string("mutated-") + m.kind + ".cert");
  const CliRun mu = run_program(CERTIMESH_CERT_MUTATE, std::string(m.kind) + " " + in + " " + out);
  ASSERT_EQ(mu.code, 0) << mu.out << mu.err;
  const CliRun r = check(out);
  std::filesystem::remove(out);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  // Exactly this check, and no other, names the failure.
  const std::string want = std::string("REJECTED by the ") + m.check + " check:";
  EXPECT_NE(r.out.find(want), std::string::npos) << "want \"" << want << "\"\n" << r.out;
  EXPECT_EQ(r.out.find("ACCEPTED"), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Row13, CertificateMutation,
                         ::testing::Values(Mutation{"bound", "bound"}, Mutation{"leaf-deleted", "tiling"}, Mutation{"leaf-shrunk", "tiling"},
                                           Mutation{"case-dropped", "case list"}, Mutation{"stencil", "stencil table"},
                                           Mutation{"test-swapped", "leaf test"}, Mutation{"alpha", "alpha"}, Mutation{"truncated", "file length"},
                                           Mutation{"bit-flip", "content hash"}),
                         [](const ::testing::TestParamInfo<Mutation>& i) {
                           std::string n = i.param.kind;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// The graded table's certificate (one row: the uniform proof and the three extensions) and
// Theorem 14's (the four boxes of p) are accepted too. Slow: minutes each.
TEST(CertificateCheckSlow, AcceptsAGradedRow) {
  const CliRun r = check(certificate("table-3.2-graded-row1.cert", "table-3.2-graded --rows 1"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ACCEPTED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("graded (diagonal)"), std::string::npos) << r.out;
}

TEST(CertificateCheckSlow, AcceptsTheorem14) {
  const CliRun r = check(certificate("theorem-14.cert", "theorem-14"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ACCEPTED"), std::string::npos) << r.out;
  for (int c = 1; c <= 4; ++c)
    EXPECT_NE(r.out.find("Theorem 14 case " + std::to_string(c) + ":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the theorem's bounds hold"), std::string::npos) << r.out;
}

// The whole Table 3.2 (rows 1-13 and certimesh's row 14): CI re-checks the complete
// certificate on every run (scripts/bench-certificates.sh stays the benchmark of the same two
// commands). The checker's case count must be the committed report's, row by row summed; row
// 14 is in the checker's own statement of the α table, with its safety and bounds. Sanitized
// scale: rows 13 and 14 only (the fewest cases, and row 14 with its statement), every check
// on them: each row checked, their case count summed, row 14's safety and bound, the seal.
TEST(CertificateCheckSlow, AcceptsTheWholeTable32) {
  using certimesh::test_support::kSanitizedScale;
  std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2.json");
  const auto report = nlohmann::json::parse(in);
  const auto in_run = [](int row) { return !kSanitizedScale || row >= 13; };
  int64_t cases = 0;
  for (const auto& row : report["rows"]) {
    if (in_run(row["row"].get<int>())) cases += row["case_fingerprint"]["cases"].get<int64_t>();
  }
  const CliRun r = kSanitizedScale ? check(certificate("table-3.2-rows13-14.cert", "table-3.2 --rows 13,14"))
                                   : check(certificate("table-3.2.cert", "table-3.2"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("ACCEPTED"), std::string::npos) << r.out;
  for (const auto& row : report["rows"]) {
    if (in_run(row["row"].get<int>())) {
      EXPECT_NE(r.out.find("  row " + row["row"].dump() + ": "), std::string::npos) << "row " << row["row"] << " not checked\n" << r.out;
    }
  }
  EXPECT_NE(r.out.find("checked: " + std::to_string(cases) + " cases,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("row 14 safety: safe"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("min dihedral 7.7070"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sealed content intact"), std::string::npos) << r.out;
}

// A Theorem 14 certificate whose star is not the one the box face vertices give is rejected
// before any leaf is evaluated (the bound and leaf mutations of Theorem 14 take a whole check
// each: reports/trust.md lists them, measured by hand).
TEST(CertificateCheckSlow, RejectsTheorem14WithAnAlteredStar) {
  const std::string in = certificate("theorem-14.cert", "theorem-14");
  const std::string out = certimesh::test_support::temp_path("mutated-t14-star.cert");
  const CliRun mu = run_program(CERTIMESH_CERT_MUTATE, "t14-star " + in + " " + out);
  ASSERT_EQ(mu.code, 0) << mu.out << mu.err;
  const CliRun r = check(out);
  std::filesystem::remove(out);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("REJECTED by the star check:"), std::string::npos) << r.out;
}

}  // namespace
