#include "meshers/io/obj_format.hpp"

#include <charconv>

#include "geometry/errors.hpp"
#include "mesh/mesh_topology.hpp"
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

TetMesh read_obj(const std::string& path) { return parse_obj(read_file_bytes(path), path); }

namespace {

// A corner "v", "v/vt", "v//vn" or "v/vt/vn": each present part must be a nonzero integer.
bool parse_corner(std::string_view t, int64_t& v) {
  int part = 0;
  size_t start = 0;
  while (true) {
    const size_t slash = t.find('/', start);
    const std::string_view s = t.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
    if (!s.empty() || part == 0) {
      int64_t x = 0;
      const char* b = s.data();
      if (!s.empty() && s[0] == '+') ++b;
      const auto [p, ec] = std::from_chars(b, s.data() + s.size(), x);
      if (ec != std::errc() || p != s.data() + s.size() || x == 0 || b == s.data() + s.size()) return false;
      if (part == 0) v = x;
    }
    if (slash == std::string_view::npos) break;
    if (++part > 2) return false;
    start = slash + 1;
  }
  return true;
}

}  // namespace

TetMesh parse_obj(std::string_view text, const std::string& path) {
  TetMesh mesh;
  std::vector<int> face_line;  // for index errors found after all vertices are known
  std::vector<int64_t> poly;
  std::string joined;  // a statement continued over lines with a trailing backslash
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    ++line;
    const int first = line;
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view stmt = text.substr(pos, end - pos);
    pos = end + 1;
    // Continuation: "\" as the last character (before an optional '\r').
    auto continued = [](std::string_view s) {
      while (!s.empty() && s.back() == '\r') s.remove_suffix(1);
      return !s.empty() && s.back() == '\\';
    };
    if (continued(stmt)) {
      joined.clear();
      while (continued(stmt)) {
        while (stmt.back() == '\r') stmt.remove_suffix(1);
        joined.append(stmt.substr(0, stmt.size() - 1));
        joined.push_back(' ');
        if (pos >= text.size()) {
          stmt = {};
          break;
        }
        ++line;
        end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        stmt = text.substr(pos, end - pos);
        pos = end + 1;
      }
      joined.append(stmt);
      stmt = joined;
    }
    TextScanner in(path, stmt, '#', first);
    in.set_end_name("end of line");
    const std::string_view kw = in.next();
    if (kw == "v") {
      const double x = in.real("x"), y = in.real("y"), z = in.real("z");
      if (mesh.vertices.size() >= size_t(INT32_MAX)) in.fail("too many vertices");
      mesh.vertices.push_back({x, y, z});
      // an optional w or colour follows; ignored
    } else if (kw == "f") {
      poly.clear();
      for (std::string_view t = in.next(); !t.empty(); t = in.next()) {
        int64_t v = 0;
        if (!parse_corner(t, v)) in.fail(fmt::format("bad face vertex '{}'", t.substr(0, 40)));
        // Negative indices count back from the last vertex defined so far.
        const int64_t i = v < 0 ? int64_t(mesh.vertices.size()) + v : v - 1;
        if (i < 0 || i >= int64_t(INT32_MAX))
          in.fail(fmt::format("face vertex {} out of range (have {} vertices)", v, mesh.vertices.size()));
        poly.push_back(i);
      }
      if (poly.size() < 3) in.fail(fmt::format("face with {} vertices (at least 3 needed)", poly.size()));
      for (size_t k = 1; k + 1 < poly.size(); ++k) {
        mesh.boundary.push_back({int32_t(poly[0]), int32_t(poly[k]), int32_t(poly[k + 1])});
        face_line.push_back(first);
      }
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p, ...: ignored
  }
  for (size_t i = 0; i < mesh.boundary.size(); ++i)
    for (int32_t v : mesh.boundary[i])
      if (size_t(v) >= mesh.vertices.size())
        throw InputError(fmt::format("{}:{}: face vertex {} out of range (have {} vertices)", path, face_line[i],
                                     int64_t(v) + 1, mesh.vertices.size()));
  return mesh;
}

}  // namespace certimesh
