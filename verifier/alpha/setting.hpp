// A setting of Table 3.1 (what a row's α is optimized under) and, per enumeration regime,
// the cases and angle subproblems every α of that regime shares.
//
// The enumeration depends on α only through its regime (alpha_box.hpp), so one list of
// cases and one structural problem set per regime serve every α in it: at a point or box
// of α the proof re-decides only which cases may flatten (degenerate_cases), and where none
// may, the structural set is exactly what build_problems gives at that α (angle_problem.hpp).
#pragma once
#include <string>
#include <vector>

#include "cases/enumerator.hpp"
#include "verifier/alpha/alpha_box.hpp"
#include "verifier/angle_problem.hpp"

namespace certimesh::verifier::alpha {

struct Setting {
  bool ordered_warping = false;  // ordered warping (§3.1.3)
  bool double_sided = false;     // quadruple-zero tetrahedra are output (double-sided meshes)
  bool graded = false;           // the graded table: leaf BCC tetrahedra plus the graded extension
                                 // with the default (diagonal) extra octants (§3.5.3)
  bool safe = false;             // only α for which no BCC tetrahedron can invert
  std::string str() const;       // "unsafe, any order, single-sided", ...
  friend bool operator==(const Setting&, const Setting&) = default;
};

// The row spec the mesher runs with these α under this setting.
cases::RowSpec spec_at(const Setting& s, double alpha_long, double alpha_short);

// One part of a setting's case space: the uniform cases, or (graded) the extension.
struct CasePart {
  std::string name;  // "uniform" or "graded-diagonal"
  cases::Enumeration enumeration;
  ProblemSet problems;  // structural (no case removed as degenerate)
};

struct RegimeModel {
  Setting setting;
  Regime regime = Regime::Open;
  cases::RowSpec reference;  // the α the cases were enumerated at (any α of the regime)
  std::vector<CasePart> parts;
};

// The regime's model (about 1 s of CPU; cases counted without per-rule counts).
RegimeModel build_regime_model(const Setting& s, Regime r);

// The subproblems a column ranges over in a part.
const std::vector<AngleProblem>& column_problems(const CasePart& part, Column c);
inline bool is_min_column(Column c) { return int(c) % 2 == 0; }
inline bool is_dihedral_column(Column c) { return c == Column::MinDihedral || c == Column::MaxDihedral; }

}  // namespace certimesh::verifier::alpha
