// The exact quality test that triggers refinement: is a tetrahedron bad — a dihedral angle
// below 30° or above 135°, or radius-edge ratio above β? Exact, because Table 4.1 holds
// tetrahedra exactly at 30°, 135° and √5/2: a double evaluation with a semi-static error
// bound decides almost every tetrahedron; the rest are decided in GMP rationals.
// Internal to meshers/refinement/.
#pragma once
#include <cstdint>

#include "geometry/vec3.hpp"
#include "meshers/refinement/exact_radicals.hpp"

namespace certimesh::refinement {

struct QualityTester {
  Q beta2_q;               // β² exactly
  double beta2_d;          // β² rounded to double (the filter's)
  int64_t* exact_count;    // incremented for each tetrahedron the filter could not decide
  // pts[0..3]: the tetrahedron's vertices.
  bool bad(const Vec3d* pts) const;
};

}  // namespace certimesh::refinement
