#include "meshers/io/nrrd_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include "geometry/errors.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/text_scanner.hpp"
#include "meshers/io/zlib_codec.hpp"

namespace certimesh {

namespace {

std::string normalise(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' || c == '\t') {
      if (!out.empty() && out.back() != ' ') out.push_back(' ');
    } else {
      out.push_back(char(std::tolower(static_cast<unsigned char>(c))));
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::optional<ScalarType> nrrd_type(std::string_view name) {
  const std::string n = normalise(name);
  for (const char* s : {"signed char", "int8", "int8_t"}) if (n == s) return ScalarType::Int8;
  for (const char* s : {"uchar", "unsigned char", "uint8", "uint8_t"}) if (n == s) return ScalarType::UInt8;
  for (const char* s : {"short", "short int", "signed short", "signed short int", "int16", "int16_t"}) if (n == s) return ScalarType::Int16;
  for (const char* s : {"ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"}) if (n == s) return ScalarType::UInt16;
  for (const char* s : {"int", "signed int", "int32", "int32_t"}) if (n == s) return ScalarType::Int32;
  for (const char* s : {"uint", "unsigned int", "uint32", "uint32_t"}) if (n == s) return ScalarType::UInt32;
  for (const char* s : {"longlong", "long long", "long long int", "signed long long", "signed long long int", "int64", "int64_t"})
    if (n == s) return ScalarType::Int64;
  for (const char* s : {"ulonglong", "unsigned long long", "unsigned long long int", "uint64", "uint64_t"}) if (n == s) return ScalarType::UInt64;
  if (n == "float") return ScalarType::Float32;
  if (n == "double") return ScalarType::Float64;
  return std::nullopt;
}

enum class Encoding { Raw, Gzip, Ascii };

// The values an integer type holds (uint64 only up to INT64_MAX: ASCII values are int64).
std::pair<int64_t, int64_t> integer_range(ScalarType t) {
  switch (t) {
    case ScalarType::Int8: return {INT8_MIN, INT8_MAX};
    case ScalarType::UInt8: return {0, UINT8_MAX};
    case ScalarType::Int16: return {INT16_MIN, INT16_MAX};
    case ScalarType::UInt16: return {0, UINT16_MAX};
    case ScalarType::Int32: return {INT32_MIN, INT32_MAX};
    case ScalarType::UInt32: return {0, UINT32_MAX};
    case ScalarType::UInt64: return {0, INT64_MAX};
    default: return {INT64_MIN, INT64_MAX};
  }
}

struct Header {
  std::optional<ScalarType> type;
  std::optional<int> dimension;
  std::optional<std::array<int64_t, 3>> sizes;
  std::optional<Encoding> encoding;
  std::optional<bool> big_endian;
  std::optional<Vec3d> spacings;
  std::optional<std::array<Vec3d, 3>> directions;
  std::optional<Vec3d> origin;
  std::string data_file;
  int64_t line_skip = 0, byte_skip = 0;
};

class FieldParser {
 public:
  FieldParser(const std::string& path, int line, std::string_view text) : path_(path), line_(line), text_(text) {}
  [[noreturn]] void fail(const std::string& what) const { throw InputError(fmt::format("{}:{}: {}", path_, line_, what)); }
  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string_view word() {
    skip_space();
    const size_t s = pos_;
    while (pos_ < text_.size() && text_[pos_] != ' ' && text_[pos_] != '\t') ++pos_;
    return text_.substr(s, pos_ - s);
  }
  double number(const char* what, const char* stop = " \t") {
    skip_space();
    const size_t s = pos_;
    while (pos_ < text_.size() && !std::strchr(stop, text_[pos_])) ++pos_;
    const std::string_view t = text_.substr(s, pos_ - s);
    double v = 0;
    const char* b = t.data();
    if (!t.empty() && t[0] == '+') ++b;
    const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || p != t.data() + t.size()) fail(fmt::format("expected {} (a number), got '{}'", what, t.substr(0, 40)));
    if (!std::isfinite(v)) fail(fmt::format("{} is not finite", what));
    return v;
  }
  int64_t integer(const char* what) {
    const std::string_view t = word();
    int64_t v = 0;
    const char* b = t.data();
    if (!t.empty() && t[0] == '+') ++b;
    const auto [p, ec] = std::from_chars(b, t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || p != t.data() + t.size()) fail(fmt::format("expected {} (an integer), got '{}'", what, t.substr(0, 40)));
    return v;
  }
  void expect(char c, const char* what) {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != c) fail(fmt::format("expected '{}' {}", c, what));
    ++pos_;
  }
  // "(a,b,c)", or nullopt for "none".
  std::optional<Vec3d> vector(const char* what) {
    skip_space();
    if (text_.substr(pos_, 4) == "none") {
      pos_ += 4;
      return std::nullopt;
    }
    expect('(', what);
    Vec3d v;
    for (int a = 0; a < 3; ++a) {
      v[a] = number(what, ",) \t");
      expect(a < 2 ? ',' : ')', what);
    }
    return v;
  }
  void done() {
    if (!at_end()) fail(fmt::format("unexpected '{}' at the end of the field", text_.substr(pos_, 40)));
  }

