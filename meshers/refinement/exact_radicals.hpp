// Exact rationals and the radical constants of lattice refinement (thesis §4.4–4.5).
// Every lattice-point decision compares a rational with a constant K = c0 + c2√2 + c3√3 +
// c5√5 + c6√6 (a radius like √3/2 + ρ, ρ = √3(2+√6)/4, scaled by 2^k): cmp_rad decides the
// sign exactly — by squaring when K has at most one radical, otherwise by MPFR intervals of
// growing precision, which must separate because K is then irrational (never a tolerance).
// Internal to meshers/refinement/ (the public header lattice_refinement.hpp is CGAL-free).
#pragma once
#include <CGAL/Gmpq.h>

#include <cstdint>

#include "geometry/vec3.hpp"

namespace certimesh::refinement {

using Q = CGAL::Gmpq;  // an exact rational (GMP)
using QV = Vec3<Q>;

inline QV vq(const Vec3d& p) { return {Q(p.x), Q(p.y), Q(p.z)}; }  // exact: doubles are rationals
inline double qd(const Q& q) { return q.to_double(); }
inline Vec3d vd(const QV& p) { return {qd(p.x), qd(p.y), qd(p.z)}; }

// 2^k exactly, for any integer k.
Q pow2(int k);
// ⌊q⌋ (the result must fit in int64_t).
int64_t qfloor(const Q& q);

// K = c0 + c2√2 + c3√3 + c5√5 + c6√6.
struct Rad {
  Q c0 = 0, c2 = 0, c3 = 0, c5 = 0, c6 = 0;
};

// sign(x − K) for x ≥ 0 rational and K > 0; with `square`, sign(x − K²) (i.e. √x vs K).
// Throws std::logic_error if K ≤ 0 with `square`, or if 16384-bit intervals cannot separate.
int cmp_rad(const Q& x, const Rad& k, bool square);

// Constants (thesis §4.4–4.5), as multiples of 2^k.
inline Rad rad_sqrt3_half() { return Rad{0, 0, Q(1, 2), 0, 0}; }  // √3/2 = r(SC_0)
inline Rad rad_sqrt5_half() { return Rad{0, 0, 0, Q(1, 2), 0}; }  // √5/2 = 2 r(BCC_0)
// with ρ = √3(2+√6)/4 = √3/2 + (3/4)√2:
inline Rad rad_A_rho() { return Rad{0, Q(3, 4), 1, 0, 0}; }              // √3/2 + ρ
inline Rad rad_B_rho() { return Rad{0, Q(3, 4), Q(1, 2), Q(1, 2), 0}; }  // √5/2 + ρ
// (√3 + 2ρ = 2(√3/2 + ρ): the upper end of Algorithm 2's case 2 is the next j's case-1 start.)
inline Rad rad_alg5_radius() { return Rad{0, Q(3, 8), Q(3, 4), 0, 0}; }  // √3/2 + ρ/2 = r(SC_0) + ρ/2
inline Rad rad_alg5_dist() { return Rad{0, Q(3, 4), Q(3, 2), 0, 0}; }    // √3 + ρ (Lemma 16)
inline Rad rad_sigma() { return Rad{Q(1, 2), 0, 0, 0, Q(1, 4)}; }        // σ = (2+√6)/4

}  // namespace certimesh::refinement
