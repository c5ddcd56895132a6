// `certimesh stuff --graded` on every kind of input the uniform mesher takes: CGAL's bunny00
// (a triangle surface), a synthetic NRRD label image (--label), a float MetaImage (--iso), a
// CSG shape and a lattice configuration (a proof witness). Each graded mesh passes
// --check-bounds (the proven graded bounds), has no inverted tetrahedra, a closed 2-manifold
// boundary and no face with more than two tetrahedra — and its boundary triangles are the
// uniform mesh's of the same input and options, triangle for triangle in world coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "meshers/io/mesh_io.hpp"
#include "meshers/io/volume_image.hpp"
#include "support_cli.hpp"
#include "support_stuffing.hpp"

namespace certimesh {
namespace {

namespace fs = std::filesystem;
using test_support::CliRun;
using test_support::hull_faces;
using test_support::temp_path;

struct Run {
  nlohmann::json stats;
  TetMesh mesh;
};

Run stuff(const std::string& input, bool graded) {
  const std::string vtu = temp_path("graded-inputs.vtu"), json = temp_path("graded-inputs.json");
  const CliRun r = test_support::run_cli("stuff -q " + input + (graded ? " --graded" : "") + " --check-bounds -o " + vtu + " --json " + json);
  EXPECT_EQ(r.code, 0) << input << (graded ? " --graded" : "") << ": " << r.err;
  Run out;
  if (r.code != 0) return out;
  std::ifstream in(json);
  out.stats = nlohmann::json::parse(in);
  out.mesh = read_mesh(vtu);
  fs::remove(vtu);
  fs::remove(json);
  return out;
}

// Graded and uniform meshes of `input`: both valid within their bounds, the same boundary.
void expect_graded_like_uniform(const std::string& input, int euler, double min_ratio) {
  SCOPED_TRACE(input);
  const Run g = stuff(input, true), u = stuff(input, false);
  ASSERT_TRUE(g.stats.is_object() && u.stats.is_object());
  EXPECT_EQ(g.stats["mesher"], "graded");
  EXPECT_EQ(g.stats["inverted_tetrahedra"], 0);
  EXPECT_EQ(g.stats["faces_with_more_than_two_owners"], 0);
  EXPECT_EQ(g.stats["boundary_mismatch"], 0);
  EXPECT_EQ(g.stats["boundary_closed_manifold"], true);
  EXPECT_EQ(g.stats["boundary_euler_characteristic"], euler);
  EXPECT_EQ(g.stats["table_3_2_published"]["mesh_within"], true);
  EXPECT_EQ(g.stats["boundary_triangles"], u.stats["boundary_triangles"]);
  EXPECT_NEAR(g.stats["volume"].get<double>(), u.stats["volume"].get<double>(), 1e-9 * std::abs(u.stats["volume"].get<double>()));
  const auto gh = hull_faces(g.mesh);
  EXPECT_EQ(gh.size(), size_t(g.stats["boundary_triangles"].get<int64_t>()));
  EXPECT_TRUE(gh == hull_faces(u.mesh)) << "the graded boundary is not the uniform mesh's";
  const double ratio = double(u.mesh.tets.size()) / double(g.mesh.tets.size());
  EXPECT_GE(ratio, min_ratio) << "graded " << g.mesh.tets.size() << " vs uniform " << u.mesh.tets.size();
  std::printf("%s: graded %zu tetrahedra, uniform %zu (%.2fx), dihedral %.2f..%.2f deg\n", input.c_str(), g.mesh.tets.size(), u.mesh.tets.size(),
              ratio, g.stats["dihedral_deg"]["min"].get<double>(), g.stats["dihedral_deg"]["max"].get<double>());
}

const char* const kCgalData = "/usr/share/doc/libcgal-dev/data.tar.gz";

TEST(CliGradedInputs, Bunny00Surface) {
  const fs::path dir = temp_path("graded-models");
  fs::create_directories(dir);
  ASSERT_TRUE(fs::exists(kCgalData)) << "run scripts/install-deps.sh (libcgal-demo)";
  ASSERT_EQ(std::system(("tar xzf " + std::string(kCgalData) + " -C " + dir.string() + " data/meshes/bunny00.off").c_str()), 0);
  expect_graded_like_uniform("--surface " + (dir / "data/meshes/bunny00.off").string() + " --cells-across 60 --alpha-row 3", 2, 1.5);
  fs::remove_all(dir);
}

// Labels 1 (a ball of radius 0.7) and 2 (a box around it, minus the ball) in a uint8 volume
// of 0.04-wide voxels, centres off the mesh lattice.
VolumeImage label_image() {
  const std::array<int64_t, 3> n{61, 56, 51};
  VolumeImage im = VolumeImage::zeros(n, ScalarType::UInt8, {0.04, 0.04, 0.04}, {-1.21, -1.13, -1.02});
  for (int64_t k = 0; k < n[2]; ++k)
    for (int64_t j = 0; j < n[1]; ++j)
      for (int64_t i = 0; i < n[0]; ++i) {
        const Vec3d p = im.centre(i, j, k) - Vec3d{0.013, -0.007, 0.011};
        const bool in_box = std::abs(p.x) < 0.95 && std::abs(p.y) < 0.9 && std::abs(p.z) < 0.85;
        im.set(im.index(i, j, k), dot(p, p) < 0.49 ? 1 : in_box ? 2 : 0);
      }
  return im;
}

TEST(CliGradedInputs, NrrdLabelImage) {
  const std::string nrrd = temp_path("graded-labels.nrrd");
  write_volume_image(label_image(), nrrd);
  expect_graded_like_uniform("--image " + nrrd + " --label 1 --spacing 0.05 --alpha-row 2", 2, 1.5);
  // Label 2 has a hole (the ball): its boundary is two spheres. The graded continuation
  // follows the surface from the seed's first crossing, so it does not reach the inner
  // sphere and says so (exit 2, advising --search scan); the scan finds both.
  const std::string label2 = "--image " + nrrd + " --label 2 --spacing 0.05 --alpha-row 2 --origin 0.0071,0.0053,0.0029";
  const CliRun missed = test_support::run_cli("stuff -q --graded " + label2);
  EXPECT_EQ(missed.code, 2);
  EXPECT_NE(missed.err.find("--search scan"), std::string::npos) << missed.err;
  expect_graded_like_uniform(label2 + " --search scan", 4, 1.0);
  fs::remove(nrrd);
}

TEST(CliGradedInputs, FloatMetaImageIsoValue) {
  const std::string mha = temp_path("graded-distance.mha");
  const int64_t n = 51;
  VolumeImage im = VolumeImage::zeros({n, n, n}, ScalarType::Float32, {0.04, 0.04, 0.04}, {-1.003, -0.998, -1.001});
  for (int64_t k = 0; k < n; ++k)
    for (int64_t j = 0; j < n; ++j)
      for (int64_t i = 0; i < n; ++i) {
        const Vec3d d = im.centre(i, j, k);
        im.set(im.index(i, j, k), 0.8 - std::sqrt(dot(d, d)));
      }
  write_volume_image(im, mha, /*compress=*/true);
  expect_graded_like_uniform("--image " + mha + " --iso 0.05 --spacing 0.04 --alpha-row 11", 2, 1.5);
  fs::remove(mha);
}

TEST(CliGradedInputs, CsgShape) {
  expect_graded_like_uniform("--shape 'difference(box(0.9,0.8,0.7),sphere(0.5))' --spacing 0.04 --alpha-row 5 --ordered-warping", 4, 1.5);
}

// A proof witness: every lattice point near its cut edges is a leaf, so the graded mesh is
// the uniform one.
TEST(CliGradedInputs, LatticeConfiguration) {
  const std::string w = std::string(CERTIMESH_SOURCE_DIR) + "/reports/witnesses/row3-min_dihedral.json";
  expect_graded_like_uniform("--lattice-config " + w + " --spacing 1 --alpha-row 3", 2, 1.0);
}

}  // namespace
}  // namespace certimesh
