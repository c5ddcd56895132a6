// Graded-interior isosurface stuffing (thesis §3.5): uniformly fine tetrahedra at the
// boundary, coarse ones inside.
//
// The graded octree (graded_octree.hpp) and its background grid (graded_background.hpp)
// replace the BCC grid; then, as §3.5.5 says, the mesher is the uniform one: f at every
// background vertex (memoised), cut points on the cut edges and warping by the very code
// the uniform mesher runs (cut_points.cpp, warping.cpp: same α, same (z, y, x) order and
// ties, the same ordered-warping cascade), THE stencil table for the BCC tetrahedra, and
// every other background tetrahedron kept whole iff it has a positive vertex after warping.
// Memory and evaluations are proportional to the octree, not to the bounding box.
//
// Double-sided (options.double_sided, options.box): {f ≥ 0} as region 1 and {f ≤ 0} as
// region 2, both graded, within the box snapped outward to the lattice — as the uniform
// double-sided mesher: the region-2 tetrahedra are the inside's of −f (the sign-swapped
// stencils; whole background tetrahedra with a − vertex), every quadruple-zero tetrahedron
// is kept on one side, and only tetrahedra with their four vertices in the box are meshed.
// The octree is searched by a scan of the box, and its leaves include the two layers of
// cubes along the box's faces, inside and outside: near the box every background
// tetrahedron is a leaf BCC tetrahedron, so the box's hull, and the cut points and warping
// there (no lattice point outside the box counts), are the uniform mesher's. The interface
// is conforming: both sides are stencils of the same warped BCC tetrahedra, or the same
// whole tetrahedron.
#pragma once
#include "meshers/stuffing/uniform_stuffer.hpp"

namespace certimesh::stuffing {

// Meshes {f ≥ 0} (double-sided: and {f ≤ 0} in the box); result.stats.graded holds the
// per-kind counts. Throws InputError on bad options (--box without double-sided), NaN
// values, a search that would not fit in memory, or a surface the leaf width does not
// resolve (an isosurface crossing a background tetrahedron that is not a leaf BCC
// tetrahedron, e.g. a cut blue edge, or a part of the surface the continuation did not
// reach).
StuffingResult stuff_graded(const CutFunction& f, const StuffingOptions& options,
                            const StencilTable& table = StencilTable::standard());

}  // namespace certimesh::stuffing
