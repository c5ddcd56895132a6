#include "verifier/angle_bnb.hpp"

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mpfr.h>
#include <stdexcept>
#include <vector>

#include "geometry/tet_measures.hpp"
#include "verifier/bnb/branch_and_bound.hpp"
#include "verifier/dual.hpp"
#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/mpfr_thread_caches.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/problem_args.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double sample_at(const AngleProblem& p, const AlphaValues<double>& alpha, const ProblemParameters& dims, const std::array<double, 3>& lam) {
  std::array<Vec3<double>, 4> v;
  for (int k = 0; k < segments_used(p); ++k) v[k] = segment_point<double>(p.seg[k], dims.dim_of_seg[k] >= 0 ? lam[dims.dim_of_seg[k]] : 0.0, alpha);
  const auto g = angle_args(p, v);
  return rad2deg(std::atan2(g.y, g.x));
}

// Decimal rounding of an angle to 4 places, then to the double on the safe side.
double decimal4_threshold(double u, bool minimize) {
  const long double q = minimize ? std::floor((long double)u * 10000.0L) : std::ceil((long double)u * 10000.0L);
  const long long k = (long long)q;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%lld.%04lld", k < 0 ? "-" : "", std::llabs(k) / 10000, std::llabs(k) % 10000);
  mpfr_t m;
  mpfr_init2(m, 64);
  mpfr_set_str(m, buf, 10, minimize ? MPFR_RNDU : MPFR_RNDD);
  const double d = mpfr_get_d(m, minimize ? MPFR_RNDU : MPFR_RNDD);
  mpfr_clear(m);
  return d;
}

double threshold_uncached(double u, bool minimize, double tol, bool decimal) {
  if (!std::isfinite(u)) return minimize ? 180.0 : 0.0;
  if (!decimal) return minimize ? u - tol : u + tol;
  const double f4 = decimal4_threshold(u, minimize);
  const double margin = minimize ? u - f4 : f4 - u;
  const double loose = minimize ? u - tol : u + tol;
  if (margin < 1e-10) return loose;  // too close to resolve: settle for the tolerance
  return minimize ? std::max(f4, loose) : std::min(f4, loose);
}

struct SinCos {
  double s_lo, s_hi, c_lo, c_hi;
};
SinCos sincos_enclosure_uncached(double deg) {
  const int saved = std::fegetround();
  std::fesetround(FE_TONEAREST);
  free_mpfr_caches_at_thread_exit();  // mpfr_sinu/mpfr_cosu cache per (worker) thread
  mpfr_t x, r;
  mpfr_init2(x, 53);
  mpfr_init2(r, 53);
  mpfr_set_d(x, deg, MPFR_RNDN);  // exact
  SinCos out;
  mpfr_sinu(r, x, 360, MPFR_RNDD);
  out.s_lo = mpfr_get_d(r, MPFR_RNDD);
  mpfr_sinu(r, x, 360, MPFR_RNDU);
  out.s_hi = mpfr_get_d(r, MPFR_RNDU);
  mpfr_cosu(r, x, 360, MPFR_RNDD);
  out.c_lo = mpfr_get_d(r, MPFR_RNDD);
  mpfr_cosu(r, x, 360, MPFR_RNDU);
  out.c_hi = mpfr_get_d(r, MPFR_RNDU);
  mpfr_clear(x);
  mpfr_clear(r);
  std::fesetround(saved);
  return out;
}

// Every subproblem of a column starts from the same seed: remember the last conversion
// per thread instead of redoing the MPFR work ~10^6 times.
// The threshold is clamped to where θ ≥ t ⟺ sin t·x − cos t·y ≤ 0 holds: t ∈ [0, 180) for
// a minimum (t = 0 is trivially true of every angle), t ∈ (0, 180] for a maximum (t = 180
// trivially true).
double threshold(double u, bool minimize, double tol, bool decimal) {
  thread_local double last_u = std::nan(""), last_tol = std::nan(""), last_t = 0;
  thread_local bool last_min = false, last_decimal = true;
  if (u == last_u && tol == last_tol && minimize == last_min && decimal == last_decimal) return last_t;
  last_u = u, last_tol = tol, last_min = minimize, last_decimal = decimal;
  double t = threshold_uncached(u, minimize, tol, decimal);
  if (minimize) t = std::clamp(t, 0.0, std::nextafter(180.0, 0.0));
  else t = std::clamp(t, std::nextafter(0.0, 1.0), 180.0);
  return last_t = t;
}
bool trivially_true(double thr, bool minimize) { return minimize ? thr <= 0 : thr >= 180; }
SinCos sincos_enclosure(double deg) {
  thread_local double last = std::nan("");
  thread_local SinCos value{};
  if (deg == last) return value;
  last = deg;
  return value = sincos_enclosure_uncached(deg);
}

