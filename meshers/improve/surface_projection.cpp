#include "meshers/improve/surface_projection.hpp"

#include <cmath>

namespace certimesh::improve {

std::optional<Vec3d> SurfaceProjector::project(const Vec3d& p, const Vec3d& n, double reach, int64_t* evaluations) const {
  const double f0 = f_->value(p);
  ++*evaluations;
  if (!std::isfinite(f0)) return std::nullopt;
  if (f0 == 0) return p;
  const double dir = f0 > 0 ? 1.0 : -1.0;
  for (double s = 0.25 * reach; s <= reach * (1 + 1e-12); s *= 2) {
    const Vec3d b = p + (dir * s) * n;
    const double fb = f_->value(b);
    ++*evaluations;
    if (!std::isfinite(fb)) return std::nullopt;
    if (fb == 0) return b;
    if ((fb > 0) == (f0 > 0)) continue;
    if (const auto t = f_->crossing(p, b)) {
      ++*evaluations;
      if (*t >= 0 && *t <= 1) return lerp(p, b, *t);
    }
    // Bisection, as for stuffing's cut points: the bracket [lo, hi] keeps f(lo) of p's sign.
    double lo = 0, hi = 1;
    const double width_limit = tolerance_ / s;
    while (hi - lo > width_limit) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      const double v = f_->value(lerp(p, b, mid));
      ++*evaluations;
      if (!std::isfinite(v)) return std::nullopt;
      if (v == 0) return lerp(p, b, mid);
      if ((v > 0) == (f0 > 0)) lo = mid;
      else hi = mid;
    }
    return lerp(p, b, 0.5 * (lo + hi));
  }
  return std::nullopt;
}

}  // namespace certimesh::improve
