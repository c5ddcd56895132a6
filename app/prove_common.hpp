// Shared by the `prove` subcommands: row lists, files, prover options.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/commands.hpp"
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
};
void add_prove_common_options(CLI::App* c, ProveCommonArgs& a, const std::string& published_what);

// The interval self-test; on failure says so on stderr, sets exit code 1 and returns false.
bool interval_self_test_passes(Context& ctx);
// The report header of a proof run that took `seconds`.
reports::Table32Meta table32_meta(const ProveCommonArgs& a, const verifier::ProveOptions& o, double seconds);
// Is this column's bound (JSON as the reports write it) farther than the tolerance from its
// witness? Each bound must sit within one tolerance of an attained angle.
bool witness_gap(const nlohmann::json& column, double tolerance);
// The row of `ref["rows"]` with the same row number as `row`, or null.
const nlohmann::json* reference_row(const nlohmann::json& ref, const nlohmann::json& row);

// "all" or a list like "1,3,5-7" of Table 3.1 rows; throws InputError otherwise.
std::vector<int> parse_rows(const std::string& s);
// The whole file; throws InputError if it cannot be opened.
std::string read_file(const std::string& path);
// Validated options (tolerance in (0,1]°, backend double|mpfr, precision 53..4096 bits);
// progress on stderr only when it is a terminal, and only on the root rank.
verifier::ProveOptions prove_options(double tolerance, const std::string& arith, int precision, int threads);

}  // namespace certimesh::app
