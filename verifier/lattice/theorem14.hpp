// Theorem 14 / Table 4.2: S = {p} ∪ (SC_0 \ R(p, 0)), R the forbidden cube of half-side
// σ = (2+√6)/4, for p in each of the four boxes I³, I²×J, I×J², J³ (I = (σ, 3/2],
// J = [3−σ, 2]).
//
// What is proved, per box (all Delaunay tetrahedra = every tetrahedron of S whose
// circumsphere has no point of S strictly inside; the point set is cospherical, so this is
// the union over all Delaunay tetrahedralizations, never one perturbed triangulation):
//  * connectivity (exact, Q(√6)): p is strictly inside every facet plane of H, the hull of
//    the box face vertices, and for every triangle abc of a facet whose circumcircle has
//    no facet point strictly inside, every point of S other than p and the facet's points
//    is strictly outside the sphere through p, a, b, c. With the facet Delaunay cells
//    tiling every facet (checked by area), this shows the tetrahedra with vertex p are
//    exactly those cones, for every Delaunay tetrahedralization.
//  * the tetrahedra without p (exact, p-independent): a lattice sphere empty of S is a unit-
//    cube circumsphere or passes through box face vertices only (a point with its six axis
//    neighbours in S pins the centre to its unit Voronoi cube); the latter are enumerated
//    from 4-subsets of face vertices, with the radius bound √3 + diam(removed)/2, and kept
//    when p can be outside them.
//  * angles and radius-edge ratios of the tetrahedra with vertex p: interval branch and
//    bound over the closure of the box (the extremes of a continuous function over the
//    half-open box are the extremes over its closure, reported as infimum/supremum with
//    the limit point when they sit on an open face).
//
// Three outcomes per check: Proven, Counterexample (a point p and the failing tetrahedron),
// Undecided (a box the branch and bound could not close, or a part not checked).
#pragma once
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "verifier/lattice/theorem14_observer.hpp"

namespace certimesh::verifier::lattice {

namespace t14 {
struct Geometry;
}

enum class Outcome { Proven, Counterexample, Undecided };
std::string outcome_name(Outcome o);

struct Theorem14Options {
  int max_depth = 36;        // halvings of each coordinate before a leaf box is undecided
  bool progress = false;     // progress on stderr
  double sigma_scale = 1.0;  // tests: σ' = σ·scale (a dyadic rational; same points removed)
  int only_case = 0;         // 0: all four cases; 1..4: that case only (tests, benchmark)
  Theorem14Observer* observer = nullptr;  // receives every closed box of the branch and bound
  // Tests only: alter a case's geometry before its connectivity check, or before its
  // tetrahedra without p are enumerated (to show that a failed sanity check is not proven).
  std::function<void(t14::Geometry&)> mutate_before_connectivity, mutate_before_lattice_tetrahedra;
};

// A proven enclosure [lo, hi] of an infimum or supremum, with the point of the closed box
// where it is attained or approached.
struct Extremum {
  double lo = 0, hi = 0;   // rigorous: lo <= value <= hi
  std::string text;        // printed like Table 4.2 ("≈31.962°", "< 127.903°", ...)
  std::string at;          // "(σ, σ, σ)", ...
  bool on_open_face = false;  // true: approached at a limit point only (not attained there)
  std::string source;      // "p-tetrahedron", "unit cube (*)", "lattice tetrahedron"
};

struct Theorem14Case {
  int id = 0;                  // 1..4
  std::string box;             // "I³" ...
  Outcome connectivity = Outcome::Undecided;
  Outcome angles = Outcome::Undecided;
  std::string min_dihedral, max_dihedral, max_radius_edge;  // printed bounds
  double min_dihedral_value = 0, max_dihedral_value = 0, max_radius_edge_value = 0;
  Extremum min_dih, max_dih, max_ratio;
  std::string attained_at;     // limit point of the minimum dihedral angle (Table 4.2 column)
  // Sizes of the enumeration (a wrong enumeration changes these).
  int removed = 0, face_vertices = 0, facets = 0, p_tetrahedra = 0, lattice_spheres = 0, lattice_tetrahedra = 0;
  long long connectivity_checks = 0, boxes = 0;
  std::vector<std::string> notes;  // counterexamples, undecided boxes
};

struct Theorem14Result {
  std::vector<Theorem14Case> cases;
  // The reduction of every p ∈ R³ to the four boxes by symmetry (theorem14_symmetry.hpp):
  // Proven when machine-checked; otherwise the theorem is not proven.
  Outcome reduction = Outcome::Undecided;
  std::vector<std::string> notes;
  Outcome outcome() const;
  std::vector<std::string> failure_lines() const;
};

Theorem14Result prove_theorem14(const Theorem14Options& options = {});

}  // namespace certimesh::verifier::lattice
