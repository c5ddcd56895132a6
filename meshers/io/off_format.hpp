// Object File Format .off surface: the boundary triangles and the vertices they use.
#pragma once
#include <string>

#include "meshers/io/tet_mesh.hpp"

namespace certimesh {

void write_off(const TetMesh& mesh, const std::string& path);
// Fills vertices and boundary only; polygons are fan-triangulated, trailing colours on a
// vertex or face line are ignored.
TetMesh read_off(const std::string& path);

}  // namespace certimesh
