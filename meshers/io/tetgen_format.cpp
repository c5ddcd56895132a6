#include "meshers/io/tetgen_format.hpp"

#include <cmath>
#include <filesystem>

#include "meshers/io/output_file.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

namespace {

std::string stem_of(const std::string& path) {
  return path.substr(0, path.size() - std::filesystem::path(path).extension().string().size());
}

}  // namespace

void write_tetgen(const TetMesh& mesh, const std::string& path) {
  const std::string stem = stem_of(path);
  {
    OutputFile out(stem + ".node");
    out.print("# certimesh\n{} 3 0 0\n", mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Vec3d& p = mesh.vertices[i];
      out.print("{} {} {} {}\n", i + 1, p.x, p.y, p.z);
    }
    out.close();
  }
  {
    const bool labels = !mesh.tet_region.empty();
    OutputFile out(stem + ".ele");
    out.print("# certimesh\n{} 4 {}\n", mesh.tets.size(), labels ? 1 : 0);
    for (size_t t = 0; t < mesh.tets.size(); ++t) {
      const auto& T = mesh.tets[t];
      if (labels)
        out.print("{} {} {} {} {} {}\n", t + 1, T[0] + 1, T[1] + 1, T[2] + 1, T[3] + 1, int(mesh.tet_region[t]));
      else
        out.print("{} {} {} {} {}\n", t + 1, T[0] + 1, T[1] + 1, T[2] + 1, T[3] + 1);
    }
    out.close();
  }
  {
    OutputFile out(stem + ".face");
    out.print("# certimesh\n{} 1\n", mesh.boundary.size());
    for (size_t i = 0; i < mesh.boundary.size(); ++i) {
      const auto& B = mesh.boundary[i];
      out.print("{} {} {} {} 1\n", i + 1, B[0] + 1, B[1] + 1, B[2] + 1);
    }
    out.close();
  }
}

namespace {

// The three files in order, each adding to `mesh` (`p` names the file in errors). The .node
// file sets the index base (0 or 1) the others use.
void parse_node(TetMesh& mesh, int64_t& base, std::string_view text, const std::string& p) {
  TextScanner in(p, text, '#');
  const int64_t n = in.count("point count", 8);
  if (n > INT32_MAX) in.fail("too many points");
  if (in.integer("dimension") != 3) in.fail("only 3-dimensional .node files are supported");
  const int64_t attrs = in.integer_in("attribute count", 0, 1 << 20);
  const int64_t markers = in.integer_in("boundary marker flag", 0, 1);
  mesh.vertices.reserve(size_t(n));
  for (int64_t i = 0; i < n; ++i) {
    const int64_t idx = in.integer("point index");
    if (i == 0) {
      if (idx != 0 && idx != 1) in.fail(fmt::format("first point index must be 0 or 1, got {}", idx));
      base = idx;
    } else if (idx != base + i) {
      in.fail(fmt::format("point index {} out of sequence (expected {})", idx, base + i));
    }
    const double x = in.real("x"), y = in.real("y"), z = in.real("z");
    for (int64_t k = 0; k < attrs; ++k) in.real("point attribute");
    if (markers) in.integer("boundary marker");
    mesh.vertices.push_back({x, y, z});
  }
}

void parse_ele(TetMesh& mesh, int64_t base, std::string_view text, const std::string& p) {
  TextScanner in(p, text, '#');
  const int64_t nv = int64_t(mesh.vertices.size());
  const int64_t n = in.count("tetrahedron count", 10);
  const int64_t corners = in.integer("nodes per tetrahedron");
  if (corners != 4 && corners != 10) in.fail(fmt::format("nodes per tetrahedron must be 4 or 10, got {}", corners));
  const int64_t attrs = in.integer_in("attribute count", 0, 1 << 20);
  mesh.tets.reserve(size_t(n));
  if (attrs > 0) mesh.tet_region.reserve(size_t(n));
  for (int64_t i = 0; i < n; ++i) {
    in.integer("tetrahedron index");
    std::array<int32_t, 4> t;
    for (int64_t k = 0; k < corners; ++k) {
      const int64_t v = in.integer_in("tetrahedron vertex", base, base + nv - 1);
      if (k < 4) t[size_t(k)] = int32_t(v - base);
    }
    for (int64_t k = 0; k < attrs; ++k) {
      const double a = in.real("region attribute");
      if (k > 0) continue;
      if (a != std::floor(a) || a < -128 || a > 127) in.fail(fmt::format("region attribute {} is not an int8 label", a));
      mesh.tet_region.push_back(int8_t(a));
    }
    mesh.tets.push_back(t);
  }
}

void parse_face(TetMesh& mesh, int64_t base, std::string_view text, const std::string& p) {
  TextScanner in(p, text, '#');
  const int64_t nv = int64_t(mesh.vertices.size());
  const int64_t n = in.count("face count", 8);
  const int64_t markers = in.integer_in("boundary marker flag", 0, 1);
  mesh.boundary.reserve(size_t(n));
  for (int64_t i = 0; i < n; ++i) {
    in.integer("face index");
    std::array<int32_t, 3> f;
    for (auto& v : f) v = int32_t(in.integer_in("face vertex", base, base + nv - 1) - base);
    if (markers) in.integer("boundary marker");
    mesh.boundary.push_back(f);
  }
}

}  // namespace

TetMesh read_tetgen(const std::string& path) {
  const std::string stem = stem_of(path);
  TetMesh mesh;
  int64_t base = 1;
  parse_node(mesh, base, read_file_bytes(stem + ".node"), stem + ".node");  // a bad .node is named even without .ele
  parse_ele(mesh, base, read_file_bytes(stem + ".ele"), stem + ".ele");
  if (std::filesystem::exists(stem + ".face")) parse_face(mesh, base, read_file_bytes(stem + ".face"), stem + ".face");
  return mesh;
}

TetMesh parse_tetgen(std::string_view node, std::string_view ele, std::optional<std::string_view> face, const std::string& stem) {
  TetMesh mesh;
  int64_t base = 1;
  parse_node(mesh, base, node, stem + ".node");
  parse_ele(mesh, base, ele, stem + ".ele");
  if (face) parse_face(mesh, base, *face, stem + ".face");
  return mesh;
}

}  // namespace certimesh
