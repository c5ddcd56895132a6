// Independent sets of vertices for parallel smoothing: a greedy colouring in which two
// vertices of one colour never share a tetrahedron, so their stars are disjoint and each
// can move (and rewrite its star's cached qualities) without seeing the other's move.
#pragma once
#include <cstdint>
#include <vector>

#include "meshers/improve/tet_complex.hpp"

namespace certimesh::improve {

// The colour classes of `vertices` (sorted, distinct) in colour order, each class in
// ascending vertex order: each vertex takes the smallest colour no earlier vertex it
// shares a tet with has. A function of the complex and the list alone.
std::vector<std::vector<int32_t>> color_vertices(const TetComplex& c, const std::vector<int32_t>& vertices);

}  // namespace certimesh::improve
