// The computer-assisted proof of Table 3.2 (thesis §3.3): for each row, every bound comes
// out of the enumeration of the mesher's stencil table and interval branch and bound.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "cases/enumerator.hpp"
#include "cases/graded_cases.hpp"
#include "verifier/angle_bnb.hpp"

namespace certimesh::verifier {

struct ColumnResult {
  bool bounded = true;
  double bound = 0;            // proven; lower bounds below every angle, upper above
  double witness = 0;          // angle of the witness configuration (MPFR, ≥128 bits)
  std::array<double, 2> witness_enclosure{};
  std::string case_id;         // the case the witness belongs to
  std::string angle;           // e.g. "dihedral at edge (0,2)" or "plane angle at 1 in (1,0,3)"
  std::array<double, 3> lambda{};  // witness parameters along its segments
  int problem = -1;            // index into the row's problem list of that kind
  AngleProblem witness_problem{};  // the subproblem and case the witness lies in
  cases::TetCase witness_case{};
  int64_t boxes = 0;           // boxes examined for this column
  int64_t problems = 0;
  bool tolerance_met = true;
};

struct SafetyResult {
  bool safe = true;
  bool approaches_degenerate = false;  // triple product → 0 at an open end only
  std::string witness;                 // a placement and corner with triple product ≤ 0
  int64_t checked = 0;                 // triple products evaluated
};

struct RowResult {
  int row = 0;
  cases::RowSpec spec;
  std::array<ColumnResult, kColumns> column;
  SafetyResult safety;
  std::string case_fingerprint;
  std::map<std::string, int64_t> per_class, removed_by_rule;
  int64_t cases = 0, dihedral_problems = 0, plane_problems = 0, degenerate_cases = 0;
  std::string degenerate_example;
  double seconds = 0;
};

class AngleProofRecorder;  // verifier/certificate/angle_proof_recorder.hpp

struct ProveOptions {
  double tolerance_deg = 1e-4;
  Backend backend = Backend::Double;
  int mpfr_precision = 128;
  int threads = 0;               // 0: hardware concurrency
  bool progress = false;         // progress line on stderr
  bool count_rules = true;
  int64_t max_boxes_per_subproblem = 4'000'000;  // beyond, boxes are bounded as they are (tolerance_met = false)
  AngleProofRecorder* recorder = nullptr;        // receives the proof for a certificate (null: nothing recorded)
};

// Proves one row of Table 3.1 (its α, ordering and sidedness) against `table`.
RowResult prove_row(int row_number, const cases::RowSpec& spec, const stuffing::StencilTable& table, const ProveOptions& o);

// The six columns over an arbitrary enumeration (no safety decision). graded: the rules of a
// graded extension's enumeration, for the recorder only (null: the uniform enumeration).
RowResult prove_enumeration(int row_number, const cases::RowSpec& spec, const cases::Enumeration& en, const ProveOptions& o,
                            const cases::GradedSpec* graded = nullptr);

// Is any BCC tetrahedron invertible for these α (any signs, any vertices warped)? Decided
// exactly: the triple product is multilinear, its extremes are at segment ends, and each
// corner value is evaluated exactly.
SafetyResult decide_safety(const cases::RowSpec& spec);

}  // namespace certimesh::verifier
