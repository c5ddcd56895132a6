#include "meshers/io/zlib_codec.hpp"

#include <fmt/format.h>
#include <zlib.h>

#include <climits>

#include "geometry/errors.hpp"
#include "meshers/io/scalar_type.hpp"

namespace certimesh {

uint64_t max_inflated_size(uint64_t in_size) { return in_size * 1032 + 4096; }

std::string inflate_exact(std::string_view in, size_t expected, const std::string& path, uint64_t offset) {
  if (expected > max_inflated_size(in.size()))
    fail_at_byte(path, offset, fmt::format("{} compressed bytes cannot hold the {} bytes the header declares", in.size(), expected));
  std::string out(expected, '\0');
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) fail_at_byte(path, offset, "zlib initialisation failed");
  const auto* next_in = reinterpret_cast<const Bytef*>(in.data());
  size_t in_left = in.size();
  auto* next_out = reinterpret_cast<Bytef*>(out.data());
  size_t out_left = out.size();
  int rc = Z_OK;
  unsigned char spare;  // a one-byte window to tell "exactly full" from "more to come"
  while (true) {
    const uInt in_chunk = uInt(std::min<size_t>(in_left, UINT_MAX));
    z.next_in = const_cast<Bytef*>(next_in);
    z.avail_in = in_chunk;
    const bool full = out_left == 0;
    const uInt out_chunk = full ? 1u : uInt(std::min<size_t>(out_left, UINT_MAX));
    z.next_out = full ? &spare : next_out;
    z.avail_out = out_chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    const size_t used_in = in_chunk - z.avail_in, made = out_chunk - z.avail_out;
    next_in += used_in;
    in_left -= used_in;
    if (full && made > 0) {
      inflateEnd(&z);
      fail_at_byte(path, offset + (in.size() - in_left),
                   fmt::format("compressed data gives more than the {} bytes the header declares", expected));
    }
    if (!full) {
      next_out += made;
      out_left -= made;
    }
    if (rc == Z_STREAM_END) break;
    if (rc == Z_BUF_ERROR && in_left == 0) {
      inflateEnd(&z);
      fail_at_byte(path, offset + in.size(), fmt::format("compressed data ends early ({} of {} bytes)", expected - out_left, expected));
    }
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      const std::string msg = z.msg ? z.msg : "corrupt stream";
      inflateEnd(&z);
      fail_at_byte(path, offset + (in.size() - in_left), "bad compressed data: " + msg);
    }
    if (used_in == 0 && made == 0) {  // no progress: never spin
      inflateEnd(&z);
      fail_at_byte(path, offset + in.size(), "compressed data ends early");
    }
  }
  inflateEnd(&z);
  if (out_left != 0)
    fail_at_byte(path, offset + (in.size() - in_left),
                 fmt::format("compressed data gives {} bytes, the header declares {}", expected - out_left, expected));
  return out;
}

std::string deflate_bytes(std::string_view in, bool gzip) {
  if (in.size() > UINT_MAX / 2) throw InputError("image too large to compress in one zlib call");
  z_stream z{};
  if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, gzip ? 15 + 16 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw InputError("zlib initialisation failed");
  std::string out(deflateBound(&z, uLong(in.size())) + 64, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  const int rc = deflate(&z, Z_FINISH);
  const size_t n = out.size() - z.avail_out;
  deflateEnd(&z);
  if (rc != Z_STREAM_END) throw InputError("zlib compression failed");
  out.resize(n);
  return out;
}

}  // namespace certimesh
