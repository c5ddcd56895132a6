#include "meshers/io/ply_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <optional>

#include "geometry/errors.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/scalar_type.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

void write_ply(const TetMesh& mesh, const std::string& path) {
  const CompactSurface s = compact_boundary(mesh);
  OutputFile out(path);
  out.print("ply\nformat binary_little_endian 1.0\ncomment certimesh boundary surface\nelement vertex {}\n"
            "property double x\nproperty double y\nproperty double z\nelement face {}\n"
            "property list uchar int vertex_indices\nend_header\n",
            s.vertices.size(), s.triangles.size());
  const auto put = [&out](auto v) {
    unsigned char b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    if (host_is_big_endian()) swap_bytes(b, 1, sizeof v);
    out.write(b, sizeof v);
  };
  for (const Vec3d& p : s.vertices) {
    put(p.x);
    put(p.y);
    put(p.z);
  }
  for (const auto& t : s.triangles) {
    put(uint8_t(3));
    for (int k = 0; k < 3; ++k) put(int32_t(t[size_t(k)]));
  }
  out.close();
}

TetMesh read_ply(const std::string& path) { return parse_ply(read_file_bytes(path), path); }

namespace {

std::optional<ScalarType> ply_type(std::string_view n) {
  if (n == "char" || n == "int8") return ScalarType::Int8;
  if (n == "uchar" || n == "uint8") return ScalarType::UInt8;
  if (n == "short" || n == "int16") return ScalarType::Int16;
  if (n == "ushort" || n == "uint16") return ScalarType::UInt16;
  if (n == "int" || n == "int32") return ScalarType::Int32;
  if (n == "uint" || n == "uint32") return ScalarType::UInt32;
  if (n == "int64") return ScalarType::Int64;
  if (n == "uint64") return ScalarType::UInt64;
  if (n == "float" || n == "float32") return ScalarType::Float32;
  if (n == "double" || n == "float64") return ScalarType::Float64;
  return std::nullopt;
}

struct Property {
  std::string name;
  ScalarType type = ScalarType::Float32;  // of a scalar, or of a list's entries
  std::optional<ScalarType> count_type;   // set for a list
};

struct Element {
  std::string name;
  int64_t count = 0;
  int header_line = 0;
  std::vector<Property> props;
};

enum class Format { Ascii, LittleEndian, BigEndian };

// Where a triangle came from, for index errors found after every element is read.
struct Source {
  int64_t where;  // line (ASCII) or byte offset (binary)
};

class PlyReader {
 public:
  PlyReader(std::string_view data, const std::string& path) : data_(data), path_(path) {}

  TetMesh read() {
    parse_header();
    if (format_ == Format::Ascii) ascii_.emplace(path_, data_.substr(pos_), '\0', header_lines_);
    for (const Element& e : elements_) {
      if (format_ == Format::Ascii) read_ascii(e);
      else read_binary(e);
    }
    if (format_ == Format::Ascii) {
      TextScanner& in = *ascii_;
      if (!in.at_end()) in.fail("data after the last element");
    }
    for (size_t i = 0; i < mesh_.boundary.size(); ++i)
      for (int32_t v : mesh_.boundary[i])
        if (v < 0 || size_t(v) >= mesh_.vertices.size()) {
          const std::string what = fmt::format("face vertex {} out of range (have {} vertices)", v, mesh_.vertices.size());
          if (format_ == Format::Ascii) throw InputError(fmt::format("{}:{}: {}", path_, source_[i].where, what));
          fail_at_byte(path_, uint64_t(source_[i].where), what);
        }
    return std::move(mesh_);
  }

