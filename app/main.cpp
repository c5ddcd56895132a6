// certimesh: tetrahedral meshing with proven angle bounds (see README.md).
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <fstream>

#include "app/commands.hpp"
#include "geometry/errors.hpp"

namespace certimesh::app {

void write_text_file(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return;
  }
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  out << text;
  if (!out.flush()) throw InputError(path + ": write failed");
}

void write_json_file(const std::string& path, const std::string& text) { write_text_file(path, text + "\n"); }

}  // namespace certimesh::app

int main(int argc, char** argv) {
  using namespace certimesh;
  // The meshers allocate and free arrays of tens of megabytes in turn (lattice state, mesh,
  // quality census). Served from the heap (up to glibc's 32 MB limit) and kept there when
  // freed, they reuse pages instead of faulting in fresh ones: 40% fewer page faults and a
  // fifth less CPU time for bunny00 at a million tetrahedra.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"certimesh — tetrahedral meshes whose angles are proven good (Labelle 2007)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "certimesh 0.1.0");
  app::Context ctx;
  app::add_stuff_command(app, ctx);
  app::add_quality_command(app, ctx);
  app::add_prove_command(app, ctx);
  app::add_refine_command(app, ctx);
  app::add_search_alpha_command(app, ctx);
  app::add_improve_command(app, ctx);
  std::string known;
  bool is_known = false;
  for (const auto* sub : app.get_subcommands({})) {
    known += (known.empty() ? "" : ", ") + sub->get_name();
    is_known |= argc > 1 && sub->get_name() == argv[1];
  }
  if (argc > 1 && argv[1][0] != '-' && !is_known) {
    std::fprintf(stderr, "certimesh: error: unknown subcommand '%s' (known: %s)\n", argv[1], known.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "certimesh: error: %s (see certimesh --help)\n", e.what());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "certimesh: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "certimesh: error: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "certimesh: internal error: %s\n", e.what());
    return 3;
  }
  return ctx.exit_code;
}
