// End-to-end tests of `certimesh improve` and `certimesh stuff --improve`: the improvement
// JSON, the bounds check afterwards, a mesh file improved with its domain, one-line errors.
#include <gtest/gtest.h>

#include "support_cli.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

using certimesh::test_support::CliRun;
CliRun run(const std::string& args) { return certimesh::test_support::run_cli(args); }
std::string tmp(const std::string& name) { return certimesh::test_support::temp_path(name); }

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(CliImprove, StuffImproveReportsTheImprovementAndStillPassesTheBoundsCheck) {
  const std::string json = tmp("imp.json"), mesh = tmp("imp.mesh");
  const CliRun r = run("stuff --shape torus --spacing 0.12 --alpha-row 2 --improve --improve-goal 28 --check-bounds -o " + mesh + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("improvement:"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << "no progress line unless stderr is a terminal: " << r.err;
  const auto j = read_json(json);
  const auto& imp = j["improvement"];
  for (const char* key : {"passes", "operations", "seconds", "stopped", "before", "after", "history", "goal_deg"}) EXPECT_TRUE(imp.contains(key)) << key;
  for (const char* kind : {"smoothing", "flip23", "flip32", "flip44", "edge_removal", "boundary_flip22", "boundary_edge_removal",
                           "multi_face_removal", "insertion", "contraction"})
    EXPECT_TRUE(imp["operations"].contains(kind)) << kind;
  EXPECT_EQ(imp["stopped"], "goal");
  EXPECT_GT(imp["operations"]["smoothing"].get<int64_t>(), 0);
  // Before and after: the angle statistics and the histograms.
  const auto& before = imp["before"]["mesh"];
  const auto& after = imp["after"]["mesh"];
  EXPECT_EQ(before["dihedral_histogram_2deg"].size(), 90u);
  EXPECT_EQ(after["dihedral_histogram_2deg"].size(), 90u);
  EXPECT_LT(before["dihedral_deg"]["min"].get<double>(), 28);
  EXPECT_GE(after["dihedral_deg"]["min"].get<double>(), 28);
  EXPECT_LE(after["dihedral_deg"]["max"].get<double>(), 124);
  // The top-level statistics are the improved mesh's.
  EXPECT_EQ(j["dihedral_deg"]["min"], after["dihedral_deg"]["min"]);
  EXPECT_EQ(j["table_3_2_published"]["mesh_within"], true);
  EXPECT_EQ(j["boundary_euler_characteristic"], 0);
  EXPECT_EQ(j["inverted_tetrahedra"], 0);
  // `improve` of that mesh again: already at the goal, nothing to do.
  const CliRun again = run("improve " + mesh + " --shape torus --alpha-row 2 --goal 28 --check-bounds --json -");
  ASSERT_EQ(again.code, 0) << again.err;
  const auto ja = nlohmann::json::parse(again.out);
  EXPECT_EQ(ja["improvement"]["stopped"], "goal");
  EXPECT_EQ(ja["improvement"]["passes"], 0);
  for (const auto& f : {json, mesh}) std::filesystem::remove(f);
}

TEST(CliImprove, ImprovesAMeshFileWithItsDomain) {
  const std::string in = tmp("raw.vtu"), out = tmp("better.vtu"), json = tmp("better.json"), svg = tmp("before.svg"), svg2 = tmp("after.svg");
  ASSERT_EQ(run("stuff --shape 'sphere(1)' --spacing 0.2 --alpha-row 3 -q -o " + in).code, 0);
  const CliRun r = run("improve " + in + " --shape 'sphere(1)' --alpha-row 3 --goal 32 --threads 2 --check-bounds -q -o " + out + " --json " + json +
                       " --histogram " + svg2 + " --histogram-before " + svg);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(json);
  EXPECT_EQ(j["bounds_within"], true);
  EXPECT_EQ(j["boundary_topology_kept"], true);
  EXPECT_GT(j["dihedral_deg"]["min"].get<double>(), j["improvement"]["before"]["mesh"]["dihedral_deg"]["min"].get<double>());
  EXPECT_GT(std::filesystem::file_size(svg), 1000u);
  EXPECT_GT(std::filesystem::file_size(svg2), 1000u);
  // The improved file reads back with the same statistics.
  const CliRun q = run("quality " + out + " --json -");
  ASSERT_EQ(q.code, 0) << q.err;
  const auto jq = nlohmann::json::parse(q.out);
  EXPECT_EQ(jq["tetrahedra"], j["tetrahedra"]);
  EXPECT_NEAR(jq["dihedral_deg"]["min"].get<double>(), j["dihedral_deg"]["min"].get<double>(), 1e-6);
  for (const auto& f : {in, out, json, svg, svg2}) std::filesystem::remove(f);
}

TEST(CliImprove, BadInputExitsTwoWithOneClearLine) {
  const std::string in = tmp("small.mesh");
  ASSERT_EQ(run("stuff --shape 'sphere(1)' --spacing 0.4 -q -o " + in).code, 0);
  const struct {
    std::string args, says;
  } cases[] = {
      {"improve " + in, "domain"},
      {"improve " + in + " --shape 'sphere(1)' --surface x.off", "one domain"},
      {"improve " + in + " --shape 'sphere(1)' --goal 91", "goal"},
      {"improve " + in + " --shape 'sphere(1)' --seconds -1", "seconds"},
      {"improve " + in + " --shape 'sphere(1)' --graded", "--alpha-row"},
      {"improve /nonexistent/m.vtu --shape 'sphere(1)'", "m.vtu"},
      {"improve " + in + " --shape 'sphere(1)' -o out.xyz", "out.xyz"},
      {"stuff --shape 'sphere(1)' --spacing 0.4 --improve --improve-goal 0", "--improve-goal"},
      {"stuff --double-sided --box -1,-1,-1,1,1,1 --shape 'sphere(0.5)' --spacing 0.4 --improve", "--improve"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  std::filesystem::remove(in);
}
