#include "meshers/io/volume_image.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <type_traits>

#include "geometry/errors.hpp"
#include "meshers/io/metaimage_format.hpp"
#include "meshers/io/nrrd_format.hpp"
#include "meshers/io/text_scanner.hpp"
#include "meshers/io/zlib_codec.hpp"

namespace certimesh {

namespace {
// 16 GiB of voxel data: beyond any image this tool can mesh, and far below overflow.
constexpr uint64_t kMaxImageBytes = uint64_t(1) << 34;

std::string lower_extension(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const size_t dot = name.rfind('.');
  return dot == std::string::npos ? "" : name.substr(dot);
}

template <class T>
void store(unsigned char* p, double v) {
  T x;
  if constexpr (std::is_floating_point_v<T>) {
    x = T(v);
  } else {
    const double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
    const double r = std::nearbyint(std::isnan(v) ? 0.0 : v);
    x = r <= lo ? std::numeric_limits<T>::lowest() : r >= hi ? std::numeric_limits<T>::max() : T(r);
  }
  std::memcpy(p, &x, sizeof x);
}
}  // namespace

VolumeImage VolumeImage::zeros(std::array<int64_t, 3> dims, ScalarType type, Vec3d spacing, Vec3d origin) {
  VolumeImage im;
  const uint64_t n = checked_voxel_count(dims, type, "image");
  im.dims = dims;
  im.type = type;
  im.spacing = spacing;
  im.origin = origin;
  im.data.assign(size_t(n) * scalar_size(type), 0);
  return im;
}

double VolumeImage::value(size_t n) const { return decode_real(data.data() + n * scalar_size(type), type, host_is_big_endian()); }

bool VolumeImage::equals(size_t n, int64_t label) const {
  const unsigned char* p = data.data() + n * scalar_size(type);
  if (!scalar_is_integer(type)) return decode_real(p, type, host_is_big_endian()) == double(label);
  const auto v = decode_integer(p, type, host_is_big_endian());
  return v && *v == label;
}

void VolumeImage::set(size_t n, double v) {
  unsigned char* p = data.data() + n * scalar_size(type);
  switch (type) {
    case ScalarType::Int8: return store<int8_t>(p, v);
    case ScalarType::UInt8: return store<uint8_t>(p, v);
    case ScalarType::Int16: return store<int16_t>(p, v);
    case ScalarType::UInt16: return store<uint16_t>(p, v);
    case ScalarType::Int32: return store<int32_t>(p, v);
    case ScalarType::UInt32: return store<uint32_t>(p, v);
    case ScalarType::Int64: return store<int64_t>(p, v);
    case ScalarType::UInt64: return store<uint64_t>(p, v);
    case ScalarType::Float32: return store<float>(p, v);
    case ScalarType::Float64: return store<double>(p, v);
  }
}

uint64_t checked_voxel_count(const std::array<int64_t, 3>& dims, ScalarType type, const std::string& where) {
  uint64_t n = 1;
  for (int a = 0; a < 3; ++a) {
    if (dims[size_t(a)] < 1) throw InputError(fmt::format("{}: size {} along axis {} (each size must be at least 1)", where, dims[size_t(a)], a));
    if (uint64_t(dims[size_t(a)]) > kMaxImageBytes) throw InputError(fmt::format("{}: absurd size {} along axis {}", where, dims[size_t(a)], a));
    n *= uint64_t(dims[size_t(a)]);
    if (n > kMaxImageBytes / scalar_size(type))
      throw InputError(fmt::format("{}: image of {} x {} x {} voxels is larger than the {} GiB limit", where, dims[0], dims[1], dims[2],
                                   kMaxImageBytes >> 30));
  }
  return n;
}

void set_image_bytes(VolumeImage& image, std::string_view raw, bool big_endian) {
  image.data.assign(reinterpret_cast<const unsigned char*>(raw.data()), reinterpret_cast<const unsigned char*>(raw.data()) + raw.size());
  if (big_endian != host_is_big_endian()) swap_bytes(image.data.data(), image.voxel_count(), scalar_size(image.type));
}

void read_raw_voxels(VolumeImage& im, std::string_view data, int64_t skip, bool big_endian, const std::string& file, uint64_t base) {
  const uint64_t want = uint64_t(im.voxel_count()) * scalar_size(im.type);
  if (skip == -1) {
    if (data.size() < want) fail_at_byte(file, base, fmt::format("data has {} bytes, the header declares {}", data.size(), want));
    skip = int64_t(data.size() - want);
  }
  if (skip < 0 || uint64_t(skip) > data.size()) fail_at_byte(file, base, fmt::format("skipping {} bytes runs past the end", skip));
  data.remove_prefix(size_t(skip));
  base += uint64_t(skip);
  if (data.size() < want)
    fail_at_byte(file, base + data.size(), fmt::format("data ends after {} of the {} bytes the header declares", data.size(), want));
  set_image_bytes(im, data.substr(0, size_t(want)), big_endian);
}

std::string encode_voxels(const VolumeImage& im, bool compress, bool gzip) {
  const std::string_view raw(reinterpret_cast<const char*>(im.data.data()), im.data.size());
  return compress ? deflate_bytes(raw, gzip) : std::string(raw);
}

std::string image_extension(const std::string& path) { return lower_extension(path); }

void finish_image_file(OutputFile& out, const std::string& data_file, std::string_view voxels) {
  if (data_file.empty()) {
    out.write(voxels);
    out.close();
    return;
  }
  out.close();
  OutputFile d((std::filesystem::path(out.path()).parent_path() / data_file).string());
  d.write(voxels);
  d.close();
}

void validate_image(const VolumeImage& im, const std::string& path) {
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(im.spacing[a]) || im.spacing[a] == 0)
      throw InputError(fmt::format("{}: spacing {} along axis {} (must be finite and nonzero)", path, im.spacing[a], a));
    if (!std::isfinite(im.origin[a])) throw InputError(fmt::format("{}: origin is not finite", path));
    // The far corner must be finite too.
    if (!std::isfinite(im.origin[a] + im.spacing[a] * double(im.dims[size_t(a)] + 1)))
      throw InputError(fmt::format("{}: the image extent overflows along axis {}", path, a));
  }
  if (scalar_is_integer(im.type)) return;
  const size_t n = im.voxel_count();
  for (size_t v = 0; v < n; ++v) {
    const double x = im.value(v);
    if (!std::isfinite(x)) {
      const int64_t i = int64_t(v % size_t(im.dims[0])), j = int64_t(v / size_t(im.dims[0]) % size_t(im.dims[1])),
                    k = int64_t(v / size_t(im.dims[0]) / size_t(im.dims[1]));
      throw InputError(fmt::format("{}: voxel ({},{},{}) is {}", path, i, j, k, std::isnan(x) ? "NaN" : "infinite"));
    }
  }
}

