#include "verifier/lattice/theorem14_min_angle30.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "verifier/bnb/branch_and_bound.hpp"
#include "verifier/interval/atan2_bounds.hpp"

namespace certimesh::verifier::lattice::t14 {

// With u, v, w the edge vectors of formula (3.1), X = (u·u)(v·w) − (u·v)(u·w),
// T = [u, v, w] > 0: cos θ = X/√(X² + (u·u)T²), so θ >= 30°  <=>  X <= 0 or X² <= 3 (u·u) T².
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

namespace {

// Polynomials in t over Q(√6), coefficients by increasing degree.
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

}  // namespace

// With P(t) = X² − 3(u·u)T² (a polynomial over Q(√6)), the angle is >= 30° wherever
// P <= 0; writing P = t^m (c_m + Σ_{j>m} c_j t^{j−m}) with c_m the first nonzero
// coefficient, P <= 0 on [0, L] if c_m < 0 and c_m + Σ_{j>m} max(c_j, 0) L^{j−m} <= 0.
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

namespace {

using BoxD = bnb::Box<3>;

// The statement as a branch-and-bound problem (verifier/bnb).
class MinAngle30Search {
 public:
  static constexpr int kDims = 3;
  struct State {
    std::vector<int> act;  // the tetrahedra not closed yet
  };
  using Evidence = MinAngle30Evidence;
  using NodeT = bnb::Node<kDims, State>;

  MinAngle30Search(const Geometry& g, const std::vector<TetD>& tets) : g_(g), tets_(tets), c30_(cot_deg_enclosure(30.0)) {}

  State all_tets() const {
    State s;
    for (int t = 0; t < int(tets_.size()); ++t) s.act.push_back(t);
    return s;
  }

  template <class Closer>
  bool evaluate(NodeT& n, Closer& closer) {
    std::vector<int> keep;
    for (int t : n.state.act) {
      MinAngle30Evidence ev;
      bool closed;
      {
        RoundingScope rs;
        closed = close_edges(t, n.box, ev);
      }
      if (closed) closer.close(t, bnb::Closure::Conjunction, std::numeric_limits<double>::quiet_NaN(), ev);
      else keep.push_back(t);
    }
    n.state.act = std::move(keep);
    return !n.state.act.empty();
  }

  template <class Closer>
  void exhausted(NodeT& n, bnb::Exhaustion, Closer& closer) {
    undecided_ = true;
    if (out_.notes.size() < 5) out_.notes.push_back("min dihedral >= 30°: box " + box_str(n.box.lo, n.box.hi) + " undecided");
    for (int t : n.state.act) closer.close(t, bnb::Closure::Undecided);
  }

  MinAngle30 finish(const bnb::Stats& st) {
    out_.boxes = st.boxes;
    out_.outcome = fail_ ? Outcome::Counterexample : undecided_ ? Outcome::Undecided : Outcome::Proven;
    return out_;
  }

 private:
  // Whether all six edges of tetrahedron t close over the box (inside a RoundingScope);
  // stops at the first open edge.
  bool close_edges(int t, const BoxD& b, MinAngle30Evidence& ev) {
    std::array<D3, 6> f;
    if (!objective_components(dual_box(b.lo, b.hi), tets_[t], Objective::MinDihedralCot, f)) return false;
    for (int k = 0; k < 6; ++k) {
      const std::optional<EdgeTest> e = close_edge(t, k, b, f);
      if (!e) return false;
      ev[k] = *e;
    }
    return true;
  }

  std::optional<EdgeTest> close_edge(int t, int k, const BoxD& b, const std::array<D3, 6>& f) {
    if (f[k].v.upper() <= c30_.lo) return EdgeTest{bnb::Closure::EnclosureBound};
    if (const auto e = exact_towards_corner(t, k, b, f)) return e;
    return mean_value_test(t, k, b, f);
  }

