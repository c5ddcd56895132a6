// Vertex insertion (Klingner and Shewchuk 2007 §4, simplified): a new vertex inside a bad
// tet, a cavity grown from that tet across every face the new vertex would make a bad tet
// with, the cavity re-coned from the new vertex, and the vertex moved to the best point of
// its new star by the smoothing's climb (smoothing.hpp). Proposed when the worst new tet
// beats the worst tet of the cavity. The new vertex is interior: boundary faces of the
// cavity keep their triangles and get the new vertex as apex.
#pragma once
#include <cstdint>

#include "meshers/improve/operation.hpp"

namespace certimesh::improve {

bool propose_insertion(const TetComplex& c, int32_t t, const OpSettings& s, Operation& op);

}  // namespace certimesh::improve
