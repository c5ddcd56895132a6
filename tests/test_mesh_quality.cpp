// Quality statistics on hand-made meshes with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

#include "geometry/errors.hpp"
#include "geometry/exact_orientation.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_cube_grid_mesh.hpp"
#include "support_stuffing.hpp"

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

// The straightforward computation measure_quality's shortcuts (cosine bins, screens by
// squares, the exact predicate's filter) must reproduce bit for bit: atan2 of every angle,
// its bin from the degrees, the extremes over all of them, and the exact orientation.
struct ReferenceAngles {
  double dmin = INFINITY, dmax = -INFINITY, pmin = INFINITY, pmax = -INFINITY, emin = INFINITY, emax = -INFINITY;
  std::array<int64_t, 90> hist{};
  int64_t inverted = 0;
};

ReferenceAngles reference_angles(const TetMesh& m) {
  ReferenceAngles r;
  for (const auto& T : m.tets) {
    std::array<Vec3d, 4> v;
    for (size_t i = 0; i < 4; ++i) v[i] = m.vertices[size_t(T[i])];
    r.inverted += orient3d_exact(v[0], v[1], v[2], v[3]) <= 0;
    for (const auto& e : kTetEdges) {
      const double d = dihedral_deg(v[size_t(e[0])], v[size_t(e[1])], v[size_t(e[2])], v[size_t(e[3])]);
      r.dmin = std::min(r.dmin, d);
      r.dmax = std::max(r.dmax, d);
      if (d >= 0) ++r.hist[std::min<size_t>(89, size_t(d / 2.0 + 1e-7))];
    }
    for (const auto& f : kTetFaces)
      for (size_t c = 0; c < 3; ++c) {
        const double a = plane_deg(v[size_t(f[c])], v[size_t(f[(c + 1) % 3])], v[size_t(f[(c + 2) % 3])]);
        r.pmin = std::min(r.pmin, a);
        r.pmax = std::max(r.pmax, a);
      }
  }
  for (const auto& b : m.boundary)
    for (size_t c = 0; c < 3; ++c) {
      const double a = plane_deg(m.vertices[size_t(b[c])], m.vertices[size_t(b[(c + 1) % 3])], m.vertices[size_t(b[(c + 2) % 3])]);
      r.emin = std::min(r.emin, a);
      r.emax = std::max(r.emax, a);
    }
  return r;
}

// Bitwise equality of doubles (NaN equal to NaN: the empty mesh's ranges).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

void expect_matches_reference(const TetMesh& m, const std::string& what) {
  SCOPED_TRACE(what);
  const ReferenceAngles r = reference_angles(m);
  for (const int threads : {1, 3}) {
    const MeshQuality q = measure_quality(m, threads);
    const auto lo = [](double x) { return std::isinf(x) ? NAN : x; };
    EXPECT_TRUE(same_bits(q.dihedral_deg.min, lo(r.dmin))) << q.dihedral_deg.min << " " << r.dmin;
    EXPECT_TRUE(same_bits(q.dihedral_deg.max, lo(r.dmax))) << q.dihedral_deg.max << " " << r.dmax;
    EXPECT_TRUE(same_bits(q.plane_deg.min, lo(r.pmin))) << q.plane_deg.min << " " << r.pmin;
    EXPECT_TRUE(same_bits(q.plane_deg.max, lo(r.pmax))) << q.plane_deg.max << " " << r.pmax;
    EXPECT_TRUE(same_bits(q.exposed_plane_deg.min, lo(r.emin))) << q.exposed_plane_deg.min << " " << r.emin;
    EXPECT_TRUE(same_bits(q.exposed_plane_deg.max, lo(r.emax))) << q.exposed_plane_deg.max << " " << r.emax;
    EXPECT_EQ(q.dihedral_histogram_2deg, r.hist);
    EXPECT_EQ(q.inverted_tetrahedra, r.inverted);
  }
}

// A tetrahedron whose dihedral angle at edge (0,0,0)-(0,0,1) is theta degrees, scaled by s.
std::array<Vec3d, 4> dihedral_tet(double theta_deg, double s) {
  const double t = theta_deg * (kPi / 180.0);
  return {{{0, 0, 0}, {0, 0, s}, {s, 0, 0.3 * s}, {s * std::cos(t), s * std::sin(t), 0.6 * s}}};
}

TEST(MeshQuality, MatchesTheStraightforwardComputation) {
  // Meshes of both meshers: many exact 45°, 60° and 90° angles (60° and 90° sit 2e-7° from a
  // bin edge), and graded ones with every angle in between.
  const auto sphere = make_shape("sphere"), torus = make_shape("torus");
  expect_matches_reference(stuffing::stuff_uniform(*sphere, test_support::row_options(2, 0.15)).mesh, "uniform sphere");
  expect_matches_reference(stuffing::stuff_graded(*sphere, test_support::row_options(2, 0.1)).mesh, "graded sphere");
  expect_matches_reference(stuffing::stuff_graded(*torus, test_support::row_options(3, 0.12)).mesh, "graded torus");
  expect_matches_reference(cube_grid_mesh(9, 7, 5, 0.1), "cube grid");
  // The cube grid jittered (some tetrahedra inverted, angles anywhere in [0°, 180°]).
  TetMesh jittered = cube_grid_mesh(12, 10, 8);
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> jitter(-0.45, 0.45);
  for (Vec3d& p : jittered.vertices) p = p + Vec3d{jitter(rng), jitter(rng), jitter(rng)};
  expect_matches_reference(jittered, "jittered grid");
  // Single tetrahedra: dihedral angles on the bin edges (2k − 2e-7)° and within 1e-12° of
  // them, at ordinary, tiny and huge scales (outside the cosine's range: the exact path),
  // and degenerate ones (a repeated vertex, a flat tetrahedron).
  TetMesh edges;
  for (int k = 1; k < 90; ++k)
    for (const double off : {-1e-9, -1e-12, 0.0, 1e-12, 1e-9})
      for (const double s : {1.0, 0x1p-400, 0x1p400, 3e-3}) {
        const auto p = dihedral_tet(2.0 * k - 2e-7 + off, s);
        const int32_t o = int32_t(edges.vertices.size());
        edges.vertices.insert(edges.vertices.end(), p.begin(), p.end());
        edges.tets.push_back({o, o + 1, o + 2, o + 3});
      }
  const int32_t o = int32_t(edges.vertices.size());
  edges.vertices.insert(edges.vertices.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 1}});
  edges.tets.push_back({o, o + 1, o + 2, o + 3});  // flat
  edges.tets.push_back({o, o + 1, o + 1, o + 4});  // a repeated vertex
  edges.boundary = boundary_faces(edges);
  expect_matches_reference(edges, "single tetrahedra");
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
