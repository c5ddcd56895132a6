// libFuzzer target: the .vtu reader (parse_vtu over the input bytes), then what
// `certimesh quality` does with the mesh it returns.
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/vtu_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return certimesh::fuzz::run([&] { certimesh::fuzz::exercise_tet_mesh(certimesh::parse_vtu(certimesh::fuzz::bytes(data, size), "fuzz.vtu"), "fuzz.vtu"); });
}
