#include "meshers/stuffing/surface_graded_pinches.hpp"

#include <algorithm>

#include "mesh/mesh_topology.hpp"

namespace certimesh::stuffing {

std::vector<int32_t> boundary_pinches(const TetMesh& mesh) {
  const size_t n = mesh.vertices.size();
  // Boundary triangles around each vertex (CSR).
  std::vector<uint32_t> start(n + 1, 0);
  for (const Triangle& t : mesh.boundary)
    for (int32_t v : t) ++start[size_t(v) + 1];
  for (size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<uint32_t> star(start[n]);
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t k = 0; k < mesh.boundary.size(); ++k)
      for (int32_t v : mesh.boundary[k]) star[fill[size_t(v)]++] = uint32_t(k);
  }
  std::vector<int32_t> pinches, local_vertex;
  std::vector<Triangle> local;
  for (size_t v = 0; v < n; ++v) {
    if (start[v] == start[v + 1]) continue;
    // The star renumbered 0..m−1, so surface_topology's arrays are its size, not the mesh's.
    local.clear();
    local_vertex.clear();
    const auto id = [&](int32_t u) {
      const auto it = std::find(local_vertex.begin(), local_vertex.end(), u);
      if (it != local_vertex.end()) return int32_t(it - local_vertex.begin());
      local_vertex.push_back(u);
      return int32_t(local_vertex.size() - 1);
    };
    for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const Triangle& t = mesh.boundary[star[i]];
      local.push_back({id(t[0]), id(t[1]), id(t[2])});
    }
    const SurfaceTopology topo = surface_topology(local_vertex.size(), local);
    if (topo.nonmanifold_vertices == topo.vertices) pinches.push_back(int32_t(v));
  }
  return pinches;
}

}  // namespace certimesh::stuffing
