// The general cut-and-warp prover (issue 17): proves the six angle bounds of a scheme
// (cases/scheme.hpp) for one α row. The stuffed part is the Table 3.2 proof of its stencil
// table (prove_row: enumeration, branch and bound, safety); each variant's whole classes are
// the same branch and bound over enumerate_whole_cases; a scheme bound is the worse of the
// two (worse_column). Nothing here proves anything of its own: it only decides which case
// sets the one engine runs over, so the uniform and interior-graded schemes reproduce
// `prove table-3.2` and `prove table-3.2-graded` exactly.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cases/scheme.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::verifier {

struct SchemeVariantResult {
  std::string name;
  cases::WholeRules rules;
  bool has_whole = false;
  RowResult whole;  // the whole classes (when the scheme has any)
  std::array<ColumnResult, kColumns> combined;
  std::array<bool, kColumns> from_whole{};  // a whole class (not the stuffed part) attains it
  // Every background tetrahedron of the scheme stays positively oriented: the stuffed
  // part's safety and no whole-class case that can become flat.
  bool safe = true;
};

struct SchemeRowResult {
  int row = 0;
  cases::RowSpec spec;
  bool has_stuffed = false;
  RowResult stuffed;  // the stuffed part (when the scheme has one)
  std::vector<SchemeVariantResult> variants;  // in the scheme's order
  double seconds = 0;
};

SchemeRowResult prove_scheme_row(const cases::Scheme& s, int row_number, const cases::RowSpec& spec, const ProveOptions& o);

}  // namespace certimesh::verifier
