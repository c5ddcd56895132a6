// certimesh search-alpha: search α_long × α_short for the best proven bound of one column,
// with a certificate that no α of the region does better (verifier/alpha/search.hpp).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.hpp"
#include "app/prove_common.hpp"
#include "geometry/errors.hpp"
#include "geometry/parse_number.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "reports/alpha_pareto_plot.hpp"
#include "parallel/session.hpp"
#include "reports/table32_report.hpp"
#include "verifier/alpha/pareto.hpp"
#include "verifier/alpha/search.hpp"

namespace certimesh::app {
namespace {

using verifier::Column;
using verifier::alpha::Constraint;

struct SearchArgs {
  std::string objective, pareto, box = "0,0.5,0,0.5", budget, json, markdown, plot;
  std::vector<std::string> constraints, plot_with, seeds;
  bool safe = false, ordered = false, double_sided = false, graded = false;
  double tolerance = 1e-5, gap = 0.01;
  int threads = 0;
  int pareto_steps = 5;
};

Column parse_column(const std::string& s) {
  for (int c = 0; c < verifier::kColumns; ++c)
    if (s == verifier::column_name(Column(c))) return Column(c);
  throw InputError("unknown column '" + s + "' (min_dihedral, max_dihedral, min_plane, max_plane, min_exposed_plane, max_exposed_plane)");
}

double parse_number(const std::string& s, const std::string& what) {
  const std::optional<double> v = parse_double(s);
  if (!v || !std::isfinite(*v)) throw InputError("bad number '" + s + "' in " + what);
  return *v;
}

Constraint parse_constraint(const std::string& s) {
  for (const char* op : {"<=", ">="}) {
    const size_t at = s.find(op);
    if (at == std::string::npos) continue;
    Constraint c;
    c.column = parse_column(s.substr(0, at));
    c.at_most = op[0] == '<';
    c.value = parse_number(s.substr(at + 2), "--constraint " + s);
    return c;
  }
  throw InputError("bad constraint '" + s + "' (COLUMN<=X or COLUMN>=X)");
}

verifier::alpha::AlphaBox parse_box(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');) v.push_back(parse_number(part, "--box " + s));
  if (v.size() != 4) throw InputError("--box takes L0,L1,S0,S1 (four numbers), got '" + s + "'");
  for (double x : v)
    if (x < 0 || x > 0.5) throw InputError("--box " + s + ": α must lie in (0, 1/2]");
  if (v[0] > v[1] || v[2] > v[3]) throw InputError("--box " + s + " is empty");
  if (v[1] == 0 || v[3] == 0) throw InputError("--box " + s + " has no α > 0");
  return {{v[0], v[2]}, {v[1], v[3]}};
}

// "N" proofs or "Ns" seconds.
void parse_budget(const std::string& s, verifier::alpha::SearchOptions& o) {
  if (s.empty()) return;
  const bool seconds = s.back() == 's';
  const double v = parse_number(seconds ? s.substr(0, s.size() - 1) : s, "--budget " + s);
  if (!(v > 0)) throw InputError("--budget must be > 0");
  if (seconds) o.max_seconds = v;
  else o.max_proofs = int64_t(v);
}

std::string fixed4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

nlohmann::json column_json(const verifier::ColumnResult& c) {
  if (!c.bounded) return {{"bounded", false}};
  return {{"bounded", true}, {"bound", c.bound}, {"witness", c.witness}, {"case", c.case_id}, {"angle", c.angle}};
}

nlohmann::json point_json(const verifier::alpha::PointProof& p) {
  nlohmann::json j{{"alpha", {p.alpha[0], p.alpha[1]}}, {"safe", p.result.safety.safe}, {"approaches_degenerate", p.result.safety.approaches_degenerate}, {"feasible", p.feasible}};
  for (int c = 0; c < verifier::kColumns; ++c) j[verifier::column_name(Column(c))] = column_json(p.result.column[c]);
  return j;
}

// The options shared by a single search and a front (objective and constraints aside).
verifier::alpha::SearchOptions base_options(const SearchArgs& a) {
  if (!(a.tolerance > 0 && a.tolerance <= 1)) throw InputError("--tolerance must be in (0, 1]");
  if (!(a.gap > 0 && a.gap <= 10)) throw InputError("--gap must be in (0, 10]");
  if (a.threads < 0) throw InputError("--threads must be ≥ 0");
  verifier::alpha::SearchOptions o;
  o.setting.safe = a.safe;
  o.setting.ordered_warping = a.ordered;
  o.setting.double_sided = a.double_sided;
  o.setting.graded = a.graded;
  o.region = parse_box(a.box);
  o.tolerance_deg = a.tolerance;
  o.gap_deg = a.gap;
  o.threads = a.threads;
  parse_budget(a.budget, o);
  if (isatty(STDERR_FILENO) && parallel::is_root())
    o.progress = [](const verifier::alpha::SearchProgress& p) {
      std::fprintf(stderr, "\r%lld screens, %lld open boxes, %lld witnesses, best %s, no α beats %s, %.0f s   ", (long long)p.screens,
                   (long long)p.open_boxes, (long long)p.witnesses, p.found ? fixed4(p.best).c_str() : "-", fixed4(p.bound).c_str(), p.seconds);
    };
  return o;
}

void run_pareto(const SearchArgs& a, Context& ctx);

void run(const SearchArgs& a, Context& ctx) {
  if (!a.pareto.empty()) return run_pareto(a, ctx);
  if (!a.plot.empty() || !a.plot_with.empty()) throw InputError("--plot and --plot-with need --pareto COLUMN,COLUMN");
  if (a.objective.empty()) throw InputError("--objective COLUMN (or --pareto COLUMN,COLUMN) is required");
  verifier::alpha::SearchOptions o = base_options(a);
  o.objective = parse_column(a.objective);
  for (const auto& c : a.constraints) o.constraints.push_back(parse_constraint(c));
  const verifier::alpha::SearchResult r = verifier::alpha::search_alpha(o);
  if (o.progress) std::fprintf(stderr, "\n");
  // Every rank holds the same result; the root alone reports it (parallel/session.hpp).
  if (!parallel::is_root()) return;

  nlohmann::json j{{"setting", o.setting.str()},
                   {"objective", verifier::column_name(o.objective)},
                   {"sense", verifier::alpha::is_min_column(o.objective) ? "maximize" : "minimize"},
                   {"region", o.region.str()},
                   {"tolerance_deg", o.tolerance_deg},
                   {"gap_target_deg", o.gap_deg}};
  j["constraints"] = nlohmann::json::array();
  for (const auto& c : o.constraints) j["constraints"].push_back(c.str());
  j["found"] = r.found;
  if (r.found) {
    j["best_value"] = r.best_value;
    j["best_alpha"] = {r.best.alpha[0], r.best.alpha[1]};
    j["best"] = point_json(r.best);
  }
  j["global"] = {{"region", o.region.str()},
                 {"no_alpha_beats", std::isfinite(r.no_alpha_beats) ? nlohmann::json(r.no_alpha_beats) : nlohmann::json(nullptr)},
                 {"gap", std::isfinite(r.gap) ? nlohmann::json(r.gap) : nlohmann::json(nullptr)},
                 {"complete", r.complete},
                 {"closed_boxes", r.closed_boxes},
                 {"open_boxes", r.open_boxes},
                 {"unsafe_boxes", r.unsafe_boxes},
                 {"infeasible_boxes", r.infeasible_boxes},
                 {"flat_boxes", r.flat_boxes},
                 {"witness_splits", r.witness_splits}};
  j["global"]["worst_open"] = nlohmann::json::array();  // what keeps it from closing: box and its bound U (degrees)
  for (const auto& [box, u] : r.worst_open)
    j["global"]["worst_open"].push_back({{"box", box.str()}, {"bound", std::isfinite(u) ? nlohmann::json(verifier::alpha::score_sign(o.objective) * u) : nlohmann::json(nullptr)}});
  j["screens"] = r.screens;
  j["point_proofs"] = r.point_proofs;
  j["witnesses"] = r.witnesses;
  j["proven"] = nlohmann::json::array();
  for (const auto& p : r.proven) j["proven"].push_back(point_json(p));
  if (!a.json.empty()) write_json_file(a.json, j.dump(1));
  const std::string sense = verifier::alpha::is_min_column(o.objective) ? "above" : "below";
  std::ostringstream md;
  md << "search-alpha: " << verifier::column_name(o.objective) << " (" << j["sense"].get<std::string>() << "), " << o.setting.str() << ", region "
     << o.region.str() << "\n\n";
  if (r.found)
    md << "- best proven: " << fixed4(r.best_value) << "° at α = (" << verifier::alpha::shortest(r.best.alpha[0]) << ", "
       << verifier::alpha::shortest(r.best.alpha[1]) << "), witness " << r.best.result.column[int(o.objective)].case_id << "\n";
  else
    md << "- no feasible α proven\n";
  if (std::isfinite(r.no_alpha_beats))
    md << "- no α of the region gives a bound " << sense << " " << fixed4(r.no_alpha_beats) << "° (gap " << fixed4(r.gap) << "°"
       << (r.complete ? "" : ", search stopped before every box was closed") << ")\n";
  md << "- " << r.screens << " screens, " << r.point_proofs << " point proofs at " << o.tolerance_deg << "°, " << r.witnesses << " witnesses, "
     << r.closed_boxes << " boxes closed, " << r.unsafe_boxes << " unsafe, " << r.infeasible_boxes << " infeasible, " << r.flat_boxes << " flat, " << r.open_boxes << " open, " << r.witness_splits << " split by witnesses alone\n";
  if (!a.markdown.empty()) write_text_file(a.markdown, md.str());
  if (a.json != "-" && a.markdown != "-") std::printf("%s(%.1f s)\n", md.str().c_str(), r.seconds);
  finish_proof(ctx, r.found ? ProofFailures{} : ProofFailures{"search-alpha: no feasible α was proven in the region"});
}

nlohmann::json optional_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// --pareto A,B: the proven front of A against B (verifier/alpha/pareto.hpp), the thesis's
// rows of this setting proven at their α for comparison, and the plot.
void run_pareto(const SearchArgs& a, Context& ctx) {
  if (!a.objective.empty()) throw InputError("give either --objective or --pareto, not both");
  const size_t comma = a.pareto.find(',');
  if (comma == std::string::npos) throw InputError("--pareto takes COLUMN,COLUMN, got '" + a.pareto + "'");
  verifier::alpha::ParetoOptions po;
  po.first = parse_column(a.pareto.substr(0, comma));
  po.second = parse_column(a.pareto.substr(comma + 1));
  po.steps = a.pareto_steps;
  for (const auto& f : a.plot_with)
    if (f == a.plot) throw InputError("--plot-with " + f + " is the --plot file itself");
  std::vector<nlohmann::json> overlays;  // read before the search: bad input fails fast
  for (const auto& f : a.plot_with) {
    try {
      overlays.push_back(nlohmann::json::parse(read_file(f)));
      if (!overlays.back().contains("front")) throw InputError(f + ": not the JSON of search-alpha --pareto");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(f + ": not JSON (" + e.what() + ")");
    }
  }
  po.base = base_options(a);
  for (const auto& c : a.constraints) po.base.constraints.push_back(parse_constraint(c));
  // Seeds: the thesis's rows optimized under this setting (Table 3.1's flags) whose α lies in
  // the region, then --seed's; the rows are reported from their seed proofs.
  std::vector<int> rows;
  for (int row = 1; row <= stuffing::kThesisAlphaRows; ++row) {
    const auto& t = stuffing::alpha_row(row);
    const auto& st = po.base.setting;
    if (t.safe != st.safe || t.ordered_warping != st.ordered_warping || t.double_sided != st.double_sided) continue;
    if (!po.base.region.contains(t.alpha_long, t.alpha_short)) continue;
    rows.push_back(row);
    po.seeds.push_back({t.alpha_long, t.alpha_short});
  }
  for (const auto& sd : a.seeds) {
    const size_t at = sd.find(',');
    if (at == std::string::npos) throw InputError("--seed takes L,S (α_long,α_short), got '" + sd + "'");
    po.seeds.push_back({parse_number(sd.substr(0, at), "--seed " + sd), parse_number(sd.substr(at + 1), "--seed " + sd)});
  }
  const verifier::alpha::ParetoResult r = verifier::alpha::pareto_front(po);
  if (po.base.progress) std::fprintf(stderr, "\n");
  const std::string c1 = verifier::column_name(po.first), c2 = verifier::column_name(po.second);
  nlohmann::json j{{"pareto", {c1, c2}},
                   {"setting", po.base.setting.str()},
                   {"region", po.base.region.str()},
                   {"tolerance_deg", po.base.tolerance_deg},
                   {"gap_target_deg", po.base.gap_deg},
                   {"budget_per_search", a.budget.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.budget)},
                   {"point_proofs", r.point_proofs},
                   {"screens", r.screens},
                   {"reused_screens", r.reused_screens},
                   {"reused_point_proofs", r.reused_point_proofs}};
  j["seeds"] = nlohmann::json::array();
  for (const auto& p : r.seeds) j["seeds"].push_back(point_json(p));
  j["front"] = nlohmann::json::array();
  for (const auto& p : r.front)
    j["front"].push_back({{"alpha", {p.alpha[0], p.alpha[1]}}, {"first", p.result.column[int(po.first)].bound},
                          {"second", p.result.column[int(po.second)].bound}, {"point", point_json(p)}});
  j["steps"] = nlohmann::json::array();
  for (const auto& st : r.steps) {
    const auto& sr = st.search;
    nlohmann::json js{{"optimized", verifier::column_name(st.optimized)},
                      {"constraint", st.constrained ? nlohmann::json({{"column", verifier::column_name(st.constraint.column)},
                                                                      {"at_most", st.constraint.at_most},
                                                                      {"value", st.constraint.value},
                                                                      {"text", st.constraint.str()}})
                                                    : nlohmann::json(nullptr)},
                      {"found", sr.found},
                      {"no_alpha_beats", optional_number(sr.no_alpha_beats)},
                      {"gap", optional_number(sr.gap)},
                      {"complete", sr.complete},
                      {"screens", sr.screens},
                      {"open_boxes", sr.open_boxes}};
    if (sr.found) {
      js["best_value"] = sr.best_value;
      js["best_alpha"] = {sr.best.alpha[0], sr.best.alpha[1]};
    }
    j["steps"].push_back(js);
  }
  // The thesis's rows optimized under this setting, proven at their α (the first seeds).
  j["thesis_rows"] = nlohmann::json::array();
  for (size_t i = 0; i < rows.size(); ++i) {
    const verifier::RowResult& pr = r.seeds[i].result;
    const auto value = [&](Column c) { return pr.column[int(c)].bounded ? nlohmann::json(pr.column[int(c)].bound) : nlohmann::json(nullptr); };
    j["thesis_rows"].push_back({{"row", rows[i]}, {"alpha", {r.seeds[i].alpha[0], r.seeds[i].alpha[1]}}, {"first", value(po.first)}, {"second", value(po.second)}});
  }
  if (!a.json.empty()) write_json_file(a.json, j.dump(1));
  if (!a.plot.empty()) {
    overlays.insert(overlays.begin(), j);
    write_text_file(a.plot, reports::pareto_svg(overlays));
  }
  std::ostringstream md;
  md << "search-alpha --pareto " << c1 << "," << c2 << ": " << po.base.setting.str() << ", region " << po.base.region.str() << "\n\n";
  md << "| α_long | α_short | " << c1 << " | " << c2 << " |\n|---:|---:|---:|---:|\n";
  for (const auto& p : r.front)
    md << "| " << verifier::alpha::shortest(p.alpha[0]) << " | " << verifier::alpha::shortest(p.alpha[1]) << " | "
       << fixed4(p.result.column[int(po.first)].bound) << " | " << fixed4(p.result.column[int(po.second)].bound) << " |\n";
  md << "\ncertificate (no α of the region beyond):\n";
  for (const auto& st : r.steps) {
    md << "- " << verifier::column_name(st.optimized) << (st.constrained ? " with " + st.constraint.str() : std::string(" alone")) << ": no α beats "
       << (std::isfinite(st.search.no_alpha_beats) ? fixed4(st.search.no_alpha_beats) : std::string("-")) << "°"
       << (st.search.found ? ", best proven " + fixed4(st.search.best_value) + "°" : std::string(", no feasible α proven"))
       << (st.search.complete ? "" : " (stopped before every box was closed)") << "\n";
  }
  if (!a.markdown.empty()) write_text_file(a.markdown, md.str());
  if (a.json != "-" && a.markdown != "-") std::printf("%s(%.1f s)\n", md.str().c_str(), r.seconds);
  finish_proof(ctx, r.front.empty() ? ProofFailures{"search-alpha --pareto: no feasible α was proven in the region"} : ProofFailures{});
}

}  // namespace

