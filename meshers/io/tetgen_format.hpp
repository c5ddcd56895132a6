// TetGen .node/.ele/.face triple (1-based). Given foo.node or foo.ele, the writer writes
// all three: .ele carries the region label as its one attribute when the mesh has labels,
// .face the boundary triangles with boundary marker 1.
#pragma once
#include <string>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_tetgen(const TetMesh& mesh, const std::string& path);
// Reads foo.node and foo.ele (both required) and foo.face when it exists. The index base
// (0 or 1) is the first node's index, as in TetGen.
TetMesh read_tetgen(const std::string& path);

}  // namespace certimesh
