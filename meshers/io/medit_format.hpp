// Medit .mesh (ASCII, as read by Medit, MMG and Gmsh): Vertices, Tetrahedra (reference =
// region label) and Triangles (the boundary), all 1-based.
#pragma once
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_medit(const TetMesh& mesh, const std::string& path);
// Reads Vertices/Tetrahedra/Triangles; other standard sections are skipped. The result's
// tet_region holds the tetrahedron references (the caller normalises all-1 to empty).
TetMesh read_medit(const std::string& path);
// The same over bytes in memory; `path` only names them in errors.
TetMesh parse_medit(std::string_view text, const std::string& path);

}  // namespace certimesh
