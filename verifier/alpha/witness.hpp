// Witnesses: configurations of the case space that exist for every α of a regime, and
// rigorous enclosures of what they show over a box of α.
//
// An AngleWitness is one subproblem of a case with its parameters λ fixed. The case is in
// the enumeration of every α of its regime (alpha_box.hpp), and its vertices sit at
// P + (lo(α) + λ(hi(α) − lo(α)))·D with lo, hi = a + b·α: a point of the case's (closed)
// configuration space for every α. So its angle θ_w(α) is an angle the case space reaches
// at α — attained, or a limit of attained angles where λ sits at an open segment end — and
//   min column:  F(α) = inf over the case space ≤ θ_w(α)   for every α of the regime,
//   max column:  G(α) = sup over the case space ≥ θ_w(α),
// whatever the case space's other configurations do. A FlatWitness is four vertices at
// segment ends (a + b·α each) whose triple product over a box of α is ≤ 0 (a case that may
// flatten: no dihedral bound, F = 0°, G = 180°) or < 0 (a BCC tetrahedron that inverts:
// unsafe α).
#pragma once
#include <array>
#include <string>

#include "verifier/alpha/alpha_box.hpp"
#include "verifier/angle_problem.hpp"

namespace certimesh::verifier::alpha {

struct AngleWitness {
  AngleProblem problem;            // the subproblem (segments; a dihedral's c, d at ends)
  std::array<double, 3> lambda{};  // its parameters
  int part = 0;                    // the setting's case part it comes from (setting.hpp)
  std::string case_id;
  std::array<double, 2> found_at{};  // the α where a probe found it, and its angle there
  double found_angle = 0;
};

// Can the witness bound this column? Dihedral angles bound both dihedral columns; plane
// angles the plane columns, and the exposed columns when the face can be exposed.
bool witness_bounds(const AngleWitness& w, Column c);

struct AngleRange {
  bool ok = false;  // false: nothing is known (y ≤ 0 on the whole box, or NaN)
  // true: y's enclosure reaches 0, the configuration may be flat or inverted at some α of
  // the box. [lo, hi] then encloses θ_w at every α where it is not, and at the others the
  // verifier's bound is no dihedral bound (0° for a min column, 180° for a max column) or
  // a flat plane angle (0° or 180°): a min column's F(α) ≤ hi and a max column's G(α) ≥ lo
  // still hold at every α of the box, which is all a score bound needs.
  bool flat = false;
  double lo = 0, hi = 180;  // degrees, lo rounded down, hi rounded up
};
// Encloses θ_w(α) for every α in the box: the atan2 arguments (Dual in α) give the naive
// range, intersected with the mean-value form around the box's centre; where y may reach 0
// (typically a box touching α = 0, whose segment end parts shrink to points) the one-sided
// range of AngleRange::flat.
AngleRange angle_range(const AngleWitness& w, const AlphaBox& box);
// θ_w at one α in double arithmetic (an estimate: for ranking witnesses, never a bound).
double angle_estimate(const AngleWitness& w, double alpha_long, double alpha_short);

struct FlatWitness {
  std::array<cases::Segment, 4> vertex{};  // each a point segment (lo == hi = a + b·α)
  std::string what;                        // the case or placement, for reports
};
// Encloses the triple product [b − a, c − a, d − a] over the box.
std::array<double, 2> orient_range(const FlatWitness& f, const AlphaBox& box);

}  // namespace certimesh::verifier::alpha
