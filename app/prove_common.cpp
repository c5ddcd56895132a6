#include "app/prove_common.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "geometry/errors.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/stencil_table.hpp"
#include "parallel/session.hpp"
#include "verifier/interval/self_test.hpp"

namespace certimesh::app {

std::vector<int> parse_rows(const std::string& s, int last) {
  std::vector<int> rows;
  if (s == "all") {
    for (int r = 1; r <= last; ++r) rows.push_back(r);
    return rows;
  }
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto dash = item.find('-');
    try {
      const int a = std::stoi(item.substr(0, dash)), b = dash == std::string::npos ? a : std::stoi(item.substr(dash + 1));
      for (int r = a; r <= b; ++r) {
        stuffing::alpha_row(r);  // validates
        if (r > last) throw InputError("--rows: row " + std::to_string(r) + " is certimesh's, not Table 3.1's (1.." + std::to_string(last) + " here)");
        rows.push_back(r);
      }
    } catch (const std::invalid_argument&) {
      throw InputError("--rows: '" + item + "' is not a row number or range (e.g. 1,3,5-7 or all)");
    }
  }
  if (rows.empty()) throw InputError("--rows: no rows given");
  return rows;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void finish_proof(Context& ctx, const ProofFailures& failures) {
  for (const auto& line : failures) std::fprintf(stderr, "certimesh: %s\n", line.c_str());
  if (!failures.empty()) ctx.exit_code = 1;
}

void note_loose(const nlohmann::json& column, const std::string& where, std::vector<std::string>& loose) {
  if (column["bound"].is_null() || column["tolerance_met"].get<bool>()) return;
  char gap[64];
  std::snprintf(gap, sizeof gap, "%.3g", column["witness_gap_deg"].get<double>());
  loose.push_back(where + ": loose (a subproblem reached the box budget or the minimum width), bound " + column["bound"].dump() +
                  " proven but the tolerance is not shown; gap |witness - bound| = " + gap + "°");
}

ProofFailures table32_failures(const ProveCommonArgs& a, int gaps, int mismatches, const std::string& published_what,
                               const std::vector<std::string>& reference_diff, const std::vector<std::string>& loose) {
  ProofFailures f;
  for (const auto& l : loose) {
    if (a.strict) f.push_back(l + " (--strict)");
    else std::fprintf(stderr, "certimesh: warning: %s\n", l.c_str());
  }
  if (gaps) f.push_back(std::to_string(gaps) + " bounds are not within the tolerance of their witness");
  if (a.check_published && mismatches) f.push_back(std::to_string(mismatches) + " entries differ from " + published_what);
  for (const auto& d : reference_diff) f.push_back("differs from " + a.check_against + ": " + d);
  return f;
}

bool interval_self_test_passes(Context& ctx) {
  std::string why;
  if (verifier::interval_self_test(&why)) return true;
  finish_proof(ctx, {"the interval self-test failed (" + why + "): refusing to prove anything on this build"});
  return false;
}

reports::Table32Meta table32_meta(const ProveCommonArgs& a, const verifier::ProveOptions& o, double seconds) {
  reports::Table32Meta meta;
  meta.tolerance_deg = a.tolerance;
  meta.arith = a.arith;
  meta.precision = o.backend == verifier::Backend::Mpfr ? a.precision : 53;
  meta.stencil_fingerprint = stuffing::StencilTable::standard().fingerprint_hex();
  meta.seconds = seconds;
  return meta;
}

bool witness_gap(const nlohmann::json& column, double tolerance) {
  // Plus the rounding of the two doubles.
  return !column["bound"].is_null() && std::fabs(column["witness"].get<double>() - column["bound_full"].get<double>()) > tolerance * (1 + 1e-6);
}

void certificate_written(const std::string& path, size_t bytes, bool stdout_is_report) {
  std::fprintf(stdout_is_report ? stderr : stdout, "certificate: %s (%zu bytes); check it with certimesh-check %s\n", path.c_str(), bytes, path.c_str());
}

const nlohmann::json* reference_row(const nlohmann::json& ref, const nlohmann::json& row) {
  for (const auto& x : ref["rows"])
    if (x["row"] == row["row"]) return &x;
  return nullptr;
}

namespace {
// Appends "<prefix><label>: ..." to `diff` if the field differs between `now` and `ref`.
void compare_field(const nlohmann::json& now, const nlohmann::json& ref, const ReportField& f, const std::string& prefix, std::vector<std::string>& diff) {
  const bool in_now = now.contains(f.where), in_ref = ref.contains(f.where);
  if (in_now != in_ref) diff.push_back(prefix + f.label + ": in " + (in_now ? "this run" : "the reference") + " only");
  else if (in_now && now[f.where] != ref[f.where]) diff.push_back(prefix + f.label + ": " + now[f.where].dump() + " != reference " + ref[f.where].dump());
}
}  // namespace

std::vector<std::string> reference_differences(const nlohmann::json& now, const nlohmann::json& ref, const std::vector<ReportField>& top,
                                               const std::function<std::vector<ReportField>(const nlohmann::json& row)>& row_fields) {
  std::vector<std::string> diff;
  for (const auto& f : top) compare_field(now, ref, f, "", diff);
  for (const auto& r : now["rows"]) {
    const std::string row = "row " + r["row"].dump();
    const nlohmann::json* it = reference_row(ref, r);
    if (!it) diff.push_back(row + ": not in the reference");
    else
      for (const auto& f : row_fields(r)) compare_field(r, *it, f, row + " ", diff);
  }
  return diff;
}

void add_prove_common_options(CLI::App* c, ProveCommonArgs& a, const std::string& published_what) {
  c->add_option("--rows", a.rows, "Rows of Table 3.1: all, or a list like 1,3,5-7")->capture_default_str();
  c->add_option("--tolerance", a.tolerance, "Branch-and-bound tolerance in degrees")->capture_default_str();
  c->add_option("--arith", a.arith, "Interval backend: double (Boost.Interval) or mpfr")->capture_default_str();
  c->add_option("--precision", a.precision, "MPFR precision in bits (mpfr backend, and witnesses)")->capture_default_str();
  c->add_option("--threads", a.threads, "Threads per process (0: all cores, shared by the MPI ranks on a host)")->capture_default_str();
  c->add_option("--json", a.json, "Write the proof as JSON ('-' for stdout)");
  c->add_option("--markdown", a.markdown, "Write the table and witnesses as Markdown ('-' for stdout)");
  c->add_option("--check-against", a.check_against, "Exit 1 if a bound or fingerprint differs from this reference JSON");
  c->add_flag("--check-published", a.check_published, "Exit 1 if an entry differs from " + published_what);
  c->add_flag("--strict", a.strict, "Exit 1 if an entry is loose (a subproblem reached the box budget: the tolerance is not shown)");
}

verifier::ProveOptions prove_options(double tolerance, const std::string& arith, int precision, int threads) {
  if (!(tolerance > 0) || tolerance > 1) throw InputError("--tolerance must lie in (0, 1] degrees");
  verifier::ProveOptions o;
  o.tolerance_deg = tolerance;
  if (arith == "double") o.backend = verifier::Backend::Double;
  else if (arith == "mpfr") o.backend = verifier::Backend::Mpfr;
  else throw InputError("--arith must be double or mpfr, got '" + arith + "'");
  if (precision < 53 || precision > 4096) throw InputError("--precision must lie in [53, 4096] bits");
  o.mpfr_precision = precision;
  o.threads = threads;
  o.progress = isatty(STDERR_FILENO) != 0 && parallel::is_root();
  return o;
}

}  // namespace certimesh::app
