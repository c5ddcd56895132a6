#include "meshers/io/metaimage_format.hpp"

#include <fmt/format.h>

#include <algorithm>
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

std::optional<ScalarType> met_type(std::string_view n) {
  if (iequals(n, "MET_CHAR")) return ScalarType::Int8;
  if (iequals(n, "MET_UCHAR")) return ScalarType::UInt8;
  if (iequals(n, "MET_SHORT")) return ScalarType::Int16;
  if (iequals(n, "MET_USHORT")) return ScalarType::UInt16;
  if (iequals(n, "MET_INT") || iequals(n, "MET_LONG")) return ScalarType::Int32;
  if (iequals(n, "MET_UINT") || iequals(n, "MET_ULONG")) return ScalarType::UInt32;
  if (iequals(n, "MET_LONG_LONG")) return ScalarType::Int64;
  if (iequals(n, "MET_ULONG_LONG")) return ScalarType::UInt64;
  if (iequals(n, "MET_FLOAT")) return ScalarType::Float32;
  if (iequals(n, "MET_DOUBLE")) return ScalarType::Float64;
  return std::nullopt;
}

const char* met_name(ScalarType t) {
  switch (t) {
    case ScalarType::Int8: return "MET_CHAR";
    case ScalarType::UInt8: return "MET_UCHAR";
    case ScalarType::Int16: return "MET_SHORT";
    case ScalarType::UInt16: return "MET_USHORT";
    case ScalarType::Int32: return "MET_INT";
    case ScalarType::UInt32: return "MET_UINT";
    case ScalarType::Int64: return "MET_LONG_LONG";
    case ScalarType::UInt64: return "MET_ULONG_LONG";
    case ScalarType::Float32: return "MET_FLOAT";
    case ScalarType::Float64: return "MET_DOUBLE";
  }
  return "?";
}

bool boolean(TextScanner& in, const char* key) {
  const std::string_view v = in.token(key);
  if (iequals(v, "true") || v == "1") return true;
  if (iequals(v, "false") || v == "0") return false;
  in.fail(fmt::format("{} must be True or False, got '{}'", key, v.substr(0, 40)));
}

}  // namespace

VolumeImage read_metaimage(const std::string& path) { return parse_metaimage(read_file_bytes(path), path); }

