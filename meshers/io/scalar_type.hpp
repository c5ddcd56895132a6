// Numeric element types of binary mesh and image files (PLY properties, NRRD and MetaImage
// voxels), their byte order, and "path: byte offset N:" errors for binary input.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace certimesh {

enum class ScalarType : uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

size_t scalar_size(ScalarType t);
bool scalar_is_integer(ScalarType t);
// "int8", "uint8", ..., "float", "double".
const char* scalar_name(ScalarType t);

// One value stored at p in the given byte order (p must hold scalar_size(t) bytes).
double decode_real(const unsigned char* p, ScalarType t, bool big_endian);
// The exact value of an integer type; nullopt for a uint64 beyond INT64_MAX or a float type.
std::optional<int64_t> decode_integer(const unsigned char* p, ScalarType t, bool big_endian);
// Reverses the bytes of each of `count` values of `size` bytes.
void swap_bytes(unsigned char* data, size_t count, size_t size);
constexpr bool host_is_big_endian() {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  return true;
#else
  return false;
#endif
}

// Throws InputError "path: byte offset N: what".
[[noreturn]] void fail_at_byte(const std::string& path, uint64_t offset, const std::string& what);

}  // namespace certimesh
