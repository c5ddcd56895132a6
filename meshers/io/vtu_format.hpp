// VTK XML UnstructuredGrid (.vtu) for ParaView. The writer uses appended raw binary
// (UInt64 headers), so a million tetrahedra are a few memcpy-sized writes: Points
// (Float64), tetra cells, CellData "region" (Int32; 1 everywhere when the mesh has no
// labels) and "min_dihedral_deg" (Float64: each tetrahedron's smallest dihedral angle, the
// active scalar), and
// the boundary triangles as a FieldData array "boundary_triangles" (Int32, 3 components)
// so that a round trip keeps them exactly. ParaView shows the tetrahedra; field data
// does not get in the way.
#pragma once
#include <string>
#include <string_view>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_vtu(const TetMesh& mesh, const std::string& path);
// Reads single-piece, uncompressed files with ascii or appended raw arrays. Cells may be
// tetrahedra (10) or triangles (5, taken as boundary); "boundary_triangles" field data,
// when present, is taken as boundary too.
TetMesh read_vtu(const std::string& path);
// The same over bytes in memory; `path` only names them in errors.
TetMesh parse_vtu(std::string_view data, const std::string& path);

}  // namespace certimesh
