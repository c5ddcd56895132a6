// The point lattices of thesis §1.3: SC_k, BCC_k and (for comparison) FCC_k, k ∈ Z.
//
//   SC_0  = Z³                                   SC_k  = 2^k SC_0
//   BCC_0 = {0, (½,½,½)} + Z³                    BCC_k = 2^k BCC_0
//   FCC_0 = {0, (½,½,0), (½,0,½), (0,½,½)} + Z³  FCC_k = 2^k FCC_0
//
// Points are exact integer vectors on a caller-chosen dyadic grid: p (a Vec3i) stands
// for the point 2^unit · p. A lattice L is representable on the grid of `unit` iff
// unit <= finest_unit(L) (then every point of L has integer grid coordinates); the
// design's doubled coordinates for BCC_0 are unit = -1. Everything here is exact integer
// arithmetic (int64 coordinates, __int128 products); nothing rounds.
//
// Shared by the lattice-refinement mesher (which inserts lattice points) and the proof
// engine (verifier/lattice, which checks Lemmas 11-12, Table 4.1, Theorem 14), so that
// what is proved is about exactly the lattices the mesher uses.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"

namespace certimesh::lattice {

using i128 = __int128;

enum class LatticeKind : uint8_t { SC, BCC, FCC };

struct Lattice {
  LatticeKind kind = LatticeKind::SC;
  int level = 0;  // k in SC_k / BCC_k / FCC_k
  friend constexpr bool operator==(const Lattice&, const Lattice&) = default;
};

inline constexpr Lattice SC(int k) { return {LatticeKind::SC, k}; }
inline constexpr Lattice BCC(int k) { return {LatticeKind::BCC, k}; }
inline constexpr Lattice FCC(int k) { return {LatticeKind::FCC, k}; }

inline std::string kind_name(LatticeKind k) { return k == LatticeKind::SC ? "SC" : k == LatticeKind::BCC ? "BCC" : "FCC"; }
inline std::string name(const Lattice& L) { return kind_name(L.kind) + "_" + std::to_string(L.level); }

// The coarsest grid exponent on which every point of L has integer coordinates.
inline constexpr int finest_unit(const Lattice& L) { return L.kind == LatticeKind::SC ? L.level : L.level - 1; }

// The next-coarser lattice in the nesting chain of Proposition 1,
// ... ⊂ BCC_{k+1} ⊂ SC_k ⊂ BCC_k ⊂ ...:  SC_k → BCC_{k+1},  BCC_k → SC_k.
// (FCC is not in the chain; throws.)
inline Lattice next_coarser(const Lattice& L) {
  if (L.kind == LatticeKind::SC) return BCC(L.level + 1);
  if (L.kind == LatticeKind::BCC) return SC(L.level);
  throw std::invalid_argument("next_coarser: FCC is not in the SC/BCC nesting chain");
}
inline Lattice next_finer(const Lattice& L) {
  if (L.kind == LatticeKind::SC) return BCC(L.level);
  if (L.kind == LatticeKind::BCC) return SC(L.level - 1);
  throw std::invalid_argument("next_finer: FCC is not in the SC/BCC nesting chain");
}

namespace detail {
inline void require_grid(const Lattice& L, int unit) {
  if (unit > finest_unit(L))
    throw std::invalid_argument("lattice " + name(L) + " has non-integer coordinates on the grid 2^" + std::to_string(unit));
  if (finest_unit(L) - unit > 60) throw std::invalid_argument("lattice " + name(L) + " too coarse for int64 grid 2^" + std::to_string(unit));
}
// x divisible by 2^s (s >= 0), and the quotient.
inline constexpr bool divisible_pow2(int64_t x, int s) { return s == 0 || (x & ((int64_t(1) << s) - 1)) == 0; }
inline constexpr int64_t floor_div(int64_t a, int64_t b) {  // b > 0
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
inline constexpr int64_t ceil_div(int64_t a, int64_t b) { return -floor_div(-a, b); }
}  // namespace detail

// Exact membership: is the grid point 2^unit·p a point of L? Requires unit <= finest_unit(L).
inline bool contains(const Lattice& L, const Vec3i& p, int unit) {
  detail::require_grid(L, unit);
  const int s = finest_unit(L) - unit;  // L's points are 2^s·q with q integer and a condition on q
  for (int i = 0; i < 3; ++i)
    if (!detail::divisible_pow2(p[i], s)) return false;
  const Vec3i q{p.x >> s, p.y >> s, p.z >> s};  // exact (arithmetic shift of a multiple of 2^s)
  switch (L.kind) {
    case LatticeKind::SC: return true;
    case LatticeKind::BCC: return ((q.x ^ q.y) & 1) == 0 && ((q.y ^ q.z) & 1) == 0;  // one parity
    case LatticeKind::FCC: return ((q.x + q.y + q.z) & 1) == 0;                         // even sum
  }
  return false;
}

// The translation period of L on the grid: period·Z³ ⊂ L (an SC sublattice), period = 2^(level-unit).
inline int64_t period(const Lattice& L, int unit) {
  detail::require_grid(L, unit);
  return int64_t(1) << (L.level - unit);
}

// Calls f(p) for every point of L in the closed grid box [lo, hi] (componentwise),
// in lexicographic order of (x, y, z). Visits only points of the finest-unit sub-grid.
template <class F>
void for_each_point_in_box(const Lattice& L, int unit, const Vec3i& lo, const Vec3i& hi, F&& f) {
  detail::require_grid(L, unit);
  const int64_t step = int64_t(1) << (finest_unit(L) - unit);
  Vec3i a, b;
  for (int i = 0; i < 3; ++i) {
    a[i] = detail::ceil_div(lo[i], step) * step;
    b[i] = detail::floor_div(hi[i], step) * step;
  }
  for (int64_t x = a.x; x <= b.x; x += step)
    for (int64_t y = a.y; y <= b.y; y += step)
      for (int64_t z = a.z; z <= b.z; z += step) {
        const Vec3i p{x, y, z};
        if (contains(L, p, unit)) f(p);
      }
}

// Integer floor of the square root of n >= 0 (exact).
inline int64_t isqrt(i128 n) {
  if (n <= 0) return 0;
  int64_t r = int64_t(std::sqrt(double(n)));
  while (i128(r) * r > n) --r;
  while (i128(r + 1) * (r + 1) <= n) ++r;
  return r;
}

inline i128 norm2(const Vec3i& v) { return i128(v.x) * v.x + i128(v.y) * v.y + i128(v.z) * v.z; }

// Calls f(p) for every point p of L with |p - c|² <= r2 (closed ball; grid units).
template <class F>
void for_each_point_in_ball(const Lattice& L, int unit, const Vec3i& c, i128 r2, F&& f) {
  const int64_t r = isqrt(r2);
  for_each_point_in_box(L, unit, c - Vec3i{r, r, r}, c + Vec3i{r, r, r}, [&](const Vec3i& p) {
    if (norm2(p - c) <= r2) f(p);
  });
}

// Calls f(p) for every point p of L strictly inside the sphere of centre N/D and squared
// radius R2N/D² (D > 0): |D·p − N|² < R2N. Used with exact circumcentres. The candidates
// are those of the box of integer half-side ceil(√R2N / D) around N/D.
template <class F>
void for_each_point_strictly_inside(const Lattice& L, int unit, const std::array<i128, 3>& N, i128 D, i128 R2N, F&& f) {
  const i128 r = isqrt(R2N) / D + 2;  // ≥ radius
  Vec3i lo, hi;
  for (int i = 0; i < 3; ++i) {
    const i128 c = N[i] >= 0 ? N[i] / D : -((-N[i] + D - 1) / D);  // floor(N/D)
    lo[i] = int64_t(c - r);
    hi[i] = int64_t(c + r + 1);
  }
  for_each_point_in_box(L, unit, lo, hi, [&](const Vec3i& p) {
    i128 s = 0;
    for (int i = 0; i < 3; ++i) {
      const i128 d = D * p[i] - N[i];
      s += d * d;
    }
    if (s < R2N) f(p);
  });
}

// An exact non-negative rational num/den (den > 0), always reduced.
struct Ratio {
  i128 num = 0, den = 1;
  static Ratio make(i128 n, i128 d) {
    if (d < 0) n = -n, d = -d;
    i128 a = n < 0 ? -n : n, b = d;
    while (b) { const i128 t = a % b; a = b; b = t; }
    if (a > 1) n /= a, d /= a;
    return {n, d};
  }
  friend bool operator==(const Ratio& a, const Ratio& b) { return a.num == b.num && a.den == b.den; }
  friend bool operator<(const Ratio& a, const Ratio& b) { return a.num * b.den < b.num * a.den; }
  friend bool operator<=(const Ratio& a, const Ratio& b) { return a.num * b.den <= b.num * a.den; }
  double to_double() const { return double(num) / double(den); }
};

// Squared length in absolute units of a squared grid length q (grid 2^unit): q·4^unit.
inline Ratio absolute2(Ratio q, int unit) {
  if (unit >= 0) return Ratio::make(q.num << (2 * unit), q.den);
  return Ratio::make(q.num, q.den << (-2 * unit));
}

// e(L)²: squared minimum distance between two distinct points of L, in grid units.
// Computed by search: period·e_x ∈ L, so e(L) <= period and the box of that half-side
// around the origin contains a closest pair partner of 0 (L is a group).
inline i128 min_distance2(const Lattice& L, int unit) {
  const int64_t P = period(L, unit);
  i128 best = 3 * i128(P) * P + 1;
  for_each_point_in_box(L, unit, Vec3i{-P, -P, -P}, Vec3i{P, P, P}, [&](const Vec3i& p) {
    const i128 n = norm2(p);
    if (n > 0 && n < best) best = n;
  });
  return best;
}

// The exact circumcentre of the tetrahedron (0, q1, q2, q3) as N/D (D = 2[q1,q2,q3], may
// be negative; D = 0 means degenerate): N = |q1|²(q2×q3) + |q2|²(q3×q1) + |q3|²(q1×q2).
struct Circumcentre {
  std::array<i128, 3> N{};
  i128 D = 0;
};
inline Circumcentre circumcentre_from_origin(const Vec3i& q1, const Vec3i& q2, const Vec3i& q3) {
  const auto cr = [](const Vec3i& a, const Vec3i& b) {
    return std::array<i128, 3>{i128(a.y) * b.z - i128(a.z) * b.y, i128(a.z) * b.x - i128(a.x) * b.z, i128(a.x) * b.y - i128(a.y) * b.x};
  };
  const auto c23 = cr(q2, q3), c31 = cr(q3, q1), c12 = cr(q1, q2);
  const i128 n1 = norm2(q1), n2 = norm2(q2), n3 = norm2(q3);
  Circumcentre c;
  for (int i = 0; i < 3; ++i) c.N[i] = n1 * c23[i] + n2 * c31[i] + n3 * c12[i];
  c.D = 2 * (i128(q1.x) * c23[0] + i128(q1.y) * c23[1] + i128(q1.z) * c23[2]);
  if (c.D < 0) {
    c.D = -c.D;
    for (auto& v : c.N) v = -v;
  }
  return c;
}

// The covering radius r(L) (largest empty open ball of R³ \ L, thesis §4.4) and a point
// where it is attained, computed — not typed in — from the Voronoi vertices of L:
// the largest empty ball is centred at a Voronoi vertex v of (by translation) the
// origin's cell; v is the circumcentre of 0 and three affinely independent lattice points
// at distance |v| from it, with no lattice point strictly closer. Since period·Z³ ⊂ L,
// |v|² <= 3·period²/4, so those three points lie within distance 2|v| of the origin and
// every candidate is enumerated. Exact rationals throughout.
struct CoveringRadius {
  Ratio r2;                        // r(L)² in grid units
  std::array<i128, 3> centre_num;  // a Voronoi vertex attaining it: centre_num / centre_den
  i128 centre_den = 1;
  int64_t voronoi_vertices_checked = 0;
};
inline CoveringRadius covering_radius(const Lattice& L, int unit) {
  const int64_t P = period(L, unit);
  const i128 bound2 = 3 * i128(P) * P;  // (2·(√3/2)·P)² : squared distance of candidate partners
  std::vector<Vec3i> near;
  for_each_point_in_ball(L, unit, Vec3i{0, 0, 0}, bound2, [&](const Vec3i& p) {
    if (norm2(p) > 0) near.push_back(p);
  });
  CoveringRadius best{Ratio{0, 1}, {0, 0, 0}, 1, 0};
  // Prefer, among centres of equal radius, one with non-negative coordinates, then the
  // lexicographically smallest (so reports show e.g. (1/2, 1/4, 0)); exact comparisons.
  const auto nicer = [](const Circumcentre& a, const CoveringRadius& b) {
    const auto neg = [](const std::array<i128, 3>& n) { return (n[0] < 0) + (n[1] < 0) + (n[2] < 0); };
    if (neg(a.N) != neg(b.centre_num)) return neg(a.N) < neg(b.centre_num);
    for (int i = 0; i < 3; ++i)
      if (a.N[i] * b.centre_den != b.centre_num[i] * a.D) return a.N[i] * b.centre_den < b.centre_num[i] * a.D;
    return false;
  };
  for (size_t i = 0; i < near.size(); ++i)
    for (size_t j = i + 1; j < near.size(); ++j)
      for (size_t k = j + 1; k < near.size(); ++k) {
        const Circumcentre c = circumcentre_from_origin(near[i], near[j], near[k]);
        if (c.D == 0) continue;
        const i128 R2N = c.N[0] * c.N[0] + c.N[1] * c.N[1] + c.N[2] * c.N[2];  // |N|² = (D·R)²
        const Ratio r2 = Ratio::make(R2N, c.D * c.D);
        if (r2 < best.r2 || (r2 == best.r2 && !nicer(c, best))) continue;  // cannot improve
        // A lattice point strictly inside a ball of radius |c| <= √3·P/2 through the origin is
        // within 2|c| of the origin, hence in `near`: testing `near` decides emptiness.
        if (Ratio::make(bound2, 4) < r2) continue;  // larger than any empty ball can be
        ++best.voronoi_vertices_checked;
        bool empty = true;
        for (const Vec3i& q : near) {
          i128 s = 0;
          for (int a = 0; a < 3; ++a) {
            const i128 d = c.D * q[a] - c.N[a];
            s += d * d;
          }
          if (s < R2N) { empty = false; break; }
        }
        if (empty) best = CoveringRadius{r2, c.N, c.D, best.voronoi_vertices_checked};
      }
  return best;
}

// The 48 signed permutation matrices of the cube's symmetry group O_h: each maps SC_k,
// BCC_k and FCC_k onto themselves (all are invariant under permuting axes and flipping
// signs). Element g acts by (g·p)_i = sign_i · p[perm_i].
struct CubeSymmetry {
  std::array<int, 3> perm;
  std::array<int, 3> sign;
  Vec3i apply(const Vec3i& p) const { return {sign[0] * p[perm[0]], sign[1] * p[perm[1]], sign[2] * p[perm[2]]}; }
};
inline std::array<CubeSymmetry, 48> cube_symmetries() {
  std::array<CubeSymmetry, 48> out{};
  std::array<int, 3> perm{0, 1, 2};
  int n = 0;
  do {
    for (int s = 0; s < 8; ++s)
      out[n++] = CubeSymmetry{perm, {(s & 1) ? -1 : 1, (s & 2) ? -1 : 1, (s & 4) ? -1 : 1}};
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

// Coset representatives of fine / coarse (coarse ⊂ fine, both on grid `unit`): one point
// per class p + coarse, the lexicographically smallest of the class inside the period
// cube [0, P)³ of the coarse lattice. Computed by search; throws if coarse ⊄ fine.
inline std::vector<Vec3i> coset_representatives(const Lattice& fine, const Lattice& coarse, int unit) {
  const int64_t P = period(coarse, unit);
  std::vector<Vec3i> reps;
  for_each_point_in_box(coarse, unit, Vec3i{0, 0, 0}, Vec3i{P - 1, P - 1, P - 1}, [&](const Vec3i& p) {
    if (!contains(fine, p, unit)) throw std::invalid_argument(name(coarse) + " is not a sublattice of " + name(fine));
  });
  for_each_point_in_box(fine, unit, Vec3i{0, 0, 0}, Vec3i{P - 1, P - 1, P - 1}, [&](const Vec3i& p) {
    for (const Vec3i& r : reps)
      if (contains(coarse, p - r, unit)) return;
    reps.push_back(p);
  });
  return reps;
}

// Is A ⊂ B? Decided exactly: A ⊂ B iff a set of generators of A lies in B (lattices are
// groups). Generators of A: period(A)·e_i and A's points in its period cube.
inline bool is_sublattice(const Lattice& A, const Lattice& B, int unit) {
  const int64_t P = period(A, unit);
  bool ok = true;
  for_each_point_in_box(A, unit, Vec3i{0, 0, 0}, Vec3i{P, P, P}, [&](const Vec3i& p) { ok = ok && contains(B, p, unit); });
  return ok;
}

}  // namespace certimesh::lattice
