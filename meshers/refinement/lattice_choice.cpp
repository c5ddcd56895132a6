#include "meshers/refinement/lattice_choice.hpp"

#include <algorithm>
#include <stdexcept>

#include "meshers/refinement/dyadic_grid.hpp"

namespace certimesh::refinement {

namespace lat = certimesh::lattice;

namespace {
const Q kHalf = Q(1, 2);

// z as an int64, if it fits.
bool to_int64(const mpz_t z, int64_t* out) {
  if (!mpz_fits_slong_p(z)) return false;
  *out = mpz_get_si(z);
  return true;
}

// The membership test of tangent_ball_point in __int128, when it fits. On the grid 2^g
// (g ≤ the units of v and of L): x = w − v in grid units, di a primitive integer vector that
// is a positive multiple λ·dir (both sides of |x|⁴|dir|² ≤ 4 rB2 (x·dir)² scale by λ², and
// by 2^(4g) with the grid), rB2·4^(-g) = p/q. Candidates whose products could exceed 2^127
// are left to the rational test (test returns -1).
class IntegerTangentTest {
 public:
  IntegerTangentTest(const lat::Lattice& L, const Vec3d& v, const QV& dir, const Q& rB2) {
    int uv = 0;
    int64_t mv[3];
    const double vs[3] = {v.x, v.y, v.z};
    if (!to_common_grid(vs, 3, 61, mv, &uv)) return;
    g_ = std::min(uv, lat::finest_unit(L));
    for (int a = 0; a < 3; ++a) {
      if (bit_length(mv[a]) + (uv - g_) > 61) return;
      v_[a] = mv[a] * (int64_t(1) << (uv - g_));
    }
    // di = dir · lcm(denominators) / gcd(numerators).
    mpz_t l, t, gc, n[3];
    mpz_inits(l, t, gc, n[0], n[1], n[2], (mpz_ptr)0);
    mpz_set_ui(l, 1);
    for (int a = 0; a < 3; ++a) mpz_lcm(l, l, mpq_denref(dir[a].mpq()));
    for (int a = 0; a < 3; ++a) {
      mpz_divexact(t, l, mpq_denref(dir[a].mpq()));
      mpz_mul(n[a], mpq_numref(dir[a].mpq()), t);
      mpz_gcd(gc, gc, n[a]);
    }
    bool fits = mpz_sgn(gc) != 0;
    for (int a = 0; a < 3 && fits; ++a) {
      mpz_divexact(n[a], n[a], gc);
      fits = to_int64(n[a], &di_[a]) && bit_length(di_[a]) <= 62;
    }
    // rB2 · 4^-g as p/q.
    const Q r = rB2 * pow2(-2 * g_);
    fits = fits && to_int64(mpq_numref(r.mpq()), &p_) && to_int64(mpq_denref(r.mpq()), &q_);
    mpz_clears(l, t, gc, n[0], n[1], n[2], (mpz_ptr)0);
    if (!fits) return;
    di2_ = i128(di_[0]) * di_[0] + i128(di_[1]) * di_[1] + i128(di_[2]) * di_[2];
    bd_ = std::max({bit_length(di_[0]), bit_length(di_[1]), bit_length(di_[2])});
    bdi2_ = bit_length(di2_), bp_ = bit_length(p_), bq_ = bit_length(q_);
    ok_ = true;
  }
  // 1: w in the closed tangent ball (and w ≠ v on the open side), 0: not, -1: undecided here.
  int test(const Vec3d& w) const {
    if (!ok_) return -1;
    int64_t x[3];
    for (int a = 0; a < 3; ++a) {
      const double s = std::ldexp(w[a], -g_);  // an integer: w is on L's grid, g ≤ its unit
      if (!(std::fabs(s) < 0x1p61)) return -1;
      x[a] = int64_t(s) - v_[a];
    }
    const int bx = std::max({bit_length(x[0]), bit_length(x[1]), bit_length(x[2])});
    // |d| < 2^(bx+bd+2), |x|² < 2^(2bx+2): the two sides below 2^127.
    if (2 + bp_ + 2 * (bx + bd_ + 2) > 127 || bq_ + 4 * bx + 4 + bdi2_ > 127) return -1;
    const i128 d = i128(x[0]) * di_[0] + i128(x[1]) * di_[1] + i128(x[2]) * di_[2];
    if (!(d > 0)) return 0;
    const i128 x2 = i128(x[0]) * x[0] + i128(x[1]) * x[1] + i128(x[2]) * x[2];
    return x2 * x2 * di2_ * q_ <= 4 * p_ * d * d ? 1 : 0;
  }

