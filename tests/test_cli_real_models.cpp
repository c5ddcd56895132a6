// Real triangle surfaces meshed end to end through `certimesh stuff --surface`: bunny00,
// elephant, fandisk and ChineseDragon-10kv from the data tarball of Debian's libcgal-demo,
// the npm package `bunny` (scripts/install-test-models.sh converts it to OFF), and
// elephant-with-holes. Every mesh must be valid (no inverted tetrahedra, conforming, a
// closed 2-manifold boundary), within its row's Table 3.2 bounds (--check-bounds) and
// enclose the surface's volume to within a few percent.
#include <gtest/gtest.h>

#include "support_cli.hpp"
#include "support_models.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "geometry/fnv1a.hpp"
#include "meshers/domains/triangle_surface.hpp"

namespace {

namespace fs = std::filesystem;
using certimesh::test_support::CliRun;

using certimesh::test_support::cgal_model;

std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Model {
  std::string path;
  int cells_across;
  int row;
};

nlohmann::json mesh_model(const Model& m, const std::string& extra = "") {
  const std::string json = certimesh::test_support::temp_path("real.json");
  const std::string ordered = (m.row == 5 || m.row == 8 || m.row == 10 || m.row == 13) ? " --ordered-warping" : "";
  const CliRun r = certimesh::test_support::run_cli("stuff --surface " + m.path + " --cells-across " + std::to_string(m.cells_across) +
                                                    " --alpha-row " + std::to_string(m.row) + ordered + " --check-bounds -q --json " + json + extra);
  EXPECT_EQ(r.code, 0) << r.err;
  std::ifstream in(json);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  fs::remove(json);
  return j;
}

void expect_good_mesh(const Model& m, int64_t min_tets) {
  ASSERT_FALSE(m.path.empty()) << "test model missing: run scripts/install-deps.sh (libcgal-demo, npm bunny)";
  ASSERT_TRUE(fs::exists(m.path)) << m.path << " missing: run scripts/install-deps.sh";
  const nlohmann::json j = mesh_model(m);
  ASSERT_TRUE(j.is_object());
  EXPECT_GE(j["tetrahedra"].get<int64_t>(), min_tets);
  EXPECT_EQ(j["inverted_tetrahedra"], 0);
  EXPECT_EQ(j["faces_with_more_than_two_owners"], 0);
  EXPECT_EQ(j["boundary_mismatch"], 0);
  EXPECT_EQ(j["boundary_closed_manifold"], true);
  EXPECT_EQ(j["table_3_2_published"]["mesh_within"], true);
  EXPECT_EQ(j["domain_search"], "continuation");
  // The mesh fills the surface: its volume is the surface's enclosed volume, within 4%.
  // The loaded surface is held for as long as s refers to it (a reference into the temporary
  // pointer's object dangled once the statement ended: ASan heap-use-after-free).
  const auto surface = certimesh::load_triangle_surface(m.path);
  const auto& s = dynamic_cast<const certimesh::TriangleSurface&>(*surface);
  EXPECT_NEAR(j["volume"].get<double>(), s.report().volume, 0.04 * s.report().volume) << j["shape"];
  std::printf("%s: %lld tetrahedra, dihedral %.2f..%.2f deg, row %d\n", fs::path(m.path).filename().c_str(),
              (long long)j["tetrahedra"].get<int64_t>(), j["dihedral_deg"]["min"].get<double>(), j["dihedral_deg"]["max"].get<double>(), m.row);
}

}  // namespace

TEST(CliRealModels, Bunny00) { expect_good_mesh({cgal_model("bunny00.off"), 60, 3}, 100000); }
TEST(CliRealModels, Elephant) { expect_good_mesh({cgal_model("elephant.off"), 60, 4}, 40000); }
TEST(CliRealModels, Fandisk) { expect_good_mesh({cgal_model("fandisk.off"), 60, 12}, 100000); }
TEST(CliRealModels, ChineseDragonWithItsSmallHole) { expect_good_mesh({cgal_model("ChineseDragon-10kv.off"), 60, 5}, 100000); }
TEST(CliRealModels, NpmBunny) { expect_good_mesh({std::string(CERTIMESH_SOURCE_DIR) + "/third_party/npm/bunny.off", 50, 2}, 60000); }

