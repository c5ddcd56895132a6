// Subcommands of the certimesh CLI. Each registers itself on the app and sets `exit_code`
// from its callback: 0 success, 1 a proof or quality check failed, 2 bad usage/input.
#pragma once
#include <CLI/CLI.hpp>

namespace certimesh::app {

struct Context {
  int exit_code = 0;
};

void add_stuff_command(CLI::App& app, Context& ctx);
void add_quality_command(CLI::App& app, Context& ctx);
void add_prove_command(CLI::App& app, Context& ctx);
void add_refine_command(CLI::App& app, Context& ctx);
void add_search_alpha_command(CLI::App& app, Context& ctx);
void add_improve_command(CLI::App& app, Context& ctx);

// Writes text to path ("-" = stdout) as it is; throws InputError if unwritable.
void write_text_file(const std::string& path, const std::string& text);
// The same with a final newline (JSON).
void write_json_file(const std::string& path, const std::string& text);

}  // namespace certimesh::app
