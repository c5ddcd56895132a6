// Theorem 14: "every dihedral angle of a p-tetrahedron is >= 30°", decided for boxes whose
// infimum is exactly 30° on an open face (case 3), where no enclosure of the minimum can
// separate it from 30° (internal to theorem14.cpp; exposed for the tests).
//
// Depth-first branch and bound in cot space over the closed box of p, one component per
// p-tetrahedron: a tetrahedron closes over a box when each of its six edges does, by
//  * its interval or mean-value bound below cot 30° (EnclosureBound), or
//  * being monotone in all three coordinates towards a corner of the closed box, on the
//    box extended to that corner, with the exact Q(√6) value there >= 30° (ExactCorner:
//    then every point of the box is at least as large), or
//  * being monotone in two coordinates, the third decided exactly along the closure edge
//    (ExactSegment: a polynomial sign certificate over Q(√6)), or
//  * a proven value < 30° at a point (Counterexample: the statement fails).
// Outcome: Proven when every box closed without a counterexample; Counterexample; or
// Undecided (a box at max_depth or past max_boxes).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "verifier/lattice/theorem14_functions.hpp"
#include "verifier/lattice/theorem14_observer.hpp"

namespace certimesh::verifier::lattice::t14 {

// θ_e(p) >= 30° exactly at a point p of Q(√6)³ (edge e of (p, s.a, s.b, s.c), kTetEdges).
bool angle_at_least_30_exact(const std::array<Q6, 3>& p, const StarTet& s, int edge);

// θ_e >= 30° exactly on the segment p = base + dir·t·e_axis, t ∈ [0, 2^-k].
bool angle_ge30_on_segment(const StarTet& s, int edge, const std::array<Q6, 3>& base, int axis, int dir, int k);

struct MinAngle30 {
  Outcome outcome = Outcome::Undecided;
  long long boxes = 0, exact_corners = 0;  // exact_corners: exact corner and segment decisions
  std::vector<std::string> notes;          // counterexamples, undecided boxes
};

// observer (may be null): receives every closed box, as min_angle_30_closed(g.id, leaf).
MinAngle30 prove_min_angle_30(const Geometry& g, const std::vector<TetD>& tets, int max_depth, long long max_boxes,
                              Theorem14Observer* observer = nullptr);

}  // namespace certimesh::verifier::lattice::t14
