// libFuzzer target: the nrrd reader (parse_nrrd over the input bytes, detached data from an
// in-memory pattern), then the image cut function over a small image that reads cleanly.
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/nrrd_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return certimesh::fuzz::run([&] {
    certimesh::fuzz::exercise_image(certimesh::parse_nrrd(certimesh::fuzz::bytes(data, size), "fuzz.nrrd", certimesh::fuzz::fake_data_file), size);
  });
}
