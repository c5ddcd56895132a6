#include "checker/theorem14.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "checker/parallel.hpp"
#include "checker/q6.hpp"
#include "checker/reader.hpp"
#include "checker/tiling.hpp"
#include "checker/vec.hpp"

namespace certimesh::check {
namespace {

using P3 = std::array<int64_t, 3>;
using Tri = std::array<P3, 3>;

P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
__int128 idot(const P3& a, const P3& b) { return __int128(a[0]) * b[0] + __int128(a[1]) * b[1] + __int128(a[2]) * b[2]; }
P3 icross(const P3& a, const P3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

std::string fmt(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// ---- 1. Geometry ------------------------------------------------------------------------

struct Geometry {
  std::array<bool, 3> J{};
  std::array<Q6, 3> lo, hi;  // the exact box (lo open on I)
  std::vector<Tri> star;
};

// A triangle with its lexicographically smallest vertex first (orientation kept).
Tri canonical(Tri t) {
  while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}

Geometry derive(int id) {
  Geometry g;
  std::array<int, 3> m{};
  const Q6 sigma = Q6::of(2, 1, 4);
  for (int i = 0; i < 3; ++i) {
    g.J[i] = i >= 4 - id;  // case 1: I³, 2: I²×J, 3: I×J², 4: J³
    m[i] = g.J[i] ? 4 : 3;
    g.lo[i] = g.J[i] ? Q6::rational(3) - sigma : sigma;
    g.hi[i] = g.J[i] ? Q6::rational(2) : Q6::rational(3, 2);
  }
  // Box face vertices: one coordinate on the hole box [0, m], the other two strictly inside.
  std::vector<P3> F;
  for (int x = 0; x <= m[0]; ++x)
    for (int y = 0; y <= m[1]; ++y)
      for (int z = 0; z <= m[2]; ++z) {
        const P3 q{x, y, z};
        int ext = 0;
        for (int i = 0; i < 3; ++i) ext += q[i] == 0 || q[i] == m[i];
        if (ext == 1) F.push_back(q);
      }
  // Hull facets, each as its outward primitive normal n, offset d (n·x ≤ d on the hull).
  std::set<std::pair<P3, __int128>> facets;
  const int nF = int(F.size());
  for (int i = 0; i < nF; ++i)
    for (int j = i + 1; j < nF; ++j)
      for (int k = j + 1; k < nF; ++k) {
        P3 n = icross(sub(F[j], F[i]), sub(F[k], F[i]));
        if (n == P3{0, 0, 0}) continue;
        const int64_t gg = std::gcd(std::gcd(std::abs(n[0]), std::abs(n[1])), std::abs(n[2]));
        for (auto& c : n) c /= gg;
        __int128 d = idot(n, F[i]);
        bool pos = false, neg = false;
        for (const P3& q : F) pos |= idot(n, q) > d, neg |= idot(n, q) < d;
        if (pos && neg) continue;
        if (pos) n = {-n[0], -n[1], -n[2]}, d = -d;
        facets.insert({n, d});
      }
  // The star: facet triangles with an empty circumcircle, oriented with the outward normal.
  for (const auto& [n, d] : facets) {
    std::vector<P3> pts;
    for (const P3& q : F)
      if (idot(n, q) == d) pts.push_back(q);
    const int k = int(pts.size());
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j)
        for (int l = j + 1; l < k; ++l) {
          P3 a = pts[i], b = pts[j], c = pts[l];
          const P3 u = sub(b, a), v = sub(c, a), nn = icross(u, v);
          if (nn == P3{0, 0, 0}) continue;
          if (idot(nn, n) < 0) std::swap(b, c);
          // x strictly inside the circumcircle ⟺ |n|²|w|² − w·Q < 0 with w = x − a and
          // Q = |u|²(v × n) + |v|²(n × u) = 2|n|²(centre − a).
          const __int128 n2 = idot(nn, nn), uu = idot(u, u), vv = idot(v, v);
          const P3 vn = icross(v, nn), nu = icross(nn, u);
          bool empty = true;
          for (const P3& x : pts) {
            const P3 w = sub(x, a);
            const __int128 wQ = uu * idot(w, vn) + vv * idot(w, nu);
            if (n2 * idot(w, w) - wQ < 0) empty = false;
          }
          if (empty) g.star.push_back(canonical({a, b, c}));
        }
  }
  std::sort(g.star.begin(), g.star.end());
  return g;
}

// ---- 2. The functions of p and the leaves ------------------------------------------------

struct Box {
  std::array<double, 3> lo, hi;
};

// The region of bisection indices (depth, index) of the root, per dimension.
Box region(const Box& root, const DyadicBox& d) {
  Box b = root;
  for (int i = 0; i < 3; ++i)
    for (int l = d.depth[i] - 1; l >= 0; --l) {
      const double m = 0.5 * (b.lo[i] + b.hi[i]);
      if (d.index[i] >> l & 1) b.lo[i] = m;
      else b.hi[i] = m;
    }
  return b;
}

struct TetBalls {
  V3<Ball> A, B, C;
  Tri t;
};
template <class T>
V3<T> lift(const V3<Ball>& p) {
  return {T(p.x), T(p.y), T(p.z)};
}

// The six components of an objective at P (0: cot θ_k, 1: −cot θ_k, 2: R²/ℓ_k²); false
// where an atan2 argument y (six volumes times an edge) is not certainly positive.
template <class T>
bool components(const V3<T>& P, const TetBalls& t, int obj, std::array<T, 6>& f) {
  const V3<T> A = lift<T>(t.A), B = lift<T>(t.B), C = lift<T>(t.C);
  if (obj < 2) {
    const std::array<V3<T>, 4> v{P, A, B, C};
    for (int k = 0; k < 6; ++k) {
      const auto& e = kTetEdges[k];
      const Args<T> g = dihedral_args(v[e[0]], v[e[1]], v[e[2]], v[e[3]]);
      if constexpr (std::is_same_v<T, Ball>) {
        if (!g.y.positive()) return false;
      } else {
        if (!g.y.v.positive()) return false;
      }
      f[k] = obj == 0 ? g.x / g.y : -(g.x / g.y);
    }
    return true;
  }
  // The radius-edge ratio squared: R² = |n|² / (4 [u, w1, w2]²), n = |u|²(w1 × w2) + ...
  const V3<T> u = A - P, w1 = B - P, w2 = C - P;
  const V3<T> n = scale(dot(u, u), cross(w1, w2)) + scale(dot(w1, w1), cross(w2, u)) + scale(dot(w2, w2), cross(u, w1));
  const T tr = dot(u, cross(w1, w2));
  const T R2 = dot(n, n) / (T(Ball(4)) * tr * tr);
  const std::array<T, 6> e2{dot(u, u), dot(w1, w1), dot(w2, w2), dot(B - A, B - A), dot(C - A, C - A), dot(C - B, C - B)};
  for (int k = 0; k < 6; ++k) f[k] = R2 / e2[k];
  return true;
}

V3<Ball> box_point(const Box& b) { return {Ball::interval(b.lo[0], b.hi[0]), Ball::interval(b.lo[1], b.hi[1]), Ball::interval(b.lo[2], b.hi[2])}; }
V3<Dual<3>> box_dual(const Box& b) {
  V3<Dual<3>> P{Dual<3>(Ball::interval(b.lo[0], b.hi[0])), Dual<3>(Ball::interval(b.lo[1], b.hi[1])), Dual<3>(Ball::interval(b.lo[2], b.hi[2]))};
  P.x.d[0] = Ball(1), P.y.d[1] = Ball(1), P.z.d[2] = Ball(1);
  return P;
}

// Is component k ≤ `bound` over the box: the naive enclosure or the mean-value form after
// restricting the coordinates where it is monotone to the end where it is largest?
bool component_below(const TetBalls& t, int obj, int k, const Box& b, const Ball& bound, const std::array<Dual<3>, 6>& fd) {
  if ((fd[k].v - bound).nonpositive()) return true;
  Box r = b;
  std::array<Ball, 3> c;
  for (int i = 0; i < 3; ++i) {
    if (fd[k].d[i].positive()) r.lo[i] = b.hi[i];
    else if (fd[k].d[i].negative()) r.hi[i] = b.lo[i];
    c[i] = Ball::interval(r.lo[i], r.hi[i]);
    arb_get_mid_arb(c[i].get(), c[i].get());  // an exact point of the restriction
  }
  std::array<Ball, 6> fc;
  if (!components<Ball>(V3<Ball>{c[0], c[1], c[2]}, t, obj, fc)) return false;
  Ball mv = fc[k];
  for (int i = 0; i < 3; ++i) {
    if (r.lo[i] == r.hi[i]) continue;
    Ball half = Ball::interval(r.lo[i], r.hi[i]) - c[i];
    mv = mv + fd[k].d[i] * half;
  }
  return mv.finite() && (mv - bound).nonpositive();
}

bool objective_leaf_holds(const TetBalls& t, int obj, const Box& b, double bound) {
  std::array<Ball, 6> f;
  if (!components<Ball>(box_point(b), t, obj, f)) return false;
  bool all = true;
  for (const Ball& x : f) all &= le(x, bound);
  if (all) return true;
  std::array<Dual<3>, 6> fd;
  if (!components<Dual<3>>(box_dual(b), t, obj, fd)) return false;
  for (int k = 0; k < 6; ++k)
    if (!le(f[k], bound) && !component_below(t, obj, k, b, Ball(bound), fd)) return false;
  return true;
}

// The same, where the leaf's box is too coarse for the balls: the claim holds over the box
// if it holds over both halves (split at the double midpoint of the widest coordinate), to
// `splits` levels. Needed because a ball's radius carries 30 bits: over a wide box the
// balls are wider than the prover's double intervals by ~2^−26 relative, and a leaf's
// bound is the prover's enclosure itself, without margin.
constexpr int kMaxSplits = 12;
bool objective_holds_split(const TetBalls& t, int obj, const Box& b, double bound, int splits, int64_t& sub) {
  if (objective_leaf_holds(t, obj, b, bound)) return true;
  if (splits == 0) return false;
  int w = 0;
  for (int i = 1; i < 3; ++i)
    if (b.hi[i] - b.lo[i] > b.hi[w] - b.lo[w]) w = i;
  const double m = 0.5 * (b.lo[w] + b.hi[w]);
  if (!(m > b.lo[w] && m < b.hi[w])) return false;
  Box lo = b, hi = b;
  lo.hi[w] = m, hi.lo[w] = m;
  sub += 2;
  return objective_holds_split(t, obj, lo, bound, splits - 1, sub) && objective_holds_split(t, obj, hi, bound, splits - 1, sub);
}

// ---- The exact parts of "≥ 30°" ----------------------------------------------------------

Q6 q6_of_double(double x) {  // exactly
  int e = 0;
  const double m = std::frexp(x, &e);  // x = m·2^e, 0.5 ≤ |m| < 1
  const double M = std::ldexp(m, 53);
  Q6 q;
  q.a = mpz_class(std::to_string(static_cast<long long>(M)));
  e -= 53;
  if (e >= 0) q.a <<= e;
  else q.d = mpz_class(1) << (-e);
  q.normalize();
  return q;
}

using QV = std::array<Q6, 3>;
QV qsub(const QV& a, const QV& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Q6 qdot(const QV& a, const QV& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
QV qcross(const QV& a, const QV& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
QV qv(const P3& p) { return {Q6::rational(p[0]), Q6::rational(p[1]), Q6::rational(p[2])}; }

// θ_k ≥ 30° at the point p exactly: with X, T of (3.1), T > 0 and (X ≤ 0 or X² ≤ 3(u·u)T²).
bool at_least_30(const QV& p, const Tri& t, int k) {
  const std::array<QV, 4> v{p, qv(t[0]), qv(t[1]), qv(t[2])};
  const auto& e = kTetEdges[k];
  const QV u = qsub(v[e[1]], v[e[0]]), w1 = qsub(v[e[2]], v[e[0]]), w2 = qsub(v[e[3]], v[e[0]]);
  const Q6 uu = qdot(u, u), T = qdot(u, qcross(w1, w2)), X = uu * qdot(w1, w2) - qdot(u, w1) * qdot(u, w2);
  if (T.sign() <= 0) return false;
  if (X.sign() <= 0) return true;
  return (X * X - Q6::rational(3) * uu * T * T).sign() <= 0;
}

// θ_k ≥ 30° on the segment p = base + dir·t·e_axis, t ∈ [0, L]: P(t) = X² − 3(u·u)T² ≤ 0
// there, from its first non-zero coefficient c_m < 0 and c_m + Σ_{j>m} max(c_j, 0)·L^{j−m} ≤ 0.
bool at_least_30_on_segment(const QV& base, int axis, int dir, const Q6& L, const Tri& t, int k) {
  using PV = std::array<Poly6, 3>;
  PV p{Poly6{base[0]}, Poly6{base[1]}, Poly6{base[2]}};
  p[size_t(axis)] = Poly6{base[size_t(axis)], Q6::rational(dir)};
  const auto cst = [](const P3& a) { return PV{Poly6{Q6::rational(a[0])}, Poly6{Q6::rational(a[1])}, Poly6{Q6::rational(a[2])}}; };
  const std::array<PV, 4> v{p, cst(t[0]), cst(t[1]), cst(t[2])};
  const auto psub = [](const PV& a, const PV& b) { return PV{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  const auto pdot = [](const PV& a, const PV& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const auto pcross = [](const PV& a, const PV& b) { return PV{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
  const auto& e = kTetEdges[k];
  const PV u = psub(v[e[1]], v[e[0]]), w1 = psub(v[e[2]], v[e[0]]), w2 = psub(v[e[3]], v[e[0]]);
  const Poly6 uu = pdot(u, u), T = pdot(u, pcross(w1, w2)), X = uu * pdot(w1, w2) - pdot(u, w1) * pdot(u, w2);
  const Poly6 P = X * X - Poly6{Q6::rational(3)} * uu * T * T;
  size_t m = 0;
  while (m < P.size() && P[m].sign() == 0) ++m;
  if (m == P.size()) return true;  // P ≡ 0: cos²θ = 3/4 along the segment
  if (P[m].sign() > 0) return false;
  Q6 sum = P[m], Lp = Q6::rational(1);
  for (size_t j = m + 1; j < P.size(); ++j) {
    Lp = Lp * L;
    if (P[j].sign() > 0) sum = sum + P[j] * Lp;
  }
  return sum.sign() <= 0;
}

// The coordinate p moves along without changing the dihedral angle at lattice edge k (an
// axis-parallel edge between two lattice vertices), or −1.
int irrelevant_axis(const Tri& t, int k) {
  const auto& e = kTetEdges[k];
  if (e[0] < 1 || e[1] < 1) return -1;
  const P3 d = sub(t[size_t(e[1] - 1)], t[size_t(e[0] - 1)]);
  if ((d[0] != 0) + (d[1] != 0) + (d[2] != 0) != 1) return -1;
  return d[0] ? 0 : d[1] ? 1 : 2;
}

struct EdgeEvidence {
  uint8_t test = 0, corner = 0;
  int8_t axis = -1, log2 = 0;
};

struct Context {
  const Geometry& g;
  Box root;
  Ball sqrt3;
};

// One edge of a "≥ 30°" leaf. nullopt: it holds.
std::optional<std::string> edge_holds(const Context& cx, const TetBalls& t, const Box& b, int k, const EdgeEvidence& ev, int64_t& exact) {
  switch (ev.test) {
    case 4: {  // cot θ_k ≤ √3 = cot 30°
      std::array<Ball, 6> f;
      if (components<Ball>(box_point(b), t, 0, f) && (f[k] - cx.sqrt3).nonpositive()) return std::nullopt;
      std::array<Dual<3>, 6> fd;
      if (components<Dual<3>>(box_dual(b), t, 0, fd) && component_below(t, 0, k, b, cx.sqrt3, fd)) return std::nullopt;
      return "cot θ ≤ cot 30° is not proven";
    }
    case 8:
    case 9: {
      const int free_axis = irrelevant_axis(t.t, k);
      const int jb = ev.test == 9 ? ev.axis : -1;
      if (ev.test == 9 && (jb < 0 || jb > 2 || jb == free_axis)) return "segment along an invalid axis";
      // The box extended to the corner of the closed root box.
      Box e = b;
      QV q;
      for (int i = 0; i < 3; ++i) {
        const bool hi = (ev.corner >> i & 1) != 0 && i != free_axis;
        q[size_t(i)] = hi ? cx.g.hi[size_t(i)] : cx.g.lo[size_t(i)];
        if (i == free_axis) continue;
        (hi ? e.hi[i] : e.lo[i]) = hi ? cx.root.hi[i] : cx.root.lo[i];
      }
      std::array<Dual<3>, 6> fd;
      if (!components<Dual<3>>(box_dual(e), t, 0, fd)) return "not positively oriented on the extended box";
      for (int i = 0; i < 3; ++i) {
        if (i == free_axis || i == jb) continue;
        const bool up = (ev.corner >> i & 1) != 0;
        if (up ? !fd[k].d[i].positive() : !fd[k].d[i].negative()) return "cot θ is not monotone toward the corner in coordinate " + std::to_string(i);
      }
      ++exact;
      if (ev.test == 8) {
        if (!at_least_30(q, t.t, k)) return "θ < 30° at the corner (exact)";
        return std::nullopt;
      }
      const bool from_hi = (ev.corner >> jb & 1) != 0;
      if (ev.log2 < 0 || ev.log2 > 60) return "segment length out of range";
      const Q6 L = Q6{mpz_class(1), mpz_class(0), mpz_class(1) << ev.log2};
      // The segment must reach across the box in its axis.
      const Q6 need = from_hi ? q[size_t(jb)] - q6_of_double(b.lo[jb]) : q6_of_double(b.hi[jb]) - q[size_t(jb)];
      if ((L - need).sign() < 0) return "the exact segment does not span the box";
      if (!at_least_30_on_segment(q, jb, from_hi ? -1 : 1, L, t.t, k)) return "the polynomial certificate along the closure edge fails";
      return std::nullopt;
    }
    default: return "the edge is not closed by a test that proves θ ≥ 30°";
  }
}

// The extremes over the unit-cube tetrahedra (every 4 affinely independent cube vertices),
// present for every p: min and max dihedral angle (degrees), max radius-edge ratio squared.
std::array<Ball, 3> unit_cube_extremes() {
  std::vector<P3> cube;
  for (int i = 0; i < 8; ++i) cube.push_back({i & 1, i >> 1 & 1, i >> 2 & 1});
  Ball mn(180), mx(0), ratio(0);
  bool first = true;
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      for (int c = b + 1; c < 8; ++c)
        for (int d = c + 1; d < 8; ++d) {
          std::array<P3, 4> p{cube[a], cube[b], cube[c], cube[d]};
          if (idot(sub(p[1], p[0]), icross(sub(p[2], p[0]), sub(p[3], p[0]))) < 0) std::swap(p[2], p[3]);
          if (idot(sub(p[1], p[0]), icross(sub(p[2], p[0]), sub(p[3], p[0]))) == 0) continue;
          const auto ball = [](const P3& x) { return V3<Ball>{Ball(double(x[0])), Ball(double(x[1])), Ball(double(x[2]))}; };
          std::array<V3<Ball>, 4> v{ball(p[0]), ball(p[1]), ball(p[2]), ball(p[3])};
          TetBalls t{v[1], v[2], v[3], {}};
          std::array<Ball, 6> f;
          components<Ball>(v[0], t, 2, f);
          for (int k = 0; k < 6; ++k) {
            const auto& e = kTetEdges[k];
            const Args<Ball> g = dihedral_args(v[e[0]], v[e[1]], v[e[2]], v[e[3]]);
            const Ball th = atan2_deg(g.y, g.x);
            if (first || (th - mn).negative()) mn = th;
            if (first || (th - mx).positive()) mx = th;
            if (first || (f[k] - ratio).positive()) ratio = f[k];
            first = false;
          }
        }
  return {mn, mx, ratio};
}

struct Leaf {
  uint32_t component = 0;
  uint8_t test = 0;
  DyadicBox box;
  double bound = 0;
  std::array<EdgeEvidence, 6> edges{};
};

std::vector<Leaf> read_leaves(ByteReader& r, bool min30, size_t components) {
  const uint64_t n = r.count(r.left() / 8, "leaves");
  std::vector<Leaf> out(n);
  for (Leaf& l : out) {
    l.component = uint32_t(r.varint());
    if (l.component >= components) r.fail("a leaf of no star tetrahedron");
    l.test = r.u8();
    for (int i = 0; i < 3; ++i) {
      const uint64_t d = r.varint();
      if (d > 62) r.fail("leaf depth beyond 62");
      l.box.depth[i] = uint8_t(d);
      l.box.index[i] = r.varint();
    }
    if (!min30) l.bound = r.f64();
    else if (l.test == 6)
      for (auto& e : l.edges) e.test = r.u8(), e.corner = r.u8(), e.axis = r.i8(), e.log2 = r.i8();
  }
  return out;
}

}  // namespace

Theorem14Report check_theorem14_case(std::string_view body, int threads, Failures& fail) {
  ByteReader r(body, "Theorem 14 section");
  Theorem14Report rep;
  rep.id = r.u8();
  if (rep.id < 1 || rep.id > 4) r.fail("case beyond 1..4");
  const std::string where = "Theorem 14 case " + std::to_string(rep.id);
  Box root;
  for (int i = 0; i < 3; ++i) root.lo[i] = r.f64(), root.hi[i] = r.f64();
  const uint64_t n = r.count(r.left() / 9, "star tetrahedra");
  std::vector<Tri> star(n);
  for (auto& t : star)
    for (auto& v : t)
      for (auto& c : v) c = r.i8();
  // 1. Geometry.
  const Geometry g = derive(rep.id);
  {
    std::vector<Tri> mine = g.star, theirs;
    for (const Tri& t : star) theirs.push_back(canonical(t));
    std::sort(theirs.begin(), theirs.end());
    if (mine != theirs) throw Rejection("star", where + ": the star tetrahedra are not the " + std::to_string(mine.size()) + " the box face vertices give");
  }
  const Ball s6 = [] {
    Ball b(6);
    arb_sqrt(b.get(), b.get(), kPrec);
    return b;
  }();
  for (int i = 0; i < 3; ++i) {
    const Ball sigma = (Ball(2) + s6) / Ball(4);
    const Ball lo = g.J[i] ? Ball(3) - sigma : sigma, hi = g.J[i] ? Ball(2) : Ball(1.5);
    if (!(lo - Ball(root.lo[i])).nonnegative() || !(Ball(root.hi[i]) - hi).nonnegative())
      throw Rejection("root box", where + ": the searches' root box does not contain the box of p in coordinate " + std::to_string(i));
  }
  std::vector<TetBalls> tets;
  for (const Tri& t : star) {
    const auto ball = [](const P3& x) { return V3<Ball>{Ball(double(x[0])), Ball(double(x[1])), Ball(double(x[2]))}; };
    tets.push_back({ball(t[0]), ball(t[1]), ball(t[2]), t});
  }
  Ball sqrt3(3);
  arb_sqrt(sqrt3.get(), sqrt3.get(), kPrec);
  const Context cx{g, root, sqrt3};

  // 2. The searches.
  const auto tile = [&](const std::vector<Leaf>& leaves, const std::string& what) {
    std::vector<std::vector<DyadicBox>> per(n);
    for (const Leaf& l : leaves) per[l.component].push_back(l.box);
    for (size_t t = 0; t < n; ++t)
      if (const auto d = tiling_defect(per[t], 3)) fail.add("tiling", where + " " + what + ", star tetrahedron " + std::to_string(t) + ": " + *d);
  };
  static const char* kObjective[3] = {"min dihedral (max cot)", "max dihedral (max −cot)", "max radius-edge (ratio²)"};
  std::array<double, 3> U{-INFINITY, -INFINITY, -INFINITY};
  for (int o = 0; o < 3; ++o) {
    const std::vector<Leaf> leaves = read_leaves(r, false, n);
    rep.leaves += int64_t(leaves.size());
    tile(leaves, kObjective[o]);
    std::vector<Failures> lf(leaves.size());
    std::vector<int64_t> split(leaves.size());
    parallel_for(int64_t(leaves.size()), threads, [&](int64_t i) {
      const Leaf& l = leaves[size_t(i)];
      if (l.test != 4 && l.test != 5 && l.test != 7) {
        lf[size_t(i)].add("leaf test", where + " " + kObjective[o] + ", leaf " + std::to_string(i) + ": not a bound");
        return;
      }
      const Box b = region(root, l.box);
      if (objective_leaf_holds(tets[l.component], o, b, l.bound)) return;
      TightScope tight;
      if (!objective_holds_split(tets[l.component], o, b, l.bound, kMaxSplits, split[size_t(i)]))
        lf[size_t(i)].add("leaf test", where + " " + kObjective[o] + ", leaf " + std::to_string(i) + ": the bound " + fmt(l.bound) + " is not proven over its box");
    });
    for (size_t i = 0; i < leaves.size(); ++i) {
      fail.merge(lf[i]);
      rep.split_boxes += split[i];
      U[size_t(o)] = std::max(U[size_t(o)], leaves[i].bound);
    }
  }
  bool min30 = false;
  if (r.u8()) {
    const std::vector<Leaf> leaves = read_leaves(r, true, n);
    rep.leaves += int64_t(leaves.size());
    tile(leaves, "≥ 30°");
    std::vector<Failures> lf(leaves.size());
    std::vector<int64_t> exact(leaves.size());
    parallel_for(int64_t(leaves.size()), threads, [&](int64_t i) {
      const Leaf& l = leaves[size_t(i)];
      const std::string name = where + " ≥ 30°, leaf " + std::to_string(i);
      if (l.test != 6) {
        lf[size_t(i)].add("leaf test", name + ": not closed by its six edges");
        return;
      }
      const Box b = region(root, l.box);
      for (int k = 0; k < 6; ++k) {
        auto why = edge_holds(cx, tets[l.component], b, k, l.edges[size_t(k)], exact[size_t(i)]);
        if (why) {
          TightScope tight;
          why = edge_holds(cx, tets[l.component], b, k, l.edges[size_t(k)], exact[size_t(i)]);
        }
        if (why) lf[size_t(i)].add("leaf test", name + ", edge " + std::to_string(k) + ": " + *why);
      }
    });
    for (size_t i = 0; i < leaves.size(); ++i) fail.merge(lf[i]), rep.exact_checks += exact[i];
    min30 = true;
  }
  // 3. The claims.
  std::array<std::array<double, 2>, 3> claim;
  for (auto& c : claim) c[0] = r.f64(), c[1] = r.f64();
  const bool connectivity = r.u8() != 0, angles = r.u8() != 0;
  const uint64_t spheres = r.varint(), lattice_tets = r.varint();
  if (!r.done()) r.fail("trailing bytes");
  if (spheres != 0 || lattice_tets != 0)
    throw Rejection("lattice tetrahedra", where + ": lattice tetrahedra other than the unit cubes' are not supported by this checker");
  const std::array<Ball, 3> cube = unit_cube_extremes();
  // Over the p-tetrahedra: θ ≥ acot(U0) (≥ 30° where that search closed), θ ≤ acot(−U1),
  // ratio² ≤ U2; with the unit-cube tetrahedra.
  Ball lower = atan2_deg(Ball(1), Ball(U[0]));
  if (min30 && !(lower - Ball(30)).nonnegative()) lower = Ball(30);
  if ((cube[0] - lower).negative()) lower = cube[0];
  Ball upper = atan2_deg(Ball(1), Ball(-U[1]));
  if ((cube[1] - upper).positive()) upper = cube[1];
  Ball ratio2 = Ball(U[2]);
  if ((cube[2] - ratio2).positive()) ratio2 = cube[2];
  const Ball ratio = sqrt_nonneg(ratio2);
  if (!ge(lower, claim[0][0])) fail.add("bound", where + ": the claimed infimum of the dihedral angles " + fmt(claim[0][0]) + "° is above what the leaves prove");
  if (!le(upper, claim[1][1])) fail.add("bound", where + ": the claimed supremum of the dihedral angles " + fmt(claim[1][1]) + "° is below what the leaves prove");
  if (!le(ratio, claim[2][1])) fail.add("bound", where + ": the claimed supremum of the radius-edge ratios " + fmt(claim[2][1]) + " is below what the leaves prove");
  const bool statement = ge(lower, 30) && le(upper, 127.903) && le(ratio, 1.368);
  if (angles && !statement) fail.add("statement", where + ": the angles are claimed proven, but [30°, 127.903°] and 1.368 do not follow from the leaves");
  char line[400];
  std::snprintf(line, sizeof line,
                "  %s: %zu star tetrahedra (the box face vertices give the same), %lld leaves%s; dihedral angles in [%.4f°, %.4f°], radius-edge ratio ≤ %.4f: %s "
                "(connectivity %s: taken from the prover)",
                where.c_str(), size_t(n), (long long)rep.leaves, min30 ? (", ≥ 30° with " + std::to_string(rep.exact_checks) + " exact Q(√6) checks").c_str() : "",
                lower.lower(), upper.upper(), ratio.upper(), statement ? "the theorem's bounds hold" : "the theorem's bounds do not follow",
                connectivity ? "proven" : "NOT proven");
  rep.summary = line;
  if (!connectivity && angles) fail.add("statement", where + ": connectivity is not proven");
  return rep;
}

}  // namespace certimesh::check
