// VolumeImage: a 3-D scalar or label image (NRRD .nrrd/.nhdr, MetaImage .mha/.mhd), the
// input of the image cut function (meshers/domains/image_domain.hpp).
//
// Voxel (i,j,k), i fastest in memory, has its centre at world
//     origin + (spacing.x·i, spacing.y·j, spacing.z·k).
// Only axis-aligned images are represented: a direction matrix that is not diagonal is
// rejected by the readers; a negative diagonal entry becomes a negative spacing.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/scalar_type.hpp"

namespace certimesh {

struct VolumeImage {
  std::array<int64_t, 3> dims{0, 0, 0};
  Vec3d spacing{1, 1, 1};  // signed, never 0
  Vec3d origin{0, 0, 0};
  ScalarType type = ScalarType::UInt8;
  std::vector<unsigned char> data;  // dims product × scalar_size(type) bytes, host byte order

  // A zero-filled image (throws InputError on a non-positive or absurd size).
  static VolumeImage zeros(std::array<int64_t, 3> dims, ScalarType type, Vec3d spacing = {1, 1, 1}, Vec3d origin = {0, 0, 0});

  size_t voxel_count() const { return size_t(dims[0]) * size_t(dims[1]) * size_t(dims[2]); }
  size_t index(int64_t i, int64_t j, int64_t k) const { return size_t(i + dims[0] * (j + dims[1] * k)); }
  Vec3d centre(int64_t i, int64_t j, int64_t k) const {
    return {origin.x + spacing.x * double(i), origin.y + spacing.y * double(j), origin.z + spacing.z * double(k)};
  }
  // The value of voxel n as a double (a 64-bit integer beyond 2^53 is rounded).
  double value(size_t n) const;
  // Exact comparison of voxel n with an integer label (floating voxels compare by value).
  bool equals(size_t n, int64_t label) const;
  // Stores v in voxel n, converted to the type (rounded to nearest and clamped for integers).
  void set(size_t n, double v);
};

// Reads .nrrd, .nhdr, .mha or .mhd by extension. Every failure is an InputError that starts
// with the path: "path:line:" in a header, "path: byte offset N:" in binary data.
VolumeImage read_volume_image(const std::string& path);
// Writes .nrrd/.mha (attached) or .nhdr/.mhd (detached: a .raw beside it, or .raw.gz
// when compressed); `compress` gives gzip (NRRD) or zlib (MetaImage) data.
void write_volume_image(const VolumeImage& image, const std::string& path, bool compress = false);

// How a reader obtains a detached data file named in a header. The default opens the file
// (relative to the header's directory), and only if it is a regular file: a header naming
// /dev/zero or a FIFO must not hang us. Fuzzers substitute an in-memory loader.
using DataFileLoader = std::function<std::string(const std::string& header_path, const std::string& data_file)>;
std::string load_data_file(const std::string& header_path, const std::string& data_file);
// The data file's path as errors name it: relative names are relative to the header.
std::string resolve_data_path(const std::string& header_path, const std::string& data_file);

// Shared by the readers: checks the size (each dimension ≥ 1, at most 16 GiB of data) and
// returns the voxel count; `where` starts the error message.
uint64_t checked_voxel_count(const std::array<int64_t, 3>& dims, ScalarType type, const std::string& where);
// Fills image.data from `raw` (exactly voxel_count × size bytes, the file's byte order).
void set_image_bytes(VolumeImage& image, std::string_view raw, bool big_endian);
// Raw voxel bytes: `skip` bytes first (−1: the data is the last bytes of `bytes`); then
// exactly voxel_count × size bytes must follow (more is allowed). `file` and `offset` (of
// bytes[0] in it) locate errors.
void read_raw_voxels(VolumeImage& image, std::string_view bytes, int64_t skip, bool big_endian, const std::string& file, uint64_t offset);
// For the writers: the voxel bytes in host order, compressed as gzip or zlib if asked.
std::string encode_voxels(const VolumeImage& image, bool compress, bool gzip);
// For the writers: the lower-case extension of `path` ("" if none).
std::string image_extension(const std::string& path);
// For the writers: closes the header `out` after appending `voxels` (attached), or writes
// them to `data_file` beside the header (detached, when data_file is not empty).
void finish_image_file(OutputFile& out, const std::string& data_file, std::string_view voxels);
// Rejects NaN or infinite voxels ("path: voxel (i,j,k) is NaN"), spacings that are zero or
// not finite, and a non-finite origin.
void validate_image(const VolumeImage& image, const std::string& path);

}  // namespace certimesh
