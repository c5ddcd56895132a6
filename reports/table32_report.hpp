// Reports of the Table 3.2 proof: JSON (the machine-readable reference CI compares) and
// Markdown (the table as the thesis prints it, with ours beside it).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "verifier/table32_prover.hpp"

namespace certimesh::reports {

// A proven bound rounded outward to 4 decimals: lower bounds down, upper bounds up.
std::string outward4(double bound, bool lower);

struct Table32Meta {
  double tolerance_deg = 1e-4;
  std::string arith = "double";
  int precision = 53;
  std::string stencil_fingerprint;
  double seconds = 0;
};

// v to 4 decimals, as the thesis prints its tables.
std::string four(double v);
// A column's proven bound as the tables print it (outward to 4 decimals), or "n/a".
std::string bound_cell(const verifier::ColumnResult& col, int column);
// |witness − bound| of a bounded column, in degrees.
double witness_gap_deg(const verifier::ColumnResult& col);
// A loose entry: bounded, but some subproblem reached the box budget (or the minimum box
// width) and was bounded by its own enclosure, so the tolerance is not shown; the bound is
// still proven. The reports mark it (JSON "warning", Markdown ‡ and a footnote).
bool is_loose(const verifier::ColumnResult& col);
inline constexpr const char* kLooseWarning =
    "a subproblem reached the box budget or the minimum box width and was bounded by its own enclosure: the bound is proven, but it is "
    "not shown to be within the tolerance of the extremum; only its gap to the witness is known.";
// " ‡" for a loose entry, else "".
std::string loose_mark(const verifier::ColumnResult& col);
// The Markdown footnote naming each loose entry ("row 8 max_exposed_plane") and its gap; "" if none.
std::string loose_footnote(const std::vector<std::pair<std::string, const verifier::ColumnResult*>>& entries);
// Does the proven bound, printed to 4 decimals, equal the published value (NaN: n/a)?
bool matches_published(const verifier::ColumnResult& col, int column, double published);
// A row's α, ordering and sidedness.
nlohmann::json row_spec_json(int row, const cases::RowSpec& spec);

// The header fields every Table 3.2 report carries (table, tool, backend, toolchain).
nlohmann::json table32_meta_json(const Table32Meta& meta, const std::string& table, const std::string& generated_by);
// One proven column: bound (outward to 4 decimals), witness, case, boxes; or why unbounded.
nlohmann::json column_json(const verifier::ColumnResult& col, int column);

nlohmann::json table32_json(const std::vector<verifier::RowResult>& rows, const Table32Meta& meta);
std::string table32_markdown(const std::vector<verifier::RowResult>& rows, const Table32Meta& meta);

// The compiler, flags and library versions this binary was built with.
nlohmann::json toolchain_json();

}  // namespace certimesh::reports
