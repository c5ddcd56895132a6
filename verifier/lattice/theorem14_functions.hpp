// Theorem 14: the functions of p that the branch and bound bounds (internal to the
// theorem14_*.cpp units; exposed for the tests), and the points of the box of p they are
// evaluated at.
#pragma once
#include <array>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "verifier/bnb/box.hpp"
#include "verifier/dual.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/lattice/theorem14_geometry.hpp"
#include "verifier/lattice/theorem14_observer.hpp"

namespace certimesh::verifier::lattice::t14 {

using IF = IntervalFast;
using D3 = Dual<IF, 3>;

// The lattice vertices a, b, c of a p-tetrahedron (p, a, b, c), as doubles (exact).
struct TetD {
  Vec3<double> a, b, c;
};
inline std::vector<TetD> star_tets(const Geometry& g) {
  std::vector<TetD> tets;
  for (const StarTet& s : g.star)
    tets.push_back({Vec3<double>(double(s.a.x), double(s.a.y), double(s.a.z)), Vec3<double>(double(s.b.x), double(s.b.y), double(s.b.z)),
                    Vec3<double>(double(s.c.x), double(s.c.y), double(s.c.z))});
  return tets;
}

// The six smooth component functions of the tetrahedron (P, a, b, c) for an objective:
// cot θ_e (MinDihedralCot) or −cot θ_e (MaxDihedralNegCot) for e = the six edges, or
// R² / ℓ_k² for k = the six edges (RadiusEdgeRatioSquared: the radius-edge ratio squared is
// their maximum). Returns false if an atan2 argument y (six times the volume times an edge
// length) is not certainly positive. T: IF (inside a RoundingScope) or D3.
template <class T>
bool objective_components(const Vec3<T>& P, const TetD& t, Objective obj, std::array<T, 6>& f) {
  const Vec3<T> A{T(t.a.x), T(t.a.y), T(t.a.z)}, B{T(t.b.x), T(t.b.y), T(t.b.z)}, C{T(t.c.x), T(t.c.y), T(t.c.z)};
  if (obj != Objective::RadiusEdgeRatioSquared) {
    const std::array<Vec3<T>, 4> v{P, A, B, C};
    for (int k = 0; k < 6; ++k) {
      const auto& e = kTetEdges[k];
      const auto g = dihedral_args(v[e[0]], v[e[1]], v[e[2]], v[e[3]]);
      if constexpr (std::is_same_v<T, IF>) {
        if (!(g.y.lower() > 0)) return false;
      } else {
        if (!(g.y.v.lower() > 0)) return false;
      }
      f[k] = obj == Objective::MinDihedralCot ? g.x / g.y : -(g.x / g.y);
    }
    return true;
  }
  const Vec3<T> u = A - P, w1 = B - P, w2 = C - P;
  const Vec3<T> n = dot(u, u) * cross(w1, w2) + dot(w1, w1) * cross(w2, u) + dot(w2, w2) * cross(u, w1);
  const T tr = triple(u, w1, w2);
  const T R2 = dot(n, n) / (T(4) * tr * tr);
  const std::array<T, 6> e2{dot(u, u), dot(w1, w1), dot(w2, w2), dot(B - A, B - A), dot(C - A, C - A), dot(C - B, C - B)};
  for (int k = 0; k < 6; ++k) f[k] = R2 / e2[k];
  return true;
}

// p over the box [lo, hi] with the identity gradient (call inside a RoundingScope).
inline Vec3<D3> dual_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  Vec3<D3> P;
  for (int i = 0; i < 3; ++i) {
    std::array<IF, 3> gr{IF(0), IF(0), IF(0)};
    gr[i] = IF(1);
    P[i] = D3(IF(lo[i], hi[i]), gr);
  }
  return P;
}

// A thin enclosure of the point of the box closure with coordinate x on axis i: the two
// ends of the double box are replaced by enclosures of the true (irrational) ends.
inline IF coord_point(const Geometry& g, int i, double x) {
  if (x == g.blo_lo[i]) return IF(g.blo_lo[i], g.blo_hi[i]);
  if (x == g.bhi_hi[i]) return IF(g.bhi_lo[i], g.bhi_hi[i]);
  return IF(x, x);
}
inline Vec3<IF> point_enclosure(const Geometry& g, const std::array<double, 3>& m) {
  return {coord_point(g, 0, m[0]), coord_point(g, 1, m[1]), coord_point(g, 2, m[2])};
}

// The box [lo, hi] restricted, in every coordinate where a component is proven monotone
// (the sign of its derivative over the box), to the end where it is largest, and the
// centre of the restriction (call inside a RoundingScope).
struct MonotoneRestriction {
  std::array<double, 3> lo, hi, centre;
};
inline MonotoneRestriction restrict_to_increasing(const D3& fk, const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  MonotoneRestriction r{lo, hi, {}};
  for (int i = 0; i < 3; ++i) {
    if (fk.d[i].lower() > 0) r.lo[i] = hi[i];
    else if (fk.d[i].upper() < 0) r.hi[i] = lo[i];
    r.centre[i] = r.lo[i] == r.hi[i] ? r.lo[i] : 0.5 * (r.lo[i] + r.hi[i]);
  }
  return r;
}
// The mean-value form of the component over the restriction, from an enclosure of its
// value at the centre: encloses the component's values over the restricted box, whose
// maximum is the maximum over the box.
inline IF mean_value_form(const Geometry& g, const D3& fk, const MonotoneRestriction& r, const IF& at_centre) {
  IF mv = at_centre;
  for (int i = 0; i < 3; ++i)
    if (r.lo[i] != r.hi[i]) mv += fk.d[i] * (IF(r.lo[i], r.hi[i]) - coord_point(g, i, r.centre[i]));
  return mv;
}

// The root of every search: the closed box of p, in doubles (the outer ends of the
// enclosures of its irrational ends).
inline bnb::Box<3> p_box(const Geometry& g) { return {g.blo_lo, g.bhi_hi}; }

inline std::string dec(double x, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}
inline std::string box_str(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  return "[" + dec(lo[0], 12) + ", " + dec(hi[0], 12) + "]×[" + dec(lo[1], 12) + ", " + dec(hi[1], 12) + "]×[" + dec(lo[2], 12) + ", " +
         dec(hi[2], 12) + "]";
}

}  // namespace certimesh::verifier::lattice::t14
