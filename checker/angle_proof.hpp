// Checking one AngleProof section (FORMAT.md): a Table 3.1 row's uniform proof, or a graded
// extension's. In order:
//   1. the row's α and flags are Table 3.1's (rules.hpp);
//   2. the case list equals the checker's own enumeration (enumerate.hpp, graded.hpp);
//   3. every case that is not a representative maps onto its representative by the
//      recorded isometry (signed axis permutation, vertex permutation, a translation the
//      checker finds), exposed faces onto exposed faces;
//   4. every representative is never coplanar (its 16 corner triple products, exact) — or,
//      where the certificate says it can become flat, it does (the dihedral columns then
//      claim no bound); so its dihedral angles are extreme with c, d at segment ends;
//   5. every subproblem of every representative (dihedral: each edge with c and d at each
//      end; plane: each corner of each face, exposed faces also in the exposed list) maps
//      onto a solved subproblem by the recorded isometry;
//   6. every solved dihedral subproblem is positively oriented at its box's corners (exact),
//      so y > 0 on its whole box;
//   7. per column, the leaves of every solved subproblem tile its box exactly (tiling.hpp),
//      and every leaf's test holds in Arb (angle_leaf.hpp);
//   8. the claimed bound is ≤ (min) / ≥ (max) every leaf's bound, and the witness angle,
//      evaluated in Arb, is within the tolerance of it.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "checker/angle_leaf.hpp"
#include "checker/failures.hpp"
#include "checker/stencil.hpp"

namespace certimesh::check {

struct ColumnCheck {
  uint8_t status = 2;      // 0 bounded, 1 unbounded (a case can become flat), 2 no subproblem, 3 unbounded (a flat box)
  double bound = 0;        // the claim
  double leaf_bound = 0;   // the weakest leaf bound (the bound the leaves prove)
  double witness_lo = 0, witness_hi = 0;  // Arb enclosure of the witness angle
};

struct AngleProofReport {
  int row = 0;
  bool graded = false;
  uint8_t graded_rules = 0;  // bit 0 extra-octants, 1 red-target-neighbours-warp, 2 diagonal-octants
  double alpha_long = 0, alpha_short = 0, tolerance = 0;
  int64_t cases = 0, representatives = 0, degenerate = 0;
  std::array<int64_t, 3> solved{};  // dihedral, plane, exposed
  int64_t subproblem_maps = 0;      // representatives' subproblems mapped onto solved ones
  std::array<int64_t, 4> leaves{};  // by test: threshold-sign, trivial, bound-as-is, degenerate
  int64_t pins = 0;
  std::array<ColumnCheck, 6> column{};
};

// Where the fields a mutation test edits lie (byte offsets in the section body), for the
// mutation tool (tests/certificate_mutate.cpp). structure_only: parse, but evaluate no leaf.
struct ProofLocator {
  bool structure_only = false;
  size_t alpha_long = 0;
  size_t case_count = 0, case_count_len = 0;  // the case-count varint
  size_t last_case = 0, case_record = 0;      // the last case's record and its length
  size_t last_map = 0, last_map_len = 0;      // its representative entry
  std::array<size_t, 6> column_bound{};       // each column's claimed bound (f64)
  std::array<uint8_t, 6> column_status{};
  // The first leaf block with at least three leaves (column, count varint, each leaf).
  int block_column = -1;
  size_t block_count = 0, block_count_len = 0;
  std::vector<std::pair<size_t, size_t>> block_leaves;  // (offset, length)
  std::vector<AngleLeaf> block_leaf_data;
  std::vector<uint8_t> block_heads;
  int block_dims = 0;
};

// Throws Rejection for structural defects (and the first failed exact check); leaf-test and
// bound failures go to `fail` (every one counted).
AngleProofReport check_angle_proof(std::string_view body, const Stencil& stencil, int threads, Failures& fail, ProofLocator* where = nullptr);

const char* column_name(int c);  // "min dihedral", ...

}  // namespace certimesh::check
