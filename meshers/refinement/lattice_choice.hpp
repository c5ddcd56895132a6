// Which lattice point lattice refinement inserts (thesis §4.4–4.5), decided in exact
// arithmetic: Algorithm 2's level and nearest point for an empty ball, the point of the next
// coarser lattice in the ball tangent at a vertex (Algorithms 1 and 4), a point strictly
// inside a circumsphere (Lemma 12), and the forbidden regions R(w, k) of Definition 8.
// Doubles only locate candidates; every membership test is exact (rationals, cmp_rad; the
// tangent-ball test in __int128 when its products fit, which is every lattice case).
// Internal to meshers/refinement/.
#pragma once
#include <array>
#include <cmath>
#include <optional>

#include "geometry/lattices.hpp"
#include "geometry/vec3.hpp"
#include "meshers/refinement/dyadic_grid.hpp"
#include "meshers/refinement/exact_radicals.hpp"

namespace certimesh::refinement {

inline double norm(const Vec3d& v) { return std::sqrt(dot(v, v)); }

// r(L)² exactly (Proposition 2): r(SC_k)² = 3·4^k/4, r(BCC_k)² = 5·4^k/16.
Q covering_radius2(const lattice::Lattice& L);

// Calls f(w) for the lattice points w of L in the world box [lo, hi] (padded by one lattice
// step), in the order of lattice::for_each_point_in_box.
template <class F>
void lattice_points_near(const lattice::Lattice& L, const Vec3d& lo, const Vec3d& hi, F&& f) {
  const int u = lattice::finest_unit(L);
  Vec3i a, b;
  for (int i = 0; i < 3; ++i) {
    a[i] = int64_t(std::floor(std::ldexp(lo[i], -u))) - 1;
    b[i] = int64_t(std::ceil(std::ldexp(hi[i], -u))) + 1;
  }
  const double scale = std::ldexp(1.0, u);  // x·2^u rounds as ldexp(x, u) does (exact for grid points)
  const bool normal = u >= -1022 && u <= 1023;
  lattice::for_each_point_in_box(L, u, a, b, [&](const Vec3i& p) {
    if (normal) {
      f(Vec3d{double(p.x) * scale, double(p.y) * scale, double(p.z) * scale});
    } else {
      f(Vec3d{std::ldexp(double(p.x), u), std::ldexp(double(p.y), u), std::ldexp(double(p.z), u)});
    }
  });
}

// The same sphere in integers, when the tetrahedron's vertices lie on a common dyadic grid
// 2^unit with small differences: centre = (origin + N/D)·2^unit, r² = R2N/D²·4^unit, D > 0.
struct GridSphere {
  bool valid = false;
  int unit = 0;
  Vec3i origin{};
  std::array<i128, 3> N{};
  i128 D = 0, R2N = 0;
};
// Exact circumcentre and squared circumradius of a tetrahedron (and its GridSphere when
// valid; lets inside_sphere_point test candidates in __int128).
struct QSphere {
  QV c;
  Q r2;
  GridSphere grid{};
};
QSphere circumsphere_q(const Vec3d* pts);  // pts[0..3]

// A lattice point w and the lattice L it was chosen from.
struct Choice {
  Vec3d w;
  lattice::Lattice L;
};

// Algorithm 2: the point to insert for the empty ball of centre c and squared radius r2,
// with safety factor ρ (`safety`) or 0: the level j with r ∈ (2^j A, 2^(j+1) A] (decided
// exactly), then SC_j or BCC_{j+1} by comparing r with 2^j B, and the point of that lattice
// nearest c (exact rounding). Throws std::logic_error if r2 is not positive.
Choice algorithm2(const QV& c, const Q& r2, bool safety);
// The same choice for a centre and radius given as doubles (exact rationals; r² = r·r
// exactly), decided without rationals where that is certain — the level by a filtered
// comparison, the nearest point by exact double rounding, the coset comparison in __int128
// — and by the rational algorithm2 otherwise.
Choice algorithm2(const Vec3d& c, double r, bool safety);

// The point of lattice L in the closed ball of squared radius rB2 tangent at v in direction
// dir (|dir|² = dir2), other than v; among those, nearest the ball's centre.
// Exact membership: d = (w−v)·dir > 0 and |w−v|⁴·|dir|² ≤ 4·rB2·d².
std::optional<Vec3d> tangent_ball_point(const lattice::Lattice& L, const Vec3d& v, const QV& dir, const Q& dir2, const Q& rB2);

// The point of L strictly inside the sphere s nearest its centre (Lemma 12), if any.
std::optional<Vec3d> inside_sphere_point(const lattice::Lattice& L, const QSphere& s);

// Is u in the forbidden region R(w, k) = {q : ‖q − w‖∞ ≤ 2^k (2+√6)/4}? Exact.
bool in_forbidden(const Vec3d& u, const Vec3d& w, int k);

}  // namespace certimesh::refinement
