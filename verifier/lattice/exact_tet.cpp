#include "verifier/lattice/exact_tet.hpp"

#include <algorithm>

namespace certimesh::verifier::lattice {

namespace {
int sgn(i128 v) { return (v > 0) - (v < 0); }
int cmp(i128 a, i128 b) { return (a > b) - (a < b); }
i128 dot3(const Vec3i& a, const Vec3i& b) { return i128(a.x) * b.x + i128(a.y) * b.y + i128(a.z) * b.z; }
i128 triple3(const Vec3i& u, const Vec3i& v, const Vec3i& w) {
  return i128(u.x) * (i128(v.y) * w.z - i128(v.z) * w.y) + i128(u.y) * (i128(v.z) * w.x - i128(v.x) * w.z) +
         i128(u.z) * (i128(v.x) * w.y - i128(v.y) * w.x);
}
}  // namespace

int compare_cos(const ExactCos& a, const ExactCos& b) {
  const int sa = sgn(a.x), sb = sgn(b.x);
  if (sa != sb) return cmp(sa, sb);
  if (sa == 0) return 0;
  // Same sign s: a.x/√a.d − b.x/√b.d has sign s·sign(a.x² b.d − b.x² a.d).
  return sa * cmp(a.x * a.x * b.d, b.x * b.x * a.d);
}

int compare_cos(const ExactCos& a, const CosThreshold& c) {
  const int sa = sgn(a.x), sc = c.num == 0 ? 0 : (c.sign < 0 ? -1 : 1);
  if (sa != sc) return cmp(sa, sc);
  if (sa == 0) return 0;
  // x/√d vs s√(num/den): compare x²·den with num·d, oriented by the common sign.
  return sa * cmp(a.x * a.x * c.den, c.num * a.d);
}

Circumsphere circumsphere(const Tet& t) {
  const auto c = certimesh::lattice::circumcentre_from_origin(t.v[1] - t.v[0], t.v[2] - t.v[0], t.v[3] - t.v[0]);
  Circumsphere s;
  s.D = c.D;
  if (c.D == 0) return s;
  s.R2N = c.N[0] * c.N[0] + c.N[1] * c.N[1] + c.N[2] * c.N[2];
  for (int i = 0; i < 3; ++i) s.centre_num[i] = c.D * t.v[0][i] + c.N[i];
  return s;
}

int insphere_sign(const Circumsphere& s, const Vec3i& q) {
  i128 d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const i128 d = s.D * q[i] - s.centre_num[i];
    d2 += d * d;
  }
  return cmp(d2, s.R2N);
}

bool lattice_point_strictly_inside(const Circumsphere& s, const certimesh::lattice::Lattice& L, int unit, Vec3i* witness) {
  bool found = false;
  certimesh::lattice::for_each_point_strictly_inside(L, unit, s.centre_num, s.D, s.R2N, [&](const Vec3i& p) {
    if (!found && witness) *witness = p;
    found = true;
  });
  return found;
}

ExactCos dihedral_cos(const Tet& t, int e) {
  const auto& ix = kTetEdges[e];
  const Vec3i a = t.v[ix[0]], u = t.v[ix[1]] - a, v = t.v[ix[2]] - a, w = t.v[ix[3]] - a;
  const i128 uu = dot3(u, u), T = triple3(u, v, w);
  const i128 X = uu * dot3(v, w) - dot3(u, v) * dot3(u, w);
  return ExactCos{X, X * X + uu * T * T};
}

TetFacts tet_facts(const Tet& t, const Circumsphere& s) {
  TetFacts f;
  f.sphere = s;
  for (int e = 0; e < 6; ++e) {
    f.cos[e] = dihedral_cos(t, e);
    if (compare_cos(f.cos[e], f.cos[f.min_dihedral_edge]) > 0) f.min_dihedral_edge = e;
    if (compare_cos(f.cos[e], f.cos[f.max_dihedral_edge]) < 0) f.max_dihedral_edge = e;
  }
  f.min_edge2 = certimesh::lattice::norm2(t.v[1] - t.v[0]);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) f.min_edge2 = std::min(f.min_edge2, certimesh::lattice::norm2(t.v[j] - t.v[i]));
  f.radius_edge2 = Ratio::make(s.R2N, s.D * s.D * f.min_edge2);
  return f;
}

std::array<i128, 6> congruence_key(const Tet& t) {
  std::array<int, 4> p{0, 1, 2, 3};
  std::array<i128, 6> best{};
  bool first = true;
  do {
    std::array<i128, 6> k{};
    int n = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) k[n++] = certimesh::lattice::norm2(t.v[p[j]] - t.v[p[i]]);
    if (first || k < best) best = k;
    first = false;
  } while (std::next_permutation(p.begin(), p.end()));
  return best;
}

bool lex_less(const Vec3i& a, const Vec3i& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}
bool lex_less(const Tet& a, const Tet& b) {
  for (int i = 0; i < 4; ++i) {
    if (lex_less(a.v[i], b.v[i])) return true;
    if (lex_less(b.v[i], a.v[i])) return false;
  }
  return false;
}
Tet sorted(Tet t) {
  std::sort(t.v.begin(), t.v.end(), [](const Vec3i& a, const Vec3i& b) { return lex_less(a, b); });
  return t;
}

}  // namespace certimesh::verifier::lattice
