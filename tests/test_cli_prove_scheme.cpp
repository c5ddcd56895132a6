// certimesh prove scheme end to end (app/cmd_prove_scheme.cpp): the JSON's columns, the
// reference check, --derive, and bad input (one line on stderr, exit 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "cases/scheme.hpp"
#include "support_cli.hpp"

using certimesh::test_support::run_cli;
using certimesh::test_support::temp_path;

namespace {
std::string scheme(const std::string& f) { return std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/" + f; }
}  // namespace

TEST(CliProveScheme, UniformRowWritesColumnsAndPassesItsOwnReference) {
  const std::string out = temp_path("scheme-row13.json");
  const auto r = run_cli("prove scheme " + scheme("uniform-bcc.json") + " --rows 13 --json " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  for (const char* c : {"min_dihedral", "max_dihedral", "min_plane", "max_plane", "min_exposed_plane", "max_exposed_plane"}) {
    ASSERT_TRUE(j["columns"].contains(c)) << c;
    EXPECT_TRUE(j["columns"][c].contains("bound") && j["columns"][c].contains("witness") && j["columns"][c].contains("case")) << c;
  }
  std::ifstream ref(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2.json");
  const auto table = nlohmann::json::parse(ref);
  EXPECT_EQ(j["columns"]["min_dihedral"]["bound"], table["rows"][12]["min_dihedral"]["bound"]) << "row 13 of Table 3.2";
  EXPECT_EQ(run_cli("prove scheme " + scheme("uniform-bcc.json") + " --rows 13 --check-against " + out).code, 0);
  // A reference with another bound: exit 1, one line naming it.
  auto k = j;
  k["rows"][0]["variants"]["uniform"]["columns"]["min_dihedral"]["bound"] = 1.0;
  const std::string bad = temp_path("scheme-row13-bad.json");
  std::ofstream(bad) << k.dump();
  const auto d = run_cli("prove scheme " + scheme("uniform-bcc.json") + " --rows 13 --check-against " + bad);
  EXPECT_EQ(d.code, 1);
  EXPECT_NE(d.err.find("row 13 uniform min_dihedral bound: " + j["columns"]["min_dihedral"]["bound"].dump() + " != reference 1.0"), std::string::npos) << d.err;
  std::filesystem::remove(out);
  std::filesystem::remove(bad);
}

// A scheme's own "alpha" (cases/scheme.hpp) is what prove scheme proves when told no rows
// and no α: one row 0 at that α, single-sided, unordered; --rows and --alpha-* still win. A
// one-class scheme with no stuffed part keeps the proofs to milliseconds.
TEST(CliProveScheme, TheSchemesAlphaIsTheDefault) {
  nlohmann::json j = {{"format", "certimesh-scheme/1"}, {"name", "t"}, {"description", "t"}, {"rows", {1}}, {"stuffed", nullptr}};
  nlohmann::json c = {{"tag", "b"}, {"kind", "bcc"}, {"level", 0}, {"vertices", {{0, 0, 0}, {2, 0, 0}, {1, 1, 1}, {1, -1, 1}}}};
  c["warp_directions"] = {{{-2, 0, 0}}, {{2, 0, 0}}, {{1, 1, -1}}, {{0, -2, 0}}};
  j["whole_classes"] = {c};
  j["variants"] = {{{"name", "v"}, {"extra-octants", false}, {"diagonal-octants", false}, {"red-target-neighbours-warp", false}}};
  j["alpha"] = {{"alpha_long", 0.3}, {"alpha_short", 0.35}, {"found_by", "this test"}};
  const std::string file = temp_path("scheme-with-alpha.json"), out = temp_path("scheme-with-alpha-proof.json");
  std::ofstream(file) << j.dump();
  const auto row_of = [&](const std::string& args) {
    const auto r = run_cli("prove scheme " + file + " --threads 1 --json " + out + args);
    EXPECT_EQ(r.code, 0) << r.err;
    std::ifstream in(out);
    const auto p = nlohmann::json::parse(in);
    EXPECT_EQ(p["rows"].size(), 1u);
    return p["rows"][0];
  };
  const auto own = row_of("");
  EXPECT_EQ(own["row"], 0);
  EXPECT_EQ(own["alpha_long"], 0.3);
  EXPECT_EQ(own["alpha_short"], 0.35);
  EXPECT_EQ(own["ordered_warping"], false);
  EXPECT_EQ(own["double_sided"], false);
  EXPECT_EQ(own["columns"], row_of(" --alpha-long 0.3 --alpha-short 0.35")["columns"]);
  EXPECT_EQ(row_of(" --rows 1")["row"], 1);
  EXPECT_EQ(row_of(" --alpha-long 0.2 --alpha-short 0.25")["alpha_long"], 0.2);
  std::filesystem::remove(file);
  std::filesystem::remove(out);
}

TEST(CliProveScheme, DeriveWritesTheCommittedUncutScheme) {
  const std::string out = temp_path("derived.json");
  ASSERT_EQ(run_cli("prove scheme --derive octree-transition --write-scheme " + out).code, 0);
  std::ifstream a(out), b(scheme("octree-transition-uncut.json"));
  EXPECT_EQ(nlohmann::json::parse(a), nlohmann::json::parse(b)) << "regenerate cases/schemes/octree-transition-uncut.json";
  // Format 2, with the local-size warp limit.
  ASSERT_EQ(run_cli("prove scheme --derive red-green --warp-limit local-size --write-scheme " + out).code, 0);
  std::ifstream c(out), d(scheme("red-green-local-size-uncut.json"));
  EXPECT_EQ(nlohmann::json::parse(c), nlohmann::json::parse(d)) << "regenerate cases/schemes/red-green-local-size-uncut.json";
  // Format 3, the full scheme before the stencil search: it reads back.
  ASSERT_EQ(run_cli("prove scheme --derive red-green --warp-limit local-size --stencils longer-cut-edge --clamp --write-scheme " + out).code, 0);
  std::ifstream e(out);
  EXPECT_EQ(nlohmann::json::parse(e)["format"], "certimesh-scheme/3");
  EXPECT_NO_THROW(certimesh::cases::read_scheme(out));
  std::filesystem::remove(out);
}

TEST(CliProveScheme, BadInputIsOneLineAndExitTwo) {
  const std::vector<std::string> bad = {"prove scheme /nonexistent/scheme.json", "prove scheme", "prove scheme --derive nothing",
                                        "prove scheme " + scheme("uniform-bcc.json") + " --alpha-long 0.7 --alpha-short 0.3",
                                        "prove scheme " + scheme("uniform-bcc.json") + " --rows 15",  // past the α table (row 14 is certimesh's)
                                        "prove scheme --derive red-green --warp-limit sideways --write-scheme /dev/null",
                                        "prove scheme " + scheme("uniform-bcc.json") + " --warp-limit forbid",
                                        "prove scheme --derive kuhn-bisection-g9-s0 --write-scheme /dev/null",
                                        "prove scheme --derive red-green --clamp --write-scheme /dev/null",  // --clamp needs --stencils
                                        "prove scheme --derive kuhn-bisection-g7-s0 --stencils any --write-scheme /dev/null",  // every family has a cut part; G is 1..6
                                        "prove scheme --derive red-green --stencils diagonal --write-scheme /dev/null",
                                        "prove scheme --derive red-green --warp-limit forbid --stencils any --write-scheme /dev/null"};
  for (const std::string& args : bad) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
  }
}
