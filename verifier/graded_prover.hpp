// The graded Table 3.2 (thesis §3.5.3): the uniform proof for the leaf BCC tetrahedra, and
// the same branch and bound over the graded extension (cases/graded_cases.hpp) for every
// other background tetrahedron a graded mesh can contain. A graded bound is the worse of
// the two. The extension is proven for each way of protecting leaf half-pyramids:
//   thesis    extra leaf octants as §3.5.3 states them (violated centre + two violated
//             opposite corners of a face)
//   none      no extra octants
//   diagonal  certimesh's stronger rule (two violated opposite corners of a face suffice)
// and, on the double-sided rows, for double-sided graded meshes (both regions graded):
//   double-sided  diagonal, with tetrahedra whose four vertices are warped kept too
//                 (cases/graded_cases.hpp: region 2's cases are region 1's)
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cases/graded_cases.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::verifier {

struct GradedVariant {
  std::string name;  // "thesis", "none", "diagonal", "double-sided"
  cases::GradedSpec rules;
  RowResult extension;
  std::array<ColumnResult, kColumns> combined;
  std::array<bool, kColumns> from_extension{};  // the extension (not a leaf BCC tetrahedron) attains it
};

struct GradedRowResult {
  int row = 0;
  cases::RowSpec spec;
  RowResult uniform;                    // leaf BCC tetrahedra: exactly the uniform proof
  std::vector<GradedVariant> variants;  // thesis, none, diagonal (, double-sided)
  const GradedVariant& variant(const std::string& name) const;
  double seconds = 0;
};

// The three protections, in report order, and double-sided meshes on a double-sided row.
std::vector<std::pair<std::string, cases::GradedSpec>> graded_variants(const cases::RowSpec& spec);

// The worse of two column results (lower for min columns, higher for max); an unbounded
// side makes the result unbounded. *second tells whether b is the one kept.
ColumnResult worse_column(const ColumnResult& a, const ColumnResult& b, bool minimize, bool* second);

GradedRowResult prove_graded_row(int row_number, const cases::RowSpec& spec, const stuffing::StencilTable& table, const ProveOptions& o);

}  // namespace certimesh::verifier
