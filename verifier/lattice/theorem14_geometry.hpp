// Theorem 14: the exact, finite part of the proof (internal to theorem14.cpp; exposed
// for the tests).
//
//  build_geometry: the removed points X, the box face vertices F, the facets of their hull
//    H (all supporting planes through three face vertices, exact), and the p-tetrahedra:
//    (p, a, b, c) for every triangle abc of a facet's points whose circumcircle has no
//    facet point strictly inside (both diagonals of every square and rectangle).
//  check_connectivity: exact Q(√6) proof, see theorem14.hpp.
//  lattice_tetrahedra: the Delaunay tetrahedra of S without p (unit-cube shapes and the
//    empty spheres through face vertices), exact.
#pragma once
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "geometry/vec3.hpp"
#include "verifier/lattice/exact_tet.hpp"
#include "verifier/lattice/theorem14.hpp"
#include "verifier/lattice/theorem14_exact.hpp"

namespace certimesh::verifier::lattice::t14 {

struct Facet {
  Vec3i n;                // outward normal (primitive); n·x <= d on H
  i128 d = 0;
  std::vector<int> pts;   // indices into Geometry::F of the points on the facet
};

struct StarTet {
  Vec3i a, b, c;  // (b−a)×(c−a) points out of H, so (p, a, b, c) is positively oriented
  int facet = 0;
};

struct Geometry {
  int id = 0;
  std::string name;             // "I³", "I²×J", ...
  std::array<bool, 3> J{};      // axis of type J (3 points removed) or I (2)
  std::array<int, 3> m{};       // hole extent: 3 (I) or 4 (J); removed coordinates 1..m−1
  Box3 box;                     // exact, with the open faces
  std::array<double, 3> blo_lo{}, blo_hi{}, bhi_lo{}, bhi_hi{};  // enclosures of the ends
  std::array<std::string, 3> lo_name, hi_name;
  std::vector<Vec3i> F;         // box face vertices
  std::vector<Facet> facets;
  std::vector<StarTet> star;
  long removed_count = 0;
  bool removed(const Vec3i& q) const {
    for (int i = 0; i < 3; ++i)
      if (q[i] < 1 || q[i] > m[i] - 1) return false;
    return true;
  }
};

// case 1..4; sigma_scale != 1 replaces σ by a dyadic rational near σ·scale (tests).
Geometry build_geometry(int id, double sigma_scale = 1.0);

struct Connectivity {
  Outcome outcome = Outcome::Undecided;
  long long checks = 0;            // exact sign decisions made
  std::vector<std::string> notes;  // counterexamples (p, tetrahedron, point) or failures
};
Connectivity check_connectivity(const Geometry& g);

struct LatticeExtreme {
  ExactCos cos;          // for angles
  Ratio ratio2;          // for the radius-edge ratio
  std::string source;    // "unit cube (*)" / "lattice tetrahedron ..."
  std::string where;     // "every p" / "p outside sphere ..."
};
struct LatticeTets {
  int spheres_kept = 0, tets_kept = 0;
  int spheres_always_containing_p = 0;
  LatticeExtreme min_angle, max_angle, max_ratio;
  bool min_angle_is_30 = false;
  // false: an empty sphere passes through a point that is not a box face vertex, so the
  // enumeration's completeness argument (the Voronoi cubes) fails and nothing is proven.
  bool consistent = true;
  std::vector<std::string> notes;
};
LatticeTets lattice_tetrahedra(const Geometry& g);

std::string point_str(const Vec3i& v);

// The lattice search window of a sphere of centre centre_num/D and radius √R2N/|D|: per axis
// an integer range holding the centre ± (radius + 1), from outward-rounded arithmetic (so
// never smaller than the exact one).
std::array<std::pair<int64_t, int64_t>, 3> sphere_window(const std::array<i128, 3>& centre_num, i128 D, i128 R2N);

}  // namespace certimesh::verifier::lattice::t14
