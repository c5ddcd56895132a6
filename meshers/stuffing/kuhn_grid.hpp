// The Kuhn-grid background of the surface-graded mesher (issue 17, `stuff --graded-surface
// --grid kuhn`): the Kuhn (Freudenthal) triangulation graded by longest-edge bisection with
// conforming closure (Rivara), the grid family of cases::kuhn_bisection_patch, whose every
// tetrahedron is one of a scheme's classes.
//
//   top     the Kuhn triangulation of cubes of side 2^(K+1)·H (six tetrahedra around each
//           cube's (1,1,1) diagonal), every tetrahedron bisected three times: the level-K
//           grid, cubes of side 2^K·H whose diagonals meet at the corners and centres of the
//           first cubes. Three more bisections give the same grid at half the size, so every
//           transition of a multi-level grid is the patch's start-3 transition (K G3 → K G6,
//           cases/surface_patches.hpp) — not the start-0 one, which only the Kuhn grid
//           itself has as its coarse side;
//   size    a K tetrahedron (a multiple of three bisections) of level k > 0 is bisected three
//           times (to its eight level-(k−1) K descendants) while h < 2^k·H at every one of
//           its vertices, or one of them is in `fine_at` (the stuffer's retries) with its
//           fine_at_level below k (0 unless a pinch round carried it from a coarser H). A K
//           tetrahedron spans its cube in every axis, so with h monotone across an axis plane
//           the refined region is whole cubes on one side of a cube face: one planar
//           transition, the patch's. A closure (C or B) tetrahedron with a vertex in
//           `fine_at` refines the K tetrahedron it was bisected from to its eight K
//           descendants, which are sized in turn: every tetrahedron at a `fine_at` vertex
//           ends a level-0 K tetrahedron;
//   closure every tetrahedron with a grid vertex at the midpoint of an edge is bisected,
//           until none is (conforming; C and B tetrahedra of the Sommerville cycle K → C → B
//           → K/2 on the coarse side of a transition), and the size rule runs on the K
//           tetrahedra the closure completes.
// A bisection splits the unique longest edge at its midpoint (std::logic_error on a tie: a
// tetrahedron outside the cycle). Each output tetrahedron is classified by its exact integer
// shape against the scheme's classes (SchemeShapes); one that matches none is an InputError
// naming where. Levels: a tetrahedron between 3j and 3j + 2 bisections below the level-K
// grid is of level K − j (the level of the K tetrahedron it comes from); `closure` names its
// Sommerville class ("K", "C" or "B").
//
// Coordinates are doubled finest-cube coordinates (world = origin + (H/2)·p): the level-0
// cubes have side 2, as the red-green grid's level-0 BCC black edges.
#pragma once
#include "meshers/stuffing/surface_graded_grid.hpp"

namespace certimesh::stuffing {

SurfaceGradedGrid kuhn_grid(const SizeField& h, const SurfaceGradedGridOptions& o, const SchemeShapes& shapes);

}  // namespace certimesh::stuffing
