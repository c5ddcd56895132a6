#include "meshers/refinement/quality_test.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "meshers/refinement/dyadic_grid.hpp"
#include "meshers/refinement/exact_radicals.hpp"

namespace certimesh::refinement {

namespace {

// A magnitude type for a semi-static error bound: evaluating the same straight-line program
// on |inputs| with every − turned into + bounds |value|; the rounding error of the double
// evaluation (≤ 40 operations deep) is below 40·2^-53 times that bound.
struct Mag {
  double v = 0;
  Mag() = default;
  Mag(double x) : v(std::fabs(x)) {}
};
inline Mag operator+(Mag a, Mag b) { Mag r; r.v = a.v + b.v; return r; }
inline Mag operator-(Mag a, Mag b) { Mag r; r.v = a.v + b.v; return r; }
inline Mag operator*(Mag a, Mag b) { Mag r; r.v = a.v * b.v; return r; }

// The polynomials of degree ≤ 4 in the coordinates are evaluated in T, their products (the
// sign tests, degree 8) in W: the integer evaluation uses T = int64_t, W = __int128.
template <class W>
struct TetPolys {
  W dotn[6], n1[6], n2[6], e2[6];  // per edge: n1·n2, |n1|², |n2|², edge length²
  W D2, N2;                         // R² = N2 / D2
};
constexpr int kEdge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

template <class T, class W = T>
TetPolys<W> tet_polys(const Vec3<T>* p) {
  TetPolys<W> r;
  for (int e = 0; e < 6; ++e) {
    const Vec3<T> a = p[kEdge[e][0]], ab = p[kEdge[e][1]] - a, ac = p[kEdge[e][2]] - a, ad = p[kEdge[e][3]] - a;
    const Vec3<T> m1 = cross(ab, ac), m2 = cross(ab, ad);
    r.dotn[e] = W(dot(m1, m2));
    r.n1[e] = W(dot(m1, m1));
    r.n2[e] = W(dot(m2, m2));
    r.e2[e] = W(dot(ab, ab));
  }
  const Vec3<T> u = p[1] - p[0], v = p[2] - p[0], w = p[3] - p[0];
  const Vec3<T> vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const W D = W(T(2) * dot(u, vw));
  const Vec3<T> N = dot(u, u) * vw + dot(v, v) * wu + dot(w, w) * uv;
  r.D2 = D * D;
  r.N2 = W(N.x) * W(N.x) + W(N.y) * W(N.y) + W(N.z) * W(N.z);
  return r;
}

// The sign tests of "bad": any edge with θ < 30° (n1·n2 > 0, 4(n1·n2)² > 3|n1|²|n2|²) or
// θ > 135° (n1·n2 < 0, 2(n1·n2)² > |n1|²|n2|²), or R² > β² e² for some edge, i.e.
// den·N2 − num·e²·D2 > 0 with β² = num/den.
template <class T>
std::array<T, 24> bad_terms(const TetPolys<T>& t, const T& num, const T& den) {
  std::array<T, 24> s;
  for (int e = 0; e < 6; ++e) {
    s[e] = t.dotn[e];
    s[6 + e] = T(4) * t.dotn[e] * t.dotn[e] - T(3) * t.n1[e] * t.n2[e];
    s[12 + e] = T(2) * t.dotn[e] * t.dotn[e] - t.n1[e] * t.n2[e];
    s[18 + e] = den * t.N2 - num * t.e2[e] * t.D2;
  }
  return s;
}
template <class S>
bool bad_from_signs(const S& sg) {
  for (int e = 0; e < 6; ++e) {
    if (sg(e) > 0 && sg(6 + e) > 0) return true;
    if (sg(e) < 0 && sg(12 + e) > 0) return true;
    if (sg(18 + e) > 0) return true;
  }
  return false;
}
template <class T>
int sign_of(const T& v) {
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

}  // namespace

// The integer bound. With every coordinate difference |d| < 2^B (grid units) and β² = num/den,
// num, den < 2^b: cross products < 2^(2B+1) per component; n1·n2, |n1|², |n2|² < 3·2^(4B+2);
// so 4(n1·n2)² + 3|n1|²|n2|² < 63·2^(8B+4) < 2^(8B+10). |u|² < 2^(2B+2), N < 9·2^(4B+1)
// per component, N2 < 243·2^(8B+2) < 2^(8B+10); D < 3·2^(3B+2), e²·D2 < 2^(8B+10); so
// den·N2 + num·e²·D2 < 2^(8B+11+b). Every intermediate is bounded by its term's sum of
// magnitudes, so all of them stay below 2^127 when 8B + 11 + b ≤ 127 — and those of degree
// ≤ 4 (below 9·2^(4B+1) ≤ 2^61 for B ≤ 14) below 2^63.
QualityTester::QualityTester(int64_t beta2_num, int64_t beta2_den, QualityCounts* counts)
    : num_(beta2_num), den_(beta2_den), counts_(counts) {
  if (!(num_ > 0 && den_ > 0 && num_ < (int64_t(1) << 20) && den_ < (int64_t(1) << 20)))
    throw std::invalid_argument("QualityTester: beta² must be a ratio of positive integers below 2^20");
  const int b = std::max(bit_length(num_), bit_length(den_));
  max_diff_bits_ = std::min(14, (127 - 11 - b) / 8);
}

bool QualityTester::bad_integer(const Vec3d* pts, bool* decided) const {
  double xs[12];
  for (int i = 0; i < 4; ++i)
    for (int a = 0; a < 3; ++a) xs[3 * i + a] = pts[i][a];
  int64_t m[12];
  int unit = 0;
  *decided = false;
  if (!to_common_grid(xs, 12, 61, m, &unit)) return false;
  const int64_t lim = int64_t(1) << max_diff_bits_;
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int64_t d = m[3 * i + a] - m[3 * j + a];  // |m| < 2^61: no overflow
        if (d >= lim || d <= -lim) return false;
      }
  Vec3i p[4];
  for (int i = 0; i < 4; ++i) p[i] = {m[3 * i], m[3 * i + 1], m[3 * i + 2]};
  const auto s = bad_terms(tet_polys<int64_t, i128>(p), i128(num_), i128(den_));
  *decided = true;
  return bad_from_signs([&](int i) { return sign_of(s[i]); });
}

bool QualityTester::bad_filter(const Vec3d* pts, bool* decided) const {
  Vec3<Mag> pm[4];
  for (int i = 0; i < 4; ++i) pm[i] = Vec3<Mag>{Mag(pts[i].x), Mag(pts[i].y), Mag(pts[i].z)};
  const auto vals = bad_terms(tet_polys(pts), double(num_), double(den_));  // num, den exact in double
  const auto mags = bad_terms(tet_polys(pm), Mag(double(num_)), Mag(double(den_)));
  int sg[24];
  *decided = true;
  for (int i = 0; i < 24; ++i) {
    const double tol = 1e-12 * mags[i].v;
    sg[i] = vals[i] > tol ? 1 : vals[i] < -tol ? -1 : 0;
    if (sg[i] == 0) *decided = false;
  }
  return *decided && bad_from_signs([&](int i) { return sg[i]; });
}

bool QualityTester::bad_rational(const Vec3d* pts) const {
  QV pq[4];
  for (int i = 0; i < 4; ++i) pq[i] = vq(pts[i]);
  const auto ex = bad_terms(tet_polys(pq), Q(num_), Q(den_));
  return bad_from_signs([&](int i) { return sign_of(ex[i]); });
}

bool QualityTester::bad(const Vec3d* pts) const {
  bool decided = false;
  bool r = bad_integer(pts, &decided);
  if (decided) {
    if (counts_) ++counts_->integer;
    return r;
  }
  r = bad_filter(pts, &decided);
  if (decided) {
    if (counts_) ++counts_->filter;
    return r;
  }
  if (counts_) ++counts_->rational;
  return bad_rational(pts);
}

}  // namespace certimesh::refinement
