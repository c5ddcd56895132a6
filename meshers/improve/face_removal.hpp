// Face removal: the 2-3 flip, which replaces the two tets on an interior face xyz with
// apexes d and e by the three tets around the new edge de — the inverse of the 3-2 flip
// (edge_removal.hpp).
#pragma once
#include <cstdint>

#include "meshers/improve/operation.hpp"

namespace certimesh::improve {

// The 2-3 flip of face i of tet t if its three tets are admissible and their worst beats
// the worst of the two old ones by more than s.min_gain. False otherwise (also on a
// boundary face).
bool propose_flip23(const TetComplex& c, int32_t t, int i, const OpSettings& s, Operation& op);

}  // namespace certimesh::improve
