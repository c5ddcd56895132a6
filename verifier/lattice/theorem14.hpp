// Theorem 14 / Table 4.2: S = {p} ∪ (SC_0 \ R(p, 0)), R the forbidden cube of half-side
// σ = (2+√6)/4, for p in each of the four boxes I³, I²×J, I×J², J³ (I = (σ, 3/2],
// J = [3−σ, 2]).
//
// Three outcomes per check: Proven, Counterexample (a point p and the failing tetrahedron),
// Undecided (a box the branch and bound could not close, or a part not checked).
#pragma once
#include <string>
#include <vector>

namespace certimesh::verifier::lattice {

enum class Outcome { Proven, Counterexample, Undecided };
std::string outcome_name(Outcome o);

struct Theorem14Options {
  int max_depth = 14;     // bisections per box before a leaf is undecided
  bool progress = false;  // progress on stderr
  double sigma_scale = 1.0;  // tests: σ' = σ·scale (< 1 shrinks the forbidden cube)
};

struct Theorem14Case {
  int id = 0;                  // 1..4
  std::string box;             // "I³" ...
  Outcome connectivity = Outcome::Undecided;
  Outcome angles = Outcome::Undecided;
  std::string min_dihedral, max_dihedral, max_radius_edge;  // printed bounds
  double min_dihedral_value = 0, max_dihedral_value = 0, max_radius_edge_value = 0;
  std::string attained_at;
  std::vector<std::string> notes;
};

struct Theorem14Result {
  std::vector<Theorem14Case> cases;
  std::vector<std::string> notes;
  Outcome outcome() const;
  std::vector<std::string> failure_lines() const;
};

Theorem14Result prove_theorem14(const Theorem14Options& options = {});

}  // namespace certimesh::verifier::lattice
