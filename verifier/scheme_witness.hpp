// A witness of a scheme's whole class (cases/scheme.hpp: a cut case of a format 3 class, or a
// whole case) as a configuration of the surface-graded mesher (issue 17), and its replay
// through that mesher — `stuff --graded-surface --lattice-config FILE`, the same grid, class
// map, stencils, clamp and warping as a real mesh (meshers/stuffing/surface_graded_*).
//
// Realization. The class is looked up in the mesher's own red-green grid (red_green_grid, H 1,
// origin 0) at top level 1 under a planar sizing field (witness_size_fields): level 1 on one
// side of a lattice plane through the origin, level 0 on the other — the planar transition the
// scheme's patch models (cases::red_green_patch) — as a grid tetrahedron whose vertices' stars
// the mesher's SchemeClassMap matches to the witness's class and at which the mesher's
// diagonal rule (mesher_triangulation: its tie-break is by grid position) outputs the case's
// tetrahedron: the one nearest the origin, for the first of the six transition orientations
// (fine side +z, −z, +x, −x, +y, −y) that has one. The match's congruence, composed where
// needed with a self-congruence of the class (a mirror symmetry swapping two vertices: the same
// configuration, the same angles), maps the case's vertices onto the grid. Values: + vertices +1, − vertices −1, 0 vertices at their lattice
// point 0; a warped 0 vertex the sign opposite to the grid neighbour it warps toward (+1 when
// that neighbour is no class vertex, which then gets −1), with the cut on that edge at the
// witness fraction; a cut-point vertex's cut at its witness fraction on its grid edge. Every
// other sign change lies at an edge's midpoint (values ±1, no listed cut: the linear
// crossing), and 1/2 is above every threshold (p/q)·α ≤ α < 1/2, so nothing else warps (rows
// with an α of 1/2 are not realized).
// Not realizable — the independent-warp case model allows more than a mesher does — with the
// reason: a row the surface-graded mesher does not mesh (ordered or double-sided), a warp
// toward a 0 vertex (it needs that vertex to warp later, a warping order the
// mesher does not take), two warps meeting at one neighbour with opposite signs, no grid
// tetrahedron of the class, or none at which the mesher outputs the case's tetrahedron.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "cases/scheme.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "verifier/angle_problem.hpp"

namespace certimesh::verifier {

// The six sizing fields the realization tries, h = 0.9995 + |x_a ∓ 1024|/1024 along axis a:
// below 2 (the level-1 black edge at H 1) exactly where x_a ≥ 0 (resp. ≤ 0) among the level-1
// lattice points (integer coordinates), so every level-1 tetrahedron with all its vertices on
// that side is red-refined and no other one is.
std::vector<std::string> witness_size_fields();

struct ClassRealization {
  std::string unrealizable;           // non-empty: why the witness has no configuration
  // With unrealizable: the config is the nearest realizable one — the witness's labels and
  // cuts at a grid tetrahedron of its class where the mesher outputs another triangulation.
  bool nearest = false;
  LatticeConfig config;               // on the graded surface (a witness_size_fields field, top level 1), H 1, origin 0
  std::array<Vec3i, 4> background{};  // the class's grid tetrahedron, in class vertex order (doubled coordinates)
  int level = 0;                      // its red parent's level
  std::string closure;                // "red" or its green kind
  std::array<Vec3d, 4> position{};    // where the case's vertices come out (world, H 1)
  // The class's self-congruence the realization used (class vertex k placed where the class
  // map puts vertex symmetry[k]); identity unless the mesher outputs the case only mirrored.
  std::array<int, 4> symmetry{0, 1, 2, 3};
};

// c: a case of scheme s's whole classes (enumerate_whole_cases); param: its vertices' segment
// parameters (witness_parameters).
ClassRealization realize_class_witness(const cases::Scheme& s, const cases::TetCase& c, const std::array<double, 4>& param, const cases::RowSpec& row);

struct ClassReplay {
  bool found = false;          // the mesher emitted a tetrahedron at the witness positions
  double angle_deg = 0;        // the problem's angle measured on it (double)
  int32_t output_tet = -1;     // in the replay's mesh
  int32_t background_tet = -1;  // its grid tetrahedron (the realization's background, checked)
  std::string why;             // when not found
  // The column's extreme (verifier::Column order) over the output tetrahedra of the class's
  // background tetrahedron (exposed: over their boundary triangles); NaN when none.
  double class_extreme_deg = std::numeric_limits<double>::quiet_NaN();
};

// stuff_surface_graded_parts on the configuration: its grid (graded_surface), the row's α,
// no retries (the grid is the configuration's); refused or not emitted → found = false.
ClassReplay replay_class_witness(const ClassRealization& r, const AngleProblem& p, int column, const cases::Scheme& s, const cases::RowSpec& row);

}  // namespace certimesh::verifier
