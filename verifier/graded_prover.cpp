#include "verifier/graded_prover.hpp"

#include <chrono>
#include <stdexcept>

#include "verifier/scheme_prover.hpp"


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

std::vector<std::pair<std::string, cases::GradedSpec>> graded_variants() {
  std::vector<std::pair<std::string, cases::GradedSpec>> out;
  for (const auto& v : cases::interior_graded_scheme().variants) {
    cases::GradedSpec g;
    g.extra_octants = v.rules.extra_octants;
    g.diagonal_octants = v.rules.diagonal_octants;
    g.red_target_neighbours_warp = v.rules.red_target_neighbours_warp;
    out.push_back({v.name, g});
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
  // The interior-graded scheme through the general prover, in the graded report's terms.
  SchemeRowResult s = prove_scheme_row(cases::interior_graded_scheme(), row_number, spec, o, table);
  GradedRowResult g;
  g.row = row_number;
  g.spec = spec;
  g.uniform = std::move(s.stuffed);
  const auto names = graded_variants();
  for (size_t i = 0; i < s.variants.size(); ++i) {
    auto& sv = s.variants[i];
    GradedVariant v;
    v.name = sv.name;
    v.rules = names[i].second;
    v.extension = std::move(sv.whole);
    v.combined = sv.combined;
    v.from_extension = sv.from_whole;
    g.variants.push_back(std::move(v));
  }
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return g;
}

}  // namespace certimesh::verifier
