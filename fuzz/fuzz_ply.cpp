// libFuzzer target: the .ply reader (parse_ply over the input bytes).
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/ply_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return certimesh::fuzz::run([&] { certimesh::parse_ply(certimesh::fuzz::bytes(data, size), "fuzz.ply"); });
}
