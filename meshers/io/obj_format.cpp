#include "meshers/io/obj_format.hpp"

#include <charconv>

#include "meshers/io/mesh_topology.hpp"
#include "geometry/errors.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

void write_obj(const TetMesh& mesh, const std::string& path) {
  const CompactSurface s = compact_boundary(mesh);
  OutputFile out(path);
  out.print("# certimesh boundary surface: {} vertices, {} triangles\n", s.vertices.size(), s.triangles.size());
  for (const Vec3d& p : s.vertices) out.print("v {} {} {}\n", p.x, p.y, p.z);
  for (const auto& t : s.triangles) out.print("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  out.close();
}

TetMesh read_obj(const std::string& path) {
  const std::string text = read_file_bytes(path);
  TextScanner in(path, text, '#');
  TetMesh mesh;
  std::vector<int> face_line;  // for index errors found after all vertices are known
  std::vector<int64_t> poly;
  while (!in.at_end()) {
    const int line = in.line();
    const std::string_view kw = in.next();
    if (kw == "v") {
      const double x = in.real("x"), y = in.real("y"), z = in.real("z");
      mesh.vertices.push_back({x, y, z});
      if (mesh.vertices.size() > size_t(INT32_MAX)) in.fail("too many vertices");
      in.rest_of_line();  // optional w or colour
    } else if (kw == "f") {
      const std::string_view rest = in.rest_of_line();
      TextScanner f(path, rest, '#');
      poly.clear();
      for (std::string_view t = f.next(); !t.empty(); t = f.next()) {
        const std::string_view idx = t.substr(0, t.find('/'));
        int64_t v = 0;
        const auto [p, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), v);
        if (ec != std::errc() || p != idx.data() + idx.size() || v == 0)
          throw InputError(fmt::format("{}:{}: bad face vertex '{}'", path, line, t.substr(0, 40)));
        // Negative indices count back from the last vertex defined so far.
        poly.push_back(v < 0 ? int64_t(mesh.vertices.size()) + v : v - 1);
        if (poly.back() < 0) throw InputError(fmt::format("{}:{}: face vertex {} out of range", path, line, v));
      }
      if (poly.size() < 3) throw InputError(fmt::format("{}:{}: face with fewer than 3 vertices", path, line));
      for (size_t k = 1; k + 1 < poly.size(); ++k) {
        for (int64_t v : {poly[0], poly[k], poly[k + 1]})
          if (v > INT32_MAX) throw InputError(fmt::format("{}:{}: face vertex {} out of range", path, line, v + 1));
        mesh.boundary.push_back({int32_t(poly[0]), int32_t(poly[k]), int32_t(poly[k + 1])});
        face_line.push_back(line);
      }
    } else {
      in.rest_of_line();  // vt, vn, g, o, s, usemtl, mtllib, l, ...
    }
  }
  for (size_t i = 0; i < mesh.boundary.size(); ++i)
    for (int32_t v : mesh.boundary[i])
      if (size_t(v) >= mesh.vertices.size())
        throw InputError(fmt::format("{}:{}: face vertex {} out of range (have {} vertices)", path, face_line[i],
                                     int64_t(v) + 1, mesh.vertices.size()));
  return mesh;
}

}  // namespace certimesh
