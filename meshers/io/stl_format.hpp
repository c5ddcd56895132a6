// STL surface: binary on write (compact, exact float32 per corner); binary or ASCII on read.
#pragma once
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_stl(const TetMesh& mesh, const std::string& path);
// Fills vertices and boundary only. STL repeats coordinates per corner: corners with
// bit-identical coordinates become one vertex, in order of first appearance.
// Binary or ASCII is decided by the size: a file of exactly 84 + 50·n bytes, n the count at
// byte 80, is binary even if it starts with "solid" (many exporters write that); otherwise
// a file starting with "solid" is ASCII (several solids may follow each other). Errors read
// "path:line: what" (ASCII) or "path: byte offset N: what" (binary).
TetMesh read_stl(const std::string& path);
// The same over bytes in memory; `path` only names them in errors.
TetMesh parse_stl(std::string_view data, const std::string& path);

}  // namespace certimesh
