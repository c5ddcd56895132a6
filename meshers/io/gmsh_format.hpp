// Gmsh .msh, version 4.1 ASCII: one volume entity per region label (physical tag = label),
// one surface entity for the boundary triangles, all nodes in one block.
#pragma once
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_gmsh(const TetMesh& mesh, const std::string& path);
// Reads 4.1 ASCII: tetrahedra (type 4) and triangles (type 2, taken as the boundary);
// other element types and sections are skipped. Region = the volume entity's first
// physical tag, or the entity tag when it has none. Tets come back in element-tag order.
TetMesh read_gmsh(const std::string& path);
// The same over bytes in memory; `path` only names them in errors.
TetMesh parse_gmsh(std::string_view text, const std::string& path);

}  // namespace certimesh
