// The parameters of an angle subproblem and its atan2 arguments at given vertex positions,
// in any number type: what the angle search (angle_bnb.cpp) and the α search's witnesses
// (verifier/alpha/witness.cpp) evaluate.
#pragma once
#include <array>

#include "geometry/tet_measures.hpp"
#include "verifier/angle_problem.hpp"

namespace certimesh::verifier {

// Vertices the angle uses: a, b, c, d (dihedral at ab) or a, b, c (plane angle at a).
inline int segments_used(const AngleProblem& p) { return p.kind == AngleKind::Dihedral ? 4 : 3; }

// The problem's parameters: dimension i moves segment seg_of_dim[i] (only a and b for a
// dihedral angle — c and d are already segment ends — and a, b, c for a plane angle).
struct ProblemParameters {
  int n = 0;
  int seg_of_dim[3]{};
  int dim_of_seg[4]{-1, -1, -1, -1};
  explicit ProblemParameters(const AngleProblem& p) {
    const int movable = p.kind == AngleKind::Dihedral ? 2 : 3;
    for (int k = 0; k < movable; ++k)
      if (!p.seg[k].is_point()) {
        seg_of_dim[n] = k;
        dim_of_seg[k] = n++;
      }
  }
};

template <class T>
Atan2Args<T> angle_args(const AngleProblem& p, const std::array<Vec3<T>, 4>& v) {
  return p.kind == AngleKind::Dihedral ? dihedral_args(v[0], v[1], v[2], v[3]) : plane_args(v[0], v[1], v[2]);
}

}  // namespace certimesh::verifier
