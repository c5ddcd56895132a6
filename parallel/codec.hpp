// The bytes a work item's result travels as from the rank that computed it to the others
// (parallel/map_indexed.hpp). encode/decode are found by argument-dependent lookup: a
// result type is encodable when it is trivially copyable (copied as its bytes: every rank
// runs the same binary on the same architecture, checked when the ranks meet), a string,
// an array or vector of encodable values, or a type with its own encode/decode overloads
// in its namespace (written field by field with these), a variant of encodable types
// (a round whose items are of several kinds), or an optional of an encodable type.
#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace certimesh::parallel {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<char>& out) : out_(out) {}
  void bytes(const void* p, size_t n) { out_.insert(out_.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n); }

 private:
  std::vector<char>& out_;
};

class ByteReader {
 public:
  ByteReader(const char* p, size_t n) : p_(p), end_(p + n) {}
  // Throws std::runtime_error past the end (a result decoded as another type than it was
  // encoded as: an internal error).
  void bytes(void* to, size_t n) {
    if (size_t(end_ - p_) < n) throw std::runtime_error("parallel: a result is shorter than its type");
    // n == 0: an empty vector or string, whose data() may be null, and memcpy of null is
    // undefined even for 0 bytes (UBSan, nonnull-attribute).
    if (n == 0) return;
    std::memcpy(to, p_, n);
    p_ += n;
  }
  size_t remaining() const { return size_t(end_ - p_); }
  bool at_end() const { return p_ == end_; }
  // A count read from the bytes, checked against what is left (each counted thing takes at
  // least `each` bytes), so that a damaged count cannot ask for a huge allocation.
  uint64_t count(size_t each) {
    uint64_t n = 0;
    bytes(&n, sizeof n);
    if (each > 0 && n > remaining() / each) throw std::runtime_error("parallel: a result is shorter than its count");
    return n;
  }

 private:
  const char* p_;
  const char* end_;
};

template <class T>
  requires std::is_trivially_copyable_v<T>
void encode(ByteWriter& w, const T& v) {
  w.bytes(&v, sizeof v);
}
template <class T>
  requires std::is_trivially_copyable_v<T>
void decode(ByteReader& r, T& v) {
  r.bytes(&v, sizeof v);
}

inline void encode(ByteWriter& w, const std::string& s) {
  encode(w, uint64_t(s.size()));
  w.bytes(s.data(), s.size());
}
inline void decode(ByteReader& r, std::string& s) {
  s.resize(r.count(1));
  r.bytes(s.data(), s.size());
}

template <class T, class A>
void encode(ByteWriter& w, const std::vector<T, A>& v) {
  static_assert(!std::is_same_v<T, bool>, "std::vector<bool> is not encodable: use std::vector<uint8_t>");
  encode(w, uint64_t(v.size()));
  if constexpr (std::is_trivially_copyable_v<T>) {
    w.bytes(v.data(), v.size() * sizeof(T));
  } else {
    for (const T& x : v) encode(w, x);
  }
}
template <class T, class A>
void decode(ByteReader& r, std::vector<T, A>& v) {
  v.resize(r.count(std::is_trivially_copyable_v<T> ? sizeof(T) : 0));
  if constexpr (std::is_trivially_copyable_v<T>) {
    r.bytes(v.data(), v.size() * sizeof(T));
  } else {
    for (T& x : v) decode(r, x);
  }
}

template <class T, size_t N>
  requires(!std::is_trivially_copyable_v<std::array<T, N>>)
void encode(ByteWriter& w, const std::array<T, N>& a) {
  for (const T& x : a) encode(w, x);
}
template <class T, size_t N>
  requires(!std::is_trivially_copyable_v<std::array<T, N>>)
void decode(ByteReader& r, std::array<T, N>& a) {
  for (T& x : a) decode(r, x);
}

template <class... Ts>
  requires(!std::is_trivially_copyable_v<std::variant<Ts...>>)
void encode(ByteWriter& w, const std::variant<Ts...>& v) {
  encode(w, uint32_t(v.index()));
  std::visit([&](const auto& x) { encode(w, x); }, v);
}
template <size_t K = 0, class... Ts>
void decode_alternative(ByteReader& r, std::variant<Ts...>& v, uint32_t index) {
  if constexpr (K < sizeof...(Ts)) {
    if (index != K) return decode_alternative<K + 1>(r, v, index);
    decode(r, v.template emplace<K>());
  } else {
    throw std::runtime_error("parallel: a result names a variant alternative its type does not have");
  }
}
template <class... Ts>
  requires(!std::is_trivially_copyable_v<std::variant<Ts...>>)
void decode(ByteReader& r, std::variant<Ts...>& v) {
  uint32_t index = 0;
  decode(r, index);
  decode_alternative(r, v, index);
}

template <class T>
  requires(!std::is_trivially_copyable_v<std::optional<T>>)
void encode(ByteWriter& w, const std::optional<T>& v) {
  encode(w, uint8_t(v.has_value()));
  if (v) encode(w, *v);
}
template <class T>
  requires(!std::is_trivially_copyable_v<std::optional<T>>)
void decode(ByteReader& r, std::optional<T>& v) {
  uint8_t has = 0;
  decode(r, has);
  v.reset();
  if (has) decode(r, v.emplace());
}

}  // namespace certimesh::parallel
