// certimesh: tetrahedral meshing with proven angle bounds (see README.md). Under mpirun
// (parallel/session.hpp) the Table 3.2 proofs and the α search are shared over the ranks.
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <fstream>

#include "app/commands.hpp"
#include "geometry/errors.hpp"
#include "parallel/session.hpp"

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

namespace {

using namespace certimesh;

// The subcommands that share their work over the ranks under mpirun. Every other one runs
// on the root alone; the other ranks only parse its arguments (the same errors, once).
bool shares_work(const std::string& path) {
  return path == "prove table-3.2" || path == "prove table-3.2-graded" || path == "search-alpha";
}

void run_on_root_only_unless_shared(CLI::App& app, const std::string& prefix) {
  for (CLI::App* sub : app.get_subcommands({})) {
    const std::string path = prefix + sub->get_name();
    if (!sub->get_subcommands({}).empty()) run_on_root_only_unless_shared(*sub, path + " ");
    else if (!shares_work(path)) sub->callback([] {});
  }
}

// What this rank ran into: its exit code and the one line it would print on stderr.
struct Outcome {
  int code = 0;
  std::string error;          // without the "certimesh: " prefix
  bool said_by_root = false;  // the root reports it (another rank stopped the run)
};

Outcome run_cli(int argc, char** argv) {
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
  if (!parallel::is_root()) run_on_root_only_unless_shared(app, "");
  std::string known;
  bool is_known = false;
  for (const auto* sub : app.get_subcommands({})) {
    known += (known.empty() ? "" : ", ") + sub->get_name();
    is_known |= argc > 1 && sub->get_name() == argv[1];
  }
  if (argc > 1 && argv[1][0] != '-' && !is_known) return {2, "error: unknown subcommand '" + std::string(argv[1]) + "' (known: " + known + ")"};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return {app.exit(e), ""};
  } catch (const CLI::CallForAllHelp& e) {
    return {app.exit(e), ""};
  } catch (const CLI::CallForVersion& e) {
    return {app.exit(e), ""};
  } catch (const CLI::ParseError& e) {
    return {2, std::string("error: ") + e.what() + " (see certimesh --help)"};
  } catch (const InputError& e) {
    return {2, std::string("error: ") + e.what()};
  } catch (const std::bad_alloc&) {
    return {2, "error: out of memory"};
  } catch (const parallel::PeerStopped& e) {
    return {e.exit_code, std::string("error: ") + e.what(), true};
  } catch (const std::exception& e) {
    return {3, std::string("internal error: ") + e.what()};
  }
  return {ctx.exit_code, ""};
}

}  // namespace

int main(int argc, char** argv) {
  // The meshers allocate and free arrays of tens of megabytes in turn (lattice state, mesh,
  // quality census). Served from the heap (up to glibc's 32 MB limit) and kept there when
  // freed, they reuse pages instead of faulting in fresh ones: 40% fewer page faults and a
  // fifth less CPU time for bunny00 at a million tetrahedra.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // Under mpirun every rank runs the same command; only the root prints and writes.
  parallel::Session session(argc, argv);
  if (!parallel::is_root() && !std::freopen("/dev/null", "w", stdout)) std::fclose(stdout);
  const Outcome mine = session.configuration_error().empty() ? run_cli(argc, argv) : Outcome{2, "error: " + session.configuration_error()};
  const parallel::Finish all = session.finish(mine.code);
  // An error every rank met is reported by the root alone; one that only this rank met,
  // by this rank too.
  if (!mine.error.empty()) {
    if (parallel::is_root())
      std::fprintf(stderr, "certimesh: %s\n", mine.error.c_str());
    else if (!mine.said_by_root && all.root_exit_code != mine.code)
      std::fprintf(stderr, "certimesh (rank %d): %s\n", parallel::rank(), mine.error.c_str());
  }
  return all.exit_code;
}
