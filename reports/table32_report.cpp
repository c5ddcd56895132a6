#include "reports/table32_report.hpp"

#include <boost/version.hpp>
#include <cmath>
#include <cstdio>
#include <mpfr.h>
#include <sstream>

#include "meshers/stuffing/alpha_table.hpp"

namespace certimesh::reports {
namespace {

double published(int row, int column) { return stuffing::column_bound(stuffing::published_bounds(row), column); }

bool is_lower(int column) { return column % 2 == 0; }

}  // namespace

std::string four(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string bound_cell(const verifier::ColumnResult& col, int column) { return col.bounded ? outward4(col.bound, is_lower(column)) : "n/a"; }

double witness_gap_deg(const verifier::ColumnResult& col) { return std::fabs(col.witness - col.bound); }

bool is_loose(const verifier::ColumnResult& col) { return col.bounded && !col.tolerance_met; }

std::string loose_mark(const verifier::ColumnResult& col) { return is_loose(col) ? " ‡" : ""; }

std::string loose_footnote(const std::vector<std::pair<std::string, const verifier::ColumnResult*>>& entries) {
  std::ostringstream m;
  bool any = false;
  for (const auto& [where, col] : entries) {
    if (!is_loose(*col)) continue;
    if (!any) m << "\n‡ loose: " << kLooseWarning << " Gap (|witness − bound|) of each:";
    any = true;
    char g[64];
    std::snprintf(g, sizeof g, "%.3g°", witness_gap_deg(*col));
    m << " " << where << " " << g << ";";
  }
  if (!any) return "";
  std::string s = m.str();
  s.back() = '.';
  return s + "\n";
}

bool matches_published(const verifier::ColumnResult& col, int column, double published) {
  if (!col.bounded) return std::isnan(published);
  return !std::isnan(published) && outward4(col.bound, is_lower(column)) == four(published);
}

nlohmann::json row_spec_json(int row, const cases::RowSpec& spec) {
  return {{"row", row}, {"alpha_long", spec.alpha_long}, {"alpha_short", spec.alpha_short}, {"ordered_warping", spec.ordered_warping},
          {"double_sided", spec.double_sided}};
}

std::string outward4(double bound, bool lower) {
  // bound·10^4 is exact in 128 bits; floor/ceil it exactly, then print the integer.
  mpfr_t x;
  mpfr_init2(x, 128);
  mpfr_set_d(x, bound, MPFR_RNDN);
  mpfr_mul_ui(x, x, 10000, MPFR_RNDN);
  if (lower) mpfr_floor(x, x);
  else mpfr_ceil(x, x);
  const long k = mpfr_get_si(x, MPFR_RNDN);
  mpfr_clear(x);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%ld.%04ld", k < 0 ? "-" : "", std::labs(k) / 10000, std::labs(k) % 10000);
  return buf;
}

nlohmann::json toolchain_json() {
  nlohmann::json t;
#if defined(__clang__)
  t["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  t["compiler"] = "g++ " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." + std::to_string(__GNUC_PATCHLEVEL__);
#endif
  t["verifier_flags"] = "-O2/-O3 (CMAKE_BUILD_TYPE) -frounding-math -ffp-contract=off, no fast-math";
  t["boost"] = std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." + std::to_string(BOOST_VERSION % 100);
  t["mpfr"] = mpfr_get_version();
  return t;
}

nlohmann::json table32_meta_json(const Table32Meta& meta, const std::string& table, const std::string& generated_by) {
  nlohmann::json j;
  j["table"] = table;
  j["generated_by"] = generated_by;
  j["tolerance_deg"] = meta.tolerance_deg;
  j["arith"] = meta.arith;
  j["precision_bits"] = meta.precision;
  j["stencil_fingerprint"] = meta.stencil_fingerprint;
  j["seconds"] = meta.seconds;
  j["toolchain"] = toolchain_json();
  return j;
}

nlohmann::json column_json(const verifier::ColumnResult& col, int column) {
  nlohmann::json o;
  if (col.bounded) {
    o["bound"] = std::stod(outward4(col.bound, is_lower(column)));
    o["bound_full"] = col.bound;
    o["witness"] = col.witness;
    o["witness_enclosure"] = {col.witness_enclosure[0], col.witness_enclosure[1]};
    o["angle"] = col.angle;
    o["parameters"] = {col.lambda[0], col.lambda[1], col.lambda[2]};
    o["witness_gap_deg"] = witness_gap_deg(col);
    if (!col.tolerance_met) o["warning"] = kLooseWarning;
  } else {
    o["bound"] = nullptr;
    o["unbounded_because"] = col.angle;
  }
  o["case"] = col.case_id;
  o["boxes"] = col.boxes;
  o["subproblems"] = col.problems;
  o["tolerance_met"] = col.tolerance_met;
  return o;
}

nlohmann::json table32_json(const std::vector<verifier::RowResult>& rows, const Table32Meta& meta) {
  nlohmann::json j = table32_meta_json(meta, "3.2", "certimesh prove table-3.2");
  j["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json row = row_spec_json(r.row, r.spec);
    row["safe"] = r.safety.safe;
    row["safety"] = {{"witness", r.safety.witness.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.safety.witness)},
                     {"approaches_degenerate", r.safety.approaches_degenerate},
                     {"triple_products", r.safety.checked}};
    for (int c = 0; c < verifier::kColumns; ++c) {
      const auto& col = r.column[c];
      nlohmann::json o = column_json(col, c);
      const double pub = published(r.row, c);
      o["matches_published"] = matches_published(col, c, pub);
      o["published"] = std::isnan(pub) ? nlohmann::json(nullptr) : nlohmann::json(pub);
      row[verifier::column_name(verifier::Column(c))] = o;
    }
    row["seconds"] = r.seconds;
    row["case_fingerprint"] = {{"hash", r.case_fingerprint}, {"cases", r.cases}, {"per_class", r.per_class}, {"removed_by_rule", r.removed_by_rule}};
    row["subproblems"] = {{"dihedral", r.dihedral_problems}, {"plane", r.plane_problems}, {"degenerate_cases", r.degenerate_cases}};
    j["rows"].push_back(row);
  }
  return j;
}

std::string table32_markdown(const std::vector<verifier::RowResult>& rows, const Table32Meta& meta) {
  std::ostringstream m;
  m << "# Table 3.2 — angle bounds of isosurface stuffing, proven by certimesh\n\n";
  m << "Generated by `certimesh prove table-3.2` (" << meta.arith << " backend, tolerance " << meta.tolerance_deg
    << "°, stencil table " << meta.stencil_fingerprint << "). Every bound comes out of the enumeration of the mesher's own "
    << "stencil table and interval branch and bound; lower bounds are rounded down and upper bounds up to 4 decimals. "
    << "Each cell shows our proven bound, and the thesis's printed value when it differs; ✓ marks agreement.";
  bool ours = false;
  for (const auto& r : rows) ours |= !stuffing::is_thesis_row(r.row);
  if (ours)
    m << " Rows past 13 are certimesh's, not the thesis's (row 14: row 7's setting at the α `certimesh search-alpha` proved "
         "better, reports/alpha-search.md): their reference values are certimesh's own statement in the α table "
         "(meshers/stuffing/alpha_table.cpp), which this proof must reproduce.";
  m << "\n\n";
  m << "| row | α_long | α_short | order | sides | safe | min dihedral | max dihedral | min plane | max plane | min exposed plane | max exposed plane |\n";
  m << "|---:|---:|---:|:---:|:---:|:---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : rows) {
    const auto& spec = r.spec;
    const bool pub_safe = stuffing::alpha_row(r.row).safe;
    m << "| " << r.row << " | " << spec.alpha_long << " | " << spec.alpha_short << " | " << (spec.ordered_warping ? "ordered" : "any") << " | "
      << (spec.double_sided ? "double" : "single") << " | " << (r.safety.safe ? "safe" : "unsafe") << (r.safety.safe == pub_safe ? " ✓" : " ✗")
      << " |";
    for (int c = 0; c < verifier::kColumns; ++c) {
      const auto& col = r.column[c];
      const double pub = published(r.row, c);
      if (!col.bounded) {
        m << " n/a" << (std::isnan(pub) ? " ✓" : (" ✗ (thesis " + four(pub) + ")")) << " |";
        continue;
      }
      const std::string b4 = outward4(col.bound, is_lower(c));
      m << " " << b4 << (b4 == four(pub) ? " ✓" : (" ✗ (thesis " + (std::isnan(pub) ? std::string("n/a") : four(pub)) + ")")) << loose_mark(col) << " |";
    }
    m << "\n";
  }
  std::vector<std::pair<std::string, const verifier::ColumnResult*>> entries;
  for (const auto& r : rows)
    for (int c = 0; c < verifier::kColumns; ++c) entries.push_back({"row " + std::to_string(r.row) + " " + verifier::column_name(verifier::Column(c)), &r.column[c]});
  m << loose_footnote(entries);
  m << "\n## Witnesses\n\nFor each bound, the configuration that attains it to within the tolerance: its case (orientation, sign "
       "pattern, stencil tetrahedron, vertex placements), the angle, and the angle at the witness parameters evaluated in MPFR "
       "at 128 bits. `certimesh prove table-3.2 --witnesses DIR` writes each as a lattice configuration that "
       "`certimesh stuff --lattice-config FILE` meshes into that tetrahedron.\n\n";
  m << "| row | column | bound | witness (MPFR) | case | angle | boxes |\n|---:|---|---:|---:|---|---|---:|\n";
  for (const auto& r : rows)
    for (int c = 0; c < verifier::kColumns; ++c) {
      const auto& col = r.column[c];
      char w[64];
      std::snprintf(w, sizeof w, "%.7f", col.witness);
      m << "| " << r.row << " | " << verifier::column_name(verifier::Column(c)) << " | "
        << (col.bounded ? outward4(col.bound, is_lower(c)) : std::string("n/a")) << " | " << (col.bounded ? std::string(w) : std::string("—")) << " | `"
        << col.case_id << "` | " << col.angle << " | " << col.boxes << " |\n";
    }
  m << "\n## Safety (Table 3.1's last column)\n\nA row is safe when no BCC tetrahedron, with any signs and any of its vertices "
       "warped, can become inverted: decided exactly from the triple product at every combination of segment ends.\n\n";
  m << "| row | safe | triple products | a configuration that inverts |\n|---:|:---:|---:|---|\n";
  for (const auto& r : rows)
    m << "| " << r.row << " | " << (r.safety.safe ? "yes" : "no") << (r.safety.approaches_degenerate ? " (degenerate only in the limit)" : "") << " | "
      << r.safety.checked << " | " << (r.safety.witness.empty() ? "—" : "`" + r.safety.witness + "`") << " |\n";
  m << "\n## Cases\n\n| row | cases | dihedral subproblems | plane subproblems | seconds | case fingerprint |\n|---:|---:|---:|---:|---:|---|\n";
  for (const auto& r : rows) {
    char sec[32];
    std::snprintf(sec, sizeof sec, "%.1f", r.seconds);
    m << "| " << r.row << " | " << r.cases << " | " << r.dihedral_problems << " | " << r.plane_problems << " | " << sec << " | `" << r.case_fingerprint << "` |\n";
  }
  return m.str();
}

}  // namespace certimesh::reports
