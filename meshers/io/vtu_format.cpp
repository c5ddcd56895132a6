#include "meshers/io/vtu_format.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

static_assert(sizeof(Vec3d) == 3 * sizeof(double), "Vec3d must be three packed doubles");
static_assert(sizeof(std::array<int32_t, 4>) == 16, "tets must be packed int32 quadruples");

namespace {

constexpr uint8_t kVtkTetra = 10;
constexpr uint8_t kVtkTriangle = 5;

// The smallest of a tetrahedron's six dihedral angles, in degrees: the quality field.
double min_dihedral_deg(const TetMesh& mesh, const std::array<int32_t, 4>& t) {
  double m = 180;
  for (const auto& e : kTetEdges)
    m = std::min(m, dihedral_deg(mesh.vertices[size_t(t[e[0]])], mesh.vertices[size_t(t[e[1]])], mesh.vertices[size_t(t[e[2]])],
                                 mesh.vertices[size_t(t[e[3]])]));
  return m;
}

}  // namespace

void write_vtu(const TetMesh& mesh, const std::string& path) {
  const uint64_t nv = mesh.vertices.size(), nt = mesh.tets.size(), nb = mesh.boundary.size();
  // Appended blocks in order; each is a UInt64 byte count followed by the bytes.
  const uint64_t sizes[] = {nv * 24, nt * 16, nt * 8, nt, nt * 4, nt * 8, nb * 12};
  uint64_t offset[7];
  uint64_t at = 0;
  for (int i = 0; i < 7; ++i) {
    offset[i] = at;
    if (i == 6 && nb == 0) continue;
    at += 8 + sizes[i];
  }

  OutputFile out(path);
  out.print("<?xml version=\"1.0\"?>\n");
  out.print("<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n",
            std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
  out.print("  <UnstructuredGrid>\n");
  if (nb)
    out.print("    <FieldData>\n      <DataArray type=\"Int32\" Name=\"boundary_triangles\" NumberOfTuples=\"{}\" "
              "NumberOfComponents=\"3\" format=\"appended\" offset=\"{}\"/>\n    </FieldData>\n",
              nb, offset[6]);
  out.print("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", nv, nt);
  out.print("      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
            "format=\"appended\" offset=\"{}\"/>\n      </Points>\n", offset[0]);
  out.print("      <Cells>\n");
  out.print("        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n", offset[1]);
  out.print("        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n", offset[2]);
  out.print("        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{}\"/>\n", offset[3]);
  out.print("      </Cells>\n");
  out.print("      <CellData Scalars=\"min_dihedral_deg\">\n        <DataArray type=\"Int32\" Name=\"region\" "
            "format=\"appended\" offset=\"{}\"/>\n        <DataArray type=\"Float64\" Name=\"min_dihedral_deg\" "
            "format=\"appended\" offset=\"{}\"/>\n      </CellData>\n", offset[4], offset[5]);
  out.print("    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _");

  const auto header = [&](uint64_t n) { out.write(&n, sizeof n); };
  header(sizes[0]);
  out.write(mesh.vertices.data(), sizes[0]);
  header(sizes[1]);
  out.write(mesh.tets.data(), sizes[1]);
  {
    // Offsets and types through one small buffer: a mesh-sized array would cost more to
    // allocate (fresh pages) than to fill.
    constexpr uint64_t kBlock = 1 << 14;
    std::vector<int64_t> offs(kBlock);
    header(sizes[2]);
    for (uint64_t b = 0; b < nt; b += kBlock) {
      const uint64_t e = std::min(nt, b + kBlock);
      for (uint64_t i = b; i < e; ++i) offs[i - b] = int64_t(4 * (i + 1));
      out.write(offs.data(), (e - b) * 8);
    }
    const std::vector<uint8_t> types(kBlock, kVtkTetra);
    header(sizes[3]);
    for (uint64_t b = 0; b < nt; b += kBlock) out.write(types.data(), std::min(nt - b, kBlock));
  }
  {
    std::vector<int32_t> r(nt, 1);
    if (!mesh.tet_region.empty()) r.assign(mesh.tet_region.begin(), mesh.tet_region.end());
    header(sizes[4]);
    out.write(r.data(), sizes[4]);
    std::vector<double> q(nt);
    for (uint64_t i = 0; i < nt; ++i) q[i] = min_dihedral_deg(mesh, mesh.tets[i]);
    header(sizes[5]);
    out.write(q.data(), sizes[5]);
  }
  if (nb) {
    header(sizes[6]);
    out.write(mesh.boundary.data(), sizes[6]);
  }
  out.print("\n  </AppendedData>\n</VTKFile>\n");
  out.close();
}

namespace {

struct Tag {
  std::string name;  // "/Piece" for a closing tag
  std::map<std::string, std::string> attrs;
  size_t begin = 0, end = 0;  // byte range of the tag itself
};

class VtuParser {
 public:
  VtuParser(const std::string& path, std::string_view data) : path_(path), data_(data) {}

  int line_at(size_t pos) const {
    int line = 1;
    for (size_t i = 0; i < pos && i < data_.size(); ++i) line += data_[i] == '\n';
    return line;
  }
  [[noreturn]] void fail_at(size_t pos, const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", path_, line_at(pos), what));
  }

  // Next tag at or after pos_ within [0, limit); skips the declaration and comments.
  std::optional<Tag> next_tag(size_t limit) {
    while (true) {
      const size_t lt = data_.find('<', pos_);
      if (lt == std::string_view::npos || lt >= limit) return std::nullopt;
      if (data_.compare(lt, 4, "<!--") == 0) {
        const size_t e = data_.find("-->", lt);
        if (e == std::string_view::npos) fail_at(lt, "unterminated comment");
        pos_ = e + 3;
        continue;
      }
      const size_t gt = data_.find('>', lt);
      if (gt == std::string_view::npos || gt >= limit) fail_at(lt, "unterminated tag");
      pos_ = gt + 1;
      if (data_[lt + 1] == '?') continue;
      Tag tag;
      tag.begin = lt;
      tag.end = gt + 1;
      size_t i = lt + 1;
      const auto ident = [&](size_t j) {
        const char c = data_[j];
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '-' || c == ':';
      };
      while (i < gt && ident(i)) tag.name += data_[i++];
      while (i < gt) {
        while (i < gt && std::isspace(static_cast<unsigned char>(data_[i]))) ++i;
        if (i >= gt || data_[i] == '/') break;
        std::string key;
        while (i < gt && data_[i] != '=' && !std::isspace(static_cast<unsigned char>(data_[i]))) key += data_[i++];
        while (i < gt && std::isspace(static_cast<unsigned char>(data_[i]))) ++i;
        if (i >= gt || data_[i] != '=') fail_at(lt, fmt::format("malformed attribute '{}' in <{}>", key, tag.name));
        ++i;
        while (i < gt && std::isspace(static_cast<unsigned char>(data_[i]))) ++i;
        if (i >= gt || (data_[i] != '"' && data_[i] != '\'')) fail_at(lt, fmt::format("unquoted attribute '{}'", key));
        const char q = data_[i++];
        const size_t close = data_.find(q, i);
        if (close == std::string_view::npos || close >= gt) fail_at(lt, fmt::format("unterminated attribute '{}'", key));
        tag.attrs[key] = std::string(data_.substr(i, close - i));
        i = close + 1;
      }
      return tag;
    }
  }
  size_t pos() const { return pos_; }
  void seek(size_t p) { pos_ = p; }

 private:
  const std::string& path_;
  std::string_view data_;
  size_t pos_ = 0;
};

struct ArraySpec {
  std::map<std::string, std::string> attrs;
  size_t tag_pos = 0;
  size_t text_begin = 0, text_end = 0;  // ascii content
};

size_t type_size(const std::string& t) {
  if (t == "Int8" || t == "UInt8") return 1;
  if (t == "Int16" || t == "UInt16") return 2;
  if (t == "Int32" || t == "UInt32" || t == "Float32") return 4;
  if (t == "Int64" || t == "UInt64" || t == "Float64") return 8;
  return 0;
}

// n values of VTK type `t` at p, as doubles (exact for every index and label we accept).
template <class V>
void load_as(const char* p, size_t n, double* out) {
  for (size_t i = 0; i < n; ++i) {
    V v;
    std::memcpy(&v, p + i * sizeof(V), sizeof(V));
    out[i] = double(v);
  }
}
void load(const std::string& t, const char* p, size_t n, double* out) {
  if (t == "Int8") return load_as<int8_t>(p, n, out);
  if (t == "UInt8") return load_as<uint8_t>(p, n, out);
  if (t == "Int16") return load_as<int16_t>(p, n, out);
  if (t == "UInt16") return load_as<uint16_t>(p, n, out);
  if (t == "Int32") return load_as<int32_t>(p, n, out);
  if (t == "UInt32") return load_as<uint32_t>(p, n, out);
  if (t == "Int64") return load_as<int64_t>(p, n, out);
  if (t == "UInt64") return load_as<uint64_t>(p, n, out);
  if (t == "Float32") return load_as<float>(p, n, out);
  return load_as<double>(p, n, out);
}

}  // namespace

TetMesh read_vtu(const std::string& path) { return parse_vtu(read_file_bytes(path), path); }

TetMesh parse_vtu(std::string_view data, const std::string& path) {
  VtuParser xml(path, data);
  size_t appended_tag = data.find("<AppendedData");
  const size_t limit = appended_tag == std::string_view::npos ? data.size() : appended_tag;

  std::string header_type = "UInt32";
  bool seen_vtkfile = false;
  int64_t npoints = -1, ncells = -1;
  std::string section;  // Points, Cells, CellData, FieldData, PointData
  std::map<std::string, ArraySpec> arrays;  // by "section/Name"
  int pieces = 0;
  while (auto tag = xml.next_tag(limit)) {
    const std::string& n = tag->name;
    if (n == "VTKFile") {
      seen_vtkfile = true;
      if (tag->attrs["type"] != "UnstructuredGrid")
        xml.fail_at(tag->begin, fmt::format("VTK file type '{}' is not UnstructuredGrid", tag->attrs["type"]));
      if (tag->attrs.count("compressor")) xml.fail_at(tag->begin, "compressed VTU files are not supported");
      const std::string bo = tag->attrs.count("byte_order") ? tag->attrs["byte_order"] : "LittleEndian";
      if (bo != (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian"))
        xml.fail_at(tag->begin, fmt::format("byte order {} is not this machine's", bo));
      if (tag->attrs.count("header_type")) header_type = tag->attrs["header_type"];
      if (header_type != "UInt32" && header_type != "UInt64")
        xml.fail_at(tag->begin, fmt::format("unsupported header_type '{}'", header_type));
    } else if (!seen_vtkfile) {
      xml.fail_at(tag->begin, "not a VTK XML file: expected <VTKFile>");
    } else if (n == "Piece") {
      if (++pieces > 1) xml.fail_at(tag->begin, "multi-piece VTU files are not supported");
      const auto num = [&](const char* key) -> int64_t {
        const std::string& v = tag->attrs[key];
        char* e = nullptr;
        const long long x = std::strtoll(v.c_str(), &e, 10);
        if (v.empty() || *e != '\0' || x < 0 || x > INT32_MAX) xml.fail_at(tag->begin, fmt::format("bad {}='{}'", key, v));
        return x;
      };
      npoints = num("NumberOfPoints");
      ncells = num("NumberOfCells");
    } else if (n == "Points" || n == "Cells" || n == "CellData" || n == "PointData" || n == "FieldData") {
      section = n;
    } else if (n.size() > 1 && n[0] == '/' && n != "/DataArray") {
      section.clear();
    } else if (n == "DataArray") {
      ArraySpec spec;
      spec.attrs = tag->attrs;
      spec.tag_pos = tag->begin;
      const bool self_closing = data[tag->end - 2] == '/';
      if (!self_closing) {
        spec.text_begin = tag->end;
        const size_t close = data.find("</DataArray>", tag->end);
        if (close == std::string_view::npos || close > limit) xml.fail_at(tag->begin, "unterminated <DataArray>");
        spec.text_end = close;
        xml.seek(close + 12);
      }
      // The points array may carry any name; the others are found by theirs.
      const std::string key = section == "Points" ? std::string("Points/") : section + "/" + spec.attrs["Name"];
      arrays[key] = spec;
    }
  }
  if (!seen_vtkfile) throw InputError(fmt::format("{}:1: not a VTK XML file: no <VTKFile>", path));
  if (npoints < 0) throw InputError(fmt::format("{}: no <Piece> with NumberOfPoints", path));

  size_t raw_base = std::string::npos;
  if (appended_tag != std::string_view::npos) {
    xml.seek(appended_tag);
    auto tag = xml.next_tag(data.size());
    if (tag && tag->attrs["encoding"] != "raw")
      xml.fail_at(appended_tag, fmt::format("appended encoding '{}' is not supported (only raw)", tag->attrs["encoding"]));
    const size_t underscore = data.find('_', xml.pos());
    if (underscore == std::string_view::npos) xml.fail_at(appended_tag, "no '_' starting the appended data");
    raw_base = underscore + 1;
  }

  // Decodes array `key` into exactly `count` doubles (count < 0: whatever it holds).
  const auto decode = [&](const std::string& key, int64_t count, int components) -> std::vector<double> {
    const auto it = arrays.find(key);
    if (it == arrays.end()) throw InputError(fmt::format("{}: missing DataArray {}", path, key));
    ArraySpec& a = it->second;
    const std::string type = a.attrs["type"];
    const size_t ts = type_size(type);
    if (ts == 0) xml.fail_at(a.tag_pos, fmt::format("unsupported DataArray type '{}'", type));
    if (a.attrs.count("NumberOfComponents") && a.attrs["NumberOfComponents"] != std::to_string(components))
      xml.fail_at(a.tag_pos, fmt::format("{} must have {} components", key, components));
    const std::string format = a.attrs.count("format") ? a.attrs["format"] : "ascii";
    std::vector<double> out;
    if (format == "ascii") {
      const std::string_view text(data.data() + a.text_begin, a.text_end - a.text_begin);
      TextScanner in(path, text);
      // Report lines of the whole file: count lines before the content once.
      const int first_line = xml.line_at(a.text_begin);
      try {
        if (count >= 0) {
          out.reserve(size_t(std::min<int64_t>(count, int64_t(text.size()))));
          for (int64_t i = 0; i < count; ++i) out.push_back(in.real(key.c_str()));
          if (!in.at_end()) in.fail(fmt::format("{} has more than {} values", key, count));
        } else {
          while (!in.at_end()) out.push_back(in.real(key.c_str()));
        }
      } catch (const InputError& e) {
        // Rebase "path:line:" from the content's line to the file's.
        const std::string msg = e.what();
        const std::string rest = msg.substr(msg.find(':', path.size() + 1) + 1);
        throw InputError(fmt::format("{}:{}:{}", path, first_line + in.line() - 1, rest));
      }
    } else if (format == "appended") {
      if (raw_base == std::string::npos) xml.fail_at(a.tag_pos, fmt::format("{} is appended but there is no <AppendedData>", key));
      char* e = nullptr;
      const std::string& os = a.attrs["offset"];
      const unsigned long long off = std::strtoull(os.c_str(), &e, 10);
      const size_t hs = header_type == "UInt64" ? 8 : 4;
      if (os.empty() || *e != '\0' || off > data.size() || raw_base + off + hs > data.size())
        xml.fail_at(a.tag_pos, fmt::format("{} offset '{}' is outside the appended data", key, os));
      const char* p = data.data() + raw_base + off;
      uint64_t nbytes = 0;
      if (hs == 8) std::memcpy(&nbytes, p, 8);
      else { uint32_t n32; std::memcpy(&n32, p, 4); nbytes = n32; }
      p += hs;
      const uint64_t avail = data.size() - (raw_base + off + hs);
      if (nbytes > avail) xml.fail_at(a.tag_pos, fmt::format("{} block of {} bytes runs past the end of the file", key, nbytes));
      if (nbytes % ts) xml.fail_at(a.tag_pos, fmt::format("{} block size {} is not a multiple of {}", key, nbytes, ts));
      const uint64_t n = nbytes / ts;
      if (count >= 0 && n != uint64_t(count))
        xml.fail_at(a.tag_pos, fmt::format("{} holds {} values, expected {}", key, n, count));
      out.resize(n);
      load(type, p, size_t(n), out.data());
      for (double v : out)
        if (!std::isfinite(v)) xml.fail_at(a.tag_pos, fmt::format("{} holds a non-finite value", key));
    } else {
      xml.fail_at(a.tag_pos, fmt::format("DataArray format '{}' is not supported (ascii or appended raw)", format));
    }
    return out;
  };
  const auto as_index = [&](double v, int64_t hi, const char* what, int64_t i) -> int64_t {
    if (v != std::floor(v) || v < 0 || v > double(hi))
      throw InputError(fmt::format("{}: {} {} value {} out of range [0, {}]", path, what, i, v, hi));
    return int64_t(v);
  };

  TetMesh mesh;
  const std::vector<double> pts = decode("Points/", 3 * npoints, 3);
  mesh.vertices.resize(size_t(npoints));
  for (int64_t i = 0; i < npoints; ++i) mesh.vertices[size_t(i)] = {pts[size_t(3 * i)], pts[size_t(3 * i + 1)], pts[size_t(3 * i + 2)]};

  const std::vector<double> types = decode("Cells/types", ncells, 1);
  const std::vector<double> offs = decode("Cells/offsets", ncells, 1);
  const std::vector<double> conn = decode("Cells/connectivity", -1, 1);
  std::vector<double> region;
  if (arrays.count("CellData/region")) region = decode("CellData/region", ncells, 1);
  int64_t prev = 0;
  for (int64_t c = 0; c < ncells; ++c) {
    const int64_t end = as_index(offs[size_t(c)], int64_t(conn.size()), "cell offset", c);
    const double type = types[size_t(c)];  // compared as read: any finite double may come in
    const int64_t need = type == kVtkTetra ? 4 : type == kVtkTriangle ? 3 : -1;
    if (need < 0) throw InputError(fmt::format("{}: cell {} has unsupported VTK type {} (tetra 10 or triangle 5)", path, c, types[size_t(c)]));
    if (end - prev != need) throw InputError(fmt::format("{}: cell {} has {} points, its type needs {}", path, c, end - prev, need));
    std::array<int32_t, 4> v{};
    for (int64_t k = 0; k < need; ++k)
      v[size_t(k)] = int32_t(as_index(conn[size_t(prev + k)], npoints - 1, "connectivity entry", prev + k));
    if (need == 4) {
      mesh.tets.push_back(v);
      if (!region.empty()) {
        const double r = region[size_t(c)];
        if (r != std::floor(r) || r < -128 || r > 127)
          throw InputError(fmt::format("{}: region {} of cell {} is not an int8 label", path, r, c));
        mesh.tet_region.push_back(int8_t(r));
      }
    } else {
      mesh.boundary.push_back({v[0], v[1], v[2]});
    }
    prev = end;
  }
  if (arrays.count("FieldData/boundary_triangles")) {
    const std::vector<double> b = decode("FieldData/boundary_triangles", -1, 3);
    if (b.size() % 3) throw InputError(fmt::format("{}: boundary_triangles length {} is not a multiple of 3", path, b.size()));
    for (size_t i = 0; i < b.size(); i += 3)
      mesh.boundary.push_back({int32_t(as_index(b[i], npoints - 1, "boundary_triangles entry", int64_t(i))),
                               int32_t(as_index(b[i + 1], npoints - 1, "boundary_triangles entry", int64_t(i + 1))),
                               int32_t(as_index(b[i + 2], npoints - 1, "boundary_triangles entry", int64_t(i + 2)))});
  }
  return mesh;
}

}  // namespace certimesh
