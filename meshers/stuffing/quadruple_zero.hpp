// Quadruple-zero BCC tetrahedra (§3.1.4) and the boundary of the stuffed mesh.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/stuffing_options.hpp"

namespace certimesh::stuffing {

struct StuffingStats;

struct QuadrupleZeroCandidate {
  std::array<int32_t, 4> v;  // output vertex ids in the BCC orientation's order
};

// A face of an output tetrahedron that may lie on the mesh boundary.
struct SurfaceFace {
  std::array<int32_t, 3> key;       // sorted vertex ids
  std::array<int32_t, 3> oriented;  // counter-clockwise seen from outside its tetrahedron
  int32_t tet;
  int8_t region;
  bool operator<(const SurfaceFace& o) const { return key < o.key; }
};
SurfaceFace make_surface_face(const std::array<int32_t, 4>& tet, int face, int32_t tet_id, int8_t region);

// Applies the policy (discard / heuristic / keep / detect; double-sided: assign each to one
// side) and appends the kept ones to `mesh` and their faces to `faces`.
void resolve_quadruple_zero(const CutFunction& f, const StuffingOptions& o, const std::vector<QuadrupleZeroCandidate>& qz,
                            std::vector<SurfaceFace>& faces, TetMesh& mesh, StuffingStats& st);

// Boundary triangles = faces with exactly one owner in region 1; counts faces with more
// than two owners (non-conforming) into st.
void extract_boundary(std::vector<SurfaceFace>& faces, bool two_sides, TetMesh& mesh, StuffingStats& st);

}  // namespace certimesh::stuffing