TEST(CliRealModels, ElephantWithHolesMeshesWithoutError) {
  // 1353 boundary edges: cut points by bisection of the winding number where it is open.
  const std::string path = cgal_model("elephant-with-holes.off");
  ASSERT_FALSE(path.empty());
  const nlohmann::json j = mesh_model({path, 40, 3});
  ASSERT_TRUE(j.is_object());
  EXPECT_GT(j["tetrahedra"].get<int64_t>(), 5000);
  EXPECT_EQ(j["inverted_tetrahedra"], 0);
  EXPECT_EQ(j["faces_with_more_than_two_owners"], 0);
  EXPECT_NE(j["shape"].get<std::string>().find("open"), std::string::npos);
}

TEST(CliRealModels, OneAndTwoThreadsWriteTheSameMesh) {
  const std::string path = cgal_model("bunny00.off");
  ASSERT_FALSE(path.empty());
  std::string files[2];
  for (int t = 1; t <= 2; ++t) {
    files[t - 1] = certimesh::test_support::temp_path("threads" + std::to_string(t) + ".mesh");
    const CliRun r = certimesh::test_support::run_cli("stuff --surface " + path + " --cells-across 50 --threads " + std::to_string(t) + " -q -o " + files[t - 1]);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const std::string a = read_file(files[0]), b = read_file(files[1]);
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "the mesh depends on the thread count";
  for (const auto& f : files) fs::remove(f);
}

// The surface mesher's output is pinned: the speed work on triangle surfaces (the sign
// without the distance, signs continued along lattice edges, the scan, the BVH) must leave
// the mesh byte for byte as it was. FNV-1a of the .node and .ele files of bunny00 at 50 cells
// across (row 1), recorded from main at 1243d87 (before that work reached it); 1 and 2
// threads write the same bytes. A deliberate change of the mesh updates the two numbers.
TEST(CliRealModels, SurfaceMeshIsPinnedForEveryThreadCount) {
  const std::string path = cgal_model("bunny00.off");
  ASSERT_FALSE(path.empty());
  for (int t = 1; t <= 2; ++t) {
    const std::string stem = certimesh::test_support::temp_path("pinned" + std::to_string(t));
    const CliRun r = certimesh::test_support::run_cli("stuff --surface " + path + " --cells-across 50 --threads " + std::to_string(t) +
                                                      " -q -o " + stem + ".node " + stem + ".ele");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(certimesh::Fnv1a().bytes(read_file(stem + ".node")).hex(), "2e3527a8265bf018") << "threads " << t;
    EXPECT_EQ(certimesh::Fnv1a().bytes(read_file(stem + ".ele")).hex(), "3c28cc0485a863d3") << "threads " << t;
    for (const char* ext : {".node", ".ele", ".face"}) fs::remove(stem + ext);
  }
}

TEST(CliRealModels, SurfaceOptionsRejectBadUsageWithOneLine) {
  const std::string path = cgal_model("elephant.off");
  ASSERT_FALSE(path.empty());
  const struct {
    std::string args, says;
  } cases[] = {
      {"stuff --surface " + path + " --cells-across 20 --spacing 0.1", "--cells-across"},
      {"stuff --surface " + path + " --cells-across -3", "--cells-across"},
      {"stuff --surface " + path + " --cells-across 0", "--cells-across"},
      {"stuff --surface " + path + " --cells-across 20 --threads -1", "--threads"},
      {"stuff --surface /nonexistent/dir/model.off --cells-across 20", "model.off"},
      {"stuff --surface " + path + " --lattice-config x.json", "--surface"},
  };
  for (const auto& c : cases) {
    const CliRun r = certimesh::test_support::run_cli(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}
