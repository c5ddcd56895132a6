// libFuzzer target: the .obj reader (parse_obj over the input bytes).
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/obj_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return certimesh::fuzz::run([&] { certimesh::parse_obj(certimesh::fuzz::bytes(data, size), "fuzz.obj"); });
}
