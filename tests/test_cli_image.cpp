// End-to-end: `certimesh stuff --image FILE --label L | --iso V` on synthetic images written
// by the test (a sphere and a torus label in one uint8 NRRD volume, a sphere's signed
// distance as a float NRRD, the label volume again as a compressed .mha), meshed and
// checked against the analytic volumes to 1%, with valid meshes inside the Table 3.2 bounds.
//
// Why the tolerance is fair: the voxels are 0.04 wide, so the sphere (r = 0.8) is 20 voxels
// in radius and the torus tube (r = 0.4) 10; the centres are off the voxel grid and off the
// mesh lattice. A label surface lies within half a voxel of the true one and its volume
// error averages out to well under 0.5%; the BCC mesh (H = 0.06, 6.7 cells per tube radius)
// adds a cut-point error of O(H²/r) per unit area. The measured errors are printed; they
// are a few tenths of a percent, several times below the 1% bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/tet_measures.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/io/volume_image.hpp"
#include "support_cli.hpp"

namespace certimesh {
namespace {

using test_support::CliRun;
std::string tmp(const std::string& name) { return test_support::temp_path(name); }

constexpr double kVoxel = 0.04;
const Vec3d kSphereCentre{-2.4 + 0.013, 0.007, -0.011};
constexpr double kSphereR = 0.8;
const Vec3d kTorusCentre{0.017, -0.009, 0.006};
constexpr double kTorusR = 1.0, kTorusTube = 0.4;

double sphere_volume() { return 4.0 / 3.0 * kPi * kSphereR * kSphereR * kSphereR; }
double torus_volume() { return 2 * kPi * kPi * kTorusR * kTorusTube * kTorusTube; }

// Labels 1 (sphere) and 2 (torus) in a uint8 volume over [-3.4,1.6]×[-1.6,1.6]×[-1,1].
VolumeImage label_volume() {
  const Vec3d lo{-3.4, -1.6, -1.0}, hi{1.6, 1.6, 1.0};
  std::array<int64_t, 3> n;
  for (int a = 0; a < 3; ++a) n[size_t(a)] = int64_t(std::ceil((hi[a] - lo[a]) / kVoxel)) + 1;
  VolumeImage im = VolumeImage::zeros(n, ScalarType::UInt8, {kVoxel, kVoxel, kVoxel}, lo);
  for (int64_t k = 0; k < n[2]; ++k)
    for (int64_t j = 0; j < n[1]; ++j)
      for (int64_t i = 0; i < n[0]; ++i) {
        const Vec3d p = im.centre(i, j, k);
        const Vec3d s = p - kSphereCentre, t = p - kTorusCentre;
        const double q = std::hypot(t.x, t.y) - kTorusR;
        if (dot(s, s) < kSphereR * kSphereR) im.set(im.index(i, j, k), 1);
        if (q * q + t.z * t.z < kTorusTube * kTorusTube) im.set(im.index(i, j, k), 2);
      }
  return im;
}

// kSphereR − |p − c| as float over [-1,1]³ around the sphere's centre.
VolumeImage distance_volume() {
  const int64_t n = int64_t(std::ceil(2.0 / kVoxel)) + 1;
  VolumeImage im = VolumeImage::zeros({n, n, n}, ScalarType::Float32, {kVoxel, kVoxel, kVoxel}, kSphereCentre - Vec3d{1, 1, 1} + Vec3d{0.003, 0.002, 0.001});
  for (int64_t k = 0; k < n; ++k)
    for (int64_t j = 0; j < n; ++j)
      for (int64_t i = 0; i < n; ++i) {
        const Vec3d d = im.centre(i, j, k) - kSphereCentre;
        im.set(im.index(i, j, k), kSphereR - std::sqrt(dot(d, d)));
      }
  return im;
}

struct Meshed {
  double volume = 0;  // from the tetrahedra of the written mesh
  nlohmann::json stats;
};

Meshed mesh_image(const std::string& image, const std::string& select, double h) {
  const std::string vtu = tmp("image.vtu"), json = tmp("image.json");
  const CliRun r = test_support::run_cli("stuff -q --image " + image + " " + select + " --spacing " + std::to_string(h) +
                                         " --origin 0.0071,0.0053,0.0029 --check-bounds -o " + vtu + " --json " + json);
  EXPECT_EQ(r.code, 0) << select << ": " << r.err;
  Meshed m;
  if (r.code != 0) return m;
  const TetMesh mesh = read_mesh(vtu);
  for (const auto& t : mesh.tets)
    m.volume += signed_volume(mesh.vertices[size_t(t[0])], mesh.vertices[size_t(t[1])], mesh.vertices[size_t(t[2])], mesh.vertices[size_t(t[3])]);
  std::ifstream in(json);
  m.stats = nlohmann::json::parse(in);
  std::filesystem::remove(vtu);
  std::filesystem::remove(json);
  return m;
}

void expect_good(const Meshed& m, double analytic, const char* what) {
  const double err = m.volume / analytic - 1;
  std::printf("%s: mesh volume %.5f, analytic %.5f, error %+.3f%%, %d tetrahedra, dihedral %.2f..%.2f deg\n", what, m.volume, analytic,
              100 * err, m.stats.value("tetrahedra", 0), m.stats["dihedral_deg"].value("min", 0.0), m.stats["dihedral_deg"].value("max", 0.0));
  EXPECT_LT(std::abs(err), 0.01) << what;
  EXPECT_EQ(m.stats["inverted_tetrahedra"], 0) << what;
  EXPECT_EQ(m.stats["boundary_closed_manifold"], true) << what;
  EXPECT_EQ(m.stats["table_3_2_published"]["mesh_within"], true) << what;
  EXPECT_NEAR(m.stats["volume"].get<double>(), m.volume, 1e-9 * analytic) << what;
}

TEST(CliImage, LabelsAndIsoValueGiveTheAnalyticVolumes) {
  const std::string labels = tmp("labels.nrrd"), sdf = tmp("sdf.nrrd"), mha = tmp("labels.mha");
  const VolumeImage im = label_volume();
  write_volume_image(im, labels);
  write_volume_image(distance_volume(), sdf);
  write_volume_image(im, mha, /*compress=*/true);

  const Meshed sphere = mesh_image(labels, "--label 1", 0.06);
  expect_good(sphere, sphere_volume(), "label 1 (sphere)");
  EXPECT_EQ(sphere.stats["boundary_euler_characteristic"], 2);
  const Meshed torus = mesh_image(labels, "--label 2", 0.06);
  expect_good(torus, torus_volume(), "label 2 (torus)");
  EXPECT_EQ(torus.stats["boundary_euler_characteristic"], 0);
  const Meshed dist = mesh_image(sdf, "--iso 0", 0.06);
  expect_good(dist, sphere_volume(), "iso 0 (sphere distance)");
  EXPECT_EQ(dist.stats["boundary_euler_characteristic"], 2);

  // The same labels through a compressed MetaImage: the very same mesh.
  const Meshed again = mesh_image(mha, "--label 1", 0.06);
  EXPECT_EQ(again.stats["tetrahedra"], sphere.stats["tetrahedra"]);
  EXPECT_DOUBLE_EQ(again.volume, sphere.volume);
  for (const auto& f : {labels, sdf, mha}) std::filesystem::remove(f);
}

TEST(CliImage, BadImageInputExitsTwoWithOneClearLine) {
  const std::string labels = tmp("small.nrrd");
  VolumeImage im = VolumeImage::zeros({4, 4, 4}, ScalarType::UInt8);
  im.set(im.index(1, 1, 1), 1);
  write_volume_image(im, labels);
  const std::string bad = tmp("bad.nrrd");
  std::ofstream(bad) << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4 4\nencoding: raw\n\nshort";
  const struct {
    std::string args, says;
  } cases[] = {
      {"stuff --image " + labels, "exactly one of"},
      {"stuff --image " + labels + " --iso 0.5 --label 1", "exactly one of"},
      {"stuff --image " + labels + " --label 7", "label 7 does not occur"},
      {"stuff --image " + labels + " --iso 9", "no voxel is inside"},
      {"stuff --label 1", "need --image"},
      {"stuff --image /nonexistent.nrrd --label 1", "/nonexistent.nrrd"},
      {"stuff --image " + bad + " --label 1", bad + ": byte offset"},
      {"stuff --image " + labels + ".png --label 1", "unknown image format"},
  };
  for (const auto& c : cases) {
    const CliRun r = test_support::run_cli(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
  }
  std::filesystem::remove(labels);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace certimesh
