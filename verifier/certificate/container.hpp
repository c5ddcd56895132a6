// The certificate file around a payload (checker/FORMAT.md, "File"): a 64-byte header
// (magic, format version, codec, kind, both lengths) and the compressed payload, sealed by
// a SHA-256 over the header's first 32 bytes and the compressed payload.
#pragma once
#include <string>
#include <string_view>

#include "verifier/certificate/format.hpp"

namespace certimesh::verifier::certificate {

// The file bytes of a payload, compressed with `codec` (zstd level 19 or zlib level 9).
std::string seal(Kind kind, std::string_view payload, Codec codec = Codec::Zstd);

// Writes the bytes to `path`; throws std::runtime_error if the file cannot be written.
void write_file(const std::string& path, std::string_view bytes);

// Hex SHA-256 of bytes (the seal's hash function, for the reports).
std::string sha256_hex(std::string_view bytes);

}  // namespace certimesh::verifier::certificate
