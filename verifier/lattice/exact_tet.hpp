// Exact facts about a tetrahedron with integer grid vertices: circumsphere, strict
// insphere tests, dihedral-angle cosines, radius-edge ratio, congruence key.
//
// Every predicate here is decided in exact integer arithmetic (__int128): an angle is
// never computed, it is represented by its exact cosine cos θ = x/√d (d > 0) and compared
// against another angle or a threshold c = ±√(num/den) by squaring with signs. This is
// what lets Lemmas 11 and 12 and Table 4.1 be decided with no rounding at all. Coordinates
// must stay small (|coordinate| < 2^20 keeps every product below 2^120); the lattice
// checks use single digits.
#pragma once
#include <array>
#include <cstdint>

#include "geometry/lattices.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh::verifier::lattice {

using certimesh::lattice::i128;
using certimesh::lattice::Ratio;

struct Tet {
  std::array<Vec3i, 4> v;
};

// cos θ = x / √d with d > 0 (exact; θ ∈ [0°, 180°]).
struct ExactCos {
  i128 x = 0;
  i128 d = 1;
};
// A threshold angle t given by cos t = sign·√(num/den), num >= 0, den > 0
// (e.g. 30°: +√(3/4); 135°: −√(1/2); arccos(√6/3): +√(2/3); arccos(−√3/3): −√(1/3)).
struct CosThreshold {
  int sign = 1;
  i128 num = 0;
  i128 den = 1;
};
inline constexpr CosThreshold kCos30{1, 3, 4};
inline constexpr CosThreshold kCos135{-1, 1, 2};
inline constexpr CosThreshold kCosArccosSqrt6over3{1, 2, 3};
inline constexpr CosThreshold kCosArccosMinusSqrt3over3{-1, 1, 3};

// Sign of cos a − cos b (exact). Note θa < θb  ⇔  compare(a, b) > 0.
int compare_cos(const ExactCos& a, const ExactCos& b);
// Sign of cos a − c (exact).
int compare_cos(const ExactCos& a, const CosThreshold& c);
// Convenience, exact: θ(a) < t, θ(a) > t, θ(a) == t.
inline bool angle_below(const ExactCos& a, const CosThreshold& t) { return compare_cos(a, t) > 0; }
inline bool angle_above(const ExactCos& a, const CosThreshold& t) { return compare_cos(a, t) < 0; }
inline bool angle_equals(const ExactCos& a, const CosThreshold& t) { return compare_cos(a, t) == 0; }

// The exact circumsphere: centre = (D·v0 + N)/D, radius² = R2N/D², D > 0. D == 0 when the
// tetrahedron is degenerate (coplanar vertices); then N and R2N are meaningless.
struct Circumsphere {
  std::array<i128, 3> centre_num{};  // D·centre
  i128 D = 0;
  i128 R2N = 0;  // |D·centre − D·v_i|² for every vertex
  bool degenerate() const { return D == 0; }
  Ratio radius2() const { return Ratio::make(R2N, D * D); }
};
Circumsphere circumsphere(const Tet& t);

// Sign of |q − centre|² − radius² (negative: q strictly inside; zero: on the sphere).
int insphere_sign(const Circumsphere& s, const Vec3i& q);

// True iff some point of L (grid `unit`) lies strictly inside the circumsphere; if so and
// `witness` is given, stores one such point (the lexicographically first in box order).
bool lattice_point_strictly_inside(const Circumsphere& s, const certimesh::lattice::Lattice& L, int unit, Vec3i* witness = nullptr);

// The exact cosine of the dihedral angle at edge (kTetEdges[e][0], kTetEdges[e][1]):
// with u = b − a, v = c − a, w = d − a, X = (u·u)(v·w) − (u·v)(u·w) and T = [u, v, w]
// (the atan2 arguments of formula (3.1) without the square root), cos θ = X/√(X² + u·u T²).
ExactCos dihedral_cos(const Tet& t, int e);

// All exact measures a lattice check needs. Requires a non-degenerate tetrahedron.
struct TetFacts {
  Circumsphere sphere;
  std::array<ExactCos, 6> cos{};   // per edge of kTetEdges
  int min_dihedral_edge = 0;       // argmax cos
  int max_dihedral_edge = 0;       // argmin cos
  i128 min_edge2 = 0;              // shortest squared edge (grid units²)
  Ratio radius_edge2;              // (circumradius / shortest edge)²
  const ExactCos& cos_min_dihedral() const { return cos[min_dihedral_edge]; }
  const ExactCos& cos_max_dihedral() const { return cos[max_dihedral_edge]; }
};
TetFacts tet_facts(const Tet& t, const Circumsphere& s);

// Congruence key: the six squared edge lengths under the vertex labelling that makes them
// lexicographically smallest. Two tetrahedra are congruent (mirror images included) iff
// their keys are equal, because a tetrahedron is determined up to isometry by its six
// labelled edge lengths.
std::array<i128, 6> congruence_key(const Tet& t);

// Lexicographic order on grid points and tetrahedra (vertex lists), for canonical forms.
bool lex_less(const Vec3i& a, const Vec3i& b);
bool lex_less(const Tet& a, const Tet& b);
Tet sorted(Tet t);

}  // namespace certimesh::verifier::lattice
