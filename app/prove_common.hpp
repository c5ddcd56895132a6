// Shared by the `prove` subcommands: row lists, files, prover options.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "reports/table32_report.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::app {

// The options every Table 3.2 proof takes.
struct ProveCommonArgs {
  std::string rows = "all";
  double tolerance = 1e-4;
  std::string arith = "double";
  int precision = 128;
  int threads = 0;
  std::string json, markdown, check_against;
  bool check_published = false;
  bool strict = false;  // a loose entry (tolerance not shown) is a failure, not only a warning
};
void add_prove_common_options(CLI::App* c, ProveCommonArgs& a, const std::string& published_what);

// What a prove command found wrong, one line per failure; empty when the statement is
// proven and every check asked for holds.
using ProofFailures = std::vector<std::string>;
// How every prove command ends: each failure as one line on stderr ("certimesh: <line>"),
// and exit code 1 if there is one. (Bad input never gets here: it is an InputError, exit 2.)
void finish_proof(Context& ctx, const ProofFailures& failures);
// The checks both Table 3.2 proofs (uniform and graded) end with: `gaps` bounds farther than
// the tolerance from their witness; with --check-published, `mismatches` entries that differ
// from `published_what`; with --check-against, every line of `reference_diff`.
// `loose` names each loose entry (see reports::is_loose) with its gap: each is a warning on
// stderr, and a failure under --strict.
ProofFailures table32_failures(const ProveCommonArgs& a, int gaps, int mismatches, const std::string& published_what,
                               const std::vector<std::string>& reference_diff, const std::vector<std::string>& loose);
// If this column (JSON as the reports write it) is loose, appends "<where>: ... gap ..." to `loose`.
void note_loose(const nlohmann::json& column, const std::string& where, std::vector<std::string>& loose);

// The interval self-test; on failure says so on stderr, sets exit code 1 and returns false.
bool interval_self_test_passes(Context& ctx);
// The report header of a proof run that took `seconds`.
reports::Table32Meta table32_meta(const ProveCommonArgs& a, const verifier::ProveOptions& o, double seconds);
// Is this column's bound (JSON as the reports write it) farther than the tolerance from its
// witness? Each bound must sit within one tolerance of an attained angle.
bool witness_gap(const nlohmann::json& column, double tolerance);
// The row of `ref["rows"]` with the same row number as `row`, or null.
const nlohmann::json* reference_row(const nlohmann::json& ref, const nlohmann::json& row);

// One compared entry of a proof report: what the message calls it, and where it is (a JSON
// pointer into the report, or into one row of it).
struct ReportField {
  std::string label;
  nlohmann::json::json_pointer where;
};
// Where a proof report differs from a reference report of the same command (--check-against):
// the fields `top` of the whole report, then for each row of `now["rows"]` (matched to the
// reference's by its "row" number) the fields `row_fields(row)`. A field present in only one of
// the two is a difference; so is a row the reference lacks. One line per difference, e.g.
// "row 1 min_dihedral bound: 8.9716 != reference 9.5"; empty when identical.
std::vector<std::string> reference_differences(const nlohmann::json& now, const nlohmann::json& ref, const std::vector<ReportField>& top,
                                               const std::function<std::vector<ReportField>(const nlohmann::json& row)>& row_fields);

// Says on stdout (stderr when stdout carries a report) where a certificate of `bytes` went.
void certificate_written(const std::string& path, size_t bytes, bool stdout_is_report);

// "all" or a list like "1,3,5-7" of rows 1..last of the α table (default: every row, the
// thesis's 1–13 and certimesh's from 14; stuffing::kThesisAlphaRows for statements about the
// thesis's rows only); throws InputError otherwise.
std::vector<int> parse_rows(const std::string& s, int last = stuffing::kAlphaRows);
// The whole file; throws InputError if it cannot be opened.
std::string read_file(const std::string& path);
// Validated options (tolerance in (0,1]°, backend double|mpfr, precision 53..4096 bits);
// progress on stderr only when it is a terminal, and only on the root rank.
verifier::ProveOptions prove_options(double tolerance, const std::string& arith, int precision, int threads);

}  // namespace certimesh::app