// One angle subproblem as a branch-and-bound problem (verifier/bnb): a single component
// (the angle) over the box of its parameters; the incumbent is the best angle found at a
// box centre, the threshold follows it (see the header). kAlpha = 0: α is the row's point
// (dimensions 0..2 are the λs); kAlpha = 2: dimensions 3 and 4 are α_long and α_short,
// free over a box, with their own Dual gradients (mean-value form and pinning alike).
template <class I, int kAlpha>
class AngleSearch {
 public:
  static constexpr int kDims = 3 + kAlpha;
  struct State {};
  using Evidence = bnb::NoEvidence;
  using NodeT = bnb::Node<kDims, State>;

  AngleSearch(const AngleProblem& pr, const AlphaValues<double>& alpha, const alpha::AlphaBox& abox, bool mn, const BnbSettings& st, double seed)
      : p(pr),
        alpha_point(alpha),
        alpha_box(abox),
        dims(pr),
        minimize(mn),
        s(st),
        best(seed),
        thr(threshold(seed, mn, st.tolerance_deg, st.decimal_threshold)),
        sc(sincos_enclosure(thr)) {
    res.best_alpha = {alpha.along, alpha.ashort};
  }

  // The parameter box [0, 1]^n × {0}^(3−n) (× the α box).
  bnb::Box<kDims> root() const {
    bnb::Box<kDims> b;
    for (int i = 0; i < 3; ++i) b.lo[i] = 0, b.hi[i] = i < dims.n ? 1.0 : 0.0;
    for (int a = 0; a < kAlpha; ++a) b.lo[3 + a] = alpha_box.lo[a], b.hi[3 + a] = alpha_box.hi[a];
    return b;
  }
  bnb::Settings engine_settings() const {
    return {.order = bnb::Order::DepthFirst, .split = kAlpha == 0 ? bnb::SplitRule::AllFreeDims : bnb::SplitRule::ByProblem,
            .max_boxes = s.max_boxes, .min_width = s.min_width, .on_exhausted = bnb::OnExhausted::BoundAsIs};
  }

