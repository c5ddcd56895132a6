#include "meshers/io/scalar_type.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "geometry/errors.hpp"

namespace certimesh {

size_t scalar_size(ScalarType t) {
  switch (t) {
    case ScalarType::Int8: case ScalarType::UInt8: return 1;
    case ScalarType::Int16: case ScalarType::UInt16: return 2;
    case ScalarType::Int32: case ScalarType::UInt32: case ScalarType::Float32: return 4;
    case ScalarType::Int64: case ScalarType::UInt64: case ScalarType::Float64: return 8;
  }
  return 1;
}

bool scalar_is_integer(ScalarType t) { return t != ScalarType::Float32 && t != ScalarType::Float64; }

const char* scalar_name(ScalarType t) {
  switch (t) {
    case ScalarType::Int8: return "int8";
    case ScalarType::UInt8: return "uint8";
    case ScalarType::Int16: return "int16";
    case ScalarType::UInt16: return "uint16";
    case ScalarType::Int32: return "int32";
    case ScalarType::UInt32: return "uint32";
    case ScalarType::Int64: return "int64";
    case ScalarType::UInt64: return "uint64";
    case ScalarType::Float32: return "float";
    case ScalarType::Float64: return "double";
  }
  return "?";
}

namespace {
template <class T>
T load(const unsigned char* p, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof b);
  if (big_endian != host_is_big_endian()) std::reverse(b, b + sizeof b);
  T v;
  std::memcpy(&v, b, sizeof v);
  return v;
}
}  // namespace

double decode_real(const unsigned char* p, ScalarType t, bool be) {
  switch (t) {
    case ScalarType::Int8: return double(load<int8_t>(p, be));
    case ScalarType::UInt8: return double(load<uint8_t>(p, be));
    case ScalarType::Int16: return double(load<int16_t>(p, be));
    case ScalarType::UInt16: return double(load<uint16_t>(p, be));
    case ScalarType::Int32: return double(load<int32_t>(p, be));
    case ScalarType::UInt32: return double(load<uint32_t>(p, be));
    case ScalarType::Int64: return double(load<int64_t>(p, be));
    case ScalarType::UInt64: return double(load<uint64_t>(p, be));
    case ScalarType::Float32: return double(load<float>(p, be));
    case ScalarType::Float64: return load<double>(p, be);
  }
  return 0;
}

std::optional<int64_t> decode_integer(const unsigned char* p, ScalarType t, bool be) {
  switch (t) {
    case ScalarType::Int8: return load<int8_t>(p, be);
    case ScalarType::UInt8: return load<uint8_t>(p, be);
    case ScalarType::Int16: return load<int16_t>(p, be);
    case ScalarType::UInt16: return load<uint16_t>(p, be);
    case ScalarType::Int32: return load<int32_t>(p, be);
    case ScalarType::UInt32: return load<uint32_t>(p, be);
    case ScalarType::Int64: return load<int64_t>(p, be);
    case ScalarType::UInt64: {
      const uint64_t v = load<uint64_t>(p, be);
      if (v > uint64_t(INT64_MAX)) return std::nullopt;
      return int64_t(v);
    }
    case ScalarType::Float32: case ScalarType::Float64: return std::nullopt;
  }
  return std::nullopt;
}

void swap_bytes(unsigned char* data, size_t count, size_t size) {
  if (size < 2) return;
  for (size_t i = 0; i < count; ++i) std::reverse(data + i * size, data + (i + 1) * size);
}

void fail_at_byte(const std::string& path, uint64_t offset, const std::string& what) {
  throw InputError(fmt::format("{}: byte offset {}: {}", path, offset, what));
}

}  // namespace certimesh
