// What the improver optimizes and what it must never violate.
//
// Objective: the *biased dihedral quality* of a tetrahedron,
//   q = min over its six dihedral angles θ of  min(θ, (π − θ) / bias),
// so a small angle counts as itself and a large one by its distance from π scaled down by
// `bias`: q ≥ g means every dihedral angle is in [g, 180° − bias·g]. One number for both
// ends of the angle range — the worst-angle objective of the smoothing and the test every
// operation's improvement is measured by. The default bias 32/15 makes goal 30° the range
// [30°, 116°] (goal 25°: [25°, 126.7°]; bias 1.4 makes goal 25° exactly [25°, 145°]).
// Bias 2 ([30°, 120°]) stops at 120°: an interior edge with three tets has an angle ≥ 120°,
// so only a goal below 120° sends those tets to the flips that remove such edges
// (flip_with_move.hpp). Measured on the four bench models (reports/improve-vs-quartet.md):
// 116° is reached or nearly; a tighter 115.5° (bias 2.15) ended worse on the sphere
// (28.8°–120.0° against 30.0°–116.0°): the trade of small for large angles stalls earlier.
//
// Constraints (stuffing::AngleBounds, the very type `stuff --check-bounds` tests against):
// the bounds a tetrahedron the improver creates must stay within — exact positive
// orientation, and the dihedral, plane and exposed plane angles (of its boundary faces),
// measured by the same formulas as measure_quality (geometry/tet_measures.hpp), so a mesh
// that passed the check passes it again after improvement. NaN: that side does not bind.
#pragma once
#include <array>
#include <cmath>
#include <limits>

#include "geometry/vec3.hpp"
#include "meshers/stuffing/alpha_table.hpp"

namespace certimesh::improve {

inline constexpr double kDefaultBias = 32.0 / 15;  // goal 30° → max 116°

// Extreme dihedral angles of a tetrahedron, radians.
struct DihedralRange {
  double min, max;
};

// By the face normals; {0, π} for a tetrahedron that is flat or negatively oriented in
// floating point (its quality is then 0 or less: never better than a real one).
DihedralRange dihedral_range(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d);

inline double biased_quality(const DihedralRange& r, double bias) { return std::fmin(r.min, (3.14159265358979323846 - r.max) / bias); }

// The biased quality of abcd in radians; −1 if abcd is not positively oriented in floating
// point (a cheap screen: acceptance uses the exact predicate).
double tet_quality(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d, double bias);
inline double tet_quality(const std::array<Vec3d, 4>& p, double bias) { return tet_quality(p[0], p[1], p[2], p[3], bias); }

// The six dihedral angles (radians, in kTetEdges order) and their gradients with respect
// to corner `moving` (0..3). Requires a tetrahedron of positive volume.
void dihedral_gradients(const std::array<Vec3d, 4>& p, int moving, std::array<double, 6>& angle, std::array<Vec3d, 6>& grad);

using stuffing::AngleBounds;  // degrees; NaN means unconstrained

// No bound on any side (a mesh without a proven row, tests).
inline constexpr double kNoLimit = std::numeric_limits<double>::quiet_NaN();
inline constexpr AngleBounds kNoBounds{kNoLimit, kNoLimit, kNoLimit, kNoLimit, kNoLimit, kNoLimit};

// True if abcd is positively oriented by the exact predicate and its angles are within
// `limits`; the faces i with bit i of `boundary_faces` set (face i is opposite corner i)
// are boundary faces, whose plane angles must also be within the exposed limits.
bool admissible(const std::array<Vec3d, 4>& p, unsigned boundary_faces, const AngleBounds& limits);

// The plane angles of triangle abc within the exposed limits (a boundary face).
bool exposed_face_admissible(const Vec3d& a, const Vec3d& b, const Vec3d& c, const AngleBounds& limits);

}  // namespace certimesh::improve
