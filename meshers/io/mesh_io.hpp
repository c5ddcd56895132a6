// Mesh files by extension: the one entry point the CLI and the tests use.
//   .vtu  VTK XML (ParaView)        .mesh Medit            .msh  Gmsh 4.1 ASCII
//   .node / .ele  TetGen (writes .node, .ele and .face)
//   .obj .stl .off .ply  boundary surface only
// Every failure (unknown extension, unopenable path, malformed content) is an InputError
// whose message starts with the path, and for text formats "path:line:".
#pragma once
#include <string>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

void write_mesh(const TetMesh& mesh, const std::string& path);

// Reads any supported format. Afterwards every index is in range; a tet file without
// boundary triangles gets its one-owner faces as boundary; region labels that are all 1
// are dropped (empty tet_region means region 1). Surface formats fill vertices+boundary.
TetMesh read_mesh(const std::string& path);
// What read_mesh does to a reader's result (the steps above), for the in-memory parsers.
void normalize_read_mesh(TetMesh& mesh, const std::string& path);

// Lower-case extension with the dot (".vtu"), or "" if none.
std::string mesh_extension(const std::string& path);
// True if read_mesh / write_mesh know the extension.
bool is_mesh_extension(const std::string& ext);

}  // namespace certimesh
