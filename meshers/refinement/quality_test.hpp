// The exact quality test that triggers refinement: is a tetrahedron bad — a dihedral angle
// below 30° or above 135°, or radius-edge ratio above β? Exact, because Table 4.1 holds
// tetrahedra exactly at 30°, 135° and √5/2, so a lattice tetrahedron usually sits on some
// threshold. Three evaluations of the same sign tests, the first that applies decides:
//   integer  — the vertices lie on a common dyadic grid with small enough coordinate
//              differences (every lattice tetrahedron): __int128, no rounding;
//   filter   — double evaluation with a semi-static error bound, when every sign is certain;
//   rational — GMP, the rest (input vertices with arbitrary coordinates).
// Internal to meshers/refinement/.
#pragma once
#include <cstdint>

#include "geometry/vec3.hpp"

namespace certimesh::refinement {

// How many tests each evaluation decided.
struct QualityCounts {
  int64_t integer = 0, filter = 0, rational = 0;
};

class QualityTester {
 public:
  // β² = beta2_num / beta2_den exactly (positive, both below 2^20); counts may be null.
  QualityTester(int64_t beta2_num, int64_t beta2_den, QualityCounts* counts);
  // pts[0..3]: the tetrahedron's vertices.
  bool bad(const Vec3d* pts) const;
  // Each evaluation alone (the tests compare them): *decided = false when the integer
  // evaluation does not apply or the filter is not certain (the result is then meaningless).
  bool bad_integer(const Vec3d* pts, bool* decided) const;
  bool bad_filter(const Vec3d* pts, bool* decided) const;
  bool bad_rational(const Vec3d* pts) const;
  // The integer evaluation applies when every coordinate difference is below 2^max_diff_bits
  // in grid units (see quality_test.cpp for the bound).
  int max_diff_bits() const { return max_diff_bits_; }

 private:
  int64_t num_, den_;
  int max_diff_bits_;
  QualityCounts* counts_;
};

}  // namespace certimesh::refinement
