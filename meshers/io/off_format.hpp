// Object File Format .off surface: the boundary triangles and the vertices they use.
#pragma once
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_off(const TetMesh& mesh, const std::string& path);
// Fills vertices and boundary only. Header keyword OFF with the optional prefixes ST, C, N
// (texture coordinates, colours, normals: the extra numbers on a vertex line are ignored),
// or no keyword at all; counts "nv nf [ne]" on the keyword's line or the next; `#` comments;
// polygons are fan-triangulated, trailing colours on a face line are ignored. 4OFF, nOFF
// and binary OFF are rejected. Errors read "path:line: what".
TetMesh read_off(const std::string& path);
// The same over bytes in memory; `path` only names them in errors.
TetMesh parse_off(std::string_view text, const std::string& path);

}  // namespace certimesh
