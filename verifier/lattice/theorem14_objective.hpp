// Theorem 14: the supremum of an Objective over the p-tetrahedra and the closed box of p,
// by best-first branch and bound (internal to theorem14.cpp; exposed for the tests).
//
// Guarantee: every p-tetrahedron's objective is <= UB at every point p of the closed box,
// unless `undecided` is not empty (boxes the search could not close: their bound still
// enters UB, but the search stopped splitting them), and W is attained (a proven lower
// bound of the objective) at the point `at` of tetrahedron witness_tet, or, for
// witness_tet = −1, W is the initial value W0 (a lattice tetrahedron's). Boxes are closed
// once their bound is within `tolerance` of W, so UB <= W + tolerance when nothing is
// undecided.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "verifier/lattice/theorem14_functions.hpp"
#include "verifier/lattice/theorem14_observer.hpp"

namespace certimesh::verifier::lattice::t14 {

struct PointLabel {
  std::array<double, 3> lo{}, hi{};   // thin enclosure of the point
  std::array<std::string, 3> name{};  // symbolic coordinate or decimal
  std::array<bool, 3> open{};         // coordinate sits on an open face
};
std::string point_str(const PointLabel& p);

struct ObjectiveMax {
  double W = -1e300, UB = -1e300;  // W: value attained (lower bound at a point); UB: proven sup
  int witness_tet = -1;            // -1: the initial lattice value
  PointLabel at;
  long long boxes = 0;
  std::vector<std::string> undecided;  // the first three boxes not closed
};

struct ObjectiveSearchSettings {
  double tolerance = 2e-7;      // a box closes once its bound is <= W + tolerance
  int max_depth = 36;           // halvings of each coordinate
  long long max_boxes = 400000;
};

// W0: a value attained elsewhere (the lattice tetrahedra's), the first incumbent.
// observer (may be null): receives every closed box, as objective_closed(g.id, obj, leaf).
ObjectiveMax maximize_objective(const Geometry& g, const std::vector<TetD>& tets, Objective obj, double W0, const ObjectiveSearchSettings& s,
                                Theorem14Observer* observer = nullptr);

}  // namespace certimesh::verifier::lattice::t14
