// Wavefront .obj surface: the boundary triangles and the vertices they use (compacted).
#pragma once
#include <string>

#include "meshers/io/tet_mesh.hpp"

namespace certimesh {

void write_obj(const TetMesh& mesh, const std::string& path);
// Fills vertices and boundary only. Faces may use v/vt/vn and negative (relative) indices;
// polygons are fan-triangulated; lines other than v and f are ignored.
TetMesh read_obj(const std::string& path);

}  // namespace certimesh
