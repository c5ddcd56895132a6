#include "checker/angle_leaf.hpp"

#include <arf.h>

#include <algorithm>

#include "checker/vec.hpp"

namespace certimesh::check {
namespace {

// The box of a leaf in parameter space, dimension by dimension: its value (a ball, or an
// exact point once pinned), its exact midpoint and half-width.
struct ParamBox {
  std::array<Ball, 3> value, mid, half;  // half: the ball [−r, r]
  std::array<bool, 3> point{};
};

Ball dyadic(uint64_t k, int d) {  // k·2^−d, exactly
  Ball b;
  arb_set_ui(b.get(), k);
  arb_mul_2exp_si(b.get(), b.get(), -d);
  return b;
}

ParamBox leaf_box(const AngleLeaf& l, int dims) {
  ParamBox b;
  for (int i = 0; i < dims; ++i) {
    Ball m = dyadic(2 * l.index[i] + 1, l.depth[i] + 1);
    b.value[i] = m;
    mag_set_ui_2exp_si(arb_radref(b.value[i].get()), 1, -(l.depth[i] + 1));
    b.mid[i] = m;
    b.half[i] = Ball(0);
    mag_set_ui_2exp_si(arb_radref(b.half[i].get()), 1, -(l.depth[i] + 1));
  }
  return b;
}
void pin_to(ParamBox& b, const AngleLeaf& l, int dim, bool high) {
  b.value[dim] = dyadic(l.index[dim] + (high ? 1 : 0), l.depth[dim]);
  b.mid[dim] = b.value[dim];
  b.half[dim] = Ball(0);
  b.point[dim] = true;
}

template <class T>
Args<T> angle_args(const Solved& q, const std::array<V3<T>, 4>& v) {
  if (q.dihedral) return dihedral_args(v[0], v[1], v[2], v[3]);
  const V3<T> u = v[1] - v[0], w1 = v[2] - v[0];
  const T cx = u.y * w1.z - u.z * w1.y, cy = u.z * w1.x - u.x * w1.z, cz = u.x * w1.y - u.y * w1.x;
  return {sqrt_nonneg(cx * cx + cy * cy + cz * cz), dot(u, w1)};
}

// A plane angle's y² = ‖u × v‖² and x = u·v (no square root).
template <class T>
Args<T> plane_square_args(const std::array<V3<T>, 4>& v) {
  const V3<T> u = v[1] - v[0], w1 = v[2] - v[0];
  const T cx = u.y * w1.z - u.z * w1.y, cy = u.z * w1.x - u.x * w1.z, cz = u.x * w1.y - u.y * w1.x;
  return {cx * cx + cy * cy + cz * cz, dot(u, w1)};
}

// The vertices at λ (a ball per dimension): X = P + t·D with t = lo + λ·(hi − lo), the
// thesis's parametrisation (§3.3.2).
std::array<V3<Ball>, 4> vertices(const Solved& q, const std::array<Ball, 3>& lam) {
  std::array<V3<Ball>, 4> v;
  for (int k = 0; k < (q.dihedral ? 4 : 3); ++k) {
    const SegmentBalls& b = q.ball[k];
    const Ball t = q.dim_of_seg[k] >= 0 ? b.lo + lam[q.dim_of_seg[k]] * b.diff : b.lo;
    v[k] = {b.P[0] + t * b.D[0], b.P[1] + t * b.D[1], b.P[2] + t * b.D[2]};
  }
  return v;
}
// The same with the identity gradient in the free (unpinned) dimensions: ∂X/∂λ = (hi − lo)·D.
template <int N>
std::array<V3<Dual<N>>, 4> vertices(const Solved& q, const ParamBox& box) {
  const std::array<V3<Ball>, 4> p = vertices(q, box.value);
  std::array<V3<Dual<N>>, 4> v;
  for (int k = 0; k < (q.dihedral ? 4 : 3); ++k) {
    v[k] = {Dual<N>(p[k].x), Dual<N>(p[k].y), Dual<N>(p[k].z)};
    const int d = q.dim_of_seg[k];
    if (d < 0 || box.point[d]) continue;
    const SegmentBalls& b = q.ball[k];
    v[k].x.d[d] = b.diff * b.D[0], v[k].y.d[d] = b.diff * b.D[1], v[k].z.d[d] = b.diff * b.D[2];
  }
  return v;
}

Args<Ball> eval_ball(const Solved& q, const std::array<Ball, 3>& lam) { return angle_args<Ball>(q, vertices(q, lam)); }

template <int N>
Args<Dual<N>> eval_dual(const Solved& q, const ParamBox& b) {
  return angle_args<Dual<N>>(q, vertices<N>(q, b));
}

bool nonzero(const Ball& y, const Ball& x) { return y.positive() || x.positive() || x.negative(); }

// The derivative sign of θ in dimension `dim` over the box: +1, −1 or 0 (undecided).
// θ' has the sign of x·∂y − y·∂x. For a plane angle, y = √S (S = ‖u × v‖²) and
// 2y·(x·∂y − y·∂x) = x·∂S − 2S·∂x =: m; m = 0 wherever a, b, c are collinear (there u × v
// and its derivatives vanish), so a strict sign of m over the box also proves y > 0 on it,
// and θ' has the sign of m. No square root, no division: S is enclosed in [0, ∞).
template <int N>
int derivative_sign(const Solved& q, const ParamBox& b, int dim) {
  Ball m;
  if (q.dihedral) {
    const Args<Dual<N>> g = eval_dual<N>(q, b);
    if (!nonzero(g.y.v, g.x.v)) return 0;
    m = g.x.v * g.y.d[dim] - g.y.v * g.x.d[dim];
  } else {
    const Args<Dual<N>> g = plane_square_args<Dual<N>>(vertices<N>(q, b));
    const Ball S = nonnegative_part(g.y.v);
    m = g.x.v * g.y.d[dim] - Ball(2) * S * g.x.d[dim];
  }
  return m.positive() ? 1 : m.negative() ? -1 : 0;
}
int derivative_sign(const Solved& q, const ParamBox& b, int dim) {
  switch (q.dims) {
    case 1: return derivative_sign<1>(q, b, dim);
    case 2: return derivative_sign<2>(q, b, dim);
    default: return derivative_sign<3>(q, b, dim);
  }
}

// sin t·x − cos t·y on the right side of 0 over the box (naive, then the mean-value form)?
template <int N>
bool mean_value_sign(const Solved& q, const ParamBox& b, const Ball& S, const Ball& C, bool minimize) {
  const Args<Dual<N>> g = eval_dual<N>(q, b);
  if (!nonzero(g.y.v, g.x.v)) return false;
  const Args<Ball> m = eval_ball(q, b.mid);
  Ball mv = S * m.x - C * m.y;
  for (int i = 0; i < N; ++i)
    if (!b.point[i]) mv = mv + (S * g.x.d[i] - C * g.y.d[i]) * b.half[i];
  return mv.finite() && (minimize ? mv.nonpositive() : mv.nonnegative());
}
bool threshold_holds(const Solved& q, const ParamBox& b, double t, bool minimize) {
  Ball S, C;
  sin_cos_deg(t, S, C);
  const Args<Ball> g = eval_ball(q, b.value);
  const bool usable = nonzero(g.y, g.x);
  const Ball h = S * g.x - C * g.y;
  if (usable && (minimize ? h.nonpositive() : h.nonnegative())) return true;
  bool any_free = false;
  for (int i = 0; i < q.dims; ++i) any_free |= !b.point[i];
  if (!any_free) return false;
  switch (q.dims) {
    case 1: return mean_value_sign<1>(q, b, S, C, minimize);
    case 2: return mean_value_sign<2>(q, b, S, C, minimize);
    default: return mean_value_sign<3>(q, b, S, C, minimize);
  }
}

// The extreme of atan2 over the rectangle (y ∩ [0, ∞)) × x, from its corners, on the
// right side of `bound`?
bool enclosure_holds(const Solved& q, const ParamBox& b, double bound, bool minimize) {
  const Args<Ball> g = eval_ball(q, b.value);
  if (!g.y.finite() || !g.x.finite()) return false;
  const double ylo = std::max(0.0, g.y.lower()), yhi = g.y.upper(), xlo = g.x.lower(), xhi = g.x.upper();
  if (!(ylo > 0) && xlo <= 0 && xhi >= 0) return false;  // the origin may be in it
  for (double y : {ylo, yhi})
    for (double x : {xlo, xhi}) {
      const Ball th = atan2_deg(Ball(y), Ball(x));
      if (minimize ? !ge(th, bound) : !le(th, bound)) return false;
    }
  return true;
}

}  // namespace

const char* angle_test_name(uint8_t t) {
  switch (t) {
    case 0: return "threshold-sign";
    case 1: return "trivial-threshold";
    case 2: return "bound-as-is";
    case 3: return "degenerate";
  }
  return "?";
}

Solved make_solved(bool dihedral, const std::array<SolvedSegment, 4>& seg, double alpha_long, double alpha_short) {
  Solved q;
  q.dihedral = dihedral;
  q.seg = seg;
  const int movable = dihedral ? 2 : 3;
  for (int k = 0; k < movable; ++k)
    if (!seg[k].point()) q.dim_of_seg[k] = q.dims, q.seg_of_dim[q.dims++] = k;
  for (int k = 0; k < 4; ++k) {
    const SolvedSegment& s = seg[k];
    const Ball alpha(s.black ? alpha_long : alpha_short);
    SegmentBalls& b = q.ball[k];
    b.lo = Ball(int(s.lo_a)) + Ball(int(s.lo_b)) * alpha;
    b.diff = Ball(int(s.hi_a)) + Ball(int(s.hi_b)) * alpha - b.lo;
    for (int i = 0; i < 3; ++i) b.P[i] = Ball(double(s.P[i])), b.D[i] = Ball(double(s.D[i]));
  }
  return q;
}

std::optional<std::string> check_angle_leaf(const Solved& q, bool minimize, const AngleLeaf& l) {
  if (l.test > 3) return "unknown test " + std::to_string(l.test);
  for (int i = 0; i < q.dims; ++i)
    if (l.depth[i] > 60 || (l.depth[i] < 64 && l.index[i] >> l.depth[i]) != 0) return "region index beyond its depth";
  ParamBox b = leaf_box(l, q.dims);
  // The pins, in order.
  std::array<bool, 3> pinned{};
  for (int j = 0; j < l.pins; ++j) {
    const int dim = l.pin[j] & 3, sign = (l.pin[j] & 8) ? 1 : -1;
    const bool high = (l.pin[j] & 4) != 0;
    if (dim >= q.dims || pinned[dim]) return "pin " + std::to_string(j) + " of a dimension that is not free";
    if (high != ((sign > 0) != minimize)) return "pin " + std::to_string(j) + " collapses to the face where the extreme does not lie";
    int s = derivative_sign(q, b, dim);
    if (s != sign) {
      TightScope tight;
      s = derivative_sign(q, b, dim);
    }
    if (s != sign) return "pin " + std::to_string(j) + ": the derivative sign in dimension " + std::to_string(dim) + " is not proven";
    pinned[dim] = true;
    pin_to(b, l, dim, high);
  }
  switch (AngleTest(l.test)) {
    case AngleTest::ThresholdSign: {
      if (!(l.bound > 0 && l.bound < 180)) return "threshold outside (0°, 180°)";
      if (threshold_holds(q, b, l.bound, minimize)) return std::nullopt;
      TightScope tight;
      if (threshold_holds(q, b, l.bound, minimize)) return std::nullopt;
      return "the sign test fails";
    }
    case AngleTest::TrivialThreshold:
      if (minimize ? l.bound <= 0 : l.bound >= 180) return std::nullopt;
      return "the threshold is not trivially true";
    case AngleTest::BoundAsIs: {
      if (enclosure_holds(q, b, l.bound, minimize)) return std::nullopt;
      TightScope tight;
      if (enclosure_holds(q, b, l.bound, minimize)) return std::nullopt;
      return "the enclosure does not prove the bound";
    }
    case AngleTest::Degenerate:
      if (l.bound == (minimize ? 0.0 : 180.0)) return std::nullopt;
      return "a degenerate leaf claims more than the trivial bound";
  }
  return "unknown test";
}

Ball angle_at(const Solved& q, const std::array<double, 3>& lambda) {
  std::array<Ball, 3> lam{Ball(lambda[0]), Ball(lambda[1]), Ball(lambda[2])};
  const Args<Ball> g = eval_ball(q, lam);
  return atan2_deg(g.y, g.x);
}

}  // namespace certimesh::check
