// Shared by the libFuzzer targets: run a reader over the input bytes; an InputError is the
// only acceptable failure, anything else (another exception, a crash, a sanitizer report,
// a hang, an allocation beyond -rss_limit_mb) is a bug libFuzzer reports.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <algorithm>
#include <optional>

#include "geometry/errors.hpp"
#include "meshers/domains/image_domain.hpp"
#include "meshers/io/mesh_io.hpp"
#include "mesh/mesh_quality.hpp"

namespace certimesh::fuzz {

inline std::string_view bytes(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// A detached data file, for headers that name one: 4 KiB of a fixed pattern (never the
// file system: a fuzzed header must not read /dev/zero or the fuzzer's own files).
inline std::string fake_data_file(const std::string&, const std::string& name) {
  if (name.find("missing") != std::string::npos) throw InputError(name + ": does not exist");
  std::string d(4096, '\0');
  for (size_t i = 0; i < d.size(); ++i) d[i] = char((i * 2654435761u) >> 13);
  return d;
}

// Builds the image cut function over a small image that read cleanly and checks what it
// promises: every range() encloses the value at its box's corner. The input size picks the
// mode (label or iso, inverted or not).
inline void exercise_image(const VolumeImage& im, size_t size) {
  if (im.voxel_count() > 4096) return;
  const bool label = size % 2 == 0;
  const double v0 = std::clamp(im.value(0), -1e18, 1e18);  // a label must be an int64
  const auto f = make_image_cut_function(im, label ? std::nullopt : std::optional<double>(v0),
                                         label ? std::optional<int64_t>(int64_t(v0)) : std::nullopt, size % 3 == 0);
  const Box3 b = f->bounds();
  for (int i = 0; i <= 8; ++i) {
    const double t = i / 8.0;
    const Vec3d p{b.lo.x + t * (b.hi.x - b.lo.x), b.lo.y + t * t * (b.hi.y - b.lo.y), b.hi.z - t * (b.hi.z - b.lo.z)};
    const double v = f->value(p);
    const auto r = f->range({b.lo, p});
    if (r && !(r->lo <= v && v <= r->hi)) __builtin_trap();
  }
  f->seeds();
}

// What `certimesh quality` does with a tetrahedral mesh a reader returned: read_mesh's
// normalisation (index check, labels, implied boundary), then every quality statistic.
inline void exercise_tet_mesh(TetMesh mesh, const std::string& path) {
  normalize_read_mesh(mesh, path);
  measure_quality(mesh);
}

template <class F>
int run(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace certimesh::fuzz