VolumeImage parse_metaimage(std::string_view bytes, const std::string& path, const DataFileLoader& load) {
  size_t pos = 0;
  int line = 0;
  std::optional<int64_t> ndims;
  std::optional<std::array<int64_t, 3>> dims;
  std::optional<Vec3d> spacing, element_size, origin;
  std::array<double, 9> matrix{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::optional<ScalarType> type;
  bool binary = true, msb = false, compressed = false;
  int64_t header_size = 0, channels = 1;
  std::optional<std::string> data_file;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    std::string_view l = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    TextScanner in(path, l, '\0', line);
    in.set_end_name("end of line");
    if (in.at_end()) continue;
    const size_t eq = l.find('=');
    if (eq == std::string_view::npos) in.fail(fmt::format("expected 'Key = Value', got '{}'", l.substr(0, 60)));
    std::string_view key = l.substr(0, eq);
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.remove_suffix(1);
    while (!key.empty() && (key.front() == ' ' || key.front() == '\t')) key.remove_prefix(1);
    TextScanner v(path, l.substr(eq + 1), '\0', line);
    v.set_end_name("end of line");
    const auto three = [&](const char* what) {
      Vec3d x;
      for (int a = 0; a < 3; ++a) x[a] = v.real(what);
      return x;
    };
    if (iequals(key, "ObjectType")) {
      const std::string_view t = v.token("ObjectType");
      if (!iequals(t, "Image")) v.fail(fmt::format("ObjectType {} is not Image", t.substr(0, 40)));
    } else if (iequals(key, "NDims")) {
      ndims = v.integer("NDims");
      if (*ndims != 3) v.fail(fmt::format("NDims {}: only 3-D images are supported", *ndims));
    } else if (iequals(key, "DimSize")) {
      std::array<int64_t, 3> d{};
      for (auto& x : d) x = v.integer("DimSize");
      dims = d;
    } else if (iequals(key, "ElementSpacing")) {
      spacing = three("ElementSpacing");
    } else if (iequals(key, "ElementSize")) {
      element_size = three("ElementSize");
    } else if (iequals(key, "Offset") || iequals(key, "Origin") || iequals(key, "Position")) {
      origin = three(std::string(key).c_str());
    } else if (iequals(key, "TransformMatrix") || iequals(key, "Rotation") || iequals(key, "Orientation")) {
      for (double& x : matrix) x = v.real("matrix entry");
    } else if (iequals(key, "ElementType")) {
      const std::string_view t = v.token("ElementType");
      type = met_type(t);
      if (!type) v.fail(fmt::format("unknown ElementType '{}' (MET_CHAR .. MET_DOUBLE)", t.substr(0, 40)));
    } else if (iequals(key, "ElementNumberOfChannels")) {
      channels = v.integer("ElementNumberOfChannels");
      if (channels != 1) v.fail(fmt::format("{} channels: only scalar images are supported", channels));
    } else if (iequals(key, "BinaryData")) {
      binary = boolean(v, "BinaryData");
    } else if (iequals(key, "BinaryDataByteOrderMSB") || iequals(key, "ElementByteOrderMSB")) {
      msb = boolean(v, "BinaryDataByteOrderMSB");
    } else if (iequals(key, "CompressedData")) {
      compressed = boolean(v, "CompressedData");
    } else if (iequals(key, "HeaderSize")) {
      header_size = v.integer("HeaderSize");
      if (header_size < -1) v.fail("HeaderSize must be -1 or more");
    } else if (iequals(key, "ElementDataFile")) {
      std::string_view f = l.substr(eq + 1);
      while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
      while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) f.remove_suffix(1);
      if (f.empty()) v.fail("empty ElementDataFile");
      if (iequals(f.substr(0, 4), "LIST") || f.find('%') != std::string_view::npos)
        v.fail("only LOCAL or a single ElementDataFile is supported (no LIST or file pattern)");
      data_file = std::string(f);
      break;  // the last key; LOCAL data starts on the next line
    }
    // CenterOfRotation, AnatomicalOrientation, ElementMin/Max, CompressedDataSize, ...: ignored
  }
  const auto missing = [&](const char* what) { throw InputError(fmt::format("{}:{}: header has no {}", path, line, what)); };
  if (!ndims) missing("NDims");
  if (!dims) missing("DimSize");
  if (!type) missing("ElementType");
  if (!data_file) missing("ElementDataFile (it must be the last key)");

  VolumeImage im;
  im.type = *type;
  const uint64_t n = checked_voxel_count(*dims, im.type, path);
  im.dims = *dims;
  if (spacing) im.spacing = *spacing;
  else if (element_size) im.spacing = *element_size;
  if (origin) im.origin = *origin;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const double m = matrix[size_t(3 * r + c)];
      const bool ok = r == c ? std::abs(std::abs(m) - 1) <= 1e-6 : std::abs(m) <= 1e-9;
      if (!ok)
        throw InputError(fmt::format("{}: TransformMatrix {} {} {} {} {} {} {} {} {} is not axis-aligned; only a diagonal of +1/-1 is supported",
                                     path, matrix[0], matrix[1], matrix[2], matrix[3], matrix[4], matrix[5], matrix[6], matrix[7],
                                     matrix[8]));
      if (r == c && m < 0) im.spacing[r] = -im.spacing[r];
    }

  std::string detached;
  std::string_view data;
  std::string data_name = path;
  uint64_t base = 0;
  if (iequals(*data_file, "LOCAL")) {
    base = std::min(pos, bytes.size());
    data = bytes.substr(size_t(base));
  } else {
    detached = load(path, *data_file);
    data = detached;
    data_name = resolve_data_path(path, *data_file);
    if (header_size > 0) {  // bytes before the data in the data file
      if (uint64_t(header_size) > data.size()) fail_at_byte(data_name, 0, fmt::format("HeaderSize {} runs past the end", header_size));
      data.remove_prefix(size_t(header_size));
      base = uint64_t(header_size);
    }
  }
  const size_t tsize = scalar_size(im.type);
  const uint64_t want = n * tsize;
  if (!binary) {
    if (compressed) throw InputError(fmt::format("{}: CompressedData with BinaryData = False", path));
    if (n > data.size() / 2 + 1)
      throw InputError(fmt::format("{}: {} ASCII values cannot fit in the {} bytes of data", data_name, n, data.size()));
    im.data.assign(size_t(want), 0);
    TextScanner in(data_name, data, '\0', data_name == path ? line + 1 : 1);
    for (uint64_t k = 0; k < n; ++k) im.set(size_t(k), in.real("voxel value"));
  } else if (compressed) {
    if (header_size == -1) throw InputError(fmt::format("{}: HeaderSize -1 with CompressedData", path));
    const std::string raw = inflate_exact(data, size_t(want), data_name, base);
    set_image_bytes(im, raw, msb);
  } else {
    read_raw_voxels(im, data, header_size == -1 ? -1 : 0, msb, data_name, base);
  }
  validate_image(im, path);
  return im;
}

void write_metaimage(const VolumeImage& im, const std::string& path, bool compress) {
  const std::string voxels = encode_voxels(im, compress, false);
  // Axis directions go into the TransformMatrix so that ElementSpacing stays positive.
  const auto sign = [](double s) { return s < 0 ? -1 : 1; };
  OutputFile out(path);
  out.print("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = {}\nCompressedData = {}\n",
            host_is_big_endian() ? "True" : "False", compress ? "True" : "False");
  if (compress) out.print("CompressedDataSize = {}\n", voxels.size());
  out.print("TransformMatrix = {} 0 0 0 {} 0 0 0 {}\nOffset = {} {} {}\nElementSpacing = {} {} {}\nDimSize = {} {} {}\nElementType = {}\n",
            sign(im.spacing.x), sign(im.spacing.y), sign(im.spacing.z), im.origin.x, im.origin.y, im.origin.z, std::abs(im.spacing.x),
            std::abs(im.spacing.y), std::abs(im.spacing.z), im.dims[0], im.dims[1], im.dims[2], met_name(im.type));
  std::string data_file;
  if (image_extension(path) == ".mhd") data_file = std::filesystem::path(path).stem().string() + (compress ? ".zraw" : ".raw");
  out.print("ElementDataFile = {}\n", data_file.empty() ? "LOCAL" : data_file);
  finish_image_file(out, data_file, voxels);
}

}  // namespace certimesh
