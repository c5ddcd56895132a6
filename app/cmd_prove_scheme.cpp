// certimesh prove scheme FILE.json: the six angle bounds of a cut-and-warp scheme
// (cases/scheme.hpp, verifier/scheme_prover.hpp) for its α rows, or one given α.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/prove_common.hpp"
#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "reports/table32_report.hpp"
#include "verifier/realizer.hpp"
#include "verifier/scheme_prover.hpp"
#include "verifier/scheme_witness.hpp"
#include "verifier/stencil_search.hpp"

namespace certimesh::app {
namespace {

struct SchemeArgs {
  std::string file, rows, json, check_against;
  std::string derive, write_scheme;  // derive the uncut scheme of a surface-graded grid patch
  std::string warp_limit = "full";   // with --derive: cases::WarpLimit
  std::string stencils;              // with --derive: a full scheme, cut part by this cases::DiagonalRule
  bool clamp = false;                // with --stencils: clamped class edges
  std::string search_stencils;       // write the scheme with searched stencils here, then prove it
  double tolerance = 1e-4;
  std::string arith = "double";
  int precision = 128, threads = 0;
  double alpha_long = 0, alpha_short = 0;  // > 0: prove this α instead of Table 3.1 rows
  bool ordered = false, double_sided = false;
  std::string witness_dir;  // write each class-attained column's witness as a surface-graded configuration
};

// Which part attains a column: the stuffed part or a whole class (its tag).
std::string attained_by(const verifier::ColumnResult& c, bool from_whole) {
  return from_whole ? c.witness_case.class_tag : std::string("stuffed");
}

nlohmann::json fingerprint_json(const verifier::RowResult& r) {
  return {{"hash", r.case_fingerprint}, {"cases", r.cases}, {"per_class", r.per_class}, {"removed_by_rule", r.removed_by_rule},
          {"subproblems", {{"dihedral", r.dihedral_problems}, {"plane", r.plane_problems}, {"degenerate_cases", r.degenerate_cases}}}};
}

nlohmann::json columns_json(const verifier::SchemeVariantResult& v) {
  nlohmann::json cols;
  for (int c = 0; c < verifier::kColumns; ++c) {
    nlohmann::json x = reports::column_json(v.combined[c], c);
    x["attained_by"] = attained_by(v.combined[c], v.from_whole[c]);
    cols[verifier::column_name(verifier::Column(c))] = x;
  }
  return cols;
}

nlohmann::json row_json(const verifier::SchemeRowResult& r) {
  nlohmann::json row = reports::row_spec_json(r.row, r.spec);
  if (r.has_stuffed) {
    const auto& s = r.stuffed.safety;
    row["stuffed"] = {{"case_fingerprint", fingerprint_json(r.stuffed)},
                      {"safety", {{"safe", s.safe}, {"witness", s.witness.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.witness)},
                                  {"approaches_degenerate", s.approaches_degenerate}, {"triple_products", s.checked}}}};
  }
  row["columns"] = columns_json(r.variants.front());
  row["safe"] = r.variants.front().safe;
  for (const auto& v : r.variants) {
    nlohmann::json x = {{"columns", columns_json(v)}, {"safe", v.safe}};
    if (v.has_whole) x["whole"] = {{"case_fingerprint", fingerprint_json(v.whole)}};
    row["variants"][v.name] = x;
  }
  row["seconds"] = r.seconds;
  return row;
}

// What --check-against compares: per row the stuffed part's case fingerprint, and for each
// variant of this run its whole-class case fingerprint and its six bounds.
std::vector<std::string> scheme_report_differences(const nlohmann::json& now, const nlohmann::json& ref) {
  using P = nlohmann::json::json_pointer;
  return reference_differences(now, ref, {}, [](const nlohmann::json& row) {
    std::vector<ReportField> f = {{"stuffed case fingerprint", P("/stuffed/case_fingerprint/hash")}};
    for (const auto& [name, v] : row["variants"].items()) {
      if (v.contains("whole")) f.push_back({name + " whole-class case fingerprint", P("/variants/" + name + "/whole/case_fingerprint/hash")});
      for (int c = 0; c < verifier::kColumns; ++c) {
        const std::string col = verifier::column_name(verifier::Column(c));
        f.push_back({name + " " + col + " bound", P("/variants/" + name + "/columns/" + col + "/bound")});
      }
    }
    return f;
  });
}

const char* const kUncutDescription[] = {
    "The uncut tetrahedra of the thesis's octree grid (Fig. 3.23) graded on the surface, at a planar transition (leaf, level-1, level-2 "
    "octants; cases/surface_patches.hpp): every class of the transition patch's core with its vertices warped along every grid edge at "
    "them, larger neighbours' edges included. Blue and long black edges use alpha_long, red ones alpha_short. A bound over the uncut "
    "part only: every full scheme on this grid contains these cases, so none can prove better.",
    "The uncut tetrahedra of a red-green refinement of the BCC lattice (Molino et al. 2003) at a planar transition "
    "(cases/surface_patches.hpp): red BCC children, green closure tetrahedra and coarse BCC tetrahedra, each vertex warped along every "
    "grid edge at it. Long black edges use alpha_long, red ones alpha_short. A bound over the uncut part only: every full scheme on "
    "this grid contains these cases, so none can prove better."};

const char* const kKuhnDescription =
    "The uncut tetrahedra of our own surface-graded grid (cases/surface_patches.hpp): the Kuhn triangulation graded by longest-edge "
    "bisection with conforming closure, so every tetrahedron is in the Sommerville cycle K, C, B (no dihedral angle above 90 degrees) "
    "and neighbours differ by a few bisection generations. Each vertex warped along every grid edge at it; edges along (1,1,1) use "
    "alpha_short, all others alpha_long. A bound over the uncut part only.";

// --witness-dir: each column of the headline variant that a whole class attains, as a
// configuration of the surface-graded mesher (verifier/scheme_witness.hpp) written to
// DIR/rowN-COLUMN.json with its replay command, and replayed here through that mesher
// (the replayed angle goes into the row's JSON). Returns how many realizable witnesses do
// not replay within max(tolerance, 1e-4)° of the witness angle; an unrealizable one is
// reported with its reason (the case model allows more than the mesher), not counted.
int write_witnesses(const SchemeArgs& a, const std::string& scheme_file, const cases::Scheme& s, int row_number, const cases::RowSpec& spec,
                    const verifier::SchemeVariantResult& v, nlohmann::json& row) {
  int failures = 0;
  const std::string alpha = row_number > 0 ? "--alpha-row " + std::to_string(row_number)
                                           : "--alpha-long " + reports::four(spec.alpha_long) + " --alpha-short " + reports::four(spec.alpha_short);
  for (int c = 0; c < verifier::kColumns; ++c) {
    const auto& col = v.combined[c];
    const std::string cname = verifier::column_name(verifier::Column(c));
    nlohmann::json& out = row["columns"][cname];
    if (!col.bounded) continue;
    if (!v.from_whole[c]) {
      out["replay"] = "attained by the stuffed part (uniform BCC): replayed by prove table-3.2 --witnesses";
      continue;
    }
    const auto param = verifier::witness_parameters(col.witness_problem, col.witness_case, col.lambda, spec);
    const verifier::ClassRealization real = verifier::realize_class_witness(s, col.witness_case, param, spec);
    const std::string name = "row" + std::to_string(row_number) + "-" + cname;
    if (!real.unrealizable.empty() && !real.nearest) {
      out["replay"] = "not realizable by the mesher: " + real.unrealizable;
      if (a.json != "-") std::printf("witness %s (%s): not realizable by the mesher: %s\n", name.c_str(), col.case_id.c_str(), real.unrealizable.c_str());
      continue;
    }
    const verifier::ClassReplay rep = verifier::replay_class_witness(real, col.witness_problem, c, s, spec);
    const bool ok = rep.found && std::fabs(rep.angle_deg - col.witness) <= std::max(a.tolerance, 1e-4);
    failures += real.nearest ? 0 : !ok;
    nlohmann::json w = nlohmann::json::parse(real.config.to_json());
    nlohmann::json bg = nlohmann::json::array();
    for (const auto& p : real.background) bg.push_back({p.x, p.y, p.z});
    const std::string cmd = "certimesh stuff --graded-surface --grid " + std::string(stuffing::grid_family_name(real.config.graded_surface.grid)) +
                            " --lattice-config " + name + ".json --spacing 1 " + alpha + " --scheme " + scheme_file;
    const nlohmann::json extreme = std::isnan(rep.class_extreme_deg) ? nlohmann::json(nullptr) : nlohmann::json(rep.class_extreme_deg);
    w["witness"] = {{"row", row_number}, {"column", cname}, {"case", col.case_id}, {"angle", col.angle}, {"angle_deg", col.witness},
                    {"background_tetrahedron", bg}, {"level", real.level}, {"closure", real.closure}, {"class_extreme_deg", extreme}, {"replay", cmd}};
    if (real.symmetry != std::array<int, 4>{0, 1, 2, 3}) w["witness"]["class_symmetry"] = real.symmetry;  // realized mirrored
    if (real.nearest) {
      // The case's triangulation is never output here: the file is the nearest realizable configuration.
      w["witness"]["not_realizable"] = real.unrealizable;
      out["replay"] = "not realizable by the mesher: " + real.unrealizable;
      out["nearest_realizable_angle"] = extreme;
      if (a.json != "-")
        std::printf("witness %s (%s): %.6f°, not realizable by the mesher (%s); nearest realizable configuration: %s %.6f° over its class's tetrahedra\n",
                    name.c_str(), col.case_id.c_str(), col.witness, real.unrealizable.c_str(), cname.c_str(), rep.class_extreme_deg);
    } else {
      w["witness"]["replayed_angle_deg"] = rep.found ? nlohmann::json(rep.angle_deg) : nlohmann::json(nullptr);
      if (!rep.found) w["witness"]["replay_failed"] = rep.why;
      out["replayed_angle"] = rep.found ? nlohmann::json(rep.angle_deg) : nlohmann::json(nullptr);
      if (a.json != "-")
        std::printf("witness %s (%s): %.6f°, replayed through the surface-graded mesher %s\n", name.c_str(), col.case_id.c_str(), col.witness,
                    rep.found ? (std::to_string(rep.angle_deg) + "°").c_str() : ("FAILED: " + rep.why).c_str());
    }
    write_json_file(a.witness_dir + "/" + name + ".json", w.dump(1));
  }
  return failures;
}

cases::WarpLimit parse_warp_limit(const std::string& s) {
  if (s == "full") return cases::WarpLimit::Full;
  if (s == "level-scaled") return cases::WarpLimit::LevelScaled;
  if (s == "forbid") return cases::WarpLimit::Forbid;
  if (s == "local-size") return cases::WarpLimit::LocalSize;
  throw InputError("--warp-limit must be full, level-scaled, local-size or forbid, got '" + s + "'");
}

std::string limit_note(cases::WarpLimit l) {
  switch (l) {
    case cases::WarpLimit::LevelScaled:
      return " Warp limit level-scaled: a vertex warps along an edge at least 2^j times its shortest edge only within (2^-j)*alpha "
             "(format 2 alpha_scale; the edge's other end keeps its own).";
    case cases::WarpLimit::LocalSize:
      return " Warp limit local-size: a vertex warps along any edge only within alpha times its local size b = (2/sqrt 3) x its "
             "shortest edge (the black edge of a BCC lattice with that red edge), rounded down to quarters of the edge (format 2 "
             "alpha_scale p/4; the edge's other end keeps its own; uniform BCC edges keep their whole alpha).";
    case cases::WarpLimit::Forbid:
      return " Warp limit forbid: a vertex never warps along an edge at least twice as long as its shortest edge.";
    case cases::WarpLimit::Full: break;
  }
  return "";
}

// The cut part's description: the grid's name, then what a full scheme on it holds.
std::string cut_description(const std::string& grid, bool uniform_bcc) {
  return "A full surface-graded scheme on " + grid + " (cases/surface_patches.hpp, format 3): " +
         (uniform_bcc ? "the uniform BCC region with the meshers' Parity-Rule table, and every class of the transition patch's core"
                      : "every class of the transition patch's core, the uniform ones included (no BCC region: no stuffed part),") +
         " whole (each vertex warped along every grid edge at it) and cut (every sign pattern with a + and a - vertex, its stencil's "
         "triangulations, cases/class_stencils.hpp).";
}

cases::DiagonalRule parse_diagonal_rule(const std::string& s) {
  if (s == "any") return cases::DiagonalRule::Any;
  if (s == "longer-cut-edge") return cases::DiagonalRule::LongerCutEdge;
  throw InputError("--stencils must be any or longer-cut-edge, got '" + s + "'");
}

cases::Scheme derive_scheme(const std::string& name, const std::string& limit_name, const std::string& stencils, bool clamp) {
  const cases::WarpLimit limit = parse_warp_limit(limit_name);
  cases::Patch patch;
  std::string uncut_description, grid;
  stuffing::GridFamily family = stuffing::GridFamily::RedGreen;
  int g = 0, st = 0;
  char tail = 0;
  if (name == "octree-transition") {
    patch = cases::octree_transition_patch();
    uncut_description = kUncutDescription[0];
    grid = "the thesis's octree grid (Fig. 3.23) graded on the surface";
  } else if (name == "red-green") {
    patch = cases::red_green_patch();
    uncut_description = kUncutDescription[1];
    grid = "the red-green refinement of the BCC lattice";
  } else if (std::sscanf(name.c_str(), "kuhn-bisection-g%d-s%d%c", &g, &st, &tail) == 2 && g >= 1 && g <= 6 && st >= 0 && st <= 3) {
    patch = cases::kuhn_bisection_patch(g, st);
    family = stuffing::GridFamily::Kuhn;
    uncut_description = kKuhnDescription;
    grid = "the Kuhn triangulation graded by longest-edge bisection (edges along (1,1,1) use alpha_short, all others alpha_long)";
  } else {
    throw InputError("--derive must be octree-transition, red-green or kuhn-bisection-gG-sS (G 1..6 generations, S 0..3 start), got '" + name + "'");
  }
  cases::Scheme s;
  if (!stencils.empty()) {
    if (limit != cases::WarpLimit::Full && limit != cases::WarpLimit::LocalSize) throw InputError("--stencils needs --warp-limit full or local-size");
    s = cases::cut_scheme(patch,
                          cut_description(grid, patch.uniform_bcc) + limit_note(limit) + " Diagonal rule: " + stencils + "." +
                              (clamp ? " Clamped edges: a cut closer than alpha to an end that does not warp is moved to alpha." : ""),
                          limit, parse_diagonal_rule(stencils), clamp);
    if (clamp) s.name += "-clamped";
  } else {
    s = cases::uncut_scheme(patch, uncut_description + limit_note(limit), limit);
  }
  if (limit != cases::WarpLimit::Full) s.name += "-" + limit_name;
  s.grid = family;
  return s;
}

void run(const SchemeArgs& a, Context& ctx) {
  if (a.file.empty() == a.derive.empty()) throw InputError("give a scheme FILE or --derive NAME (one of them)");
  if (!a.write_scheme.empty() && a.derive.empty()) throw InputError("--write-scheme needs --derive");
  if (a.warp_limit != "full" && a.derive.empty()) throw InputError("--warp-limit needs --derive");
  if (!a.stencils.empty() && a.derive.empty()) throw InputError("--stencils needs --derive");
  if (a.clamp && a.stencils.empty()) throw InputError("--clamp needs --stencils");
  const std::string scheme_file = a.search_stencils.empty() ? a.file : a.search_stencils;
  if (!a.witness_dir.empty() && scheme_file.empty()) throw InputError("--witness-dir needs a scheme FILE (or --search-stencils OUT) for the replay command");
  const cases::Scheme scheme = a.derive.empty() ? cases::read_scheme(a.file) : derive_scheme(a.derive, a.warp_limit, a.stencils, a.clamp);
  if (!a.write_scheme.empty()) {
    write_json_file(a.write_scheme, cases::scheme_json(scheme).dump(1));
    return;
  }
  if (!interval_self_test_passes(ctx)) return;
  const verifier::ProveOptions o = prove_options(a.tolerance, a.arith, a.precision, a.threads);
  cases::Scheme searched;  // with --search-stencils: the scheme proven below
  std::vector<std::pair<int, cases::RowSpec>> rows;
  if (a.alpha_long != 0 || a.alpha_short != 0) {
    if (!a.rows.empty()) throw InputError("give either --rows or --alpha-long/--alpha-short, not both");
    if (!(a.alpha_long > 0 && a.alpha_long <= 0.5 && a.alpha_short > 0 && a.alpha_short <= 0.5))
      throw InputError("--alpha-long and --alpha-short must both lie in (0, 0.5]");
    cases::RowSpec spec = cases::scheme_row_spec(scheme, 1);
    spec.alpha_long = a.alpha_long;
    spec.alpha_short = a.alpha_short;
    spec.ordered_warping = a.ordered;
    spec.double_sided = a.double_sided;
    rows.push_back({0, spec});
  } else {
    for (int r : a.rows.empty() ? scheme.rows : parse_rows(a.rows)) rows.push_back({r, cases::scheme_row_spec(scheme, r)});
  }
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json search_log = nullptr;
  if (!a.search_stencils.empty()) {
    std::vector<verifier::StencilSearchEntry> log;
    searched = verifier::search_stencils(scheme, rows, o, &log);
    write_json_file(a.search_stencils, cases::scheme_json(searched).dump(1));
    search_log = nlohmann::json::array();
    for (const auto& e : log)
      search_log.push_back({{"class", e.tag}, {"pattern", e.pattern}, {"alternatives", e.alternatives}, {"kept", e.kept}, {"worst_kept_score", e.worst_kept}, {"best_score", e.best}});
  }
  const cases::Scheme& proven = a.search_stencils.empty() ? scheme : searched;
  nlohmann::json j;
  j["generated_by"] = "certimesh prove scheme";
  if (!search_log.is_null()) j["stencil_search"] = search_log;
  j["scheme"] = scheme.name;
  j["description"] = scheme.description;
  j["tolerance_deg"] = o.tolerance_deg;
  j["arith"] = a.arith;
  j["precision_bits"] = o.mpfr_precision;
  if (scheme.has_stuffed) j["stencil_fingerprint"] = stuffing::StencilTable::standard().fingerprint_hex();
  j["toolchain"] = reports::toolchain_json();
  j["rows"] = nlohmann::json::array();
  int gaps = 0, replay_failures = 0;
  if (!a.witness_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.witness_dir, ec);
    if (ec) throw InputError(a.witness_dir + ": cannot create directory: " + ec.message());
  }
  for (const auto& [n, spec] : rows) {
    const auto r = verifier::prove_scheme_row(proven, n, spec, o);
    j["rows"].push_back(row_json(r));
    if (!a.witness_dir.empty()) replay_failures += write_witnesses(a, scheme_file, proven, n, spec, r.variants.front(), j["rows"].back());
    for (const auto& [name, v] : j["rows"].back()["variants"].items())
      for (const auto& [cn, col] : v["columns"].items()) gaps += witness_gap(col, a.tolerance);
  }
  if (rows.size() == 1) j["columns"] = j["rows"][0]["columns"];
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.json.empty()) write_json_file(a.json, j.dump(1));
  if (a.json != "-") {
    std::printf("scheme %s (%s backend, tolerance %g°): %.1f s\n", scheme.name.c_str(), a.arith.c_str(), a.tolerance, j["seconds"].get<double>());
    for (const auto& v : scheme.variants) {
      std::printf("\nvariant %s\n%4s %13s %13s %13s %13s %13s %13s %5s\n", v.name.c_str(), "row", "min dih", "max dih", "min plane", "max plane", "min exp", "max exp", "safe");
      for (const auto& r : j["rows"]) {
        std::printf("%4d", r["row"].get<int>());
        const auto& vr = r["variants"][v.name];
        for (int c = 0; c < verifier::kColumns; ++c) {
          const auto& col = vr["columns"][verifier::column_name(verifier::Column(c))];
          std::string s = col["bound"].is_null() ? "n/a" : reports::four(col["bound"].get<double>());
          if (col["attained_by"] != "stuffed") s += "*";
          std::printf(" %13s", s.c_str());
        }
        std::printf(" %5s\n", vr["safe"].get<bool>() ? "yes" : "no");
      }
    }
    std::printf("(*: attained by a whole background class, not by the stuffed part)\n");
  }
  ProofFailures failures;
  if (gaps) failures.push_back(std::to_string(gaps) + " bound(s) farther than the tolerance from their witness");
  if (replay_failures) failures.push_back(std::to_string(replay_failures) + " witness(es) not replayed by the surface-graded mesher within the tolerance");
  if (!a.check_against.empty())
    for (const auto& d : scheme_report_differences(j, nlohmann::json::parse(read_file(a.check_against)))) failures.push_back(d);
  finish_proof(ctx, failures);
}

}  // namespace

