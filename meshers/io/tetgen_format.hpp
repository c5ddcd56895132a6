// TetGen .node/.ele/.face triple (1-based). Given foo.node or foo.ele, the writer writes
// all three: .ele carries the region label as its one attribute when the mesh has labels,
// .face the boundary triangles with boundary marker 1.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_tetgen(const TetMesh& mesh, const std::string& path);
// Reads foo.node and foo.ele (both required) and foo.face when it exists. The index base
// (0 or 1) is the first node's index, as in TetGen.
TetMesh read_tetgen(const std::string& path);
// The same over the files' bytes in memory (`face`: none when there is no .face file);
// errors name `stem` + ".node", ".ele" or ".face".
TetMesh parse_tetgen(std::string_view node, std::string_view ele, std::optional<std::string_view> face, const std::string& stem);

}  // namespace certimesh
