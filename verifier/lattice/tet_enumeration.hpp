// Complete enumeration of lattice tetrahedra with bounded circumradius, modulo the
// translations of a sublattice, and canonical forms under that sublattice's translations
// and the cube group O_h.
//
// WHY IT IS FINITE AND COMPLETE. A tetrahedron with circumradius <= R has every edge
// <= 2R (all four vertices lie on a sphere of radius R). Let G ⊂ L be the translation
// group (a sublattice): every tetrahedron with vertices in L is a G-translate of exactly
// one tetrahedron whose lexicographically smallest vertex is one of the coset
// representatives of L/G (translations preserve lexicographic order, so the smallest
// vertex moves inside one coset, which contains exactly one representative). The other
// three vertices are then points of L lexicographically after it and within distance 2R
// of it: a finite set. The enumerator visits every unordered triple of them (so every
// tetrahedron of that normal form exactly once), and keeps the non-degenerate ones whose
// exact circumradius² is <= R² (the bound is an exact rational: no tetrahedron on the
// boundary is lost to rounding).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "geometry/lattices.hpp"
#include "verifier/lattice/exact_tet.hpp"

namespace certimesh::verifier::lattice {

using certimesh::lattice::Lattice;

struct EnumerationSpec {
  Lattice vertices;      // L: where the vertices live
  Lattice translations;  // G ⊂ L: tetrahedra are enumerated modulo G-translations
  int unit = 0;          // grid 2^unit for coordinates
  Ratio max_radius2;     // R² in grid units² (inclusive)
};

struct EnumerationStats {
  int64_t coset_representatives = 0;
  int64_t triples = 0;       // unordered vertex triples visited (pairwise within 2R)
  int64_t degenerate = 0;    // coplanar
  int64_t too_large = 0;     // circumradius > R
  int64_t tetrahedra = 0;    // passed to the callback
};

// Calls f(tet, sphere) for each tetrahedron of the normal form above, vertices sorted
// lexicographically. Guarantee: every tetrahedron with vertices in L and circumradius² <=
// max_radius2 has exactly one G-translate among the calls.
EnumerationStats enumerate_tetrahedra(const EnumerationSpec& spec, const std::function<void(const Tet&, const Circumsphere&)>& f);

// The symmetry group used for "up to symmetry": translations by G composed with the 48
// elements of O_h. It maps L and every lattice containing G that is O_h-invariant (the
// coarser lattice of a check) onto themselves, so it preserves every property a lattice
// check tests (angles, radius, which lattice points lie inside the circumsphere).
class LatticeSymmetry {
 public:
  LatticeSymmetry(const Lattice& vertices, const Lattice& translations, int unit);
  // The smallest (lex_less) sorted image of t under the group, translated so that its
  // smallest vertex is a coset representative: equal for t and t' iff t' is in t's orbit.
  Tet canonical(const Tet& t) const;
  // A presentable member of the orbit: its bounding box starts in [0, P)³ (P the period
  // of G) and, among those, it has the smallest largest coordinate, then is lex smallest.
  Tet presentable(const Tet& t) const;
  const std::vector<Vec3i>& representatives() const { return reps_; }

 private:
  Lattice vertices_, translations_;
  int unit_;
  std::vector<Vec3i> reps_;
};

}  // namespace certimesh::verifier::lattice
