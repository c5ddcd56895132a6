// Stanford .ply surface: the boundary triangles and the vertices they use.
#pragma once
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

// Binary little-endian PLY: `vertex` with double x, y, z; `face` with a uchar-counted list
// of int vertex_indices (the compacted boundary surface).
void write_ply(const TetMesh& mesh, const std::string& path);
// Fills vertices and boundary only. Formats ascii, binary_little_endian and
// binary_big_endian; vertex x/y/z of any numeric type; face `vertex_indices` or
// `vertex_index`, a list with any integer count and index types, fan-triangulated; other
// elements and properties are skipped. Errors read "path:line: what" in the header and in
// ASCII data, "path: byte offset N: what" in binary data.
TetMesh read_ply(const std::string& path);
// The same over bytes in memory; `path` only names them in errors.
TetMesh parse_ply(std::string_view data, const std::string& path);

}  // namespace certimesh