std::string resolve_data_path(const std::string& header_path, const std::string& data_file) {
  std::filesystem::path p(data_file);
  if (p.is_relative()) p = std::filesystem::path(header_path).parent_path() / p;
  return p.string();
}

std::string load_data_file(const std::string& header_path, const std::string& data_file) {
  const std::filesystem::path p = resolve_data_path(header_path, data_file);
  std::error_code ec;
  const auto st = std::filesystem::status(p, ec);
  if (ec || !std::filesystem::exists(st)) throw InputError(fmt::format("{}: data file {} does not exist", header_path, p.string()));
  if (!std::filesystem::is_regular_file(st)) throw InputError(fmt::format("{}: data file {} is not a regular file", header_path, p.string()));
  return read_file_bytes(p.string());
}

VolumeImage read_volume_image(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".nrrd" || ext == ".nhdr") return read_nrrd(path);
  if (ext == ".mha" || ext == ".mhd") return read_metaimage(path);
  throw InputError(fmt::format("{}: unknown image format '{}' (known: .nrrd .nhdr .mha .mhd)", path, ext));
}

void write_volume_image(const VolumeImage& image, const std::string& path, bool compress) {
  const std::string ext = lower_extension(path);
  if (ext == ".nrrd" || ext == ".nhdr") return write_nrrd(image, path, compress);
  if (ext == ".mha" || ext == ".mhd") return write_metaimage(image, path, compress);
  throw InputError(fmt::format("{}: unknown image format '{}' (known: .nrrd .nhdr .mha .mhd)", path, ext));
}

}  // namespace certimesh
