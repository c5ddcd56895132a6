// zlib / gzip streams for compressed image data (NRRD "encoding: gzip", MetaImage
// "CompressedData = True").
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace certimesh {

// Inflates a zlib or gzip stream (detected from its header) that must decompress to
// exactly `expected` bytes. Never allocates more than `expected`; a stream that would give
// more, ends early or is corrupt is an InputError "path: byte offset N: ...", N = `offset`
// (where the stream starts in the file) plus the position of the trouble.
std::string inflate_exact(std::string_view in, size_t expected, const std::string& path, uint64_t offset);
// Deflates `in` as a gzip stream (NRRD) or a zlib stream (MetaImage).
std::string deflate_bytes(std::string_view in, bool gzip);
// Largest output a deflate stream of `in_size` bytes can give (deflate's ratio is < 1032:1),
// so a header that declares more is rejected before anything is allocated.
uint64_t max_inflated_size(uint64_t in_size);

}  // namespace certimesh
