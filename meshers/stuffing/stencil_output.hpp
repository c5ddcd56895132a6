// The output tetrahedra of one BCC background tetrahedron, for both meshers (uniform_stuffer,
// graded_stuffer): its stencil (thesis Fig. 3.3) for the sign pattern as region 1 and,
// double-sided, the sign-swapped stencil as region 2 (§3.1.4: the outside is the inside of
// −f); a quadruple-zero tetrahedron goes, once, to the candidates resolve_quadruple_zero
// decides.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/quadruple_zero.hpp"
#include "meshers/stuffing/stencil_table.hpp"

namespace certimesh::stuffing {

// v: the tetrahedron's lattice points in its orientation's vertex order; edge_of(e): the id
// of its edge e (bcc::kTetEdgeVertices order); emit(ids, region, surface_faces) per output
// tetrahedron.
template <class G, class EdgeOf, class Emit>
inline void stencil_tets(const StencilTable& table, int orientation, int pattern, bool two_sides, OutputVertices<G>& vmap, const int64_t (&v)[4],
                         EdgeOf&& edge_of, std::vector<QuadrupleZeroCandidate>& qz, Emit&& emit) {
  for (int side = 1; side <= (two_sides ? 2 : 1); ++side) {
    const StencilEntry& e = table.entry(orientation, side == 1 ? pattern : swapped_pattern(pattern));
    if (e.count == 0) continue;
    if (e.quadruple_zero) {
      if (side == 1) qz.push_back({{vmap.point(v[0]), vmap.point(v[1]), vmap.point(v[2]), vmap.point(v[3])}});
      continue;
    }
    for (int t = 0; t < e.count; ++t) emit(vmap.stencil_tet(e.tets[t], v, edge_of), int8_t(side), e.tets[t].surface_faces);
  }
}

}  // namespace certimesh::stuffing
