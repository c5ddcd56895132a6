// Lemma 11: every tetrahedron with vertices in SC_0 and circumradius <= r(BCC_1) = √5/2
// has all six dihedral angles in [30°, 135°]. (By scaling, the same holds for SC_k.)
//
// Decided exactly: the tetrahedra are enumerated completely modulo SC_0 translations
// (tet_enumeration.hpp; r(BCC_1)² is computed, not typed in), and each angle is compared
// with 30° and 135° through its exact cosine. The result lists every counterexample (none
// if the lemma holds) and every congruence class that attains a bound exactly.
#pragma once
#include <optional>
#include <vector>

#include "verifier/lattice/decimal.hpp"
#include "verifier/lattice/tet_classes.hpp"

namespace certimesh::verifier::lattice {

struct LemmaCounterexample {
  Tet tet;             // grid units
  int edge = 0;        // kTetEdges index of the offending angle
  Decimal angle;       // degrees, nearest
  std::string reason;  // what fails
};

struct Lemma11Options {
  int unit = 0;                      // grid 2^unit; -1 allows half-integer planted tetrahedra
  std::optional<Ratio> max_radius2;  // default r(BCC_1)² on the grid
  std::vector<Tet> planted;          // extra candidates fed through the same test (tests)
};

struct AttainingClass {
  Tet example;
  TetFacts facts;
  bool attains_min = false, attains_max = false;  // exactly 30°, exactly 135°
  int64_t orbits = 0;
};

struct Lemma11Result {
  int unit = 0;
  Ratio max_radius2;
  EnumerationStats stats;
  int64_t orbits = 0, classes = 0;
  Decimal min_dihedral, max_dihedral;  // extremes over all tetrahedra (nearest)
  std::vector<AttainingClass> attaining;
  std::vector<LemmaCounterexample> counterexamples;
  double seconds = 0;
  bool holds() const { return counterexamples.empty(); }
};

Lemma11Result prove_lemma11(const Lemma11Options& options = {});

}  // namespace certimesh::verifier::lattice
