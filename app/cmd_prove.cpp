// certimesh prove <statement>: computer-assisted proofs.
//   table-3.2                 isosurface-stuffing angle bounds (thesis §3.3)
//   lemma-11, lemma-12, table-4.1, theorem-14   lattice statements (thesis ch. 4)
#include "app/commands.hpp"

namespace certimesh::app {

void add_stuffing_prove_commands(CLI::App& prove, Context& ctx);
void add_lattice_prove_commands(CLI::App& prove, Context& ctx);
void add_graded_prove_command(CLI::App& prove, Context& ctx);
void add_scheme_prove_command(CLI::App& prove, Context& ctx);

void add_prove_command(CLI::App& app, Context& ctx) {
  CLI::App* prove = app.add_subcommand("prove", "Computer-assisted proofs (exit 1 if a statement is found false or undecided)");
  prove->require_subcommand(1);
  add_stuffing_prove_commands(*prove, ctx);
  add_lattice_prove_commands(*prove, ctx);
  add_graded_prove_command(*prove, ctx);
  add_scheme_prove_command(*prove, ctx);
}

}  // namespace certimesh::app
