// Face removal: the 2-3 flip and its generalization, multi-face removal (Shewchuk 2002,
// the inverse of edge removal). The faces "sandwiched" between two vertices a and b — each
// the common face of a tet with apex a and a tet with apex b — form a triangulated disk
// with boundary ring u_0 … u_{m−1}; its k faces and 2k tets are replaced by the m tets
// (a, b, u_i, u_{i+1}) around the new edge ab. One face is the 2-3 flip.
//
// Starting from one face, the sandwich grows one adjacent sandwiched face at a time, the
// one whose removal leaves the best worst tet (greedy, instead of Shewchuk's optimal DP
// over the sandwich's faces); the best disk found is proposed.
#pragma once
#include <cstdint>

#include "meshers/improve/operation.hpp"

namespace certimesh::improve {

// The best face removal that starts from face i of tet t (a = t's apex opposite the face,
// b the apex across it), if its tets are admissible and their worst beats the worst of the
// old ones by more than s.min_gain. False otherwise (also on a boundary face).
bool propose_face_removal(const TetComplex& c, int32_t t, int i, const OpSettings& s, Operation& op);

}  // namespace certimesh::improve