 private:
  bool ok_ = false;
  int g_ = 0;
  int64_t v_[3] = {}, di_[3] = {}, p_ = 0, q_ = 1;
  i128 di2_ = 0;
  int bd_ = 0, bdi2_ = 0, bp_ = 0, bq_ = 0;
};
}  // namespace

Q covering_radius2(const lat::Lattice& L) {
  const Q f = pow2(2 * L.level);
  return L.kind == lat::LatticeKind::SC ? Q(3, 4) * f : Q(5, 16) * f;
}

QSphere circumsphere_q(const Vec3d* pts) {
  const QV a = vq(pts[0]), u = vq(pts[1]) - a, v = vq(pts[2]) - a, w = vq(pts[3]) - a;
  const QV vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const Q D = Q(2) * dot(u, vw);
  const QV N = dot(u, u) * vw + dot(v, v) * wu + dot(w, w) * uv;
  const QV off{N.x / D, N.y / D, N.z / D};
  return {a + off, dot(off, off)};
}

Choice algorithm2(const QV& c, const Q& r2, bool safety) {
  const Rad A = safety ? rad_A_rho() : rad_sqrt3_half();
  const Rad B = safety ? rad_B_rho() : rad_sqrt5_half();
  const double Ad = safety ? std::sqrt(3.0) + 0.75 * std::sqrt(2.0) : std::sqrt(3.0) / 2;
  const double rd = std::sqrt(qd(r2));
  if (!(rd > 0)) throw std::logic_error("algorithm 2: empty radius");
  int j = int(std::floor(std::log2(rd / Ad)));
  // r ∈ (2^j A, 2^(j+1) A]: exact.
  const auto gt = [&](int jj, const Rad& K) { return cmp_rad(r2 * pow2(-2 * jj), K, true) > 0; };
  for (int it = 0; it < 8 && !gt(j, A); ++it) --j;
  for (int it = 0; it < 8 && gt(j + 1, A); ++it) ++j;
  if (!gt(j, A) || gt(j + 1, A)) throw std::logic_error("algorithm 2: level search failed");
  const bool case1 = !gt(j, B);
  const lat::Lattice L = case1 ? lat::SC(j) : lat::BCC(j + 1);
  // The nearest point of L to c, exactly (Lemma 10 bounds its distance by r(L)).
  const Q step = case1 ? pow2(j) : pow2(j + 1);
  const auto round_coset = [&](const Q& shift) {
    QV w;
    for (int a = 0; a < 3; ++a) w[a] = Q(qfloor((c[a] - shift) / step + kHalf)) * step + shift;
    return w;
  };
  QV w = round_coset(Q(0));
  if (!case1) {
    const QV w2 = round_coset(pow2(j));
    if (dot(w2 - c, w2 - c) < dot(w - c, w - c)) w = w2;
  }
  return {vd(w), L};
}

std::optional<Vec3d> tangent_ball_point(const lat::Lattice& L, const Vec3d& v, const QV& dir, const Q& dir2, const Q& rB2) {
  const QV vqq = vq(v);
  const double rb = std::sqrt(qd(rB2));
  const Vec3d dd = vd(dir);
  const Vec3d cen = v + (rb / norm(dd)) * dd;
  const Vec3d ext{rb, rb, rb};
  const IntegerTangentTest fast(L, v, dir, rB2);
  std::optional<Vec3d> best;
  double best_d = 1e300;
  lattice_points_near(L, cen - ext, cen + ext, [&](const Vec3d& w) {
    if (w == v) return;
    if (const int in = fast.test(w); in == 0) {
      return;
    } else if (in < 0) {
      const QV x = vq(w) - vqq;
      const Q d = dot(x, dir);
      if (!(d > 0)) return;
      const Q x2 = dot(x, x);
      if (x2 * x2 * dir2 > Q(4) * rB2 * d * d) return;
    }
    const double dc = norm(w - cen);
    if (!best || dc < best_d) best = w, best_d = dc;
  });
  return best;
}

std::optional<Vec3d> inside_sphere_point(const lat::Lattice& L, const QSphere& s) {
  const Vec3d c = vd(s.c);
  const double r = std::sqrt(qd(s.r2));
  std::optional<Vec3d> best;
  double best_d = 1e300;
  lattice_points_near(L, c - Vec3d{r, r, r}, c + Vec3d{r, r, r}, [&](const Vec3d& w) {
    const QV x = vq(w) - s.c;
    if (!(dot(x, x) < s.r2)) return;
    const double dc = norm(w - c);
    if (!best || dc < best_d) best = w, best_d = dc;
  });
  return best;
}

bool in_forbidden(const Vec3d& u, const Vec3d& w, int k) {
  const double h = std::ldexp(1.0, k);
  for (int a = 0; a < 3; ++a)
    if (std::fabs(u[a] - w[a]) > 1.2 * h) return false;
  const Q s = pow2(-k);
  for (int a = 0; a < 3; ++a) {
    Q d = Q(u[a]) - Q(w[a]);
    if (d < 0) d = -d;
    if (cmp_rad(d * s, rad_sigma(), false) > 0) return false;
  }
  return true;
}

}  // namespace certimesh::refinement
