// Edge removal (Shewchuk, "Two discrete optimization algorithms for the topological
// improvement of tetrahedral meshes", 2002): the m tets around edge ab are replaced by
// 2(m − 2) tets — a triangulation of the ring polygon u_0 … u_{m−1}, each triangle t
// joined to a and to b. Among all triangulations, dynamic programming over the ring's
// sub-polygons finds the one whose worst tet is best (O(m³) triangles). m = 3 is the 3-2
// flip and m = 4 the 4-4 flip.
//
// A boundary edge (two boundary triangles abu_0, abu_m) has an open ring u_0 … u_m, closed
// by the new edge u_0u_m: its m tets become 2(m − 1), and the boundary triangles abu_0,
// abu_m become au_0u_m, bu_mu_0 — the surface's 2-2 flip. Only where the surface is nearly
// flat (OpSettings::max_surface_bend_deg), the boundary edge is manifold and u_0u_m is not
// an edge already; the boundary keeps its vertices and topology.
#pragma once
#include <cstdint>

#include "meshers/improve/operation.hpp"

namespace certimesh::improve {

// The best removal of edge ab (t: a tet containing both) whose worst new tet beats the
// worst old one by more than s.min_gain, every new tet admissible. False if there is none.
bool propose_edge_removal(const TetComplex& c, int32_t a, int32_t b, int32_t t, const OpSettings& s, Operation& op);

}  // namespace certimesh::improve
