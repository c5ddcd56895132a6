#include "checker/reader.hpp"

#include <nettle/sha2.h>
#include <zlib.h>
#include <zstd.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace certimesh::check {
namespace {

constexpr char kMagic[8] = {'C', 'M', 'S', 'H', 'C', 'E', 'R', 'T'};
constexpr size_t kHeader = 64;
constexpr uint64_t kMaxPayload = uint64_t(1) << 34;  // 16 GiB: beyond, the header is corrupt

uint64_t le64(std::string_view s, size_t at) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(uint8_t(s[at + i])) << (8 * i);
  return v;
}

}  // namespace

const char* kind_name(CertKind k) {
  switch (k) {
    case CertKind::Table32: return "table-3.2";
    case CertKind::Table32Graded: return "table-3.2-graded";
    case CertKind::Theorem14: return "theorem-14";
  }
  return "?";
}

std::string sha256_hex(std::string_view a, std::string_view b) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, a.size(), reinterpret_cast<const uint8_t*>(a.data()));
  sha256_update(&ctx, b.size(), reinterpret_cast<const uint8_t*>(b.data()));
  uint8_t d[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, sizeof d, d);
  std::string s;
  char h[3];
  for (uint8_t x : d) {
    std::snprintf(h, sizeof h, "%02x", x);
    s += h;
  }
  return s;
}

double ByteReader::f64() { return std::bit_cast<double>(u64()); }

Container unseal(std::string_view f) {
  if (f.size() < 8 || std::memcmp(f.data(), kMagic, 8) != 0) throw BadInput("not a certimesh certificate (no CMSHCERT magic)");
  if (f.size() < kHeader) throw Rejection("file length", "the file ends inside the 64-byte header (" + std::to_string(f.size()) + " bytes)");
  Container c;
  c.version = uint16_t(uint8_t(f[8]) | uint8_t(f[9]) << 8);
  c.codec = uint8_t(f[10]);
  c.kind = CertKind(uint8_t(f[11]));
  c.file_bytes = f.size();
  const uint64_t plain = le64(f, 16), packed = le64(f, 24);
  // The seal first: any flipped bit anywhere (header, payload or the hash) fails here.
  std::string stored_hex;
  char h[3];
  for (size_t i = 32; i < 64; ++i) {
    std::snprintf(h, sizeof h, "%02x", uint8_t(f[i]));
    stored_hex += h;
  }
  if (packed != f.size() - kHeader)
    throw Rejection("file length", "the header announces " + std::to_string(packed) + " payload bytes, the file has " + std::to_string(f.size() - kHeader) +
                                       (packed > f.size() - kHeader ? " (truncated)" : " (trailing bytes)"));
  c.sha256_hex = sha256_hex(f.substr(0, 32), f.substr(kHeader));
  if (c.sha256_hex != stored_hex) throw Rejection("content hash", "SHA-256 " + c.sha256_hex + " differs from the sealed " + stored_hex);
  if (c.version != 1) throw Rejection("format version", "format version " + std::to_string(c.version) + " (this checker reads 1)");
  if (c.kind != CertKind::Table32 && c.kind != CertKind::Table32Graded && c.kind != CertKind::Theorem14)
    throw Rejection("header", "unknown certificate kind " + std::to_string(int(c.kind)));
  if (plain > kMaxPayload) throw Rejection("header", "implausible payload length " + std::to_string(plain));
  const std::string_view body = f.substr(kHeader);
  c.payload.resize(plain);
  if (c.codec == 1) {
    const size_t n = ZSTD_decompress(c.payload.data(), c.payload.size(), body.data(), body.size());
    if (ZSTD_isError(n) || n != plain) throw Rejection("decompression", std::string("zstd: ") + (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "length differs"));
  } else if (c.codec == 2) {
    uLongf n = uLongf(plain);
    if (uncompress(reinterpret_cast<Bytef*>(c.payload.data()), &n, reinterpret_cast<const Bytef*>(body.data()), uLong(body.size())) != Z_OK || n != plain)
      throw Rejection("decompression", "zlib stream is corrupt");
  } else {
    throw Rejection("header", "unknown codec " + std::to_string(int(c.codec)));
  }
  return c;
}

Container open_certificate(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return unseal(ss.str());
}

std::vector<Section> sections(std::string_view payload) {
  std::vector<Section> out;
  ByteReader r(payload, "payload");
  while (!r.done()) {
    const size_t at = r.offset();
    const uint8_t tag = r.u8();
    const uint64_t n = r.count(r.left(), "section bytes");
    out.push_back({tag, r.bytes(n), at});
  }
  return out;
}

}  // namespace certimesh::check
