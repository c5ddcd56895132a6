// libFuzzer target: the TetGen reader (parse_tetgen over the input bytes), then what
// `certimesh quality` does with the mesh it returns. The input holds the files in order,
// .node, .ele and optionally .face, each ended by a line "%%" (the seeds do the same).
#include "fuzz/fuzz_support.hpp"
#include "meshers/io/tetgen_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view rest = certimesh::fuzz::bytes(data, size);
  std::string_view part[3];
  int parts = 0;
  while (parts < 3) {
    const size_t end = rest.find("\n%%\n");
    if (end == std::string_view::npos) break;
    part[parts++] = rest.substr(0, end + 1);
    rest.remove_prefix(end + 4);
  }
  if (parts < 2) return 0;
  const std::optional<std::string_view> face = parts == 3 ? std::optional<std::string_view>(part[2]) : std::nullopt;
  return certimesh::fuzz::run([&] { certimesh::fuzz::exercise_tet_mesh(certimesh::parse_tetgen(part[0], part[1], face, "fuzz"), "fuzz.node"); });
}
