// Fnv1a: the 64-bit FNV-1a hash (xor, then multiply by the FNV prime), the one hash behind
// the stencil table's and the case enumeration's fingerprints (both recorded in the proof
// reports and compared by CI) and behind the hash tables keyed by bytes or doubles.
//
// The default offset basis is 1469598103934665603, not FNV's 14695981039346656037 (the
// first hand-written copy lost the last digit, and every committed fingerprint was computed
// with it): any nonzero basis hashes equally well, and changing it would change every
// fingerprint in reports/. FNV's own basis is kFnvBasis, for checking the algorithm.
#pragma once
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

namespace certimesh {

class Fnv1a {
 public:
  static constexpr uint64_t kBasis = 1469598103934665603ull;
  static constexpr uint64_t kFnvBasis = 14695981039346656037ull;
  static constexpr uint64_t kPrime = 1099511628211ull;

  constexpr explicit Fnv1a(uint64_t basis = kBasis) : h_(basis) {}

  // One step over a whole 64-bit word (the stencil table feeds small integers this way,
  // the STL reader the bits of doubles); a byte is the word of its value.
  constexpr Fnv1a& word(uint64_t v) {
    h_ = (h_ ^ v) * kPrime;
    return *this;
  }
  // One step per byte, in order (classic FNV-1a over a byte string).
  constexpr Fnv1a& bytes(std::string_view s) {
    for (const char c : s) word(static_cast<uint8_t>(c));
    return *this;
  }
  constexpr Fnv1a& bytes(std::span<const int8_t> s) {
    for (const int8_t c : s) word(static_cast<uint8_t>(c));
    return *this;
  }

  constexpr uint64_t value() const { return h_; }
  // 16 lower-case hex digits, as the fingerprints are written.
  std::string hex() const { return hex16(h_); }
  static std::string hex16(uint64_t h) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }

 private:
  uint64_t h_;
};

}  // namespace certimesh