void add_scheme_prove_command(CLI::App& prove, Context& ctx) {
  auto a = std::make_shared<SchemeArgs>();
  CLI::App* c = prove.add_subcommand("scheme", "Prove the angle bounds of a cut-and-warp scheme (cases/schemes/*.json)");
  c->add_option("file", a->file, "The scheme (JSON, format certimesh-scheme/1, /2 or /3)");
  c->add_option("--derive", a->derive,
                "Instead of FILE: the uncut scheme of a surface-graded grid patch (octree-transition, red-green, kuhn-bisection-gG-sS)");
  c->add_option("--warp-limit", a->warp_limit, "With --derive: full, level-scaled, local-size (format 2 alpha_scale) or forbid (cases::WarpLimit)")
      ->capture_default_str();
  c->add_option("--stencils", a->stencils,
                 "With --derive: the full scheme with its cut part, diagonals by this rule: any or longer-cut-edge "
                 "(cases/class_stencils.hpp)");
  c->add_option("--write-scheme", a->write_scheme, "With --derive: write the derived scheme as JSON and stop");
  c->add_flag("--clamp", a->clamp, "With --stencils: clamped class edges (cuts on [alpha, 1 - alpha], cases/scheme.hpp)");
  c->add_option("--search-stencils", a->search_stencils,
                 "Choose each cut class's stencils with the prover in the loop (verifier/stencil_search.hpp) for the rows proven, write "
                 "that scheme here, then prove it");
  c->add_option("--rows", a->rows, "Rows of Table 3.1 (default: the scheme's rows): all, or a list like 1,3,5-7");
  c->add_option("--alpha-long", a->alpha_long, "Prove this α_long (with --alpha-short) instead of Table 3.1 rows");
  c->add_option("--alpha-short", a->alpha_short, "Prove this α_short (with --alpha-long)");
  c->add_flag("--ordered", a->ordered, "With --alpha-*: ordered warping");
  c->add_flag("--double-sided", a->double_sided, "With --alpha-*: double-sided (keep quadruple-zero tetrahedra)");
  c->add_option("--tolerance", a->tolerance, "Branch-and-bound tolerance in degrees")->capture_default_str();
  c->add_option("--arith", a->arith, "Interval backend: double (Boost.Interval) or mpfr")->capture_default_str();
  c->add_option("--precision", a->precision, "MPFR precision in bits (mpfr backend, and witnesses)")->capture_default_str();
  c->add_option("--threads", a->threads, "Threads (0: all cores)")->capture_default_str();
  c->add_option("--json", a->json, "Write the proof as JSON ('-' for stdout)");
  c->add_option("--witness-dir", a->witness_dir,
                 "Write each column a whole class attains as a surface-graded lattice configuration (stuff --graded-surface --lattice-config) "
                 "into this directory and replay it through that mesher");
  c->add_option("--check-against", a->check_against, "Exit 1 if a bound or fingerprint differs from this reference JSON");
  c->callback([a, &ctx]() { run(*a, ctx); });
}

}  // namespace certimesh::app
