// Checking one Theorem14Case section (FORMAT.md): Theorem 14 for one box of p.
//   1. geometry: the checker derives the box (σ = (2+√6)/4; I = (σ, 3/2], J = [3−σ, 2]),
//      the box face vertices F, the facets of their hull (every plane through three of
//      them with all on one side) and the star: each facet triangle whose circumcircle has
//      no facet point strictly inside, oriented outward; the certificate's star must be
//      exactly this set; the searches' root box (doubles) must contain the exact box;
//   2. every search (min dihedral as max cot, max dihedral as max −cot, max radius-edge
//      ratio², and the "≥ 30°" statement where present): per star tetrahedron the leaves
//      tile the root exactly (bisection at the double nearest each midpoint), and every
//      leaf's claim holds in Arb: its bound dominates the six edge functions over the box
//      (naive enclosure, or the mean-value form after restricting monotone coordinates);
//      a "≥ 30°" leaf's six edges each by cot θ ≤ √3, or monotone (Arb, on the box
//      extended to a corner of the closed box) with θ ≥ 30° at that corner exactly in
//      Q(√6), or monotone in two coordinates with an exact polynomial sign certificate
//      along the closure edge;
//   3. the claims: the extremes' enclosures contain what the leaves (and the unit-cube
//      tetrahedra, present for every p: computed here) imply, and the theorem's bounds
//      [30°, 127.903°], 1.368 follow from them.
// Taken as given (not re-derived): connectivity (the star's cones are all the Delaunay
// tetrahedra with vertex p) and that no lattice sphere other than the unit cubes' is empty
// (the certificate must record none).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "checker/failures.hpp"

namespace certimesh::check {

struct Theorem14Report {
  int id = 0;
  int64_t leaves = 0, exact_checks = 0, split_boxes = 0;  // split_boxes: the checker's own sub-boxes of coarse leaves
  std::string summary;
};
Theorem14Report check_theorem14_case(std::string_view body, int threads, Failures& fail);

}  // namespace certimesh::check
