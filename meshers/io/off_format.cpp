#include "meshers/io/off_format.hpp"

#include <string>

#include "mesh/mesh_topology.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

void write_off(const TetMesh& mesh, const std::string& path) {
  const CompactSurface s = compact_boundary(mesh);
  OutputFile out(path);
  out.print("OFF\n{} {} 0\n", s.vertices.size(), s.triangles.size());
  for (const Vec3d& p : s.vertices) out.print("{} {} {}\n", p.x, p.y, p.z);
  for (const auto& t : s.triangles) out.print("3 {} {} {}\n", t[0], t[1], t[2]);
  out.close();
}

TetMesh read_off(const std::string& path) { return parse_off(read_file_bytes(path), path); }

TetMesh parse_off(std::string_view text, const std::string& path) {
  TextScanner in(path, text, '#');
  const std::string_view magic = in.peek();
  const bool digits = !magic.empty() && magic.find_first_not_of("0123456789+") == std::string_view::npos;
  if (!digits) {
    in.next();
    // [ST][C][N][4][n]OFF
    std::string_view p = magic;
    const bool off = p.size() >= 3 && p.substr(p.size() - 3) == "OFF";
    if (off) p.remove_suffix(3);
    for (const char* opt : {"ST", "C", "N"})
      if (p.substr(0, std::char_traits<char>::length(opt)) == opt) p.remove_prefix(std::char_traits<char>::length(opt));
    if (!off || (!p.empty() && p != "4" && p != "n" && p != "4n"))
      in.fail(fmt::format("not an OFF file: expected 'OFF' (or COFF, NOFF, STOFF, ...), got '{}'", magic.substr(0, 40)));
    if (!p.empty()) in.fail(fmt::format("'{}': only 3-D OFF is supported (no 4OFF or nOFF)", magic));
    if (in.more_on_line() && iequals(in.peek(), "BINARY")) in.fail("binary OFF is not supported");
  }
  const int64_t nv = in.count("vertex count", 6);
  if (nv > INT32_MAX) in.fail("too many vertices");
  const int64_t nf = in.count("face count", 8);
  if (in.more_on_line()) in.integer("edge count");
  in.rest_of_line();
  TetMesh mesh;
  mesh.vertices.reserve(size_t(nv));
  for (int64_t i = 0; i < nv; ++i) {
    const double x = in.real("x"), y = in.real("y"), z = in.real("z");
    mesh.vertices.push_back({x, y, z});
    in.rest_of_line();
  }
  mesh.boundary.reserve(size_t(nf));
  std::vector<int32_t> poly;
  for (int64_t i = 0; i < nf; ++i) {
    const int64_t n = in.integer_in("polygon size", 3, 1 << 20);
    poly.clear();
    for (int64_t k = 0; k < n; ++k) poly.push_back(int32_t(in.integer_in("face vertex", 0, nv - 1)));
    for (size_t k = 1; k + 1 < poly.size(); ++k) mesh.boundary.push_back({poly[0], poly[k], poly[k + 1]});
    in.rest_of_line();
  }
  return mesh;
}

}  // namespace certimesh
