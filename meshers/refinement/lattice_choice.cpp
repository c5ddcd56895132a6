#include "meshers/refinement/lattice_choice.hpp"

#include <stdexcept>

namespace certimesh::refinement {

namespace lat = certimesh::lattice;

namespace {
const Q kHalf = Q(1, 2);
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
  std::optional<Vec3d> best;
  double best_d = 1e300;
  lattice_points_near(L, cen - ext, cen + ext, [&](const Vec3d& w) {
    if (w == v) return;
    const QV x = vq(w) - vqq;
    const Q d = dot(x, dir);
    if (!(d > 0)) return;
    const Q x2 = dot(x, x);
    if (x2 * x2 * dir2 > Q(4) * rB2 * d * d) return;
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
