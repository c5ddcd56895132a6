// libFuzzer target: the .off reader (parse_off over the input bytes).
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/off_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return certimesh::fuzz::run([&] { certimesh::parse_off(certimesh::fuzz::bytes(data, size), "fuzz.off"); });
}
