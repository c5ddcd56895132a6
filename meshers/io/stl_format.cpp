#include "meshers/io/stl_format.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "geometry/errors.hpp"
#include "geometry/fnv1a.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/scalar_type.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

namespace {

// STL is little-endian whatever the host.
template <class T>
void put_le(char* p, T v) {
  std::memcpy(p, &v, sizeof v);
  if constexpr (std::endian::native == std::endian::big) std::reverse(p, p + sizeof v);
}
template <class T>
T get_le(const char* p) {
  char b[sizeof(T)];
  std::memcpy(b, p, sizeof b);
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof b);
  T v;
  std::memcpy(&v, b, sizeof v);
  return v;
}

struct CornerHash {
  size_t operator()(const std::array<double, 3>& c) const {
    Fnv1a f;
    for (double d : c) f.word(std::bit_cast<uint64_t>(d + 0.0));  // +0.0: -0 == 0
    const uint64_t h = f.value();
    return size_t(h ^ (h >> 29));
  }
};

class CornerMerger {
 public:
  explicit CornerMerger(TetMesh& m) : mesh_(m) {}
  int32_t add(double x, double y, double z) {
    const auto [it, fresh] = index_.try_emplace({x, y, z}, int32_t(mesh_.vertices.size()));
    if (fresh) mesh_.vertices.push_back({x, y, z});
    return it->second;
  }
 private:
  TetMesh& mesh_;
  std::unordered_map<std::array<double, 3>, int32_t, CornerHash> index_;
};

}  // namespace

void write_stl(const TetMesh& mesh, const std::string& path) {
  OutputFile out(path);
  char header[80] = {};
  std::strncpy(header, "certimesh binary STL (boundary surface)", sizeof header);
  out.write(header, sizeof header);
  char n[4];
  put_le<uint32_t>(n, uint32_t(mesh.boundary.size()));
  out.write(n, 4);
  char rec[50];
  for (const auto& t : mesh.boundary) {
    const Vec3d& a = mesh.vertices[size_t(t[0])];
    const Vec3d& b = mesh.vertices[size_t(t[1])];
    const Vec3d& c = mesh.vertices[size_t(t[2])];
    Vec3d nrm = cross(b - a, c - a);
    const double len = std::sqrt(dot(nrm, nrm));
    if (len > 0) nrm = (1.0 / len) * nrm;
    const Vec3d* vs[4] = {&nrm, &a, &b, &c};
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i) put_le<float>(rec + 12 * k + 4 * i, float((*vs[k])[i]));
    put_le<uint16_t>(rec + 48, 0);
    out.write(rec, sizeof rec);
  }
  out.close();
}

TetMesh read_stl(const std::string& path) { return parse_stl(read_file_bytes(path), path); }

namespace {

// A normal component: any number, even NaN (exporters write NaN normals for degenerate
// facets, and the normal is recomputed from the corners anyway).
void skip_number(TextScanner& in, const char* what) {
  const std::string_view t = in.token(what);
  double v;
  const char* b = t.data();
  if (!t.empty() && (t[0] == '+')) ++b;
  const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
  if (p != t.data() + t.size() || (ec != std::errc() && ec != std::errc::result_out_of_range))
    in.fail(fmt::format("expected {} (a number), got '{}'", what, t.substr(0, 40)));
}

bool starts_with_solid(std::string_view d) {
  size_t i = 0;
  while (i < d.size() && (d[i] == ' ' || d[i] == '\t' || d[i] == '\r' || d[i] == '\n')) ++i;
  return d.size() - i >= 5 && iequals(d.substr(i, 5), "solid");
}

}  // namespace

TetMesh parse_stl(std::string_view data, const std::string& path) {
  TetMesh mesh;
  CornerMerger merge(mesh);
  const bool sized_binary = data.size() >= 84 && 84 + 50 * uint64_t(get_le<uint32_t>(data.data() + 80)) == data.size();
  const bool ascii = !sized_binary && starts_with_solid(data) && data.find('\0') == std::string_view::npos;
  if (!ascii) {
    if (data.size() < 84)
      fail_at_byte(path, 0, fmt::format("not an STL file: {} bytes is shorter than a binary STL header (84) and there is no 'solid' header",
                                        data.size()));
    const uint64_t n = get_le<uint32_t>(data.data() + 80);
    if (!sized_binary)
      fail_at_byte(path, 80, fmt::format("binary STL of {} triangles must be 84 + 50·{} = {} bytes long, the file has {} (truncated, or not an STL file)",
                                         n, n, 84 + 50 * n, data.size()));
    mesh.boundary.reserve(size_t(n));
    for (uint64_t i = 0; i < n; ++i) {
      const uint64_t at = 84 + 50 * i + 12;  // skip the normal
      const char* r = data.data() + at;
      std::array<int32_t, 3> t;
      for (int k = 0; k < 3; ++k) {
        const float x = get_le<float>(r + 12 * k), y = get_le<float>(r + 12 * k + 4), z = get_le<float>(r + 12 * k + 8);
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
          fail_at_byte(path, at + 12 * uint64_t(k), fmt::format("triangle {} has a non-finite coordinate", i));
        t[size_t(k)] = merge.add(x, y, z);
      }
      mesh.boundary.push_back(t);
    }
    return mesh;
  }
  TextScanner in(path, data);
  in.expect("solid", true);
  in.rest_of_line();  // solid name
  while (true) {
    const std::string_view kw = in.token("'facet' or 'endsolid'");
    if (iequals(kw, "endsolid")) {
      in.rest_of_line();
      if (in.at_end()) break;
      in.expect("solid", true);  // another solid follows
      in.rest_of_line();
      continue;
    }
    if (!iequals(kw, "facet")) in.fail(fmt::format("expected 'facet' or 'endsolid', got '{}'", kw.substr(0, 40)));
    in.expect("normal", true);
    for (int i = 0; i < 3; ++i) skip_number(in, "normal component");
    in.expect("outer", true);
    in.expect("loop", true);
    std::array<int32_t, 3> t;
    for (auto& v : t) {
      in.expect("vertex", true);
      const double x = in.real("x"), y = in.real("y"), z = in.real("z");
      if (mesh.vertices.size() >= size_t(INT32_MAX)) in.fail("too many vertices");
      v = merge.add(x, y, z);
    }
    in.expect("endloop", true);
    in.expect("endfacet", true);
    mesh.boundary.push_back(t);
  }
  return mesh;
}

}  // namespace certimesh
