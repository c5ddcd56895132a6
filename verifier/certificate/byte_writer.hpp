// The primitive encodings of a certificate payload (checker/FORMAT.md, "Encodings"): bytes,
// little-endian fixed-width integers, IEEE binary64, unsigned LEB128 varints, zigzag
// varints and length-prefixed strings, appended to a byte string.
#pragma once
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace certimesh::verifier::certificate {

class ByteWriter {
 public:
  void u8(unsigned v) { out_.push_back(char(uint8_t(v))); }
  void i8(int v) { out_.push_back(char(int8_t(v))); }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(char(uint8_t(v >> (8 * i))));
  }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void varint(uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(char(uint8_t(v | 0x80)));
      v >>= 7;
    }
    out_.push_back(char(uint8_t(v)));
  }
  void svarint(int64_t v) { varint((uint64_t(v) << 1) ^ uint64_t(v >> 63)); }
  void str(std::string_view s) {
    varint(s.size());
    out_.append(s);
  }
  void bytes(std::string_view s) { out_.append(s); }
  // A section: its tag, the body's length, the body.
  void section(unsigned tag, std::string_view body) {
    u8(tag);
    varint(body.size());
    out_.append(body);
  }
  const std::string& data() const { return out_; }
  std::string take() { return std::move(out_); }
  size_t size() const { return out_.size(); }

 private:
  std::string out_;
};

}  // namespace certimesh::verifier::certificate
