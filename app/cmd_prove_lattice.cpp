// certimesh prove lemma-11 | lemma-12 | table-4.1 | theorem-14 (lattice statements).
#include "app/commands.hpp"

namespace certimesh::app {

void add_lattice_prove_commands(CLI::App&, Context&) {}

}  // namespace certimesh::app
