#include "meshers/io/mesh_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "geometry/errors.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/io/gmsh_format.hpp"
#include "meshers/io/medit_format.hpp"
#include "meshers/io/obj_format.hpp"
#include "meshers/io/off_format.hpp"
#include "meshers/io/ply_format.hpp"
#include "meshers/io/stl_format.hpp"
#include "meshers/io/tetgen_format.hpp"
#include "meshers/io/vtu_format.hpp"

namespace certimesh {

namespace {
constexpr const char* kKnown = ".vtu .mesh .msh .node .ele .obj .stl .off .ply";
}

std::string mesh_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

bool is_mesh_extension(const std::string& ext) {
  return ext == ".vtu" || ext == ".mesh" || ext == ".msh" || ext == ".node" || ext == ".ele" || ext == ".obj" ||
         ext == ".stl" || ext == ".off" || ext == ".ply";
}

void write_mesh(const TetMesh& mesh, const std::string& path) {
  const std::string ext = mesh_extension(path);
  if (!is_mesh_extension(ext))
    throw InputError(fmt::format("{}: unknown mesh format '{}' (known: {})", path, ext, kKnown));
  validate_indices(mesh, path);  // a writer must never read out of bounds
  if (ext == ".vtu") return write_vtu(mesh, path);
  if (ext == ".mesh") return write_medit(mesh, path);
  if (ext == ".msh") return write_gmsh(mesh, path);
  if (ext == ".node" || ext == ".ele") return write_tetgen(mesh, path);
  if (ext == ".obj") return write_obj(mesh, path);
  if (ext == ".stl") return write_stl(mesh, path);
  if (ext == ".ply") return write_ply(mesh, path);
  write_off(mesh, path);
}

TetMesh read_mesh(const std::string& path) {
  const std::string ext = mesh_extension(path);
  if (!is_mesh_extension(ext))
    throw InputError(fmt::format("{}: unknown mesh format '{}' (known: {})", path, ext, kKnown));
  TetMesh mesh;
  if (ext == ".vtu") mesh = read_vtu(path);
  else if (ext == ".mesh") mesh = read_medit(path);
  else if (ext == ".msh") mesh = read_gmsh(path);
  else if (ext == ".node" || ext == ".ele") mesh = read_tetgen(path);
  else if (ext == ".obj") mesh = read_obj(path);
  else if (ext == ".stl") mesh = read_stl(path);
  else if (ext == ".ply") mesh = read_ply(path);
  else mesh = read_off(path);
  normalize_read_mesh(mesh, path);
  return mesh;
}

void normalize_read_mesh(TetMesh& mesh, const std::string& path) {
  validate_indices(mesh, path);  // the readers check as they go; this is the backstop
  if (std::all_of(mesh.tet_region.begin(), mesh.tet_region.end(), [](int8_t r) { return r == 1; }))
    mesh.tet_region.clear();
  if (mesh.boundary.empty() && !mesh.tets.empty()) mesh.boundary = boundary_faces(mesh);
}

}  // namespace certimesh
