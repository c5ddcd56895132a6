#include "meshers/io/medit_format.hpp"

#include <string_view>
#include <utility>

#include "meshers/io/output_file.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

void write_medit(const TetMesh& mesh, const std::string& path) {
  OutputFile out(path);
  out.print("MeshVersionFormatted 2\nDimension 3\n\nVertices\n{}\n", mesh.vertices.size());
  for (const Vec3d& p : mesh.vertices) out.print("{} {} {} 0\n", p.x, p.y, p.z);
  out.print("\nTetrahedra\n{}\n", mesh.tets.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& T = mesh.tets[t];
    const int region = mesh.tet_region.empty() ? 1 : int(mesh.tet_region[t]);
    out.print("{} {} {} {} {}\n", T[0] + 1, T[1] + 1, T[2] + 1, T[3] + 1, region);
  }
  out.print("\nTriangles\n{}\n", mesh.boundary.size());
  for (const auto& B : mesh.boundary) out.print("{} {} {} 1\n", B[0] + 1, B[1] + 1, B[2] + 1);
  out.print("\nEnd\n");
  out.close();
}

namespace {

// Sections we skip, with the number of integers per entry (vertex refs + reference).
int skipped_arity(std::string_view kw) {
  static const std::pair<const char*, int> table[] = {
      {"Edges", 3},       {"Quadrilaterals", 5}, {"Hexahedra", 9},      {"Prisms", 7},
      {"Pyramids", 6},    {"Corners", 1},        {"Ridges", 1},         {"RequiredVertices", 1},
      {"RequiredEdges", 1}, {"RequiredTriangles", 1}, {"Tangents", 3}, {"Normals", 3},
      {"NormalAtVertices", 2}, {"TangentAtVertices", 2}, {"RequiredTetrahedra", 1}};
  for (const auto& [name, n] : table)
    if (iequals(kw, name)) return n;
  return 0;
}

}  // namespace

TetMesh read_medit(const std::string& path) { return parse_medit(read_file_bytes(path), path); }

TetMesh parse_medit(std::string_view text, const std::string& path) {
  TextScanner in(path, text, '#');
  TetMesh mesh;
  bool have_vertices = false, have_version = false;
  std::vector<int8_t> regions;
  const auto vertex_ref = [&](const char* what) {
    if (!have_vertices) in.fail("elements before the Vertices section");
    return int32_t(in.integer_in(what, 1, int64_t(mesh.vertices.size())) - 1);
  };
  while (true) {
    const std::string_view kw = in.next();
    if (kw.empty() || iequals(kw, "End")) break;
    if (iequals(kw, "MeshVersionFormatted")) {
      in.integer_in("mesh version", 1, 4);
      have_version = true;
    } else if (!have_version) {
      in.fail(fmt::format("not a Medit .mesh file: expected 'MeshVersionFormatted', got '{}'", kw.substr(0, 40)));
    } else if (iequals(kw, "Dimension")) {
      if (in.integer("dimension") != 3) in.fail("only Dimension 3 is supported");
    } else if (iequals(kw, "Vertices")) {
      const int64_t n = in.count("vertex count", 8);
      if (n > INT32_MAX) in.fail("too many vertices");
      mesh.vertices.reserve(size_t(n));
      for (int64_t i = 0; i < n; ++i) {
        const double x = in.real("x"), y = in.real("y"), z = in.real("z");
        in.integer("vertex reference");
        mesh.vertices.push_back({x, y, z});
      }
      have_vertices = true;
    } else if (iequals(kw, "Tetrahedra")) {
      const int64_t n = in.count("tetrahedron count", 10);
      mesh.tets.reserve(size_t(n));
      regions.reserve(size_t(n));
      for (int64_t i = 0; i < n; ++i) {
        std::array<int32_t, 4> t;
        for (auto& v : t) v = vertex_ref("tetrahedron vertex");
        regions.push_back(int8_t(in.integer_in("tetrahedron reference (region)", -128, 127)));
        mesh.tets.push_back(t);
      }
    } else if (iequals(kw, "Triangles")) {
      const int64_t n = in.count("triangle count", 8);
      mesh.boundary.reserve(size_t(n));
      for (int64_t i = 0; i < n; ++i) {
        std::array<int32_t, 3> t;
        for (auto& v : t) v = vertex_ref("triangle vertex");
        in.integer("triangle reference");
        mesh.boundary.push_back(t);
      }
    } else if (const int arity = skipped_arity(kw); arity > 0) {
      const int64_t n = in.count("entry count", 2 * arity);
      for (int64_t i = 0; i < n * arity; ++i) in.real("entry");
    } else {
      in.fail(fmt::format("unknown Medit keyword '{}'", kw.substr(0, 40)));
    }
  }
  if (!have_version) in.fail("not a Medit .mesh file (no MeshVersionFormatted)");
  mesh.tet_region = std::move(regions);
  return mesh;
}

}  // namespace certimesh
