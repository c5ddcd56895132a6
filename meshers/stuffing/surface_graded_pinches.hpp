// The pinches of a mesh's boundary, for the surface-graded stuffer's pinch repair
// (surface_graded_stuffer.hpp): its non-manifold vertices — where two sheets of the boundary
// meet at a vertex or an edge, a thin feature squeezed by the grid's resolution and warping.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/tet_mesh.hpp"

namespace certimesh::stuffing {

// The vertices of mesh.boundary that surface_topology counts as non-manifold (their link is
// not one cycle), ascending: the one test the quality report's count comes from.
std::vector<int32_t> boundary_pinches(const TetMesh& mesh);

}  // namespace certimesh::stuffing
