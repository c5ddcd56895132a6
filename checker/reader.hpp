// Reading a certificate (FORMAT.md, "File" and "Encodings"): the header, the seal (SHA-256),
// the decompressed payload, and a bounds-checked reader of its primitive encodings.
// Nothing here trusts a length or a count: every read is checked against what is left.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace certimesh::check {

// A certificate that fails a check; `check` names it ("content hash", "case list", ...).
struct Rejection : std::runtime_error {
  Rejection(std::string check_name, const std::string& what) : std::runtime_error(what), check(std::move(check_name)) {}
  std::string check;
};
// Not a certificate at all (or unreadable): exit 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class CertKind : uint8_t { Table32 = 1, Table32Graded = 2, Theorem14 = 3 };
const char* kind_name(CertKind k);

struct Container {
  uint16_t version = 0;
  uint8_t codec = 0;  // 1 zstd, 2 zlib
  CertKind kind{};
  uint64_t file_bytes = 0;
  std::string sha256_hex;
  std::string payload;  // decompressed
};

// Reads and unseals `path`. Throws BadInput (cannot open, not a certificate) or Rejection
// ("file length", "content hash", "decompression").
Container open_certificate(const std::string& path);
// The same from bytes in memory.
Container unseal(std::string_view bytes);

// SHA-256 (nettle) of a byte string, hex.
std::string sha256_hex(std::string_view a, std::string_view b = {});

class ByteReader {
 public:
  ByteReader(std::string_view data, std::string what) : d_(data), what_(std::move(what)) {}
  uint8_t u8() {
    need(1);
    return uint8_t(d_[at_++]);
  }
  int8_t i8() { return int8_t(u8()); }
  uint64_t u64() {
    need(8);
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= uint64_t(uint8_t(d_[at_ + i])) << (8 * i);
    at_ += 8;
    return v;
  }
  double f64();
  uint64_t varint() {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const uint8_t b = u8();
      v |= uint64_t(b & 0x7F) << shift;
      if (!(b & 0x80)) return v;
    }
    fail("varint longer than 64 bits");
  }
  int64_t svarint() {
    const uint64_t u = varint();
    return int64_t(u >> 1) ^ -int64_t(u & 1);
  }
  // A count that must not exceed `limit` (guards allocations against corrupt input).
  uint64_t count(uint64_t limit, const char* of) {
    const uint64_t n = varint();
    if (n > limit) fail(std::string("implausible count of ") + of + ": " + std::to_string(n));
    return n;
  }
  std::string str() {
    const uint64_t n = count(left(), "string bytes");
    std::string s(d_.substr(at_, n));
    at_ += n;
    return s;
  }
  std::string_view bytes(size_t n) {
    need(n);
    std::string_view s = d_.substr(at_, n);
    at_ += n;
    return s;
  }
  size_t left() const { return d_.size() - at_; }
  size_t offset() const { return at_; }
  bool done() const { return at_ == d_.size(); }
  [[noreturn]] void fail(const std::string& why) const {
    throw Rejection("payload structure", what_ + " at byte " + std::to_string(at_) + ": " + why);
  }

 private:
  void need(size_t n) const {
    if (d_.size() - at_ < n) fail("ends early (" + std::to_string(n) + " bytes needed, " + std::to_string(d_.size() - at_) + " left)");
  }
  std::string_view d_;
  size_t at_ = 0;
  std::string what_;
};

// The payload's sections in order: (tag, body).
struct Section {
  uint8_t tag;
  std::string_view body;
  size_t offset;  // of the tag byte in the payload
};
std::vector<Section> sections(std::string_view payload);

}  // namespace certimesh::check