  template <class Closer>
  bool evaluate(NodeT& node, Closer& closer) {
    usable = pin_monotone(node);
    if (!usable) return true;
    const bnb::Box<kDims>& b = node.box;
    double width = 0;
    std::array<double, kDims> mid{};
    for (int i : free_dims()) {
      width = std::max(width, b.width(i));
      mid[i] = b.midpoint(i);
    }
    // Prune: h = sin t·x − cos t·y ≤ 0 (min) or ≥ 0 (max) over the box.
    const I S(sc.s_lo, sc.s_hi), C(sc.c_lo, sc.c_hi);
    const D h = D(S, {}) * g.x - D(C, {}) * g.y;
    if constexpr (kAlpha > 0)
      for (int i = 0; i < kDims; ++i) spread[i] = std::max(std::fabs(h.d[i].lower()), std::fabs(h.d[i].upper())) * b.width(i);
    I hb = h.v;
    if (width > 0) {
      const Atan2Args<I> gm = eval_point(mid);
      I mv = S * gm.x - C * gm.y;
      for (int i : free_dims()) mv = mv + h.d[i] * (I(b.lo[i], b.hi[i]) - I(mid[i]));
      // Both enclose the same values, so they overlap unless the mean-value form is
      // not finite (a degenerate simplex makes a derivative infinite): then skip it.
      const bool finite = std::isfinite(mv.lower()) && std::isfinite(mv.upper());
      if (finite) {
        if (mv.lower() > hb.upper() || mv.upper() < hb.lower()) throw std::logic_error("angle_bnb: disjoint enclosures of one quantity");
        hb = I(std::max(hb.lower(), mv.lower()), std::min(hb.upper(), mv.upper()));
      }
    }
    const bool trivial = trivially_true(thr, minimize);
    if (trivial || (minimize ? hb.upper() <= 0 : hb.lower() >= 0)) {
      note(thr);
      closer.close(0, trivial ? bnb::Closure::TrivialThreshold : bnb::Closure::ThresholdSign, thr);
      return false;
    }
    // A better point? (centre of the box, double estimate)
    const Atan2Args<I> gm = eval_point(mid);
    const double th = rad2deg(std::atan2(0.5 * (gm.y.lower() + gm.y.upper()), 0.5 * (gm.x.lower() + gm.x.upper())));
    if (minimize ? th < best : th > best) {
      best = th;
      found_here = true;
      for (int i = 0; i < 3; ++i) res.best_lambda[i] = mid[i];
      for (int a = 0; a < kAlpha; ++a) res.best_alpha[a] = mid[3 + a];
      const double t2 = threshold(best, minimize, s.tolerance_deg, s.decimal_threshold);
      if (t2 != thr) {
        thr = t2;
        sc = sincos_enclosure(thr);
      }
    }
    return true;
  }

  // Out of boxes or below min_width: bound the box as it is (the last evaluation, g, is
  // of this node's box).
  template <class Closer>
  void exhausted(NodeT&, bnb::Exhaustion, Closer& closer) {
    res.tolerance_met = false;
    if (!usable) {
      res.degenerate = true;
      note(minimize ? 0.0 : 180.0);
      closer.close(0, bnb::Closure::Degenerate, minimize ? 0.0 : 180.0);
      return;
    }
    const AngleRangeDeg r = atan2_bounds(g.y.v, g.x.v);
    const double b = r.ok ? (minimize ? r.lo_deg : r.hi_deg) : (minimize ? 0.0 : 180.0);
    note(b);
    closer.close(0, r.ok ? bnb::Closure::BoundAsIs : bnb::Closure::Degenerate, b);
  }

  // With α free (SplitRule::ByProblem, called right after evaluate() of the same node):
  // bisect the dimensions whose share of the pruning function's spread over the box
  // (|∂h/∂x_i|·width_i) is at least a quarter of the largest share, so that an α box far
  // narrower than the λ boxes is not split for nothing. When the evaluation was not usable
  // (no spread), the dimensions at least half as wide as the widest.
  unsigned split_mask(const NodeT& node, const bnb::Settings& st) const {
    const auto splittable = [&](int i) { return !node.box.is_point(i) && node.depth[i] < st.max_depth && node.box.can_bisect(i); };
    std::array<double, kDims> share{};
    double top = 0;
    bool wide = false;
    for (int i : free_dims()) {
      if (!splittable(i)) continue;
      wide |= node.box.width(i) > st.min_width;
      share[i] = usable ? spread[i] : node.box.width(i);
      if (!std::isfinite(share[i])) share[i] = std::numeric_limits<double>::max();
      top = std::max(top, share[i]);
    }
    if (!wide) return 0;
    const double cut = usable ? 0.25 * top : 0.5 * top;
    unsigned mask = 0;
    for (int i : free_dims())
      if (splittable(i) && share[i] >= cut) mask |= 1u << i;
    return mask;
  }

  BnbResult result(const bnb::Stats& st) {
    res.bound = proven;
    res.best = found_here ? best : (minimize ? kInf : -kInf);
    res.boxes = st.boxes;
    return res;
  }

 private:
  using D = Dual<I, kDims>;

