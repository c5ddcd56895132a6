// Lemma 12: every tetrahedron with vertices in BCC_0, circumradius <= r(SC_0) = √3/2 and
// a dihedral angle below arccos(√6/3) (≈ 35.26°) or above arccos(−√3/3) (≈ 125.26°) has
// a point of SC_0 strictly inside its circumsphere. (By scaling, the same for BCC_k/SC_k.)
//
// Decided exactly, on the doubled grid (unit −1): complete enumeration modulo SC_0
// translations, exact cosine comparisons, exact strict insphere tests.
#pragma once
#include <optional>
#include <vector>

#include "verifier/lattice/lemma11.hpp"

namespace certimesh::verifier::lattice {

struct Lemma12Options {
  int unit = -1;
  std::optional<Ratio> max_radius2;  // default r(SC_0)² on the grid
  std::vector<Tet> planted;
};

struct Lemma12Result {
  int unit = -1;
  Ratio max_radius2;
  EnumerationStats stats;
  int64_t bad_angle = 0;              // normal forms with an angle outside the range
  int64_t bad_orbits = 0, bad_classes = 0;
  int64_t orbits = 0;
  std::vector<LemmaCounterexample> counterexamples;  // bad angle and nothing inside
  double seconds = 0;
  bool holds() const { return counterexamples.empty(); }
};

Lemma12Result prove_lemma12(const Lemma12Options& options = {});

}  // namespace certimesh::verifier::lattice
