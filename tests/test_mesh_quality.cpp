// Quality statistics on hand-made meshes with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/mesh_topology.hpp"
#include "support_cube_grid_mesh.hpp"

namespace certimesh {
namespace {

TetMesh single_tet(const std::array<Vec3d, 4>& p) {
  TetMesh m;
  m.vertices.assign(p.begin(), p.end());
  m.tets = {{0, 1, 2, 3}};
  if (orient6(p[0], p[1], p[2], p[3]) < 0) m.tets[0] = {0, 1, 3, 2};
  m.boundary = boundary_faces(m);
  return m;
}

int64_t total(const MeshQuality& q) {
  return std::accumulate(q.dihedral_histogram_2deg.begin(), q.dihedral_histogram_2deg.end(), int64_t(0));
}

void expect_clean_closed(const MeshQuality& q) {
  EXPECT_TRUE(q.boundary_closed_manifold);
  EXPECT_EQ(q.boundary_mismatch, 0);
  EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_EQ(q.nonmanifold_boundary_vertices, 0);
}

TEST(MeshQuality, RegularTetrahedron) {
  const MeshQuality q = measure_quality(single_tet({{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}}));
  const double acos13 = std::acos(1.0 / 3.0) * 180.0 / kPi;  // 70.5288°
  EXPECT_NEAR(q.dihedral_deg.min, acos13, 1e-9);
  EXPECT_NEAR(q.dihedral_deg.max, acos13, 1e-9);
  EXPECT_NEAR(acos13, 70.5288, 1e-4);
  EXPECT_NEAR(q.plane_deg.min, 60, 1e-9);
  EXPECT_NEAR(q.plane_deg.max, 60, 1e-9);
  EXPECT_NEAR(q.exposed_plane_deg.min, 60, 1e-9);
  EXPECT_NEAR(q.volume, 8.0 / 3.0, 1e-12);
  EXPECT_EQ(q.dihedral_histogram_2deg[35], 6);  // 70.53° lies in [70°, 72°)
  EXPECT_EQ(total(q), 6);
  EXPECT_EQ(q.boundary_euler_characteristic, 2);
  expect_clean_closed(q);
}

TEST(MeshQuality, BccTetrahedron) {
  const MeshQuality q = measure_quality(single_tet({{{0, 0, 0}, {2, 0, 0}, {1, 1, 1}, {1, -1, 1}}}));
  EXPECT_NEAR(q.dihedral_deg.min, 60, 1e-9);
  EXPECT_NEAR(q.dihedral_deg.max, 90, 1e-9);
  const auto& h = q.dihedral_histogram_2deg;
  EXPECT_EQ(h[29] + h[30], 4);  // four 60° angles, at the bin edge
  EXPECT_EQ(h[44] + h[45], 2);  // two 90° angles
  EXPECT_EQ(total(q), 6);
  EXPECT_NEAR(q.volume, 4.0 / 6.0, 1e-12);
  expect_clean_closed(q);
}

TEST(MeshQuality, CubeOfSixTets) {
  const MeshQuality q = measure_quality(cube_grid_mesh(1, 1, 1));
  EXPECT_EQ(q.tetrahedra, 6);
  EXPECT_EQ(q.vertices, 8);
  EXPECT_EQ(q.boundary_triangles, 12);
  EXPECT_NEAR(q.volume, 1.0, 1e-15);
  EXPECT_EQ(q.boundary_euler_characteristic, 2);
  EXPECT_NEAR(q.dihedral_deg.min, 45, 1e-9);  // Kuhn tets: 45°, 60°, 90°
  EXPECT_NEAR(q.dihedral_deg.max, 90, 1e-9);
  EXPECT_NEAR(q.exposed_plane_deg.min, 45, 1e-9);
  EXPECT_NEAR(q.exposed_plane_deg.max, 90, 1e-9);
  EXPECT_EQ(total(q), 36);
  expect_clean_closed(q);
}

TEST(MeshQuality, RingOfCubesIsATorus) {
  // 3x3x1 cubes without the middle one: a solid torus, boundary Euler characteristic 0.
  const MeshQuality q = measure_quality(cube_grid_mesh(3, 3, 1, 1.0, [](int i, int j, int) { return !(i == 1 && j == 1); }));
  EXPECT_EQ(q.tetrahedra, 48);
  EXPECT_NEAR(q.volume, 8.0, 1e-12);
  EXPECT_EQ(q.boundary_euler_characteristic, 0);
  expect_clean_closed(q);
}

TEST(MeshQuality, DuplicatedTetBreaksConformity) {
  TetMesh m = cube_grid_mesh(1, 1, 1);
  m.tets.push_back(m.tets[0]);
  const MeshQuality q = measure_quality(m);
  EXPECT_GT(q.faces_with_more_than_two_owners, 0);
  EXPECT_GT(q.boundary_mismatch, 0);  // the copy's boundary faces now have two owners
}

TEST(MeshQuality, OpenSurface) {
  TetMesh m = cube_grid_mesh(1, 1, 1);
  m.boundary.pop_back();
  const MeshQuality q = measure_quality(m);
  EXPECT_FALSE(q.boundary_closed_manifold);
  EXPECT_EQ(q.boundary_mismatch, 1);
  EXPECT_EQ(q.nonmanifold_boundary_vertices, 3);  // the hole's rim: links are paths
  EXPECT_EQ(q.boundary_euler_characteristic, 1);  // a disc
}

TEST(MeshQuality, FlippedBoundaryTriangle) {
  TetMesh m = cube_grid_mesh(1, 1, 1);
  std::swap(m.boundary[0][1], m.boundary[0][2]);
  const MeshQuality q = measure_quality(m);
  EXPECT_EQ(q.boundary_mismatch, 1);
  EXPECT_FALSE(q.boundary_closed_manifold);  // its directed edges now repeat
  EXPECT_EQ(q.nonmanifold_boundary_vertices, 0);  // unoriented links are still cycles
}

TEST(MeshQuality, InvertedTet) {
  TetMesh m = cube_grid_mesh(1, 1, 1);
  std::swap(m.tets[2][0], m.tets[2][1]);
  const MeshQuality q = measure_quality(m);
  EXPECT_EQ(q.inverted_tetrahedra, 1);
  EXPECT_NEAR(q.volume, 1.0 - 2.0 / 6.0, 1e-12);
}

TEST(MeshQuality, TwoCubesMeetingAtAnEdgeAreNonManifold) {
  const TetMesh m = cube_grid_mesh(2, 2, 1, 1.0, [](int i, int j, int) { return i == j; });
  const MeshQuality q = measure_quality(m);
  EXPECT_FALSE(q.boundary_closed_manifold);  // the shared edge is in four triangles
  EXPECT_EQ(q.nonmanifold_boundary_vertices, 2);
  EXPECT_EQ(q.boundary_mismatch, 0);
}

TEST(MeshQuality, EmptyMeshAndBadIndices) {
  const MeshQuality q = measure_quality(TetMesh{});
  EXPECT_TRUE(std::isnan(q.dihedral_deg.min));
  EXPECT_FALSE(q.boundary_closed_manifold);
  const nlohmann::json j = quality_to_json(q);
  EXPECT_TRUE(j["dihedral_deg"]["min"].is_null());
  TetMesh bad = cube_grid_mesh(1, 1, 1);
  bad.tets[0][0] = 99;
  EXPECT_THROW(measure_quality(bad), InputError);
}

TEST(MeshQuality, JsonKeys) {
  const nlohmann::json j = quality_to_json(measure_quality(cube_grid_mesh(2, 1, 1)));
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  std::vector<std::string> want = {"tetrahedra", "vertices", "boundary_triangles", "dihedral_deg", "plane_deg",
                                   "exposed_plane_deg", "volume", "boundary_closed_manifold",
                                   "boundary_euler_characteristic", "inverted_tetrahedra",
                                   "faces_with_more_than_two_owners", "boundary_mismatch",
                                   "nonmanifold_boundary_vertices", "dihedral_histogram_2deg"};
  std::sort(keys.begin(), keys.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(keys, want);
  EXPECT_EQ(j["tetrahedra"], 12);
  EXPECT_EQ(j["boundary_closed_manifold"], true);
  EXPECT_EQ(j["boundary_euler_characteristic"], 2);
  EXPECT_NEAR(j["dihedral_deg"]["min"].get<double>(), 45, 1e-9);
  EXPECT_EQ(j["dihedral_histogram_2deg"].size(), 90u);
  EXPECT_NEAR(j["volume"].get<double>(), 2.0, 1e-12);
}

TEST(MeshQuality, TableMentionsEveryRow) {
  const std::string t = quality_table(measure_quality(cube_grid_mesh(1, 1, 1)));
  for (const char* s : {"tetrahedra", "dihedral angles (deg)", "45.0000 .. 90.0000", "closed 2-manifold", "yes",
                        "Euler characteristic"})
    EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
}

TEST(MeshQuality, ResultDoesNotDependOnChunking) {
  // Big enough for several work chunks; the volume sum must be exact for a unit grid.
  const MeshQuality q = measure_quality(cube_grid_mesh(40, 40, 12));
  EXPECT_EQ(q.tetrahedra, 40 * 40 * 12 * 6);
  EXPECT_NEAR(q.volume, 40 * 40 * 12, 1e-8);
  EXPECT_EQ(total(q), q.tetrahedra * 6);
  EXPECT_EQ(q.boundary_euler_characteristic, 2);
  expect_clean_closed(q);
}

}  // namespace
}  // namespace certimesh
