// TetMesh: the mesh every mesher emits and every writer and quality check reads.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"

namespace certimesh {

struct TetMesh {
  std::vector<Vec3d> vertices;
  // Positively oriented tetrahedra (orient6 > 0 unless the mesher reports them inverted).
  std::vector<std::array<int32_t, 4>> tets;
  // Boundary triangles, counter-clockwise seen from outside (normal points out).
  std::vector<std::array<int32_t, 3>> boundary;
  // Optional region label per tetrahedron (1 inside, 2 outside for double-sided meshes);
  // empty means every tetrahedron is in region 1.
  std::vector<int8_t> tet_region;
};

}  // namespace certimesh
