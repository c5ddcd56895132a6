// certimesh search-alpha (app/cmd_search_alpha.cpp): bad input is one line on stderr and
// exit 2; a point region proves that α as prove table-3.2 does and writes its JSON.
#include <gtest/gtest.h>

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
                                 "--box 0.1,0.2,0.1,0.2"}) {                                 // no objective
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
