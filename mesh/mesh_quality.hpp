// Mesh quality statistics: the angle extremes and histogram the thesis reports (dihedral
// angles over all six edges of every tetrahedron, plane angles of all faces and of the
// exposed boundary faces), volume and inversions, and the topology checks that tell a
// broken mesh from a bad-angled one (conformity, boundary agreement, closed 2-manifold,
// Euler characteristic).
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

// Angle range in degrees; both NaN when nothing was measured (JSON null).
struct AngleRange {
  double min;
  double max;
};

struct MeshQuality {
  int64_t tetrahedra = 0;
  int64_t vertices = 0;
  int64_t boundary_triangles = 0;
  AngleRange dihedral_deg{};       // all 6 dihedral angles of every tetrahedron
  AngleRange plane_deg{};          // all 12 plane angles of every tetrahedron
  AngleRange exposed_plane_deg{};  // the 3 plane angles of every boundary triangle
  double volume = 0;               // sum of signed volumes
  int64_t inverted_tetrahedra = 0;  // exact orientation <= 0 (geometry/exact_orientation.hpp)
  // Dihedral angles in 2° bins over [0°, 180°]; 180° itself goes in the last bin.
  std::array<int64_t, 90> dihedral_histogram_2deg{};
  int64_t faces_with_more_than_two_owners = 0;
  int64_t boundary_mismatch = 0;  // see FaceCensus::boundary_mismatch
  bool boundary_closed_manifold = false;
  int64_t boundary_euler_characteristic = 0;  // V - E + F of the boundary
  int64_t boundary_edges = 0;
  int64_t nonmanifold_boundary_vertices = 0;  // link not a single cycle
};

// Throws InputError if an index is out of range. Runs on all hardware threads, or with
// threads > 0 on that many (the calling thread included: `stuff --threads 1` stays on one
// core); results do not depend on the thread count (fixed chunks, summed in order).
MeshQuality measure_quality(const TetMesh& mesh, int threads = 0);

// Keys: tetrahedra, vertices, boundary_triangles, dihedral_deg{min,max}, plane_deg{min,max},
// exposed_plane_deg{min,max}, volume, boundary_closed_manifold, boundary_euler_characteristic,
// inverted_tetrahedra, faces_with_more_than_two_owners, boundary_mismatch,
// nonmanifold_boundary_vertices, dihedral_histogram_2deg.
nlohmann::json quality_to_json(const MeshQuality& q);

// A two-column plain-text table for terminals.
std::string quality_table(const MeshQuality& q);

}  // namespace certimesh
