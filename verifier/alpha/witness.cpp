#include "verifier/alpha/witness.hpp"

#include <algorithm>
#include <cmath>
#include <mpfr.h>

#include "verifier/dual.hpp"
#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_thread_caches.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/problem_args.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier::alpha {
namespace {

using I = IntervalFast;
using D = Dual<I, 2>;

// 180/π, enclosed (MPFR, once).
std::array<double, 2> degrees_per_radian() {
  static const std::array<double, 2> k = [] {
    free_mpfr_caches_at_thread_exit();  // π is cached in the thread that computes it
    mpfr_t pi, r;
    mpfr_init2(pi, 128);
    mpfr_init2(r, 128);
    std::array<double, 2> out{};
    mpfr_const_pi(pi, MPFR_RNDU);
    mpfr_ui_div(r, 180, pi, MPFR_RNDD);
    out[0] = mpfr_get_d(r, MPFR_RNDD);
    mpfr_const_pi(pi, MPFR_RNDD);
    mpfr_ui_div(r, 180, pi, MPFR_RNDU);
    out[1] = mpfr_get_d(r, MPFR_RNDU);
    mpfr_clear(pi);
    mpfr_clear(r);
    return out;
  }();
  return k;
}

template <class T>
std::array<Vec3<T>, 4> vertices(const AngleWitness& w, const AlphaValues<T>& alpha) {
  const ProblemParameters dims(w.problem);
  std::array<Vec3<T>, 4> v;
  for (int k = 0; k < segments_used(w.problem); ++k) {
    const int d = dims.dim_of_seg[k];
    v[k] = segment_point<T>(w.problem.seg[k], T(d >= 0 ? w.lambda[d] : 0.0), alpha);
  }
  return v;
}

// The range where y's enclosure reaches 0 (the configuration may be flat or inverted in
// the box): where y > 0, θ = atan2(y, x) with y ∈ (0, y1] and x ∈ [x0, x1] lies between
// atan2(y1, x1) (if x1 < 0, else 0°) and atan2(y1, x0) (if x0 > 0, else 180°): for y > 0 θ
// decreases in x, and toward y → 0 it tends to 0° (x > 0) or 180° (x < 0). Where y ≤ 0 the
// configuration is flat or inverted, the verifier proves no dihedral bound at that α
// (min 0°, max 180°), and a plane angle (y = ‖u × v‖) is 0° or 180°: inside the range too
// for the side that matters (0° ≤ hi, 180° ≥ lo). See witness.hpp (AngleRange::flat).
AngleRange flat_somewhere_range(const I& y, const I& x) {
  AngleRange out;
  const double y1 = y.upper(), x0 = x.lower(), x1 = x.upper();
  if (!(y1 > 0) || !std::isfinite(y1) || std::isnan(x0) || std::isnan(x1)) return out;
  out.ok = true;
  out.flat = true;
  if (x1 < 0) out.lo = atan2_bounds(y1, y1, x1, x1).lo_deg;
  if (x0 > 0) out.hi = atan2_bounds(y1, y1, x0, x0).hi_deg;
  return out;
}

}  // namespace

bool witness_bounds(const AngleWitness& w, Column c) {
  if (w.problem.kind == AngleKind::Dihedral) return c == Column::MinDihedral || c == Column::MaxDihedral;
  if (c == Column::MinPlane || c == Column::MaxPlane) return true;
  return (c == Column::MinExposedPlane || c == Column::MaxExposedPlane) && w.problem.exposed;
}

AngleRange angle_range(const AngleWitness& w, const AlphaBox& box) {
  AngleRange out;
  RoundingScope up;
  D al(0), as(0);
  al.v = I(box.lo[0], box.hi[0]);
  al.d[0] = I(1);
  as.v = I(box.lo[1], box.hi[1]);
  as.d[1] = I(1);
  Atan2Args<D> g;
  try {
    g = angle_args(w.problem, vertices<D>(w, AlphaValues<D>{al, as}));
  } catch (const std::domain_error&) {
    return out;
  }
  if (!(g.y.v.lower() > 0)) return flat_somewhere_range(g.y.v, g.x.v);
  const AngleRangeDeg naive = atan2_bounds(g.y.v, g.x.v);
  if (!naive.ok) return out;
  out.ok = true;
  out.lo = naive.lo_deg;
  out.hi = naive.hi_deg;
  if (box.is_point()) return out;
  // Mean-value form: θ(α) ∈ θ(c) + Σ_i ∂θ/∂α_i(box)·(α_i − c_i), ∂θ = (x ∂y − y ∂x)/(x² + y²).
  const auto c = box.centre();
  const Atan2Args<I> gc = angle_args(w.problem, vertices<I>(w, AlphaValues<I>{I(c[0]), I(c[1])}));
  const AngleRangeDeg at_c = atan2_bounds(gc.y, gc.x);
  if (!at_c.ok) return out;
  const auto k = degrees_per_radian();
  const I r2 = g.x.v * g.x.v + g.y.v * g.y.v;
  I theta(at_c.lo_deg, at_c.hi_deg);
  for (int i = 0; i < 2; ++i) {
    if (box.width(i) == 0) continue;
    const I slope = (g.x.v * g.y.d[i] - g.y.v * g.x.d[i]) / r2 * I(k[0], k[1]);
    theta = theta + slope * (I(box.lo[i], box.hi[i]) - I(c[i]));
  }
  if (std::isfinite(theta.lower())) out.lo = std::max(out.lo, theta.lower());
  if (std::isfinite(theta.upper())) out.hi = std::min(out.hi, theta.upper());
  return out;
}

double angle_estimate(const AngleWitness& w, double alpha_long, double alpha_short) {
  const auto g = angle_args(w.problem, vertices<double>(w, AlphaValues<double>{alpha_long, alpha_short}));
  return rad2deg(std::atan2(g.y, g.x));
}

std::array<double, 2> orient_range(const FlatWitness& f, const AlphaBox& box) {
  RoundingScope up;
  const AlphaValues<I> alpha{I(box.lo[0], box.hi[0]), I(box.lo[1], box.hi[1])};
  std::array<Vec3<I>, 4> p;
  for (int k = 0; k < 4; ++k) p[k] = segment_end<I>(f.vertex[k], 0, alpha);
  const I t = orient6(p[0], p[1], p[2], p[3]);
  return {t.lower(), t.upper()};
}

}  // namespace certimesh::verifier::alpha
