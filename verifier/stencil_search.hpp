// The stencil search of a surface-graded scheme (issue 17, format 3): for every cut class
// and cut pattern, which of its allowed triangulations to keep, chosen with the prover in
// the loop. Each triangulation's cut cases (cases::enumerate_alternative_cases) are proven
// on their own by the one engine (prove_enumeration) for every given row; its score is the
// worst over those rows of min(min dihedral bound, 180° − max dihedral bound) (−1 when a
// case can become flat). Triangulations are grouped by the diagonals they take on the
// pattern's (+, +, −) faces (cases::face_diagonals): a group is one answer to "what does the
// neighbour across each face need", so each group keeps its best-scoring member (the first
// of equal scores) and every group stays — the choices left to the mesher's tie-break
// remain available and proven. What differs inside a group is only the diagonal of the cut
// surface of a prism, which no neighbour sees.
// The search only removes triangulations; the scheme it returns is proven again as a whole
// (prove_scheme_row), and that proof — not the search's scores — is the scheme's result.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "cases/scheme.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::verifier {

struct StencilSearchEntry {
  std::string tag;       // the class
  int pattern = 0;
  int alternatives = 0;  // before the search
  int kept = 0;          // after it (one per diagonal group)
  double worst_kept = 0;  // the worst score among the kept ones
  double best = 0;        // the best score of any alternative (what no diagonal rule can beat)
};

// `rows`: (Table 3.1 row number or 0, spec) pairs. `log`: one entry per stencil, if given.
cases::Scheme search_stencils(const cases::Scheme& s, const std::vector<std::pair<int, cases::RowSpec>>& rows, const ProveOptions& o,
                              std::vector<StencilSearchEntry>* log);

}  // namespace certimesh::verifier
