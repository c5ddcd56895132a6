// A witness of a scheme's whole class (cases/scheme.hpp: a cut case of a format 3 class, or a
// whole case) as a configuration of the surface-graded mesher (issue 17), and its replay
// through that mesher — `stuff --graded-surface --lattice-config FILE`, the same grid, class
// map, stencils, clamp and warping as a real mesh (meshers/stuffing/surface_graded_*).
//
// Realization. The class is looked up in the mesher's own grid of the scheme's family
// (cases::Scheme::grid: red_green_grid or kuhn_grid, through surface_graded_grid; H 1, origin
// 0) at top level 1 under a planar sizing field (witness_size_fields): level 1 on one side of
// a lattice plane through the origin, level 0 on the other — the planar transition the
// scheme's patch models (cases::red_green_patch; cases::kuhn_bisection_patch(3, 3): a level-1
// Kuhn grid bisected to level 0 on one side of an axis plane, closed by bisection) — as a grid
// tetrahedron whose vertices' stars
// the mesher's SchemeClassMap matches to the witness's class and at which the mesher's
// diagonal rule (mesher_triangulation: its tie-break is by grid position) outputs the case's
// tetrahedron: the one nearest the origin, for the first of the six transition orientations
// (fine side +z, −z, +x, −x, +y, −y) that has one. The match's congruence, composed where
// needed with a self-congruence of the class (a mirror symmetry swapping two vertices: the same
// configuration, the same angles), maps the case's vertices onto the grid. Values: + vertices +1, − vertices −1, 0 vertices at their lattice
// point 0; a warped 0 vertex the sign opposite to the grid neighbour it warps toward (+1 when
// that neighbour is no class vertex, which then gets −1), with the cut on that edge at the
// witness fraction — toward a class vertex that warps too (the unordered case model's warp
// toward a point that warps later), the configuration's "order" lists it before its target,
// and the mesher warps it first (its cut then gone when the target warps); a cut-point vertex's cut at its witness fraction on its grid edge. Every
// other sign change lies at an edge's midpoint (values ±1, no listed cut: the linear
// crossing), and 1/2 is above every threshold (p/q)·α ≤ α < 1/2, so nothing else warps (rows
// with an α of 1/2 are not realized).
// Not realizable — the independent-warp case model allows more than a mesher does — with the
// reason: a row the surface-graded mesher does not mesh (ordered or double-sided), a warp
// toward a 0 vertex that stays at its lattice point (no cut on that edge), warps toward each
// other in a cycle, two warps meeting at one neighbour with opposite signs, no grid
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
// below 2 (the level-1 edge 2^1·H at H 1: red-green black edge, Kuhn cube edge) exactly where
// x_a ≥ 0 (resp. ≤ 0) among the level-1 grid vertices (world coordinates integers; Kuhn: even
// integers, the level-1 cubes' corners). Both families refine a level-1 tetrahedron to level
// 0 iff h < 2 at all four of its vertices (surface_graded_grid.hpp, kuhn_grid.hpp), so the
// refined ones are exactly those with every vertex on that side: red-green, the red-refined
// tetrahedra of the red-green patch; Kuhn, the K tetrahedra of the level-1 cubes on that side
// of the cube-face plane x_a = 0 (a K tetrahedron spans its cube in every axis), the C and B
// tetrahedra across it coming from the closure — the g3-s3 patch's transition. Level 0 is
// the finest, so nothing else is refined by size.
std::vector<std::string> witness_size_fields();

struct ClassRealization {
  std::string unrealizable;           // non-empty: why the witness has no configuration
  // With unrealizable: the config is the nearest realizable one — the witness's labels and
  // cuts at a grid tetrahedron of its class where the mesher outputs another triangulation.
  bool nearest = false;
  LatticeConfig config;               // on the graded surface (the scheme's grid family, a witness_size_fields field, top level 1), H 1, origin 0
  std::array<Vec3i, 4> background{};  // the class's grid tetrahedron, in class vertex order (doubled coordinates)
  int level = 0;                      // its red parent's level
  std::string closure;                // "red" or its green kind (Kuhn: "K", "C" or "B")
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

// stuff_surface_graded_parts on the configuration: its grid (graded_surface: family, field,
// top level), the row's α,
// no retries (the grid is the configuration's); refused or not emitted → found = false.
ClassReplay replay_class_witness(const ClassRealization& r, const AngleProblem& p, int column, const cases::Scheme& s, const cases::RowSpec& row);

}  // namespace certimesh::verifier