  // The edge's component monotone towards a corner of the closed root box (in all three
  // coordinates, or in two with the third decided along a closure edge): decided exactly.
  std::optional<EdgeTest> exact_towards_corner(int t, int k, const BoxD& b, const std::array<D3, 6>& f) {
    const int free_axis = irrelevant_axis(t, k);
    // Signs of the gradient: +1 / −1 definite, 0 unknown, 2 irrelevant coordinate.
    std::array<int, 3> sg{};
    int nbad = 0, j = -1;
    for (int i = 0; i < 3; ++i) {
      if (i == free_axis) sg[i] = 2;
      else if (f[k].d[i].lower() > 0) sg[i] = 1;
      else if (f[k].d[i].upper() < 0) sg[i] = -1;
      else sg[i] = 0, ++nbad, j = i;
    }
    if (nbad > 1) return std::nullopt;
    // Corner of the closure the component increases towards (for the unknown coordinate:
    // the nearer end); the box extended to it.
    std::array<double, 3> m, el = b.lo, eh = b.hi;
    uint8_t corner = 0;
    for (int i = 0; i < 3; ++i) {
      bool hi_end = sg[i] == 1;
      if (sg[i] == 0) hi_end = g_.bhi_hi[i] - b.hi[i] < b.lo[i] - g_.blo_lo[i];
      if (sg[i] == 2) hi_end = false;
      m[i] = hi_end ? g_.bhi_hi[i] : g_.blo_lo[i];
      if (hi_end) corner |= uint8_t(1u << i);
      if (sg[i] != 2) (hi_end ? eh[i] : el[i]) = m[i];
    }
    std::array<D3, 6> fe;
    const bool ext_ok = objective_components(dual_box(el, eh), tets_[t], Objective::MinDihedralCot, fe);
    int jb = j, nb = nbad;
    for (int i = 0; i < 3 && ext_ok; ++i) {
      if (sg[i] == 2 || sg[i] == 0) continue;
      const bool ok = sg[i] == 1 ? fe[k].d[i].lower() > 0 : fe[k].d[i].upper() < 0;
      if (!ok) jb = i, ++nb;
    }
    std::array<Q6, 3> q;
    if (!ext_ok || !corner_q6(m, q)) return std::nullopt;
    if (nb == 0) {  // monotone on the extended box: the corner value bounds it
      ++out_.exact_corners;
      if (angle_at_least_30_exact(q, g_.star[t], k)) return EdgeTest{bnb::Closure::ExactCorner, corner};
      fail_ = true;
      out_.notes.push_back("dihedral angle < 30° at the corner p = (" + q[0].str() + ", " + q[1].str() + ", " + q[2].str() + ")");
      return EdgeTest{bnb::Closure::Counterexample, corner};
    }
    if (nb == 1) {  // monotone in the other two: exact on the closure edge along jb
      const bool from_hi = m[jb] == g_.bhi_hi[jb];
      const double len = from_hi ? g_.bhi_hi[jb] - b.lo[jb] : b.hi[jb] - g_.blo_lo[jb];
      int kk = 0;
      while (kk < 10 && std::ldexp(1.0, -(kk + 1)) >= len * 1.0000001 + 1e-15) ++kk;
      ++out_.exact_corners;
      if (angle_ge30_on_segment(g_.star[t], k, q, jb, from_hi ? -1 : 1, kk)) return EdgeTest{bnb::Closure::ExactSegment, corner, int8_t(jb), int8_t(kk)};
    }
    return std::nullopt;
  }

  // The dihedral angle at a lattice edge ab does not change when p moves along ab: for an
  // axis-parallel ab that coordinate is irrelevant (exactly). −1: none.
  int irrelevant_axis(int t, int k) const {
    const auto& ed = kTetEdges[k];
    if (ed[0] < 1 || ed[1] < 1) return -1;
    const StarTet& s = g_.star[t];
    const std::array<Vec3i, 3> L{s.a, s.b, s.c};
    const Vec3i dv = L[ed[1] - 1] - L[ed[0] - 1];
    const int nz = (dv.x != 0) + (dv.y != 0) + (dv.z != 0);
    if (nz != 1) return -1;
    return dv.x != 0 ? 0 : dv.y != 0 ? 1 : 2;
  }

  bool corner_q6(const std::array<double, 3>& m, std::array<Q6, 3>& q) const {
    for (int i = 0; i < 3; ++i) {
      if (m[i] == g_.blo_lo[i]) q[i] = g_.box[i].lo;
      else if (m[i] == g_.bhi_hi[i]) q[i] = g_.box[i].hi;
      else return false;
    }
    return true;
  }

  // Mean-value bound after restricting the monotone coordinates to the end where the
  // component is largest; a point value above cot 30° is a counterexample.
  std::optional<EdgeTest> mean_value_test(int t, int k, const BoxD& b, const std::array<D3, 6>& f) {
    const MonotoneRestriction rk = restrict_to_increasing(f[k], b.lo, b.hi);
    const std::array<double, 3>& mm = rk.centre;
    std::array<IF, 6> fm;
    if (!objective_components(point_enclosure(g_, mm), tets_[t], Objective::MinDihedralCot, fm)) return std::nullopt;
    const IF mv = mean_value_form(g_, f[k], rk, fm[k]);
    if (mv.upper() <= c30_.lo) return EdgeTest{bnb::Closure::EnclosureBound};
    if (fm[k].lower() > c30_.hi) {
      fail_ = true;
      if (out_.notes.size() < 5) out_.notes.push_back("dihedral angle < 30° near p = (" + dec(mm[0], 12) + ", " + dec(mm[1], 12) + ", " + dec(mm[2], 12) + ")");
      return EdgeTest{bnb::Closure::Counterexample};
    }
    return std::nullopt;
  }

  const Geometry& g_;
  const std::vector<TetD>& tets_;
  const DoubleEnclosure c30_;
  MinAngle30 out_;
  bool undecided_ = false, fail_ = false;
};

struct ForwardMinAngleLeaves {
  Theorem14Observer* o;
  int case_id;
  void closed(const bnb::Leaf<3, MinAngle30Evidence>& leaf) { o->min_angle_30_closed(case_id, leaf); }
};

}  // namespace

MinAngle30 prove_min_angle_30(const Geometry& g, const std::vector<TetD>& tets, int max_depth, long long max_boxes, Theorem14Observer* observer) {
  MinAngle30Search search(g, tets);
  const bnb::Settings es{.order = bnb::Order::DepthFirst, .split = bnb::SplitRule::WidestDim, .max_boxes = max_boxes, .max_depth = max_depth,
                         .on_exhausted = bnb::OnExhausted::RecordUndecided};
  ForwardMinAngleLeaves fwd{observer, g.id};
  return search.finish(bnb::run(search, p_box(g), search.all_tets(), es, observer ? &fwd : nullptr));
}

}  // namespace certimesh::verifier::lattice::t14
