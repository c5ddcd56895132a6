#include "checker/exact.hpp"

#include <cmath>
#include <string>

#include "checker/reader.hpp"

namespace certimesh::check {
namespace {

// x = m·2^−k exactly with m an integer; false if k would exceed 62.
bool dyadic(double x, int64_t& m, int& k) {
  k = 0;
  double y = x;
  while (y != std::floor(y)) {
    y *= 2;
    if (++k > 62) return false;
  }
  m = int64_t(y);
  return true;
}

constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};

}  // namespace

Scale::Scale(double alpha_long, double alpha_short) {
  int64_t ml, ms;
  int kl, ks;
  if (!(alpha_long > 0 && alpha_long <= 0.5 && alpha_short > 0 && alpha_short <= 0.5) || !dyadic(alpha_long, ml, kl) || !dyadic(alpha_short, ms, ks))
    throw Rejection("alpha", "α_long, α_short must be doubles in (0, ½] with binary denominators ≤ 2^62");
  const int K = std::max(kl, ks);
  one_ = I128(1) << K;
  al_ = I128(ml) << (K - kl);
  as_ = I128(ms) << (K - ks);
}

XPt signed_permutation(int g, const XPt& v) {
  XPt r;
  for (int a = 0; a < 3; ++a) {
    const I128 x = v[kPerm[g / 8][a]];
    r[a] = (g >> a & 1) ? -x : x;
  }
  return r;
}

bool same_set(const XSeg& a, const XSeg& b) { return (a.e0 == b.e0 && a.e1 == b.e1) || (a.e0 == b.e1 && a.e1 == b.e0); }

bool congruent(int g, const XSeg* from, const XSeg* to, int n) {
  const XPt a0 = signed_permutation(g, from[0].e0), a1 = signed_permutation(g, from[0].e1);
  for (const XPt& t : {to[0].e0 - a0, to[0].e0 - a1}) {
    bool ok = true;
    for (int j = 0; j < n && ok; ++j) {
      const XSeg m{signed_permutation(g, from[j].e0) + t, signed_permutation(g, from[j].e1) + t};
      ok = same_set(m, to[j]);
    }
    if (ok) return true;
  }
  return false;
}

mpz_class to_mpz(I128 v) {
  const bool neg = v < 0;
  unsigned __int128 u = neg ? (unsigned __int128)(-(v + 1)) + 1 : (unsigned __int128)v;
  mpz_class hi = mpz_class((unsigned long)(uint64_t)(u >> 64)), lo = mpz_class((unsigned long)(uint64_t)u);
  mpz_class r = (hi << 64) + lo;
  return neg ? mpz_class(-r) : r;
}

int orientation_sign(const XPt& a, const XPt& b, const XPt& c, const XPt& d) {
  // A floating-point filter first: with the differences rounded to doubles (relative error
  // ≤ 2^−53 each) the six products of the determinant and their sum err by less than
  // 2^−49 of the sum of their magnitudes; beyond 10^−14 of it, the sign is certain.
  {
    std::array<double, 3> u, v, w;
    for (int i = 0; i < 3; ++i) u[i] = double(b[i] - a[i]), v[i] = double(c[i] - a[i]), w[i] = double(d[i] - a[i]);
    const double p[6] = {u[0] * v[1] * w[2], -u[0] * v[2] * w[1], u[1] * v[2] * w[0], -u[1] * v[0] * w[2], u[2] * v[0] * w[1], -u[2] * v[1] * w[0]};
    double t = 0, m = 0;
    for (double x : p) t += x, m += std::fabs(x);
    if (std::fabs(t) > 1e-14 * m) return t > 0 ? 1 : -1;
  }
  // Exactly: the differences fit in 128 bits, the products do not.
  std::array<mpz_class, 3> u, v, w;
  for (int i = 0; i < 3; ++i) u[i] = to_mpz(b[i] - a[i]), v[i] = to_mpz(c[i] - a[i]), w[i] = to_mpz(d[i] - a[i]);
  const mpz_class t = u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
  return sgn(t);
}

}  // namespace certimesh::check
