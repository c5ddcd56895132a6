// End-to-end tests of `certimesh stuff` and `certimesh quality`: exit codes, the JSON
// interface other tools depend on, and one-line errors.
#include <gtest/gtest.h>

#include "meshers/stuffing/alpha_table.hpp"
#include "support_cli.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

namespace {

using certimesh::test_support::CliRun;
CliRun run(const std::string& args) { return certimesh::test_support::run_cli(args); }
std::string tmp(const std::string& name) { return certimesh::test_support::temp_path(name); }

}  // namespace

TEST(CliStuff, WritesMeshesAndTheDocumentedJson) {
  const std::string json = tmp("torus.json"), vtu = tmp("torus.vtu"), obj = tmp("torus.obj"), svg = tmp("torus.svg");
  const CliRun r = run("stuff --shape torus --spacing 0.1 --alpha-row 2 -o " + vtu + " -o " + obj + " --json " + json + " --histogram " + svg);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"tetrahedra", "vertices", "boundary_triangles", "volume", "boundary_closed_manifold", "boundary_euler_characteristic",
                          "inverted_tetrahedra", "cut_function_evaluations"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"dihedral_deg", "plane_deg", "exposed_plane_deg"}) {
    EXPECT_TRUE(j[key].contains("min")) << key;
    EXPECT_TRUE(j[key].contains("max")) << key;
  }
  for (const char* key : {"cut_function", "meshing", "total"}) EXPECT_TRUE(j["seconds"].contains(key)) << key;
  EXPECT_EQ(j["boundary_euler_characteristic"], 0);
  EXPECT_EQ(j["boundary_closed_manifold"], true);
  EXPECT_EQ(j["inverted_tetrahedra"], 0);
  EXPECT_TRUE(std::filesystem::file_size(vtu) > 1000);
  EXPECT_TRUE(std::filesystem::file_size(svg) > 1000);
  // quality reads the mesh back and agrees.
  const CliRun q = run("quality " + vtu + " --json -");
  ASSERT_EQ(q.code, 0) << q.err;
  const auto jq = nlohmann::json::parse(q.out);
  EXPECT_EQ(jq["tetrahedra"], j["tetrahedra"]);
  EXPECT_NEAR(jq["dihedral_deg"]["min"].get<double>(), j["dihedral_deg"]["min"].get<double>(), 1e-9);
  for (const auto& f : {json, vtu, obj, svg}) std::filesystem::remove(f);
}

TEST(CliStuff, BadInputExitsTwoWithOneClearLine) {
  const struct {
    const char* args;
    const char* says;
  } cases[] = {
      {"stuff --shape cube", "unknown shape"},
      {"stuff --alpha-row 15", "alpha row 15"},  // 1-13 the thesis's, 14 certimesh's
      {"stuff --spacing 0", "spacing"},
      {"stuff --spacing -0.1", "spacing"},
      {"stuff --alpha-long 0.7 --alpha-short 0.3", "alpha_long"},
      {"stuff --alpha-long 0.2 --alpha-short 0", "alpha_short"},
      {"stuff --spacing 0.1 -o /nonexistent-dir/x.vtu", "/nonexistent-dir/x.vtu"},
      {"stuff -o out.xyz", "unknown mesh extension"},
      {"stuff --spacing 1e-6", "MB"},
      {"stuff --double-sided", "--box"},
      {"stuff --quadruple-zero maybe", "quadruple-zero"},
      {"quality /nonexistent.vtu", "/nonexistent.vtu"},
      {"frobnicate", "frobnicate"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
  }
}

// A domain thinner than the lattice resolves meshes to nothing: exit 1, one line, no file
// (before, every mesher wrote an empty mesh and exited 0).
TEST(CliStuff, AnEmptyMeshIsRefusedNotWritten) {
  for (const char* mesher : {"", " --graded", " --graded-surface --top-level 2"}) {
    const std::string vtu = tmp("empty.vtu");
    const CliRun r = run(std::string("stuff --shape 'sphere(0.01)' --spacing 0.09 --threads 1 -o ") + vtu + mesher);
    EXPECT_EQ(r.code, 1) << mesher << "\n" << r.err;
    EXPECT_NE(r.err.find("is empty"), std::string::npos) << mesher << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << mesher << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(vtu)) << mesher;
  }
}

TEST(CliStuff, CheckBoundsPassesForEveryRowOnATorus) {
  for (int row = 1; row <= certimesh::stuffing::kAlphaRows; ++row) {  // the thesis's rows and certimesh's row 14
    const std::string ordered = certimesh::stuffing::alpha_row(row).ordered_warping ? " --ordered-warping" : "";
    const CliRun r = run("stuff -q --shape torus --spacing 0.09 --check-bounds --alpha-row " + std::to_string(row) + ordered);
    EXPECT_EQ(r.code, 0) << "row " << row << ": " << r.err;
  }
}