 private:
  const std::string& path_;
  int line_;
  std::string_view text_;
  size_t pos_ = 0;
};

}  // namespace

VolumeImage read_nrrd(const std::string& path) { return parse_nrrd(read_file_bytes(path), path); }

VolumeImage parse_nrrd(std::string_view bytes, const std::string& path, const DataFileLoader& load) {
  size_t pos = 0;
  int line = 0;
  auto next_line = [&](std::string_view& out) {
    if (pos >= bytes.size()) return false;
    size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    out = bytes.substr(pos, end - pos);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    pos = end + 1;
    ++line;
    return true;
  };
  std::string_view l;
  if (!next_line(l) || l.size() != 8 || l.substr(0, 7) != "NRRD000" || l[7] < '1' || l[7] > '5')
    throw InputError(fmt::format("{}:1: not a NRRD file: the first line must be NRRD0001 .. NRRD0005", path));
  Header h;
  bool blank = false;
  while (next_line(l)) {
    if (l.empty()) {
      blank = true;
      break;
    }
    if (l[0] == '#') continue;
    const size_t colon = l.find(": ");
    if (colon == std::string_view::npos) {
      if (l.find(":=") != std::string_view::npos) continue;  // key/value pair
      throw InputError(fmt::format("{}:{}: expected 'field: value', got '{}'", path, line, l.substr(0, 60)));
    }
    const std::string field = normalise(l.substr(0, colon));
    FieldParser f(path, line, l.substr(colon + 2));
    if (field == "type") {
      h.type = nrrd_type(l.substr(colon + 2));
      if (!h.type) f.fail(fmt::format("unknown type '{}'", l.substr(colon + 2, 40)));
    } else if (field == "dimension") {
      const int64_t d = f.integer("dimension");
      if (d != 3) f.fail(fmt::format("dimension {}: only 3-D scalar images are supported", d));
      h.dimension = 3;
      f.done();
    } else if (field == "sizes") {
      std::array<int64_t, 3> s{};
      for (auto& x : s) x = f.integer("size");
      f.done();
      h.sizes = s;
    } else if (field == "encoding") {
      const std::string e = normalise(l.substr(colon + 2));
      if (e == "raw") h.encoding = Encoding::Raw;
      else if (e == "gzip" || e == "gz") h.encoding = Encoding::Gzip;
      else if (e == "ascii" || e == "text" || e == "txt") h.encoding = Encoding::Ascii;
      else f.fail(fmt::format("unsupported encoding '{}' (raw, gzip and ascii are supported)", e.substr(0, 40)));
    } else if (field == "endian") {
      const std::string e = normalise(l.substr(colon + 2));
      if (e == "little") h.big_endian = false;
      else if (e == "big") h.big_endian = true;
      else f.fail(fmt::format("endian must be little or big, got '{}'", e.substr(0, 40)));
    } else if (field == "spacings") {
      Vec3d s;
      for (int a = 0; a < 3; ++a) s[a] = f.number("spacing");
      f.done();
      h.spacings = s;
    } else if (field == "space directions") {
      std::array<Vec3d, 3> d;
      for (int a = 0; a < 3; ++a) {
        const auto v = f.vector("in a space direction");
        if (!v) f.fail("space direction 'none' for a spatial axis: a 3-D scalar image needs three directions");
        d[size_t(a)] = *v;
      }
      f.done();
      h.directions = d;
    } else if (field == "space origin") {
      const auto v = f.vector("in the space origin");
      if (!v) f.fail("space origin must be a vector");
      f.done();
      h.origin = *v;
    } else if (field == "space dimension") {
      if (f.integer("space dimension") != 3) f.fail("only a 3-D space is supported");
      f.done();
    } else if (field == "data file" || field == "datafile") {
      const std::string_view v = l.substr(colon + 2);
      if (v.substr(0, 4) == "LIST" || v.find('%') != std::string_view::npos || v.find(' ') != std::string_view::npos)
        f.fail("only a single data file is supported (no LIST or file name pattern)");
      if (v.empty()) f.fail("empty data file name");
      h.data_file = std::string(v);
    } else if (field == "line skip" || field == "lineskip") {
      h.line_skip = f.integer("line skip");
      if (h.line_skip < 0) f.fail("line skip must not be negative");
    } else if (field == "byte skip" || field == "byteskip") {
      h.byte_skip = f.integer("byte skip");
      if (h.byte_skip < -1) f.fail("byte skip must be -1 or more");
    }
    // content, kinds, centerings, space, labels, units, axis mins/maxs, ...: not needed
  }
  const auto missing = [&](const char* what) { throw InputError(fmt::format("{}:{}: header has no '{}' field", path, line, what)); };
  if (!h.type) missing("type");
  if (!h.dimension) missing("dimension");
  if (!h.sizes) missing("sizes");
  if (!h.encoding) missing("encoding");
  const size_t tsize = scalar_size(*h.type);
  if (tsize > 1 && *h.encoding != Encoding::Ascii && !h.big_endian) missing("endian");

  VolumeImage im;
  im.type = *h.type;
  const uint64_t n = checked_voxel_count(*h.sizes, im.type, path);
  im.dims = *h.sizes;
  if (h.directions) {
    for (int a = 0; a < 3; ++a) {
      const Vec3d& d = (*h.directions)[size_t(a)];
      const double diag = d[a];
      for (int b = 0; b < 3; ++b)
        if (b != a && !(std::abs(d[b]) <= 1e-9 * std::abs(diag)))
          throw InputError(fmt::format("{}: space directions are not axis-aligned (axis {} is ({},{},{})); only diagonal direction "
                                       "matrices are supported",
                                       path, a, d.x, d.y, d.z));
      im.spacing[a] = diag;
    }
  } else if (h.spacings) {
    im.spacing = *h.spacings;
  }
  if (h.origin) im.origin = *h.origin;

  // The data: attached after the blank line, or in the data file.
  std::string detached;
  std::string_view data;
  std::string data_name = path;
  uint64_t base = 0;  // offset of `data` in the file named data_name
  if (!h.data_file.empty()) {
    detached = load(path, h.data_file);
    data = detached;
    data_name = resolve_data_path(path, h.data_file);
  } else {
    if (!blank) throw InputError(fmt::format("{}:{}: no data: the header ends without a blank line and names no data file", path, line));
    data = bytes.substr(std::min(pos, bytes.size()));
    base = std::min(pos, bytes.size());
  }
  for (int64_t s = 0; s < h.line_skip; ++s) {
    const size_t e = data.find('\n');
    if (e == std::string_view::npos) fail_at_byte(data_name, base + data.size(), fmt::format("fewer than {} lines to skip", h.line_skip));
    data.remove_prefix(e + 1);
    base += e + 1;
  }
  const uint64_t want = n * tsize;
  if (*h.encoding == Encoding::Raw) {
    read_raw_voxels(im, data, h.byte_skip, h.big_endian.value_or(false), data_name, base);
  } else if (*h.encoding == Encoding::Gzip) {
    if (h.byte_skip != 0) throw InputError(fmt::format("{}: byte skip with gzip encoding is not supported", path));
    const std::string raw = inflate_exact(data, size_t(want), data_name, base);
    set_image_bytes(im, raw, h.big_endian.value_or(false));
  } else {
    if (h.byte_skip < 0) throw InputError(fmt::format("{}: byte skip -1 needs raw encoding", path));
    if (uint64_t(h.byte_skip) > data.size()) fail_at_byte(data_name, base, fmt::format("byte skip {} runs past the end", h.byte_skip));
    data.remove_prefix(size_t(h.byte_skip));
    // Each value needs at least one character and a separator (the last one no separator).
    if (n > data.size() / 2 + 1)
      throw InputError(fmt::format("{}: {} ASCII values cannot fit in the {} bytes of data", data_name, n, data.size()));
    im.data.assign(size_t(want), 0);
    // Line numbers of an attached file continue the header's.
    TextScanner in(data_name, data, '\0', h.data_file.empty() ? line + 1 + int(h.line_skip) : 1 + int(h.line_skip));
    const bool integer = scalar_is_integer(im.type);
    for (uint64_t v = 0; v < n; ++v) {
      if (integer) {
        const int64_t x = in.integer("voxel value");
        const auto [lo, hi] = integer_range(im.type);
        if (x < lo || x > hi) in.fail(fmt::format("voxel value {} out of range for {}", x, scalar_name(im.type)));
        im.set(size_t(v), double(x));
        if (tsize == 8) std::memcpy(im.data.data() + v * 8, &x, 8);  // exact beyond 2^53
      } else {
        im.set(size_t(v), in.real("voxel value"));
      }
    }
  }
  validate_image(im, path);
  return im;
}

void write_nrrd(const VolumeImage& im, const std::string& path, bool gzip) {
  const std::string voxels = encode_voxels(im, gzip, true);
  OutputFile out(path);
  out.print("NRRD0004\n# certimesh volume image\ntype: {}\ndimension: 3\nspace dimension: 3\nsizes: {} {} {}\n", scalar_name(im.type),
            im.dims[0], im.dims[1], im.dims[2]);
  out.print("space directions: ({},0,0) (0,{},0) (0,0,{})\nspace origin: ({},{},{})\n", im.spacing.x, im.spacing.y, im.spacing.z,
            im.origin.x, im.origin.y, im.origin.z);
  out.print("endian: {}\nencoding: {}\n", host_is_big_endian() ? "big" : "little", gzip ? "gzip" : "raw");
  std::string data_file;
  if (image_extension(path) == ".nhdr") {
    data_file = std::filesystem::path(path).stem().string() + (gzip ? ".raw.gz" : ".raw");
    out.print("data file: {}\n", data_file);
  } else {
    out.print("\n");
  }
  finish_image_file(out, data_file, voxels);
}

}  // namespace certimesh