  // The dimensions a box may have free: the problem's λs, then α.
  std::array<int, 3 + kAlpha> free_list() const {
    std::array<int, 3 + kAlpha> l{};
    for (int i = 0; i < dims.n; ++i) l[i] = i;
    for (int a = 0; a < kAlpha; ++a) l[dims.n + a] = 3 + a;
    return l;
  }
  struct FreeDims {
    std::array<int, 3 + kAlpha> l;
    int n;
    const int* begin() const { return l.data(); }
    const int* end() const { return l.data() + n; }
  };
  FreeDims free_dims() const { return {free_list(), dims.n + kAlpha}; }

  AlphaValues<D> alpha_over(const bnb::Box<kDims>& b) const {
    if constexpr (kAlpha == 0) {
      return {D(alpha_point.along), D(alpha_point.ashort)};
    } else {
      AlphaValues<D> a{D(0), D(0)};
      a.along.v = I(b.lo[3], b.hi[3]);
      a.along.d[3] = I(1);
      a.ashort.v = I(b.lo[4], b.hi[4]);
      a.ashort.d[4] = I(1);
      return a;
    }
  }
  AlphaValues<I> alpha_at(const std::array<double, kDims>& x) const {
    if constexpr (kAlpha == 0) return {I(alpha_point.along), I(alpha_point.ashort)};
    else return {I(x[3]), I(x[4])};
  }

  Atan2Args<D> eval_box(const bnb::Box<kDims>& b) const {
    const AlphaValues<D> alpha = alpha_over(b);
    std::array<Vec3<D>, 4> v;
    for (int k = 0; k < segments_used(p); ++k) {
      const int d = dims.dim_of_seg[k];
      D lam(0);
      if (d >= 0) {
        lam.v = I(b.lo[d], b.hi[d]);
        lam.d[d] = I(1);
      }
      v[k] = segment_point<D>(p.seg[k], lam, alpha);
    }
    return angle_args(p, v);
  }
  Atan2Args<I> eval_point(const std::array<double, kDims>& x) const {
    const AlphaValues<I> alpha = alpha_at(x);
    std::array<Vec3<I>, 4> v;
    for (int k = 0; k < segments_used(p); ++k) {
      const int d = dims.dim_of_seg[k];
      v[k] = segment_point<I>(p.seg[k], I(d >= 0 ? x[d] : 0.0), alpha);
    }
    return angle_args(p, v);
  }

  // Pins the parameters in which the angle is proven monotone (the sign of
  // x·∂y − y·∂x is fixed) to the face where the extreme lies, re-evaluating after each
  // round; leaves g evaluated on the final box. Returns false when the evaluation is not
  // usable (y may be 0 with x = 0, or y < 0: a flat or inverted simplex).
  bool pin_monotone(NodeT& node) {
    bool pinned = true;
    for (int rounds = 0; pinned && rounds <= dims.n + kAlpha; ++rounds) {
      pinned = false;
      try {
        g = eval_box(node.box);
      } catch (const std::domain_error&) {
        return false;
      }
      const bool nonzero = g.y.v.lower() > 0 || g.x.v.lower() > 0 || g.x.v.upper() < 0;
      if (!nonzero || !(g.y.v.upper() >= 0)) return false;
      for (int i : free_dims()) {
        if (node.box.is_point(i)) continue;
        const I m = g.x.v * g.y.d[i] - g.y.v * g.x.d[i];  // sign of ∂θ/∂x_i
        const bool up = m.lower() > 0, down = m.upper() < 0;
        if (!up && !down) continue;
        // Increasing: a minimum lies at the low face, a maximum at the high face.
        node.pin(i, up ? 1 : -1, /*high_face=*/up != minimize);
        pinned = true;
      }
    }
    return true;
  }
  void note(double b) { proven = minimize ? std::min(proven, b) : std::max(proven, b); }

  const AngleProblem& p;
  const AlphaValues<double> alpha_point;  // kAlpha = 0: the row's α
  const alpha::AlphaBox alpha_box;         // kAlpha = 2: the α box (dimensions 3, 4)
  const ProblemParameters dims;
  const bool minimize;
  const BnbSettings& s;
  BnbResult res;
  double best;              // the incumbent: best angle at a box centre (or the seed)
  bool found_here = false;  // best was found in this subproblem
  double thr;               // the threshold the sign test proves
  SinCos sc;                // enclosure of sin thr, cos thr
  double proven = minimize ? kInf : -kInf;  // the bound so far over closed boxes
  Atan2Args<D> g;           // the last box evaluation
  std::array<double, kDims> spread{};  // kAlpha > 0: |∂h/∂x_i|·width_i of the last evaluation
  bool usable = true;
};

