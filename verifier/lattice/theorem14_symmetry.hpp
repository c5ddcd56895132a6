// Theorem 14: the reduction to four boxes, machine-checked on the boxes the proof uses.
//
// The thesis reduces every p ∈ R³ to p ∈ I³, I²×J, I×J² or J³ (I = (σ, 3/2], J = [3−σ, 2])
// by symmetries of SC_0 that carry R(p, 0) to R(g·p, 0): per axis, translations x → x + n and
// reflections x → n − x (n ∈ Z), and permutations of the axes. This checks that claim:
//  * per axis, the images of I and J under x → x + n and x → n − x (every n whose image meets
//    [0, 1]) cover [0, 1] — hence, by the translations, all of R — decided exactly in Q(√6)
//    with open and closed ends;
//  * the images of I lie in (σ, 3−σ) + Z and those of J in [3−σ, 1+σ] + Z (the two and three
//    removed points per axis are carried along);
//  * every assignment of I or J to the three axes is carried by an axis permutation to one of
//    the four boxes (I-axes first, as build_geometry orders them).
#pragma once
#include <string>
#include <vector>

#include "verifier/lattice/theorem14_exact.hpp"

namespace certimesh::verifier::lattice::t14 {

struct SymmetryReduction {
  bool holds = false;
  int images = 0;                   // interval images examined per axis
  int patterns = 0;                 // axis-type assignments carried to a box
  std::vector<std::string> notes;   // what failed
};

// I, J: the axis ranges the proof's boxes use (Geometry::box of cases 1 and 4); sigma: the
// half-side of the forbidden cube, (2+√6)/4.
SymmetryReduction check_symmetry_reduction(const AxisRange& I, const AxisRange& J, const Q6& sigma);

}  // namespace certimesh::verifier::lattice::t14
