// libFuzzer target: the metaimage reader (parse_metaimage over the input bytes, detached data from an
// in-memory pattern), then the image cut function over a small image that reads cleanly.
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/metaimage_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return certimesh::fuzz::run([&] {
    certimesh::fuzz::exercise_image(certimesh::parse_metaimage(certimesh::fuzz::bytes(data, size), "fuzz.metaimage", certimesh::fuzz::fake_data_file), size);
  });
}
