#include "meshers/refinement/quality_test.hpp"

#include <array>
#include <cmath>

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

template <class T>
struct TetPolys {
  T dotn[6], n1[6], n2[6], e2[6];  // per edge: n1·n2, |n1|², |n2|², edge length²
  T D2, N2;                         // R² = N2 / D2
};
constexpr int kEdge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

template <class T>
TetPolys<T> tet_polys(const Vec3<T>* p) {
  TetPolys<T> r;
  for (int e = 0; e < 6; ++e) {
    const Vec3<T> a = p[kEdge[e][0]], ab = p[kEdge[e][1]] - a, ac = p[kEdge[e][2]] - a, ad = p[kEdge[e][3]] - a;
    const Vec3<T> m1 = cross(ab, ac), m2 = cross(ab, ad);
    r.dotn[e] = dot(m1, m2);
    r.n1[e] = dot(m1, m1);
    r.n2[e] = dot(m2, m2);
    r.e2[e] = dot(ab, ab);
  }
  const Vec3<T> u = p[1] - p[0], v = p[2] - p[0], w = p[3] - p[0];
  const Vec3<T> vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const T D = T(2) * dot(u, vw);
  const Vec3<T> N = dot(u, u) * vw + dot(v, v) * wu + dot(w, w) * uv;
  r.D2 = D * D;
  r.N2 = dot(N, N);
  return r;
}

// The sign tests of "bad": any edge with θ < 30° (n1·n2 > 0, 4(n1·n2)² > 3|n1|²|n2|²) or
// θ > 135° (n1·n2 < 0, 2(n1·n2)² > |n1|²|n2|²), or R² > β² e² for some edge.
template <class T>
std::array<T, 18 + 6> bad_terms(const TetPolys<T>& t, const T& beta2) {
  std::array<T, 24> s;
  for (int e = 0; e < 6; ++e) {
    s[e] = t.dotn[e];
    s[6 + e] = T(4) * t.dotn[e] * t.dotn[e] - T(3) * t.n1[e] * t.n2[e];
    s[12 + e] = T(2) * t.dotn[e] * t.dotn[e] - t.n1[e] * t.n2[e];
    s[18 + e] = t.N2 - beta2 * t.e2[e] * t.D2;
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

}  // namespace

bool QualityTester::bad(const Vec3d* pts) const {
  Vec3<Mag> pm[4];
  for (int i = 0; i < 4; ++i) pm[i] = Vec3<Mag>{Mag(pts[i].x), Mag(pts[i].y), Mag(pts[i].z)};
  const auto vals = bad_terms(tet_polys(pts), beta2_d);
  const auto mags = bad_terms(tet_polys(pm), Mag(beta2_d * (1 + 1e-15)));
  int sg[24];
  bool decided = true;
  for (int i = 0; i < 24; ++i) {
    const double tol = 1e-12 * mags[i].v;
    sg[i] = vals[i] > tol ? 1 : vals[i] < -tol ? -1 : 0;
    if (sg[i] == 0) decided = false;
  }
  // If every sign is certain (or the undecided ones cannot change the answer), done.
  if (decided) return bad_from_signs([&](int i) { return sg[i]; });
  ++*exact_count;
  QV pq[4];
  for (int i = 0; i < 4; ++i) pq[i] = vq(pts[i]);
  const auto ex = bad_terms(tet_polys(pq), beta2_q);
  return bad_from_signs([&](int i) { return ex[i] > 0 ? 1 : ex[i] < 0 ? -1 : 0; });
}

}  // namespace certimesh::refinement
