#include "verifier/lattice/theorem14.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <queue>
#include <set>
#include <sstream>
#include <tuple>
#include <type_traits>

#include "geometry/lattices.hpp"
#include "geometry/tet_measures.hpp"
#include "verifier/dual.hpp"
#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/lattice/decimal.hpp"
#include "verifier/lattice/exact_tet.hpp"
#include "verifier/lattice/theorem14_exact.hpp"
#include "verifier/lattice/theorem14_geometry.hpp"

namespace certimesh::verifier::lattice {

std::string outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Proven: return "proven";
    case Outcome::Counterexample: return "counterexample";
    case Outcome::Undecided: return "undecided";
  }
  return "?";
}

Outcome Theorem14Result::outcome() const {
  Outcome o = Outcome::Proven;
  for (const auto& c : cases)
    for (Outcome x : {c.connectivity, c.angles}) {
      if (x == Outcome::Counterexample) return Outcome::Counterexample;
      if (x == Outcome::Undecided) o = Outcome::Undecided;
    }
  return cases.empty() ? Outcome::Undecided : o;
}

std::vector<std::string> Theorem14Result::failure_lines() const {
  std::vector<std::string> out;
  for (const auto& c : cases)
    for (const auto& n : c.notes) out.push_back("case " + std::to_string(c.id) + ": " + n);
  for (const auto& n : notes) out.push_back(n);
  return out;
}

