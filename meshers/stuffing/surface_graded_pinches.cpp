#include "meshers/stuffing/surface_graded_pinches.hpp"

#include "mesh/mesh_topology.hpp"

namespace certimesh::stuffing {

std::vector<int32_t> boundary_pinches(const TetMesh& mesh) {
  std::vector<int32_t> pinches;
  surface_topology(mesh.vertices.size(), mesh.boundary, &pinches);
  return pinches;
}

}  // namespace certimesh::stuffing
