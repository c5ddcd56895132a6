// libFuzzer target: the .stl reader (parse_stl over the input bytes).
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/stl_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return certimesh::fuzz::run([&] { certimesh::parse_stl(certimesh::fuzz::bytes(data, size), "fuzz.stl"); });
}
