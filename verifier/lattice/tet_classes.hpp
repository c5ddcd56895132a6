// Grouping enumerated lattice tetrahedra into lattice-symmetry orbits and congruence
// classes, and the exact order in which tables list them.
//
// An orbit is a class under LatticeSymmetry (translations of the check's coarse lattice
// and O_h): every lattice property a check tests is constant on it. A congruence class
// (equal congruence_key) may hold several orbits; the tables list congruence classes,
// so a property that differs between the orbits of one class is reported, not hidden.
#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "verifier/lattice/tet_enumeration.hpp"

namespace certimesh::verifier::lattice {

struct TetOrbit {
  Tet canonical;           // LatticeSymmetry::canonical
  Tet example;             // LatticeSymmetry::presentable
  int64_t members = 0;     // enumerated normal forms in the orbit
};

struct TetClass {
  std::array<i128, 6> key{};
  TetFacts facts;              // of orbits[0].example (all members share every measure)
  std::vector<TetOrbit> orbits;
  int64_t members = 0;
};

class TetClassifier {
 public:
  explicit TetClassifier(const LatticeSymmetry& sym) : sym_(&sym) {}
  void add(const Tet& t);
  // Classes in table order: minimum dihedral ascending, then maximum dihedral descending,
  // then radius-edge ratio ascending (exact comparisons); orbits in canonical order.
  std::vector<TetClass> classes() const;
  int64_t orbit_count() const { return int64_t(orbits_.size()); }

 private:
  struct TetLess {
    bool operator()(const Tet& a, const Tet& b) const { return lex_less(a, b); }
  };
  const LatticeSymmetry* sym_;
  std::map<Tet, int64_t, TetLess> orbits_;  // canonical → members
};

// Exact table order of two classes (see classes()).
bool table_order_less(const TetFacts& a, const TetFacts& b);

}  // namespace certimesh::verifier::lattice
