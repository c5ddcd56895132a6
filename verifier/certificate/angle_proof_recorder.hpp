// What a Table 3.2 proof (verifier/table32_prover.hpp) tells a certificate writer while it
// runs: the enumeration and its merged subproblems, every closed box of every subproblem's
// branch and bound, and the proven columns. The proof calls it only when
// ProveOptions::recorder is set; without one nothing is recorded and nothing is built.
#pragma once
#include <cstdint>

#include "cases/graded_cases.hpp"
#include "verifier/angle_bnb.hpp"
#include "verifier/angle_problem.hpp"

namespace certimesh::verifier {

struct RowResult;

class AngleProofRecorder {
 public:
  virtual ~AngleProofRecorder() = default;
  // A proof over `en` starts: ps holds its subproblems after the congruence merge. graded:
  // the rules of a graded extension's enumeration (null: the uniform stencil enumeration).
  virtual void begin(int row, const cases::RowSpec& spec, const cases::Enumeration& en, const ProblemSet& ps, const cases::GradedSpec* graded,
                     double tolerance_deg) = 0;
  // The observer of the branch and bound of subproblem `problem` (an index into the
  // column's list of ps: dihedral, plane or exposed) for column `column`. Called from the
  // proof's worker threads, once per (column, problem); each call returns its own object.
  virtual AngleLeafObserver* leaf_observer(Column column, int64_t problem) = 0;
  // Every column of the proof begun last is proven.
  virtual void end(const RowResult& result) = 0;
};

}  // namespace certimesh::verifier
