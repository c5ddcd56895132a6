// certimesh prove table-3.2 (filled in by the proof engine).
#include "app/commands.hpp"
#include "geometry/errors.hpp"

namespace certimesh::app {

void add_stuffing_prove_commands(CLI::App&, Context&) {}

}  // namespace certimesh::app