 private:
  void parse_header() {
    // The header is ASCII lines up to and including "end_header\n" (or "\r\n").
    const size_t end = find_end_header();
    TextScanner h(path_, data_.substr(0, end));
    h.set_end_name("end of header");
    const std::string_view magic = h.next();
    if (magic != "ply") h.fail(fmt::format("not a PLY file: expected 'ply', got '{}'", magic.substr(0, 40)));
    h.rest_of_line();
    bool have_format = false;
    while (true) {
      const int line = h.line();
      const std::string_view kw = h.token("'end_header'");
      if (kw == "end_header") break;
      if (kw == "comment" || kw == "obj_info") {
        h.rest_of_line();
      } else if (kw == "format") {
        const std::string_view f = h.token("format");
        if (f == "ascii") format_ = Format::Ascii;
        else if (f == "binary_little_endian") format_ = Format::LittleEndian;
        else if (f == "binary_big_endian") format_ = Format::BigEndian;
        else h.fail(fmt::format("unknown PLY format '{}' (ascii, binary_little_endian, binary_big_endian)", f.substr(0, 40)));
        const std::string_view version = h.token("format version");
        if (version != "1.0" && version != "1") h.fail(fmt::format("unsupported PLY version '{}'", version.substr(0, 40)));
        have_format = true;
        h.rest_of_line();
      } else if (kw == "element") {
        Element e;
        e.name = std::string(h.token("element name"));
        e.header_line = line;
        e.count = h.integer("element count");
        if (e.count < 0) h.fail(fmt::format("element {} has a negative count {}", e.name, e.count));
        elements_.push_back(std::move(e));
        h.rest_of_line();
      } else if (kw == "property") {
        if (elements_.empty()) h.fail("property before any element");
        Property p;
        std::string_view t = h.token("property type");
        if (t == "list") {
          const std::string_view ct = h.token("list count type");
          p.count_type = ply_type(ct);
          if (!p.count_type) h.fail(fmt::format("unknown PLY type '{}'", ct.substr(0, 40)));
          if (!scalar_is_integer(*p.count_type)) h.fail(fmt::format("list count type '{}' is not an integer type", ct));
          t = h.token("list entry type");
        }
        const auto type = ply_type(t);
        if (!type) h.fail(fmt::format("unknown PLY type '{}'", t.substr(0, 40)));
        p.type = *type;
        p.name = std::string(h.token("property name"));
        elements_.back().props.push_back(std::move(p));
        h.rest_of_line();
      } else {
        h.fail(fmt::format("unknown PLY header keyword '{}'", kw.substr(0, 40)));
      }
    }
    if (!have_format) h.fail("no 'format' line in the header");
    header_lines_ = h.line() + 1;  // the data starts on the line after end_header
    pos_ = end;
    // The vertex and face elements and what we take from them.
    for (const Element& e : elements_) {
      if (e.name == "vertex") {
        for (const char* c : {"x", "y", "z"}) {
          const Property* p = find(e, c);
          if (!p) throw InputError(fmt::format("{}:{}: element vertex has no property {}", path_, e.header_line, c));
          if (p->count_type) throw InputError(fmt::format("{}:{}: vertex property {} is a list", path_, e.header_line, c));
        }
        if (e.count > INT32_MAX) throw InputError(fmt::format("{}:{}: too many vertices ({})", path_, e.header_line, e.count));
      } else if (e.name == "face") {
        const Property* p = find(e, "vertex_indices");
        if (!p) p = find(e, "vertex_index");
        if (!p) throw InputError(fmt::format("{}:{}: element face has no property vertex_indices", path_, e.header_line));
        if (!p->count_type) throw InputError(fmt::format("{}:{}: face property {} is not a list", path_, e.header_line, p->name));
        if (!scalar_is_integer(p->type))
          throw InputError(fmt::format("{}:{}: face property {} has the non-integer type {}", path_, e.header_line, p->name, scalar_name(p->type)));
      }
    }
    for (const Element& e : elements_) {
      // A lying count must not make us allocate: every element needs some bytes.
      int64_t min_bytes = 0;
      for (const Property& p : e.props)
        min_bytes += format_ == Format::Ascii ? 2 : int64_t(p.count_type ? scalar_size(*p.count_type) : scalar_size(p.type));
      const int64_t left = int64_t(data_.size() - end);
      if (min_bytes > 0 && e.count > left / min_bytes + 1)
        throw InputError(fmt::format("{}:{}: element {} count {} is more than the rest of the file can hold", path_, e.header_line,
                                     e.name, e.count));
      if (min_bytes == 0 && e.count > (int64_t(1) << 24))
        throw InputError(fmt::format("{}:{}: element {} has no properties and an absurd count {}", path_, e.header_line, e.name, e.count));
    }
  }

  size_t find_end_header() const {
    for (size_t at = data_.find("end_header"); at != std::string_view::npos; at = data_.find("end_header", at + 1)) {
      const bool line_start = at == 0 || data_[at - 1] == '\n';
      size_t e = at + 10;
      while (e < data_.size() && (data_[e] == ' ' || data_[e] == '\t' || data_[e] == '\r')) ++e;
      if (line_start && (e == data_.size() || data_[e] == '\n')) return e < data_.size() ? e + 1 : e;
    }
    // No end: let the header parser report where it stopped.
    TextScanner h(path_, data_);
    int last = 1;
    while (!h.at_end()) {
      last = h.line();
      h.rest_of_line();
    }
    throw InputError(fmt::format("{}:{}: no 'end_header' line (not a PLY file, or truncated)", path_, last));
  }

  static const Property* find(const Element& e, std::string_view name) {
    for (const Property& p : e.props)
      if (p.name == name) return &p;
    return nullptr;
  }

  // ---- ASCII ----
  void read_ascii(const Element& e) {
    TextScanner& in = *ascii_;
    const bool vertex = e.name == "vertex", face = e.name == "face";
    const Property* fp = face ? (find(e, "vertex_indices") ? find(e, "vertex_indices") : find(e, "vertex_index")) : nullptr;
    for (int64_t i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for (const Property& p : e.props) {
        if (p.count_type) {
          const int64_t n = in.integer("list count");
          if (n < 0 || (p.count_type && n > max_of(*p.count_type)))
            in.fail(fmt::format("list count {} out of range for {}", n, scalar_name(*p.count_type)));
          if (&p == fp) {
            if (n < 3) in.fail(fmt::format("face with {} vertices (at least 3 needed)", n));
            poly_.clear();
            for (int64_t k = 0; k < n; ++k) poly_.push_back(index_ascii(in, p.type));
            add_polygon(in.line());
          } else {
            for (int64_t k = 0; k < n; ++k) in.token("list entry");  // skipped
          }
        } else if (vertex && (p.name == "x" || p.name == "y" || p.name == "z")) {
          xyz[p.name[0] - 'x'] = in.real(p.name.c_str());
        } else {
          in.token(p.name.c_str());  // skipped
        }
      }
      if (vertex) mesh_.vertices.push_back({xyz[0], xyz[1], xyz[2]});
    }
  }

