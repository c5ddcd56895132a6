// A flip followed by the best move of one interior vertex, judged as one operation.
//
// Some configurations are local optima of every single operation: an interior edge with
// three tets forces a dihedral angle of at least 120° (the three angles around it sum to
// 360°), and its 3-2 flip leaves a flat tet that only a vertex move would repair; the move
// alone cannot beat 120°. Composing the two escapes it: the flip's new tets are taken as
// proposed whatever their quality, one interior vertex w of them is moved to the optimum of
// its new star (optimize_point, the smoothing climb), and the whole change — the flip's old
// tets and w's other tets out, the new tets and w's moved tets in — is proposed only if its
// worst tet beats the worst of everything it removes by more than s.min_gain and every new
// tet is admissible (exact orientation, s.limits). So it is as monotone as any other
// operation.
#pragma once
#include "meshers/improve/operation.hpp"

namespace certimesh::improve {

// `flip`: a proposal made with no quality threshold and no limits (raw_settings), on an
// interior cavity (no boundary change). The best composite over the interior vertices of
// flip.new_tets, if one pays.
bool propose_flip_with_move(const TetComplex& c, const Operation& flip, const OpSettings& s, Operation& op);

// s without quality threshold and limits (only positive orientation binds): the settings a
// flip is proposed with before a vertex move repairs it.
OpSettings raw_settings(const OpSettings& s);

}  // namespace certimesh::improve
