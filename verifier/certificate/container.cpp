#include "verifier/certificate/container.hpp"

#include <nettle/sha2.h>
#include <zlib.h>
#include <zstd.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "verifier/certificate/byte_writer.hpp"

namespace certimesh::verifier::certificate {
namespace {

std::array<uint8_t, SHA256_DIGEST_SIZE> sha256(std::string_view a, std::string_view b = {}) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, a.size(), reinterpret_cast<const uint8_t*>(a.data()));
  sha256_update(&ctx, b.size(), reinterpret_cast<const uint8_t*>(b.data()));
  std::array<uint8_t, SHA256_DIGEST_SIZE> d{};
  sha256_digest(&ctx, d.size(), d.data());
  return d;
}

std::string compress(std::string_view in, Codec codec) {
  std::string out;
  if (codec == Codec::Zstd) {
    out.resize(ZSTD_compressBound(in.size()));
    const size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 19);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("certificate: zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return out;
  }
  uLongf n = compressBound(uLong(in.size()));
  out.resize(n);
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(in.data()), uLong(in.size()), 9) != Z_OK)
    throw std::runtime_error("certificate: zlib compression failed");
  out.resize(n);
  return out;
}

}  // namespace

std::string seal(Kind kind, std::string_view payload, Codec codec) {
  const std::string body = compress(payload, codec);
  ByteWriter h;
  h.bytes(std::string_view(kMagic, 8));
  h.u8(kFormatVersion & 0xFF);
  h.u8(kFormatVersion >> 8);
  h.u8(uint8_t(codec));
  h.u8(uint8_t(kind));
  for (int i = 0; i < 4; ++i) h.u8(0);
  h.u64(payload.size());
  h.u64(body.size());
  const auto d = sha256(h.data(), body);
  h.bytes(std::string_view(reinterpret_cast<const char*>(d.data()), d.size()));
  std::string out = h.take();
  out += body;
  return out;
}

void write_file(const std::string& path, std::string_view bytes) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f.write(bytes.data(), std::streamsize(bytes.size()));
  if (!f) throw std::runtime_error(path + ": write failed");
}

std::string sha256_hex(std::string_view bytes) {
  const auto d = sha256(bytes);
  std::string s;
  char b[3];
  for (uint8_t x : d) {
    std::snprintf(b, sizeof b, "%02x", x);
    s += b;
  }
  return s;
}

}  // namespace certimesh::verifier::certificate
