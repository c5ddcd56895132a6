// STL surface: binary on write (compact, exact float32 per corner); binary or ASCII on read.
#pragma once
#include <string>

#include "meshers/io/tet_mesh.hpp"

namespace certimesh {

void write_stl(const TetMesh& mesh, const std::string& path);
// Fills vertices and boundary only. STL repeats coordinates per corner: corners with
// bit-identical coordinates become one vertex, in order of first appearance.
TetMesh read_stl(const std::string& path);

}  // namespace certimesh
