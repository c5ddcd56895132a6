// Face and edge incidence of a TetMesh, for the readers (which must compute the boundary
// when a file has none) and for the quality checks. Keys are grouped by a counting sort on
// the smallest vertex followed by small per-bucket sorts: linear in practice, deterministic,
// and no hash table to tune, so a million tetrahedra take tens of milliseconds.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

using Triangle = std::array<int32_t, 3>;

// Throws InputError("<where>: ...") if a tet, boundary triangle or region list refers
// outside the mesh. Everything below assumes a mesh that passed this check.
void validate_indices(const TetMesh& mesh, const std::string& where);

struct FaceCensus {
  // Tetrahedron faces with exactly one owner, oriented as seen from outside the owner
  // (counter-clockwise for a positively oriented owner), in tet order.
  std::vector<Triangle> one_owner_faces;
  // Distinct triangles shared by more than two tetrahedra (a non-conforming mesh).
  int64_t faces_with_more_than_two_owners = 0;
  // Distinct triangles on which mesh.boundary and the one-owner faces disagree: a
  // one-owner face missing from the boundary, a boundary triangle that is not a
  // one-owner face, listed twice, or listed with the opposite orientation.
  int64_t boundary_mismatch = 0;
};
FaceCensus face_census(const TetMesh& mesh);

// The boundary a tet mesh implies: its one-owner faces, outward oriented.
std::vector<Triangle> boundary_faces(const TetMesh& mesh);

// Euler characteristic and manifoldness of a triangle surface.
struct SurfaceTopology {
  int64_t vertices = 0;  // distinct vertices used by the triangles
  int64_t edges = 0;     // distinct undirected edges
  int64_t triangles = 0;
  int64_t euler_characteristic = 0;  // V - E + F
  // Every edge in exactly two triangles, once in each direction (consistently oriented),
  // no degenerate triangle, and at least one triangle.
  bool closed_manifold = false;
  // Vertices whose link (the cycle of opposite edges) is not a single cycle. Vertices on
  // the rim of an open surface count: their link is a path.
  int64_t nonmanifold_vertices = 0;
};
// With `nonmanifold` given, it also receives those vertices, ascending.
SurfaceTopology surface_topology(size_t num_vertices, const std::vector<Triangle>& triangles, std::vector<int32_t>* nonmanifold = nullptr);

// The boundary as a standalone surface: the vertices it uses (in original index order)
// and the triangles renumbered into them.
struct CompactSurface {
  std::vector<Vec3d> vertices;
  std::vector<Triangle> triangles;
};
CompactSurface compact_boundary(const TetMesh& mesh);

}  // namespace certimesh
