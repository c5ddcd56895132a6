// certimesh search-alpha (app/cmd_search_alpha.cpp): bad input is one line on stderr and
// exit 2; a point region proves that α as prove table-3.2 does and writes its JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support_cli.hpp"

using certimesh::test_support::run_cli;
using certimesh::test_support::temp_path;

TEST(CliSearchAlpha, BadInputIsOneLineAndExitTwo) {
  for (const std::string args : {"--objective min_dihedral --box 0.3,0.2,0.1,0.2",          // empty box
                                 "--objective min_dihedral --box 0.1,0.6,0.1,0.2",          // α outside (0, 1/2]
                                 "--objective min_dihedral --box 0,0,0.1,0.2",              // no α > 0
                                 "--objective min_angle",                                    // unknown column
                                 "--objective min_dihedral --constraint 'max_plane<=150' --constraint 'max_plane>=151'",  // contradictory
                                 "--objective min_dihedral --constraint max_plane=150",    // malformed
                                 "--objective min_dihedral --budget -3",
                                 "--box 0.1,0.2,0.1,0.2",                                   // no objective
                                 "--objective min_dihedral --box 0.1,0.2,0.1,0.2 --plot f.svg",  // --plot without --pareto
                                 "--pareto min_dihedral",                                   // one column
                                 "--pareto min_dihedral,min_dihedral",                      // the same column twice
                                 "--pareto min_dihedral,max_angle",                         // unknown column
                                 "--pareto min_dihedral,max_dihedral --objective min_dihedral",
                                 "--pareto min_dihedral,max_dihedral --pareto-steps 99",
                                 "--pareto min_dihedral,max_dihedral --box 0.3,0.2,0.1,0.2",  // empty box
                                 "--pareto min_dihedral,max_dihedral --plot-with /nonexistent.json"}) {
    const auto r = run_cli("search-alpha " + args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

TEST(CliSearchAlpha, APointRegionIsProvenAsTheRowIs) {
  const std::string json = temp_path("search-alpha-row2.json");
  const auto r = run_cli("search-alpha --objective min_dihedral --box 0.28511,0.28511,0.39882,0.39882 --json " + json);
  EXPECT_EQ(r.code, 0) << r.err;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  std::filesystem::remove(json);
  EXPECT_TRUE(j["found"].get<bool>());
  EXPECT_NEAR(j["best_value"].get<double>(), 10.7843, 5e-5);  // Table 3.2's row 2 (reports/table-3.2.json)
  EXPECT_FALSE(j["global"]["complete"].get<bool>()) << "a point box cannot be split: it stays open";
}

// --graded: the search's point proofs are the graded table's (prove table-3.2-graded, the
// diagonal variant's combined bounds): at row 5's α every column equals the committed
// reports/table-3.2-graded.json, and min exposed plane is the graded 14.3153°, not the
// uniform 15.1645° (a search that ignored --graded would fail here). The graded report's
// combined bounds are rounded outward to 4 decimals: equal to that rounding.
TEST(CliSearchAlpha, GradedPointsReproveInTheGradedTable) {
  const std::string json = temp_path("search-alpha-graded-row5.json");
  const auto r = run_cli("search-alpha --graded --safe --ordered-warping --objective min_exposed_plane --box 0.24999,0.24999,0.42978,0.42978 --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  std::filesystem::remove(json);
  std::ifstream gin(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2-graded.json");
  const auto graded = nlohmann::json::parse(gin)["rows"][4];
  ASSERT_EQ(graded["row"], 5);
  ASSERT_TRUE(j["found"].get<bool>());
  for (const char* c : {"min_dihedral", "max_dihedral", "min_plane", "max_plane", "min_exposed_plane", "max_exposed_plane"}) {
    ASSERT_TRUE(j["best"][c]["bounded"].get<bool>()) << c;
    // The graded report keeps the combined bound rounded outward to 4 decimals.
    const double mine = j["best"][c]["bound"].get<double>(), table = graded[c]["diagonal"]["bound_full"].get<double>();
    EXPECT_LT(std::fabs(mine - table), 1e-4) << c;
    EXPECT_TRUE(std::string(c).rfind("min_", 0) == 0 ? mine >= table : mine <= table) << c << ": the rounding is outward";
  }
  EXPECT_NEAR(j["best_value"].get<double>(), 14.3153, 1e-4);
}

// --pareto on a small box: every front point is proven (its pair is the point's proof), the
// front is nondominated, the certificate's steps bound it, and --plot writes a real SVG plot.
TEST(CliSearchAlpha, ParetoFrontIsProvenAndPlotted) {
  const std::string json = temp_path("search-alpha-pareto.json"), svg = temp_path("search-alpha-pareto.svg");
  const auto r = run_cli("search-alpha --pareto min_dihedral,max_dihedral --box 0.28,0.29,0.39,0.40 --gap 0.05 --budget 8 --pareto-steps 2 --threads 2 --json " +
                         json + " --plot " + svg);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  ASSERT_FALSE(j["front"].empty());
  for (const auto& p : j["front"]) {
    EXPECT_EQ(p["first"], p["point"]["min_dihedral"]["bound"]);
    EXPECT_EQ(p["second"], p["point"]["max_dihedral"]["bound"]);
    for (const auto& q : j["front"])
      EXPECT_FALSE(q["first"].get<double>() >= p["first"].get<double>() && q["second"].get<double>() <= p["second"].get<double>() && q != p)
          << "dominated: " << p.dump();
  }
  ASSERT_EQ(j["steps"].size(), 4u);  // second alone, two constrained, first alone
  const auto& first_alone = j["steps"][3];
  ASSERT_FALSE(first_alone["no_alpha_beats"].is_null());
  for (const auto& p : j["front"]) EXPECT_LE(p["first"].get<double>(), first_alone["no_alpha_beats"].get<double>()) << "beyond the certificate";
  EXPECT_EQ(j["thesis_rows"].size(), 1u) << "row 2's α lies in the box (rows 1 and 11 do not)";
  std::ifstream sin(svg);
  const std::string s((std::istreambuf_iterator<char>(sin)), std::istreambuf_iterator<char>());
  std::filesystem::remove(json);
  std::filesystem::remove(svg);
  EXPECT_EQ(s.rfind("<svg", 0), 0u);
  for (const char* needle : {"<circle", "stroke-dasharray", "row 2", "min_dihedral (degrees, maximized)", "max_dihedral (degrees, minimized)", "proven front"})
    EXPECT_NE(s.find(needle), std::string::npos) << needle;
}
