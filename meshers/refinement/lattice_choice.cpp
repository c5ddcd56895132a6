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
    if (g_ < -1022 || g_ > 1022) return;
    inv_unit_ = std::ldexp(1.0, -g_);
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
      const double s = w[a] * inv_unit_;  // an integer, exactly: w is on L's grid, g ≤ its unit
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
  double inv_unit_ = 1;  // 2^-g
  int64_t v_[3] = {}, di_[3] = {}, p_ = 0, q_ = 1;
  i128 di2_ = 0;
  int bd_ = 0, bdi2_ = 0, bp_ = 0, bq_ = 0;
};

// The strict insphere test of inside_sphere_point in __int128: on the grid 2^g (g ≤ the
// sphere's unit and L's), |D·x − N|² < R2N with x = w − origin in grid units. Candidates
// whose terms could pass 2^62 are left to the rational test (test returns -1).
class IntegerInsideTest {
 public:
  IntegerInsideTest(const lat::Lattice& L, const GridSphere& s) {
    if (!s.valid) return;
    g_ = std::min(s.unit, lat::finest_unit(L));
    if (g_ < -1022 || g_ > 1022) return;
    inv_unit_ = std::ldexp(1.0, -g_);
    const int k = s.unit - g_;  // rescale the sphere to the finer grid: origin, N by 2^k, R2N by 4^k
    for (int a = 0; a < 3; ++a) {
      if (bit_length(s.origin[a]) + k > 61 || bit_length(s.N[a]) + k > 61) return;
      origin_[a] = s.origin[a] * (int64_t(1) << k);
      N_[a] = s.N[a] * (i128(1) << k);
    }
    if (bit_length(s.R2N) + 2 * k > 126) return;
    R2N_ = s.R2N * (i128(1) << (2 * k));
    D_ = s.D;
    bD_ = bit_length(D_);
    ok_ = true;
  }
  // 1: w strictly inside, 0: not, -1: undecided here.
  int test(const Vec3d& w) const {
    if (!ok_) return -1;
    i128 d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double sw = w[a] * inv_unit_;  // an integer, exactly: w is on L's grid, g ≤ its unit
      if (!(std::fabs(sw) < 0x1p61)) return -1;
      const int64_t x = int64_t(sw) - origin_[a];
      if (bD_ + bit_length(x) > 61) return -1;  // |D·x| < 2^61, |N| < 2^61: |e| < 2^62
      const i128 e = D_ * x - N_[a];
      d2 += e * e;  // < 3·2^124
    }
    return d2 < R2N_ ? 1 : 0;
  }

 private:
  bool ok_ = false;
  int g_ = 0, bD_ = 0;
  double inv_unit_ = 1;  // 2^-g
  int64_t origin_[3] = {};
  i128 N_[3] = {}, D_ = 0, R2N_ = 0;
};

// v as a rational, exactly.
Q q_of(i128 v) {
  const unsigned __int128 a = v < 0 ? -(unsigned __int128)v : (unsigned __int128)v;
  const uint64_t words[2] = {uint64_t(a), uint64_t(a >> 64)};
  Q r;
  mpz_import(mpq_numref(r.mpq()), 2, -1, sizeof(uint64_t), 0, 0, words);  // least significant word first
  if (v < 0) mpq_neg(r.mpq(), r.mpq());
  return r;
}
}  // namespace

Q covering_radius2(const lat::Lattice& L) {
  const Q f = pow2(2 * L.level);
  return L.kind == lat::LatticeKind::SC ? Q(3, 4) * f : Q(5, 16) * f;
}