void add_search_alpha_command(CLI::App& app, Context& ctx) {
  auto a = std::make_shared<SearchArgs>();
  CLI::App* c = app.add_subcommand("search-alpha", "Search α_long × α_short for the best proven bound, with a certificate that no α does better");
  c->add_option("--objective", a->objective, "Column to optimize: min_* maximized, max_* minimized");
  c->add_option("--constraint", a->constraints, "COLUMN<=X or COLUMN>=X on a proven bound (repeatable)");
  c->add_option("--pareto", a->pareto,
                "A,B: the proven front of A against B (A optimized under a sweep of constraints on B; every point proven, with a certificate)");
  c->add_option("--pareto-steps", a->pareto_steps, "Constraint thresholds on B between the two single-objective ends (default 5)");
  c->add_option("--seed", a->seeds,
                "L,S: an α every search of the front screens first (repeatable; the thesis's rows of the setting in the box are always seeds)");
  c->add_flag("--safe", a->safe, "Only α for which no BCC tetrahedron can invert");
  c->add_flag("--ordered-warping", a->ordered, "Ordered warping (§3.1.3)");
  c->add_flag("--double-sided", a->double_sided, "Quadruple-zero tetrahedra are output (double-sided meshes)");
  c->add_flag("--graded", a->graded, "The graded table with the diagonal extra octants");
  c->add_option("--box", a->box, "L0,L1,S0,S1: the α_long × α_short region (default 0,0.5,0,0.5: all of (0, 1/2]^2)");
  c->add_option("--tolerance", a->tolerance, "Tolerance of the reported points' proofs in degrees (default 1e-5, as prove table-3.2)");
  c->add_option("--gap", a->gap, "Target gap of the certificate in degrees (default 0.01)");
  c->add_option("--budget", a->budget, "N proofs, or Ns seconds (the certificate then covers the boxes left open); with --pareto, per search");
  c->add_option("--threads", a->threads, "Threads (0: all cores)");
  c->add_option("--json", a->json, "Write the result as JSON ('-' for stdout)");
  c->add_option("--markdown", a->markdown, "Write a Markdown summary ('-' for stdout)");
  c->add_option("--plot", a->plot, "FILE.svg: plot the front (with --pareto)");
  c->add_option("--plot-with", a->plot_with, "JSON of an earlier --pareto run to draw in the same plot (repeatable)");
  c->callback([a, &ctx]() { run(*a, ctx); });
}

}  // namespace certimesh::app