template <class I, int kAlpha, class Observer>
BnbResult solve_with(const AngleProblem& p, const AlphaValues<double>& alpha, const alpha::AlphaBox& box, bool minimize, double seed,
                     const BnbSettings& s, Observer* observer) {
  AngleSearch<I, kAlpha> search(p, alpha, box, minimize, s, seed);
  return search.result(bnb::run(search, search.root(), {}, search.engine_settings(), observer));
}

AlphaValues<double> centre_of(const alpha::AlphaBox& b) {
  const auto c = b.centre();
  return {c[0], c[1]};
}

}  // namespace

BnbResult solve_angle(const AngleProblem& p, const cases::RowSpec& row, bool minimize, double seed, const BnbSettings& s, Backend backend,
                      AngleLeafObserver* observer) {
  const AlphaValues<double> alpha = row_alpha<double>(row);
  const auto box = alpha::AlphaBox::point(row.alpha_long, row.alpha_short);
  if (backend == Backend::Double) {
    RoundingScope up;
    return solve_with<IntervalFast, 0>(p, alpha, box, minimize, seed, s, observer);
  }
  return solve_with<MpfrInterval, 0>(p, alpha, box, minimize, seed, s, observer);
}

BnbResult solve_angle_over_alpha(const AngleProblem& p, const alpha::AlphaBox& box, bool minimize, double seed, const BnbSettings& s, Backend backend,
                                 AlphaAngleLeafObserver* observer) {
  const AlphaValues<double> centre = centre_of(box);
  if (backend == Backend::Double) {
    RoundingScope up;
    return solve_with<IntervalFast, 2>(p, centre, box, minimize, seed, s, observer);
  }
  return solve_with<MpfrInterval, 2>(p, centre, box, minimize, seed, s, observer);
}

double sample_angle(const AngleProblem& p, const AlphaValues<double>& alpha, bool minimize, std::array<double, 3>* lambda) {
  const ProblemParameters dims(p);
  double best = minimize ? kInf : -kInf;
  for (int code = 0; code < (1 << dims.n) + 1; ++code) {
    std::array<double, 3> lam{};
    for (int i = 0; i < dims.n; ++i) lam[i] = code == (1 << dims.n) ? 0.5 : double(code >> i & 1);
    const double v = sample_at(p, alpha, dims, lam);
    if (minimize ? v < best : v > best) {
      best = v;
      if (lambda) *lambda = lam;
    }
  }
  return best;
}
double sample_angle(const AngleProblem& p, const cases::RowSpec& row, bool minimize, std::array<double, 3>* lambda) {
  return sample_angle(p, row_alpha<double>(row), minimize, lambda);
}

std::array<double, 2> angle_at(const AngleProblem& p, const AlphaValues<double>& alpha, const std::array<double, 3>& lambda, int bits) {
  MpfrInterval::PrecisionScope prec(bits);
  const ProblemParameters dims(p);
  const AlphaValues<MpfrInterval> a{MpfrInterval(alpha.along), MpfrInterval(alpha.ashort)};
  std::array<Vec3<MpfrInterval>, 4> v;
  for (int k = 0; k < segments_used(p); ++k) {
    const int d = dims.dim_of_seg[k];
    v[k] = segment_point<MpfrInterval>(p.seg[k], MpfrInterval(d >= 0 ? lambda[d] : 0.0), a);
  }
  const auto g = angle_args(p, v);
  const AngleRangeDeg r = atan2_bounds(g.y, g.x);
  if (!r.ok) return {0.0, 180.0};
  return {r.lo_deg, r.hi_deg};
}
std::array<double, 2> angle_at(const AngleProblem& p, const cases::RowSpec& row, const std::array<double, 3>& lambda, int bits) {
  return angle_at(p, row_alpha<double>(row), lambda, bits);
}

}  // namespace certimesh::verifier
