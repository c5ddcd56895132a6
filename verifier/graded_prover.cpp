#include "verifier/graded_prover.hpp"

#include <chrono>
#include <stdexcept>


namespace certimesh::verifier {

ColumnResult worse_column(const ColumnResult& a, const ColumnResult& b, bool minimize, bool* second) {
  *second = false;
  if (!a.bounded) return a;
  if (!b.bounded) {
    *second = true;
    return b;
  }
  if (b.problems == 0) return a;
  if (a.problems == 0 || (minimize ? b.bound < a.bound : b.bound > a.bound)) {
    *second = true;
    ColumnResult r = b;
    r.boxes += a.boxes;
    r.problems += a.problems;
    r.tolerance_met = a.tolerance_met && b.tolerance_met;
    return r;
  }
  ColumnResult r = a;
  r.boxes += b.boxes;
  r.problems += b.problems;
  r.tolerance_met = a.tolerance_met && b.tolerance_met;
  return r;
}

std::vector<std::pair<std::string, cases::GradedSpec>> graded_variants(const cases::RowSpec& spec) {
  cases::GradedSpec thesis, none, diagonal;
  none.extra_octants = false;
  diagonal.diagonal_octants = true;
  std::vector<std::pair<std::string, cases::GradedSpec>> out{{"thesis", thesis}, {"none", none}, {"diagonal", diagonal}};
  if (spec.double_sided) {
    cases::GradedSpec two = diagonal;
    two.double_sided = true;
    out.push_back({"double-sided", two});
  }
  return out;
}

const GradedVariant& GradedRowResult::variant(const std::string& name) const {
  for (const auto& v : variants)
    if (v.name == name) return v;
  throw std::out_of_range("no graded variant " + name);
}

GradedRowResult prove_graded_row(int row_number, const cases::RowSpec& spec, const stuffing::StencilTable& table, const ProveOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  GradedRowResult g;
  g.row = row_number;
  g.spec = spec;
  g.uniform = prove_row(row_number, spec, table, o);
  for (const auto& [name, rules] : graded_variants(spec)) {
    GradedVariant v;
    v.name = name;
    v.rules = rules;
    v.extension = prove_enumeration(row_number, spec, cases::enumerate_graded_cases(spec, rules), o, &v.rules);
    for (int c = 0; c < kColumns; ++c) v.combined[c] = worse_column(g.uniform.column[c], v.extension.column[c], c % 2 == 0, &v.from_extension[c]);
    g.variants.push_back(std::move(v));
  }
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return g;
}

}  // namespace certimesh::verifier
