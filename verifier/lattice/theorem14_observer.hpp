// What Theorem 14's branch and bound tells an observer (a certificate writer): every closed
// box of each search, per case, through the engine's leaves (verifier/bnb/leaf.hpp).
//
// The searches run over the closed box of p (the double enclosure [blo_lo, bhi_hi] of each
// coordinate range, root of every search), one component per p-tetrahedron (its index in
// t14::Geometry::star):
//  * objective searches (maximisation of an Objective over the box): leaves closed by
//      EnclosureBound  (bound: a proven upper bound of the tetrahedron's objective over
//                       leaf.box, at most the final W + tolerance),
//      QueuedBound     (bound: the bound computed when the box was queued),
//      Undecided       (budget or depth reached; bound: the box's bound).
//  * the statement "every dihedral angle >= 30°" (case 3): leaves closed by Conjunction,
//    the evidence saying how each of the tetrahedron's six edges (kTetEdges order) closed.
#pragma once
#include <array>
#include <cstdint>

#include "verifier/bnb/leaf.hpp"

namespace certimesh::verifier::lattice {

// The three functions of p maximised over a box, each as the maximum of six smooth
// components per p-tetrahedron (one per edge k).
enum class Objective : uint8_t {
  MinDihedralCot,          // cot θ_k: the supremum gives the minimum dihedral angle
  MaxDihedralNegCot,       // −cot θ_k: the supremum gives the maximum dihedral angle
  RadiusEdgeRatioSquared,  // R² / ℓ_k²: the supremum gives the maximum radius-edge ratio, squared
};
constexpr int kObjectives = 3;
const char* objective_name(Objective o);  // "min dihedral", "max dihedral", "max radius-edge"

// How one edge's "θ >= 30°" closed over a box.
struct EdgeTest {
  bnb::Closure closure = bnb::Closure::Undecided;  // EnclosureBound (cot θ <= cot 30° by the
                                                   // interval or mean-value bound), ExactCorner,
                                                   // ExactSegment or Counterexample
  uint8_t corner = 0;       // ExactCorner/ExactSegment: bit i set = the corner's coordinate i
                            // is the box's upper end (Geometry::box[i].hi), else its lower end
  int8_t segment_axis = -1;  // ExactSegment: the closure edge runs along this axis from the
  int8_t segment_log2 = 0;   // corner, over a length 2^-segment_log2
};
using MinAngle30Evidence = std::array<EdgeTest, 6>;

struct Theorem14Observer {
  virtual ~Theorem14Observer() = default;
  virtual void objective_closed(int case_id, Objective objective, const bnb::Leaf<3>& leaf) = 0;
  virtual void min_angle_30_closed(int case_id, const bnb::Leaf<3, MinAngle30Evidence>& leaf) = 0;
};

}  // namespace certimesh::verifier::lattice
