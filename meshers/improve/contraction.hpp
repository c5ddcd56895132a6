// Edge contraction: edge ab collapses to one vertex at a point p; the tets around ab
// disappear and every other tet of a or b takes the new vertex. Only when the link
// condition holds (Lk(a) ∩ Lk(b) = Lk(ab), with the boundary coned to a vertex at infinity
// so that a boundary vertex's link is a sphere too), which keeps the mesh a 3-manifold with
// the boundary's topology — and rules out contracting an interior edge between two boundary
// vertices, which would pinch the domain.
//
// p: for an interior edge, its midpoint or either end; with one boundary end, that end; for
// a boundary edge, either end or the midpoint projected onto the zero-surface, and only
// where the surface is nearly flat (OpSettings::max_surface_bend_deg). The best admissible
// choice is proposed if its worst tet beats the worst of the star of a and b.
#pragma once
#include <cstdint>

#include "meshers/improve/operation.hpp"
#include "meshers/improve/surface_projection.hpp"

namespace certimesh::improve {

// `surface` (may be null: boundary edges are then contracted to an end only) places the
// midpoint of a boundary edge; its cut-function calls are added to *evaluations.
bool propose_contraction(const TetComplex& c, int32_t a, int32_t b, const OpSettings& s, const SurfaceProjector* surface, Operation& op,
                         int64_t* evaluations);

// The link condition for edge ab (exposed for the tests).
bool link_condition(const TetComplex& c, int32_t a, int32_t b);

}  // namespace certimesh::improve