QSphere circumsphere_q(const Vec3d* pts) {
  // On a common grid with differences below 2^14: N < 9·2^57, D < 3·2^44, R2N = |N|² < 2^122
  // (lattice::circumcentre_from_origin), and the rationals follow from the integers.
  double xs[12];
  for (int i = 0; i < 4; ++i)
    for (int a = 0; a < 3; ++a) xs[3 * i + a] = pts[i][a];
  int64_t m[12];
  int unit = 0;
  if (to_common_grid(xs, 12, 61, m, &unit)) {
    Vec3i q[4];
    bool small = true;
    for (int i = 0; i < 4; ++i) {
      q[i] = {m[3 * i], m[3 * i + 1], m[3 * i + 2]};
      for (int a = 0; a < 3 && i > 0; ++a) small = small && bit_length(q[i][a] - q[0][a]) <= 14;
    }
    const auto cc = small ? lat::circumcentre_from_origin(q[1] - q[0], q[2] - q[0], q[3] - q[0]) : lat::Circumcentre{};
    if (cc.D != 0) {
      QSphere s;
      s.grid = {true, unit, q[0], cc.N, cc.D, cc.N[0] * cc.N[0] + cc.N[1] * cc.N[1] + cc.N[2] * cc.N[2]};
      const Q scale = pow2(unit), D = q_of(cc.D);
      for (int a = 0; a < 3; ++a) s.c[a] = (Q(q[0][a]) + q_of(cc.N[a]) / D) * scale;
      s.r2 = q_of(s.grid.R2N) / q_of(cc.D * cc.D) * pow2(2 * unit);
      return s;
    }
  }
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

namespace {
// ⌊y + 1/2⌋ exactly (t + 1/2 is exact below 2^52; from 2^52 on every double is an integer).
double floor_half_up(double y) {
  if (!(std::fabs(y) < 0x1p52)) return y;
  const double t = std::floor(y);
  return y >= t + 0.5 ? t + 1 : t;
}
// sign(r² 4^-j − K²) when the double evaluation is certain (r² rounded once, K² to a few
// ulps), 0 otherwise — never 0 for a decided sign.
int filtered_level_sign(double r, int j, double K2) {
  const double x = std::ldexp(r * r, -2 * j);
  if (!std::isnormal(x)) return 0;
  if (x > K2 * (1 + 1e-12)) return 1;
  if (x < K2 * (1 - 1e-12)) return -1;
  return 0;
}
}  // namespace

Choice algorithm2(const Vec3d& c, double r, bool safety) {
  const auto rational = [&] { return algorithm2(vq(c), Q(r) * Q(r), safety); };
  if (!(r > 0) || !std::isfinite(r) || !std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return rational();
  const double s3 = std::sqrt(3.0), s2 = std::sqrt(2.0);
  const double Ad = safety ? s3 + 0.75 * s2 : s3 / 2;
  // K² of A and B (rad_A_rho, rad_B_rho, √3/2, √5/2); the radical ones within a few ulps.
  const double A2 = safety ? Ad * Ad : 0.75;
  const double Bd = 0.75 * s2 + 0.5 * s3 + 0.5 * std::sqrt(5.0);
  const double B2 = safety ? Bd * Bd : 1.25;
  // The level j with r ∈ (2^j A, 2^(j+1) A]: unique, so any exact search finds the rational one's.
  int j = int(std::floor(std::log2(r / Ad)));
  int gj = filtered_level_sign(r, j, A2), gj1 = filtered_level_sign(r, j + 1, A2);
  for (int it = 0; it < 8 && gj < 0; ++it) gj1 = gj, gj = filtered_level_sign(r, --j, A2);
  for (int it = 0; it < 8 && gj1 > 0; ++it) gj = gj1, gj1 = filtered_level_sign(r, ++j + 1, A2);
  if (gj <= 0 || gj1 >= 0) return rational();  // undecided (or r on a level boundary)
  const int gb = filtered_level_sign(r, j, B2);
  if (gb == 0) return rational();
  const bool case1 = gb < 0;
  const lat::Lattice L = case1 ? lat::SC(j) : lat::BCC(j + 1);
  // The nearest point of L to c: per axis ⌊(c − shift)/step + 1/2⌋·step + shift, with
  // c/step exact (a power-of-two scaling, checked) and shift/step ∈ {0, 1/2}.
  const int sj = case1 ? j : j + 1;
  const auto round_coset = [&](bool shifted, Vec3d* w) {
    for (int a = 0; a < 3; ++a) {
      const double y = std::ldexp(c[a], -sj);
      if (std::ldexp(y, sj) != c[a]) return false;
      const double k = shifted ? std::floor(y) : floor_half_up(y);  // ⌊y − 1/2 + 1/2⌋ = ⌊y⌋
      if (!(std::fabs(k) < 0x1p51)) return false;
      (*w)[a] = std::ldexp(k, sj) + (shifted ? std::ldexp(1.0, j) : 0.0);  // exact: a multiple of 2^j below 2^(53+j)
    }
    return true;
  };
  Vec3d w;
  if (!round_coset(false, &w)) return rational();
  if (!case1) {
    Vec3d w2;
    if (!round_coset(true, &w2)) return rational();
    // |w2 − c|² < |w − c|², exactly on the common dyadic grid.
    const double xs[9] = {c.x, c.y, c.z, w.x, w.y, w.z, w2.x, w2.y, w2.z};
    int64_t m[9];
    int unit = 0;
    if (!to_common_grid(xs, 9, 61, m, &unit)) return rational();
    i128 d1 = 0, d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const i128 e1 = m[3 + a] - m[a], e2 = m[6 + a] - m[a];  // below 2^62 in magnitude
      d1 += e1 * e1, d2 += e2 * e2;                          // below 3·2^124
    }
    if (d2 < d1) w = w2;
  }
  return {w, L};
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
  const IntegerInsideTest fast(L, s.grid);
  std::optional<Vec3d> best;
  double best_d = 1e300;
  lattice_points_near(L, c - Vec3d{r, r, r}, c + Vec3d{r, r, r}, [&](const Vec3d& w) {
    if (const int in = fast.test(w); in == 0) {
      return;
    } else if (in < 0) {
      const QV x = vq(w) - s.c;
      if (!(dot(x, x) < s.r2)) return;
    }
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