  static int64_t max_of(ScalarType t) {
    switch (t) {
      case ScalarType::Int8: return INT8_MAX;
      case ScalarType::UInt8: return UINT8_MAX;
      case ScalarType::Int16: return INT16_MAX;
      case ScalarType::UInt16: return UINT16_MAX;
      case ScalarType::Int32: return INT32_MAX;
      case ScalarType::UInt32: return UINT32_MAX;
      default: return INT64_MAX;
    }
  }

  int64_t index_ascii(TextScanner& in, ScalarType t) {
    const int64_t v = in.integer("face vertex");
    if (v > max_of(t) || (!is_signed(t) && v < 0)) in.fail(fmt::format("face vertex {} out of range for {}", v, scalar_name(t)));
    return v;
  }

  static bool is_signed(ScalarType t) {
    return t == ScalarType::Int8 || t == ScalarType::Int16 || t == ScalarType::Int32 || t == ScalarType::Int64;
  }

  void add_polygon(int64_t where) {
    for (int64_t v : poly_)
      if (v < 0 || v > INT32_MAX) {
        // Out of range whatever the vertex count: reported now, at its place.
        const std::string what = fmt::format("face vertex {} out of range", v);
        if (format_ == Format::Ascii) throw InputError(fmt::format("{}:{}: {}", path_, where, what));
        fail_at_byte(path_, uint64_t(where), what);
      }
    for (size_t k = 1; k + 1 < poly_.size(); ++k) {
      mesh_.boundary.push_back({int32_t(poly_[0]), int32_t(poly_[k]), int32_t(poly_[k + 1])});
      source_.push_back({where});
    }
  }

  // ---- binary ----
  const unsigned char* need(size_t n, const char* what) {
    if (n > data_.size() - pos_)
      fail_at_byte(path_, pos_, fmt::format("file ends inside {} ({} bytes needed, {} left)", what, n, data_.size() - pos_));
    const unsigned char* p = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
    pos_ += n;
    return p;
  }

  void read_binary(const Element& e) {
    const bool be = format_ == Format::BigEndian;
    const bool vertex = e.name == "vertex", face = e.name == "face";
    const Property* fp = face ? (find(e, "vertex_indices") ? find(e, "vertex_indices") : find(e, "vertex_index")) : nullptr;
    if (vertex) mesh_.vertices.reserve(size_t(e.count));
    for (int64_t i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for (const Property& p : e.props) {
        if (p.count_type) {
          const size_t at = pos_;
          const unsigned char* c = need(scalar_size(*p.count_type), "a list count");
          const std::optional<int64_t> n = decode_integer(c, *p.count_type, be);
          if (!n || *n < 0) fail_at_byte(path_, at, fmt::format("negative or huge list count in element {} {}", e.name, i));
          const size_t sz = scalar_size(p.type);
          if (uint64_t(*n) > (data_.size() - pos_) / sz)
            fail_at_byte(path_, at, fmt::format("list of {} entries runs past the end of the file", *n));
          const size_t first = pos_;
          const unsigned char* v = need(size_t(*n) * sz, "a list");
          if (&p == fp) {
            if (*n < 3) fail_at_byte(path_, at, fmt::format("face with {} vertices (at least 3 needed)", *n));
            poly_.clear();
            for (int64_t k = 0; k < *n; ++k) {
              const std::optional<int64_t> idx = decode_integer(v + size_t(k) * sz, p.type, be);
              if (!idx) fail_at_byte(path_, first + size_t(k) * sz, "face vertex out of range");
              poly_.push_back(*idx);
            }
            add_polygon(int64_t(first));
          }
        } else {
          const size_t at = pos_;
          const unsigned char* v = need(scalar_size(p.type), "a property");
          if (vertex && (p.name == "x" || p.name == "y" || p.name == "z")) {
            const double x = decode_real(v, p.type, be);
            if (!std::isfinite(x)) fail_at_byte(path_, at, fmt::format("vertex {} has a non-finite {}", i, p.name));
            xyz[p.name[0] - 'x'] = x;
          }
        }
      }
      if (vertex) mesh_.vertices.push_back({xyz[0], xyz[1], xyz[2]});
    }
  }

  std::string_view data_;
  const std::string& path_;
  Format format_ = Format::Ascii;
  std::vector<Element> elements_;
  size_t pos_ = 0;
  int header_lines_ = 1;  // line number of the first data line
  std::optional<TextScanner> ascii_;
  TetMesh mesh_;
  std::vector<Source> source_;
  std::vector<int64_t> poly_;
};

}  // namespace

TetMesh parse_ply(std::string_view data, const std::string& path) { return PlyReader(data, path).read(); }

}  // namespace certimesh