namespace {

using t14::Geometry;
using t14::StarTet;
using V = Vec3i;
using IF = IntervalFast;

// ---------------------------------------------------------------------------------------
// Angles and radius-edge ratios of the tetrahedra with vertex p: interval branch and bound.
// Objectives, all maximised: 0: max over edges of cot θ (min dihedral), 1: max of −cot θ
// (max dihedral), 2: (circumradius / shortest edge)².
// ---------------------------------------------------------------------------------------

struct TetD {
  Vec3<double> a, b, c;
};

// The six smooth component functions of a tetrahedron (p, a, b, c) for an objective:
// obj 0: cot θ_e, obj 1: −cot θ_e (e = the six edges), obj 2: R² / ℓ_k² (k = the six edges;
// the radius-edge ratio squared is their maximum). Returns false if an atan2 argument y
// (six times the volume times an edge length) is not certainly positive.
template <class T>
bool components(const Vec3<T>& P, const TetD& t, int obj, std::array<T, 6>& f) {
  const Vec3<T> A{T(t.a.x), T(t.a.y), T(t.a.z)}, B{T(t.b.x), T(t.b.y), T(t.b.z)}, C{T(t.c.x), T(t.c.y), T(t.c.z)};
  if (obj < 2) {
    const std::array<Vec3<T>, 4> v{P, A, B, C};
    for (int k = 0; k < 6; ++k) {
      const auto& e = kTetEdges[k];
      const auto g = dihedral_args(v[e[0]], v[e[1]], v[e[2]], v[e[3]]);
      if constexpr (std::is_same_v<T, IF>) {
        if (!(g.y.lower() > 0)) return false;
      } else {
        if (!(g.y.v.lower() > 0)) return false;
      }
      f[k] = obj == 0 ? g.x / g.y : -(g.x / g.y);
    }
    return true;
  }
  const Vec3<T> u = A - P, w1 = B - P, w2 = C - P;
  const Vec3<T> n = dot(u, u) * cross(w1, w2) + dot(w1, w1) * cross(w2, u) + dot(w2, w2) * cross(u, w1);
  const T tr = triple(u, w1, w2);
  const T R2 = dot(n, n) / (T(4) * tr * tr);
  const std::array<T, 6> e2{dot(u, u), dot(w1, w1), dot(w2, w2), dot(B - A, B - A), dot(C - A, C - A), dot(C - B, C - B)};
  for (int k = 0; k < 6; ++k) f[k] = R2 / e2[k];
  return true;
}

using D3 = Dual<IF, 3>;

struct PointLabel {
  std::array<double, 3> lo{}, hi{};   // thin enclosure of the point
  std::array<std::string, 3> name{};  // symbolic coordinate or decimal
  std::array<bool, 3> open{};         // coordinate sits on an open face
};

struct BnbOut {
  double W = -1e300, UB = -1e300;  // W: value attained (lower bound at a point); UB: proven sup
  int witness_tet = -1;           // -1: the initial lattice value
  PointLabel at;
  long long boxes = 0;
  std::vector<std::string> undecided;
};

std::string dec(double x, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

// A thin enclosure of the point of the box closure with coordinate x on axis i: the two
// ends of the double box are replaced by enclosures of the true (irrational) ends.
IF coord_point(const Geometry& g, int i, double x) {
  if (x == g.blo_lo[i]) return IF(g.blo_lo[i], g.blo_hi[i]);
  if (x == g.bhi_hi[i]) return IF(g.bhi_lo[i], g.bhi_hi[i]);
  return IF(x, x);
}
std::string coord_name(const Geometry& g, int i, double x) {
  if (x == g.blo_lo[i]) return g.lo_name[i];
  if (x == g.bhi_hi[i]) return g.hi_name[i];
  return dec(x, 9);
}
bool coord_open(const Geometry& g, int i, double x) {
  if (x == g.blo_lo[i]) return g.box[i].lo_open;
  if (x == g.bhi_hi[i]) return g.box[i].hi_open;
  return false;
}

struct TetBound {
  double up = -1e300;                 // upper bound of the objective over the box
  double wit = -1e300;                // a value attained at wpt (lower bound)
  std::array<double, 3> wpt{};
  bool ok = true;
};

// Upper bound of max_k f_k over the box [lo, hi] (call inside a RoundingScope): the naive
// interval bound intersected with the mean-value form, after restricting every coordinate
// in which f_k is monotone to the end where it is largest.
TetBound bound_tet(const Geometry& g, const TetD& t, int obj, const std::array<double, 3>& lo, const std::array<double, 3>& hi, double cut) {
  TetBound r;
  Vec3<D3> P;
  for (int i = 0; i < 3; ++i) {
    std::array<IF, 3> gr{IF(0), IF(0), IF(0)};
    gr[i] = IF(1);
    P[i] = D3(IF(lo[i], hi[i]), gr);
  }
  std::array<D3, 6> f;
  if (!components(P, t, obj, f)) {
    r.ok = false;
    r.up = 1e300;
    return r;
  }
  std::array<std::array<double, 3>, 6> pts{};
  std::array<std::array<IF, 6>, 6> vals{};
  int npts = 0;
  for (int k = 0; k < 6; ++k) {
    double bound = f[k].v.upper();
    if (bound > cut) {
      std::array<double, 3> xl, xh, m;
      for (int i = 0; i < 3; ++i) {
        xl[i] = lo[i];
        xh[i] = hi[i];
        if (f[k].d[i].lower() > 0) xl[i] = hi[i];
        else if (f[k].d[i].upper() < 0) xh[i] = lo[i];
        m[i] = xl[i] == xh[i] ? xl[i] : 0.5 * (xl[i] + xh[i]);
      }
      int pi = -1;
      for (int q = 0; q < npts; ++q)
        if (pts[q] == m) pi = q;
      if (pi < 0) {
        pi = npts++;
        pts[pi] = m;
        const Vec3<IF> M{coord_point(g, 0, m[0]), coord_point(g, 1, m[1]), coord_point(g, 2, m[2])};
        if (!components(M, t, obj, vals[pi])) {
          r.ok = false;
          r.up = 1e300;
          return r;
        }
      }
      const IF& fm = vals[pi][k];
      IF mv = fm;
      for (int i = 0; i < 3; ++i)
        if (xl[i] != xh[i]) mv += f[k].d[i] * (IF(xl[i], xh[i]) - coord_point(g, i, m[i]));
      bound = std::min(bound, mv.upper());
      if (fm.lower() > r.wit) {
        r.wit = fm.lower();
        r.wpt = m;
      }
    }
    r.up = std::max(r.up, bound);
  }
  return r;
}

BnbOut maximize(const Geometry& g, const std::vector<TetD>& tets, int obj, double W0, double tol, int max_depth, long long max_boxes) {
  BnbOut out;
  out.W = W0;
  std::array<double, 3> blo{}, bhi{};
  for (int i = 0; i < 3; ++i) {
    blo[i] = g.blo_lo[i];
    bhi[i] = g.bhi_hi[i];
  }
  const auto label = [&](const std::array<double, 3>& m) {
    PointLabel pl;
    for (int i = 0; i < 3; ++i) {
      const IF c = coord_point(g, i, m[i]);
      pl.lo[i] = c.lower();
      pl.hi[i] = c.upper();
      pl.name[i] = coord_name(g, i, m[i]);
      pl.open[i] = coord_open(g, i, m[i]);
    }
    return pl;
  };
  const auto point_value = [&](int t, const std::array<double, 3>& m, double& lo, double& up) {
    RoundingScope rs;
    const Vec3<IF> M{coord_point(g, 0, m[0]), coord_point(g, 1, m[1]), coord_point(g, 2, m[2])};
    std::array<IF, 6> f;
    lo = up = -1e300;
    if (!components(M, tets[t], obj, f)) return false;
    for (const IF& x : f) {
      lo = std::max(lo, x.lower());
      up = std::max(up, x.upper());
    }
    return true;
  };
  // Corners of the closure (symbolic).
  for (int mask = 0; mask < 8; ++mask) {
    std::array<double, 3> m;
    for (int i = 0; i < 3; ++i) m[i] = ((mask >> i) & 1) ? bhi[i] : blo[i];
    for (int t = 0; t < int(tets.size()); ++t) {
      double lo, up;
      if (point_value(t, m, lo, up) && lo > out.W) {
        out.W = lo;
        out.witness_tet = t;
        out.at = label(m);
      }
    }
  }
  struct Node {
    std::array<double, 3> lo, hi;
    std::array<int, 3> depth;
    double U;
    std::vector<int> act;
    bool operator<(const Node& o) const { return U < o.U; }
  };
  double pruned_max = -1e300;
  const auto make_node = [&](const std::array<double, 3>& lo, const std::array<double, 3>& hi, const std::array<int, 3>& depth, const std::vector<int>& act,
                             Node& n) {
    n.lo = lo;
    n.hi = hi;
    n.depth = depth;
    n.U = -1e300;
    n.act.clear();
    std::vector<TetBound> bs(act.size());
    {
      RoundingScope rs;
      for (size_t j = 0; j < act.size(); ++j) bs[j] = bound_tet(g, tets[act[j]], obj, lo, hi, out.W + tol);
    }
    ++out.boxes;
    for (size_t j = 0; j < act.size(); ++j)
      if (bs[j].wit > out.W) {
        out.W = bs[j].wit;
        out.witness_tet = act[j];
        out.at = label(bs[j].wpt);
      }
    for (size_t j = 0; j < act.size(); ++j) {
      if (bs[j].up > out.W + tol) {
        n.act.push_back(act[j]);
        n.U = std::max(n.U, bs[j].up);
      } else {
        pruned_max = std::max(pruned_max, bs[j].up);
      }
    }
  };
  std::priority_queue<Node> q;
  {
    std::vector<int> all(tets.size());
    for (int t = 0; t < int(tets.size()); ++t) all[t] = t;
    Node root;
    make_node(blo, bhi, {0, 0, 0}, all, root);
    if (!root.act.empty()) q.push(std::move(root));
  }
  double undecided_max = -1e300;
  const auto box_str = [&](const Node& n) {
    return "[" + dec(n.lo[0], 12) + ", " + dec(n.hi[0], 12) + "]×[" + dec(n.lo[1], 12) + ", " + dec(n.hi[1], 12) + "]×[" + dec(n.lo[2], 12) + ", " +
           dec(n.hi[2], 12) + "]";
  };
  while (!q.empty()) {
    if (q.top().U <= out.W + tol) break;
    Node n = q.top();
    q.pop();
    if (n.U <= out.W + tol) {  // W improved since the node was queued
      pruned_max = std::max(pruned_max, n.U);
      continue;
    }
    if (out.boxes >= max_boxes) {
      undecided_max = std::max(undecided_max, n.U);
      if (out.undecided.size() < 3) out.undecided.push_back("box " + box_str(n) + " not closed (box budget exhausted)");
      continue;
    }
    int axis = -1;
    double wmax = -1;
    for (int i = 0; i < 3; ++i)
      if (n.depth[i] < max_depth && n.hi[i] - n.lo[i] > wmax) {
        wmax = n.hi[i] - n.lo[i];
        axis = i;
      }
    if (axis < 0) {
      undecided_max = std::max(undecided_max, n.U);
      if (out.undecided.size() < 3) out.undecided.push_back("box " + box_str(n) + " not closed at depth " + std::to_string(max_depth));
      continue;
    }
    const double m = 0.5 * (n.lo[axis] + n.hi[axis]);  // exact (dyadic halving)
    for (int side = 0; side < 2; ++side) {
      std::array<double, 3> lo = n.lo, hi = n.hi;
      std::array<int, 3> d = n.depth;
      ++d[axis];
      (side == 0 ? hi : lo)[axis] = m;
      Node c;
      make_node(lo, hi, d, n.act, c);
      if (!c.act.empty()) q.push(std::move(c));
    }
  }
  out.UB = std::max({pruned_max, undecided_max, out.W, q.empty() ? -1e300 : q.top().U});
  // Snap the witness to a box face it is next to when the face value is within the
  // tolerance (the extremes over the half-open box are approached on the closure).
  if (out.witness_tet >= 0) {
    std::array<double, 3> m;
    for (int i = 0; i < 3; ++i) m[i] = 0.5 * (out.at.lo[i] + out.at.hi[i]);
    for (int i = 0; i < 3; ++i) {
      if (out.at.name[i] == g.lo_name[i] || out.at.name[i] == g.hi_name[i]) {
        m[i] = out.at.name[i] == g.lo_name[i] ? blo[i] : bhi[i];
        continue;
      }
      for (double e : {blo[i], bhi[i]}) {
        if (std::fabs(m[i] - e) > 1e-3) continue;
        std::array<double, 3> s = m;
        s[i] = e;
        double lo, up;
        if (point_value(out.witness_tet, s, lo, up) && up >= out.W - tol) m = s;
      }
    }
    const double W = out.W;
    out.at = label(m);
    out.W = W;
  }
  return out;
}

// θ_e(p) >= 30° exactly at a point p of Q(√6)³: with u, v, w the edge vectors of formula
// (3.1), X = (u·u)(v·w) − (u·v)(u·w), T = [u, v, w] > 0: cos θ = X/√(X² + (u·u)T²), so
// θ >= 30°  <=>  X <= 0 or X² <= 3 (u·u) T².
bool angle_at_least_30_exact(const std::array<Q6, 3>& p, const StarTet& s, int edge) {
  using QV = std::array<Q6, 3>;
  const auto qv = [](const Vec3i& a) { return QV{Q6::rational(a.x), Q6::rational(a.y), Q6::rational(a.z)}; };
  const std::array<QV, 4> v{p, qv(s.a), qv(s.b), qv(s.c)};
  const auto sub = [](const QV& a, const QV& b) { return QV{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  const auto dt = [](const QV& a, const QV& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const auto cr = [](const QV& a, const QV& b) { return QV{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
  const auto& e = kTetEdges[edge];
  const QV u = sub(v[e[1]], v[e[0]]), w1 = sub(v[e[2]], v[e[0]]), w2 = sub(v[e[3]], v[e[0]]);
  const Q6 uu = dt(u, u), T = dt(u, cr(w1, w2)), X = uu * dt(w1, w2) - dt(u, w1) * dt(u, w2);
  if (T.sign() <= 0) return false;
  if (X.sign() <= 0) return true;
  return (X * X - Q6::rational(3) * uu * T * T).sign() <= 0;
}

// θ_e >= 30° on a segment of a closure edge, exactly: p = base + dir·t·e_axis for
// t ∈ [0, L] (L = 2^-k). With P(t) = X² − 3(u·u)T² (a polynomial over Q(√6)), the angle is
// >= 30° wherever P <= 0; writing P = t^m (c_m + Σ_{j>m} c_j t^{j−m}) with c_m the first
// nonzero coefficient, P <= 0 on [0, L] if c_m < 0 and c_m + Σ_{j>m} max(c_j, 0) L^{j−m} <= 0.
using Poly = std::vector<Q6>;
Poly padd(const Poly& a, const Poly& b, int sb = 1) {
  Poly r(std::max(a.size(), b.size()));
  for (size_t i = 0; i < r.size(); ++i) {
    if (i < a.size()) r[i] = r[i] + a[i];
    if (i < b.size()) r[i] = sb > 0 ? r[i] + b[i] : r[i] - b[i];
  }
  return r;
}
Poly pmul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) r[i + j] = r[i + j] + a[i] * b[j];
  return r;
}
bool angle_ge30_on_segment(const StarTet& s, int edge, const std::array<Q6, 3>& base, int axis, int dir, int k) {
  using PV = std::array<Poly, 3>;
  const auto cst = [](const Vec3i& a) { return PV{Poly{Q6::rational(a.x)}, Poly{Q6::rational(a.y)}, Poly{Q6::rational(a.z)}}; };
  PV p{Poly{base[0]}, Poly{base[1]}, Poly{base[2]}};
  p[axis] = Poly{base[axis], Q6::rational(dir)};
  const std::array<PV, 4> v{p, cst(s.a), cst(s.b), cst(s.c)};
  const auto sub = [](const PV& a, const PV& b) { return PV{padd(a[0], b[0], -1), padd(a[1], b[1], -1), padd(a[2], b[2], -1)}; };
  const auto dt = [](const PV& a, const PV& b) { return padd(padd(pmul(a[0], b[0]), pmul(a[1], b[1])), pmul(a[2], b[2])); };
  const auto cr = [](const PV& a, const PV& b) {
    return PV{padd(pmul(a[1], b[2]), pmul(a[2], b[1]), -1), padd(pmul(a[2], b[0]), pmul(a[0], b[2]), -1), padd(pmul(a[0], b[1]), pmul(a[1], b[0]), -1)};
  };
  const auto& e = kTetEdges[edge];
  const PV u = sub(v[e[1]], v[e[0]]), w1 = sub(v[e[2]], v[e[0]]), w2 = sub(v[e[3]], v[e[0]]);
  const Poly uu = dt(u, u), T = dt(u, cr(w1, w2)), X = padd(pmul(uu, dt(w1, w2)), pmul(dt(u, w1), dt(u, w2)), -1);
  const Poly P = padd(pmul(X, X), pmul(pmul(Poly{Q6::rational(3)}, uu), pmul(T, T)), -1);
  size_t m = 0;
  while (m < P.size() && P[m].sign() == 0) ++m;
  if (m == P.size()) return true;  // P ≡ 0: the angle is 30° along the segment (or X <= 0)
  if (P[m].sign() > 0) return false;
  const Q6 L = Q6::rational(1, i128(1) << k);
  Q6 sum = P[m], Lp = Q6::rational(1);
  for (size_t j = m + 1; j < P.size(); ++j) {
    Lp = Lp * L;
    if (P[j].sign() > 0) sum = sum + P[j] * Lp;
  }
  return sum.sign() <= 0;
}

// The statement "every dihedral angle of a p-tetrahedron is >= 30°" by branch and bound in
// cot space, for boxes whose infimum is exactly 30° on an open face (case 3): a component
// closes when its interval bound is below cot 30°, or when it is monotone in all three
// coordinates towards a corner of the closed box and the exact value there is >= 30°
// (then every point of the box is at least as large).
struct StatementOut {
  Outcome outcome = Outcome::Undecided;
  long long boxes = 0, exact_corners = 0;
  std::vector<std::string> notes;
};
StatementOut prove_min_angle_30(const Geometry& g, const std::vector<TetD>& tets, int max_depth, long long max_boxes) {
  StatementOut out;
  const DoubleEnclosure c30 = cot_deg_enclosure(30.0);
  struct Item {
    std::array<double, 3> lo, hi;
    std::array<int, 3> depth;
    std::vector<int> act;
  };
  std::vector<Item> stack;
  {
    Item root;
    for (int i = 0; i < 3; ++i) {
      root.lo[i] = g.blo_lo[i];
      root.hi[i] = g.bhi_hi[i];
      root.depth[i] = 0;
    }
    for (int t = 0; t < int(tets.size()); ++t) root.act.push_back(t);
    stack.push_back(root);
  }
  const auto corner_q6 = [&](const std::array<double, 3>& m, std::array<Q6, 3>& q) {
    for (int i = 0; i < 3; ++i) {
      if (m[i] == g.blo_lo[i]) q[i] = g.box[i].lo;
      else if (m[i] == g.bhi_hi[i]) q[i] = g.box[i].hi;
      else return false;
    }
    return true;
  };
  bool undecided = false, fail = false;
  while (!stack.empty()) {
    Item it = std::move(stack.back());
    stack.pop_back();
    ++out.boxes;
    std::vector<int> keep;
    for (int t : it.act) {
      bool open = false;
      {
        RoundingScope rs;
        Vec3<D3> P;
        for (int i = 0; i < 3; ++i) {
          std::array<IF, 3> gr{IF(0), IF(0), IF(0)};
          gr[i] = IF(1);
          P[i] = D3(IF(it.lo[i], it.hi[i]), gr);
        }
        std::array<D3, 6> f;
        if (!components(P, tets[t], 0, f)) {
          open = true;
        } else {
          for (int k = 0; k < 6 && !open; ++k) {
            if (f[k].v.upper() <= c30.lo) continue;
            // Monotone towards a corner?
            // The dihedral angle at a lattice edge ab does not change when p moves along
            // ab: for an axis-parallel ab that coordinate is irrelevant (exactly).
            const auto& ed = kTetEdges[k];
            int free_axis = -1;
            if (ed[0] >= 1 && ed[1] >= 1) {
              const StarTet& s = g.star[t];
              const std::array<Vec3i, 3> L{s.a, s.b, s.c};
              const Vec3i dv = L[ed[1] - 1] - L[ed[0] - 1];
              const int nz = (dv.x != 0) + (dv.y != 0) + (dv.z != 0);
              if (nz == 1) free_axis = dv.x != 0 ? 0 : dv.y != 0 ? 1 : 2;
            }
            // Signs of the gradient: +1 / −1 definite, 0 unknown, 2 irrelevant coordinate.
            std::array<int, 3> sg{};
            int nbad = 0, j = -1;
            for (int i = 0; i < 3; ++i) {
              if (i == free_axis) sg[i] = 2;
              else if (f[k].d[i].lower() > 0) sg[i] = 1;
              else if (f[k].d[i].upper() < 0) sg[i] = -1;
              else sg[i] = 0, ++nbad, j = i;
            }
            if (nbad <= 1) {
              // Corner of the closure the component increases towards (for the unknown
              // coordinate: the nearer end); the box extended to it.
              std::array<double, 3> m, el = it.lo, eh = it.hi;
              for (int i = 0; i < 3; ++i) {
                bool hi_end = sg[i] == 1;
                if (sg[i] == 0) hi_end = g.bhi_hi[i] - it.hi[i] < it.lo[i] - g.blo_lo[i];
                if (sg[i] == 2) hi_end = false;
                m[i] = hi_end ? g.bhi_hi[i] : g.blo_lo[i];
                if (sg[i] != 2) (hi_end ? eh[i] : el[i]) = m[i];
              }
              Vec3<D3> E;
              for (int i = 0; i < 3; ++i) {
                std::array<IF, 3> gr{IF(0), IF(0), IF(0)};
                gr[i] = IF(1);
                E[i] = D3(IF(el[i], eh[i]), gr);
              }
              std::array<D3, 6> fe;
              bool ext_ok = components(E, tets[t], 0, fe);
              int jb = j, nb = nbad;
              for (int i = 0; i < 3 && ext_ok; ++i) {
                if (sg[i] == 2 || sg[i] == 0) continue;
                const bool ok = sg[i] == 1 ? fe[k].d[i].lower() > 0 : fe[k].d[i].upper() < 0;
                if (!ok) jb = i, ++nb;
              }
              std::array<Q6, 3> q;
              if (ext_ok && corner_q6(m, q)) {
                if (nb == 0) {  // monotone on the extended box: the corner value bounds it
                  ++out.exact_corners;
                  if (angle_at_least_30_exact(q, g.star[t], k)) continue;
                  fail = true;
                  out.notes.push_back("dihedral angle < 30° at the corner p = (" + q[0].str() + ", " + q[1].str() + ", " + q[2].str() + ")");
                  continue;
                }
                if (nb == 1) {  // monotone in the other two: exact on the closure edge along jb
                  const bool from_hi = m[jb] == g.bhi_hi[jb];
                  const double len = from_hi ? g.bhi_hi[jb] - it.lo[jb] : it.hi[jb] - g.blo_lo[jb];
                  int kk = 0;
                  while (kk < 10 && std::ldexp(1.0, -(kk + 1)) >= len * 1.0000001 + 1e-15) ++kk;
                  ++out.exact_corners;
                  if (angle_ge30_on_segment(g.star[t], k, q, jb, from_hi ? -1 : 1, kk)) continue;
                }
              }
            }
            // Mean-value bound.
            std::array<double, 3> xl = it.lo, xh = it.hi, mm;
            for (int i = 0; i < 3; ++i) {
              if (f[k].d[i].lower() > 0) xl[i] = it.hi[i];
              else if (f[k].d[i].upper() < 0) xh[i] = it.lo[i];
              mm[i] = xl[i] == xh[i] ? xl[i] : 0.5 * (xl[i] + xh[i]);
            }
            const Vec3<IF> M{coord_point(g, 0, mm[0]), coord_point(g, 1, mm[1]), coord_point(g, 2, mm[2])};
            std::array<IF, 6> fm;
            if (!components(M, tets[t], 0, fm)) {
              open = true;
              break;
            }
            IF mv = fm[k];
            for (int i = 0; i < 3; ++i)
              if (xl[i] != xh[i]) mv += f[k].d[i] * (IF(xl[i], xh[i]) - coord_point(g, i, mm[i]));
            if (mv.upper() <= c30.lo) continue;
            if (fm[k].lower() > c30.hi) {
              fail = true;
              if (out.notes.size() < 5) out.notes.push_back("dihedral angle < 30° near p = (" + dec(mm[0], 12) + ", " + dec(mm[1], 12) + ", " + dec(mm[2], 12) + ")");
              continue;
            }
            open = true;
          }
        }
      }
      if (open) keep.push_back(t);
    }
    if (keep.empty()) continue;
    int axis = -1;
    double wmax = -1;
    for (int i = 0; i < 3; ++i)
      if (it.depth[i] < max_depth && it.hi[i] - it.lo[i] > wmax) {
        wmax = it.hi[i] - it.lo[i];
        axis = i;
      }
    if (axis < 0 || out.boxes >= max_boxes) {
      undecided = true;
      if (out.notes.size() < 5)
        out.notes.push_back("min dihedral >= 30°: box [" + dec(it.lo[0], 12) + ", " + dec(it.hi[0], 12) + "]×[" + dec(it.lo[1], 12) + ", " + dec(it.hi[1], 12) +
                            "]×[" + dec(it.lo[2], 12) + ", " + dec(it.hi[2], 12) + "] undecided");
      continue;
    }
    const double mid = 0.5 * (it.lo[axis] + it.hi[axis]);
    for (int side = 0; side < 2; ++side) {
      Item c{it.lo, it.hi, it.depth, keep};
      ++c.depth[axis];
      (side == 0 ? c.hi : c.lo)[axis] = mid;
      stack.push_back(std::move(c));
    }
  }
  out.outcome = fail ? Outcome::Counterexample : undecided ? Outcome::Undecided : Outcome::Proven;
  return out;
}

// Exact lattice tetrahedron values as enclosures in the objective spaces.
void cot_enclosure(const ExactCos& c, double& lo, double& hi) {
  MpfrInterval::PrecisionScope ps(128);
  const auto m = [](i128 v) { return MpfrInterval((long long)v); };
  const MpfrInterval x = m(c.x), s = sqrt(m(c.d - c.x * c.x));
  const MpfrInterval r = x / s;
  lo = r.lower();
  hi = r.upper();
}
void ratio_enclosure(const Ratio& r, double& lo, double& hi) {
  MpfrInterval::PrecisionScope ps(128);
  const MpfrInterval v = MpfrInterval((long long)r.num) / MpfrInterval((long long)r.den);
  lo = v.lower();
  hi = v.upper();
}

std::string point_str(const PointLabel& p) { return "(" + p.name[0] + ", " + p.name[1] + ", " + p.name[2] + ")"; }

std::string decimal3(double lo, double hi, bool& ambiguous) {
  mpfr_t a, b;
  mpfr_init2(a, 64);
  mpfr_init2(b, 64);
  mpfr_set_d(a, lo, MPFR_RNDD);
  mpfr_set_d(b, hi, MPFR_RNDU);
  std::string s;
  ambiguous = false;
  try {
    s = enclosure_decimal(a, b, 3, DecimalRounding::Nearest).str();
  } catch (const std::exception&) {
    ambiguous = true;
    s = enclosure_decimal(a, b, 4, DecimalRounding::Down).str() + "…" + enclosure_decimal(a, b, 4, DecimalRounding::Up).str();
  }
  mpfr_clear(a);
  mpfr_clear(b);
  return s;
}

Theorem14Case prove_case(int id, const Theorem14Options& opt) {
  Theorem14Case c;
  c.id = id;
  const Geometry g = t14::build_geometry(id, opt.sigma_scale);
  c.box = g.name;
  c.removed = int(g.removed_count);
  c.face_vertices = int(g.F.size());
  c.facets = int(g.facets.size());
  c.p_tetrahedra = int(g.star.size());

  // --- connectivity (exact) ---
  const t14::Connectivity con = t14::check_connectivity(g);
  c.connectivity_checks = con.checks;
  c.connectivity = con.outcome;
  for (const auto& n : con.notes) c.notes.push_back("connectivity: " + n);

  // --- tetrahedra without p (exact) ---
  const t14::LatticeTets lt = t14::lattice_tetrahedra(g);
  c.lattice_spheres = lt.spheres_kept;
  c.lattice_tetrahedra = lt.tets_kept;
  for (const auto& n : lt.notes) c.notes.push_back("lattice tetrahedra: " + n);

  // --- angles (interval branch and bound over the tetrahedra with vertex p) ---
  std::vector<TetD> tets;
  for (const StarTet& s : g.star)
    tets.push_back({Vec3<double>(double(s.a.x), double(s.a.y), double(s.a.z)), Vec3<double>(double(s.b.x), double(s.b.y), double(s.b.z)),
                    Vec3<double>(double(s.c.x), double(s.c.y), double(s.c.z))});
  const int depth = opt.max_depth;
  const long long budget = 400000;
  double l0lo, l0hi, l1lo, l1hi, l2lo, l2hi;
  cot_enclosure(lt.min_angle.cos, l0lo, l0hi);  // objective 0: cot of the smallest lattice angle
  cot_enclosure(lt.max_angle.cos, l1lo, l1hi);  // objective 1: −cot of the largest
  ratio_enclosure(lt.max_ratio.ratio2, l2lo, l2hi);
  const BnbOut b0 = maximize(g, tets, 0, l0lo, 2e-7, depth, budget);
  const BnbOut b1 = maximize(g, tets, 1, -l1hi, 2e-7, depth, budget);
  const BnbOut b2 = maximize(g, tets, 2, l2lo, 2e-7, depth, budget);
  c.boxes = b0.boxes + b1.boxes + b2.boxes;

  bool undecided = false;
  const auto fill = [&](const BnbOut& b, int obj, const t14::LatticeExtreme& lat, Extremum& e) {
    // Objective enclosure [W, UB]; a lattice value enters with its exact enclosure.
    double vlo = b.W, vhi = b.UB;
    if (b.witness_tet < 0) {
      const double llo = obj == 0 ? l0lo : obj == 1 ? -l1hi : l2lo;
      const double lhi = obj == 0 ? l0hi : obj == 1 ? -l1lo : l2hi;
      vlo = llo;
      vhi = std::max(lhi, b.UB);
      e.source = lat.source;
      e.at = lat.where;
      e.on_open_face = false;
    } else {
      e.source = "tetrahedron (p, " + t14::point_str(g.star[b.witness_tet].a) + ", " + t14::point_str(g.star[b.witness_tet].b) + ", " +
                 t14::point_str(g.star[b.witness_tet].c) + ")";
      e.at = point_str(b.at);
      e.on_open_face = b.at.open[0] || b.at.open[1] || b.at.open[2];
    }
    if (obj == 0) {
      const AngleRangeDeg a = atan2_bounds(1.0, 1.0, vlo, vhi);
      e.lo = a.lo_deg;
      e.hi = a.hi_deg;
    } else if (obj == 1) {
      const AngleRangeDeg a = atan2_bounds(1.0, 1.0, -vhi, -vlo);
      e.lo = a.lo_deg;
      e.hi = a.hi_deg;
    } else {
      Interval r = sqrt(Interval(std::max(vlo, 0.0), vhi));
      e.lo = r.lower();
      e.hi = r.upper();
    }
    for (const auto& u : b.undecided) {
      c.notes.push_back(std::string(obj == 0 ? "min dihedral" : obj == 1 ? "max dihedral" : "max radius-edge") + ": undecided " + u);
      undecided = true;
    }
  };
  fill(b0, 0, lt.min_angle, c.min_dih);
  fill(b1, 1, lt.max_angle, c.max_dih);
  fill(b2, 2, lt.max_ratio, c.max_ratio);

  const auto text = [&](Extremum& e, const char* unit) {
    bool amb = false;
    const std::string v = decimal3(e.lo, e.hi, amb);
    e.text = (amb ? "" : "≈") + v + unit + (e.source.rfind("unit cube", 0) == 0 ? " (*)" : "");
    return v;
  };
  c.min_dihedral = text(c.min_dih, "°");
  c.max_dihedral = text(c.max_dih, "°");
  c.max_radius_edge = text(c.max_ratio, "");
  c.min_dihedral = c.min_dih.text;
  c.max_dihedral = c.max_dih.text;
  c.max_radius_edge = c.max_ratio.text;
  c.min_dihedral_value = std::round(0.5 * (c.min_dih.lo + c.min_dih.hi) * 1000) / 1000;
  c.max_dihedral_value = std::round(0.5 * (c.max_dih.lo + c.max_dih.hi) * 1000) / 1000;
  c.max_radius_edge_value = std::round(0.5 * (c.max_ratio.lo + c.max_ratio.hi) * 1000) / 1000;
  c.attained_at = c.min_dih.at;

  // --- the statement of Theorem 14 for this box ---
  // [30°, 127.903°] and 1.368. The interval enclosures decide every threshold except the
  // infimum 30° of case 3 (a p-tetrahedron as p tends to the open-face corner
  // (σ, 3−σ, 3−σ)), which is decided exactly by prove_min_angle_30.
  const double kMaxDeg = 127.903, kMaxRatio = 1.368;
  bool fail = false;
  if (c.min_dih.hi < 30.0) {
    fail = true;
    c.notes.push_back("min dihedral " + dec(c.min_dih.hi, 6) + "° < 30° at p = " + c.min_dih.at + " (" + c.min_dih.source + ")");
  }
  if (c.max_dih.lo > kMaxDeg) {
    fail = true;
    c.notes.push_back("max dihedral " + dec(c.max_dih.lo, 6) + "° > 127.903° at p = " + c.max_dih.at + " (" + c.max_dih.source + ")");
  }
  if (c.max_ratio.lo > kMaxRatio) {
    fail = true;
    c.notes.push_back("radius-edge ratio " + dec(c.max_ratio.lo, 6) + " > 1.368 at p = " + c.max_ratio.at + " (" + c.max_ratio.source + ")");
  }
  bool min_ok = c.min_dih.lo >= 30.0;
  if (!min_ok && c.min_dih.hi >= 30.0) {
    // The infimum is 30° to within the enclosure: decide ">= 30°" exactly at the corner.
    const StatementOut s = prove_min_angle_30(g, tets, depth, 200000);
    c.boxes += s.boxes;
    for (const auto& n : s.notes) c.notes.push_back(n);
    if (s.outcome == Outcome::Counterexample) fail = true;
    min_ok = s.outcome == Outcome::Proven;
    if (min_ok) {
      c.min_dih.lo = std::max(c.min_dih.lo, 30.0);
      c.min_dihedral = text(c.min_dih, "°");
      c.min_dihedral = c.min_dih.text;
      c.notes.push_back("min dihedral >= 30° proven: interval bounds away from the limit point, and " + std::to_string(s.exact_corners) +
                        " exact Q(√6) checks at box corners and along closure edges where the bound is monotone");
    }
  }
  const bool ok = min_ok && c.max_dih.hi < kMaxDeg && c.max_ratio.hi < kMaxRatio;
  if (fail)
    c.angles = Outcome::Counterexample;
  else if (ok && !undecided)
    c.angles = Outcome::Proven;
  else {
    c.angles = Outcome::Undecided;
    if (!ok) c.notes.push_back("angle bounds not decided against [30°, 127.903°] / 1.368");
  }
  return c;
}

}  // namespace

Theorem14Result prove_theorem14(const Theorem14Options& options) {
  Theorem14Result r;
  for (int id = 1; id <= 4; ++id) {
    if (options.only_case != 0 && options.only_case != id) continue;
    if (options.progress) std::fprintf(stderr, "theorem-14: case %d ...\n", id);
    r.cases.push_back(prove_case(id, options));
  }
  if (options.sigma_scale != 1.0) r.notes.push_back("σ scaled by " + dec(options.sigma_scale, 6) + " (the same points removed): not the theorem's σ");
  return r;
}

}  // namespace certimesh::verifier::lattice
