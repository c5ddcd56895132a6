// One column of Table 3.2 proven over a point or a box of α, from a regime's cases
// (setting.hpp): the bound holds for every α in the box (α as interval parameters of each
// subproblem's branch and bound, angle_bnb.hpp) and every configuration of the case space
// there. Also used at points with a coarse tolerance as the search's screening proof: its
// bound is then a valid bracket, bound ≤ the true extreme ≤ witness angle ≤ bound + tol
// (up to rounding), and it returns the near-limiting configurations as witnesses.
//
// The reported points of a search are NOT proven here but by verifier::prove_row (the
// code path of `prove table-3.2`); this file never reports a bound to a user by itself.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "verifier/alpha/setting.hpp"
#include "verifier/alpha/witness.hpp"
#include "verifier/angle_bnb.hpp"

namespace certimesh::verifier::alpha {

struct ColumnProofOptions {
  double tolerance_deg = 1e-3;
  bool decimal_threshold = false;  // see BnbSettings
  int64_t max_boxes = 4'000'000;   // per subproblem
  int near_witnesses = 12;         // how many near-limiting subproblems to return as witnesses
  Backend backend = Backend::Double;
};

struct ColumnProof {
  Column column{};
  bool bounded = true;   // false: a case may flatten somewhere in the box (dihedral columns)
  double bound = 0;      // proven for every α of the box (lower for min columns, upper for max)
  bool tolerance_met = true;
  AngleWitness witness;  // the best configuration found; its α and angle:
  std::array<double, 2> witness_alpha{};
  std::array<double, 2> witness_enclosure{};  // MPFR (128 bits) at witness_alpha
  std::vector<AngleWitness> near;             // near-limiting configurations (at the box's centre)
  std::optional<FlatWitness> flat;            // unbounded: the case and corner that may flatten
  int64_t boxes = 0, problems = 0;
};

ColumnProof prove_column_over(const RegimeModel& model, const AlphaBox& box, Column column, const ColumnProofOptions& o);

}  // namespace certimesh::verifier::alpha
