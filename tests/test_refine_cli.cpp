// End-to-end tests of `certimesh refine`: the JSON interface and one-line errors (exit 2).
#include <gtest/gtest.h>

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

namespace {

using certimesh::test_support::CliRun;
CliRun run(const std::string& args) { return certimesh::test_support::run_cli(args); }
std::string tmp(const std::string& name) { return certimesh::test_support::temp_path(name); }
void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

TEST(RefineCli, JsonFieldsAndMesh) {
  const std::string json = tmp("s.json"), mesh = tmp("s.vtu");
  const auto r = run("refine --shape sphere --size 0.3 --check -q -o " + mesh + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(std::ifstream(json));
  for (const char* key : {"tetrahedra", "vertices", "dihedral_deg", "plane_deg", "radius_edge", "input_vertices", "lattice_vertices", "insertions",
                          "min_nn_over_lfs", "seconds", "shape", "mesh_within_bounds", "inverted_tetrahedra", "dihedral_histogram_2deg"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["insertions"].contains("size"));
  EXPECT_TRUE(j["insertions"].contains("quality"));
  EXPECT_TRUE(j["radius_edge"].contains("max"));
  EXPECT_LE(j["radius_edge"]["max"].get<double>(), 1.1180339887498949 + 1e-12);
  EXPECT_GE(j["dihedral_deg"]["min"].get<double>(), 30 - 1e-9);
  EXPECT_LE(j["dihedral_deg"]["max"].get<double>(), 135 + 1e-9);
  EXPECT_GE(j["min_nn_over_lfs"].get<double>(), 1 / 6.701);
  EXPECT_EQ(j["input_vertices"].get<int>(), 0);
  EXPECT_TRUE(j["mesh_within_bounds"].get<bool>());
  // The boundary is reported (the facets next to dropped or infinite cells) and agrees with
  // the one-owner faces; the exact quality tests of a lattice mesh all ran in integers.
  EXPECT_GT(j["boundary_triangles"].get<int>(), 0);
  EXPECT_EQ(j["boundary_mismatch"].get<int>(), 0);
  EXPECT_GT(j["quality_tests"]["integer"].get<int>(), 0);
  EXPECT_EQ(j["quality_tests"]["rational"].get<int>(), 0);
  EXPECT_TRUE(std::filesystem::exists(mesh));
  std::filesystem::remove(json);
  std::filesystem::remove(mesh);
}

TEST(RefineCli, PointsAndGraded) {
  const std::string pts = tmp("p.txt"), json = tmp("p.json");
  write(pts, "# three input vertices\n0.1 0.2 0.3\n-0.4 0.1 0.0  # second\n0.33333333333 -0.25 0.1\n");
  auto r = run("refine --shape sphere --size 0.4 --points " + pts + " --check -q --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(j["input_vertices"].get<int>(), 3);
  EXPECT_LE(j["radius_edge"]["max"].get<double>(), 1.368);
  EXPECT_GE(j["min_nn_over_lfs"].get<double>(), 1 / 53.086);
  r = run("refine --shape torus --size 0.05 --grade 0.5 --grade-boundary --check -q --json " + json);
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(std::ifstream(json));
  EXPECT_EQ(j["sizing"]["source"], "boundary");
  std::filesystem::remove(pts);
  std::filesystem::remove(json);
}

TEST(RefineCli, BadInputExitsTwoWithOneLine) {
  const std::string pts = tmp("bad.txt");
  const auto expect2 = [](const CliRun& r, const std::string& needle) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  };
  expect2(run("refine --shape sphere --size 0.3 --points /nonexistent/points.txt -q"), "cannot open");
  write(pts, "0 0 0\n0.1 nan 0\n");
  expect2(run("refine --shape sphere --size 0.3 --points " + pts + " -q"), ":2:");
  write(pts, "0 0 0\n0.1 0.1 0.1\n0 0 0\n");
  expect2(run("refine --shape sphere --size 0.3 --points " + pts + " -q"), "duplicates");
  expect2(run("refine --shape sphere --size 0 -q"), "--size");
  expect2(run("refine --shape sphere --size -1 -q"), "--size");
  expect2(run("refine --shape 'intersection(sphere(0.5), translate(3,0,0,sphere(0.5)))' --size 0.3 -q"), "no volume");
  std::filesystem::remove(pts);
}

}  // namespace
