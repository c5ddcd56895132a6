// Wavefront .obj surface: the boundary triangles and the vertices they use (compacted).
#pragma once
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_obj(const TetMesh& mesh, const std::string& path);
// Fills vertices and boundary only. `v x y z [w|r g b]`; `f` with v, v/vt, v//vn, v/vt/vn
// corners and negative (relative) indices; polygons are fan-triangulated; `#` comments,
// `\r\n` line ends and a trailing `\` (line continuation) are understood; other statements
// (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) are ignored. Errors read "path:line: what".
TetMesh read_obj(const std::string& path);
// The same over bytes in memory; `path` only names them in errors.
TetMesh parse_obj(std::string_view text, const std::string& path);

}  // namespace certimesh
