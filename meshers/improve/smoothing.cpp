#include "meshers/improve/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/tet_measures.hpp"

namespace certimesh::improve {
namespace {

// Angle functions within this much (radians, 0.06°) of the minimum form the active set.
constexpr double kActiveMargin = 1e-3;
constexpr size_t kMaxActive = 10;
// A move must raise the star's worst quality by at least this much (radians).
constexpr double kMinGain = 1e-9;

double star_quality(const SmoothScratch& s, const Vec3d& x, double bias) {
  double w = INFINITY;
  for (size_t i = 0; i < s.corners.size(); ++i) {
    auto p = s.corners[i];
    p[size_t(s.local[i])] = x;
    w = std::min(w, tet_quality(p, bias));
    if (w < 0) return w;
  }
  return w;
}

// The boundary triangles around v as (w1, w2), (v, w1, w2) counter-clockwise seen from
// outside. False unless they form one disk (their link edges one cycle).
bool umbrella(const TetComplex& c, int32_t v, SmoothScratch& s) {
  s.umbrella.clear();
  for (size_t i = 0; i < s.star.size(); ++i) {
    const int32_t t = s.star[i];
    const Tet& T = c.tet(t);
    for (int f = 0; f < 4; ++f) {
      if (f == s.local[i] || !c.boundary_face(t, f)) continue;
      const auto& fv = kTetFaces[size_t(f)];
      int32_t tri[3] = {T[size_t(fv[0])], T[size_t(fv[1])], T[size_t(fv[2])]};
      while (tri[0] != v) std::rotate(tri, tri + 1, tri + 3);
      s.umbrella.push_back({tri[1], tri[2]});
    }
  }
  const size_t n = s.umbrella.size();
  if (n < 3) return false;
  // One cycle: from each w1 the next triangle is the one whose w1 is this w2.
  size_t at = 0;
  for (size_t steps = 0; steps < n; ++steps) {
    size_t next = n, count = 0;
    for (size_t j = 0; j < n; ++j)
      if (s.umbrella[j][0] == s.umbrella[at][1]) next = j, ++count;
    if (count != 1) return false;
    at = next;
    if (at == 0) return steps + 1 == n;
  }
  return false;
}

bool umbrella_over_plane(const TetComplex& c, const SmoothScratch& s, const Vec3d& x, const Vec3d& n) {
  for (const auto& w : s.umbrella) {
    const Vec3d a = c.position(w[0]) - x, b = c.position(w[1]) - x;
    if (!(dot(cross(a, b), n) > 0)) return false;
  }
  return true;
}

// The active-set climb shared by smooth_vertex and optimize_point. With `normal`, steps
// are in the plane normal to it and `place` moves each trial point (onto the surface) or
// refuses it. Returns the quality at the final x.
template <class Place>
double climb(const std::vector<std::array<Vec3d, 4>>& corners, const std::vector<int>& local, Vec3d& x, double f0, double bias,
             int max_iterations, double max_step, const Vec3d* normal, Place&& place) {
  const double split = kPi / (1 + bias);  // where θ and (π − θ)/bias meet
  const size_t nt = corners.size();
  double fx = f0;
  std::array<double, 6> ang;
  std::array<Vec3d, 6> grad;
  std::vector<double> f;
  std::vector<Vec3d> g;
  std::vector<size_t> order;
  std::vector<Vec3d> active;
  for (int it = 0; it < max_iterations; ++it) {
    f.clear();
    g.clear();
    for (size_t i = 0; i < nt; ++i) {
      auto p = corners[i];
      p[size_t(local[i])] = x;
      dihedral_gradients(p, local[i], ang, grad);
      for (size_t k = 0; k < 6; ++k) {
        Vec3d gk = ang[k] <= split ? grad[k] : (-1.0 / bias) * grad[k];
        if (normal) gk = gk - dot(gk, *normal) * *normal;
        f.push_back(ang[k] <= split ? ang[k] : (kPi - ang[k]) / bias);
        g.push_back(gk);
      }
    }
    const double fmin = *std::min_element(f.begin(), f.end());
    order.resize(f.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return f[a] != f[b] ? f[a] < f[b] : a < b; });
    active.clear();
    size_t n_active = 0;
    while (n_active < order.size() && f[order[n_active]] <= fmin + kActiveMargin) ++n_active;
    for (size_t j = 0; j < std::min(n_active, kMaxActive); ++j) active.push_back(g[order[j]]);
    const Vec3d d = min_norm_in_hull(active);
    const double dd = dot(d, d);
    if (!(dd > 1e-24)) break;
    // Predicted step: where the linear model of a function outside the set reaches the
    // rising minimum.
    double alpha = max_step / std::sqrt(dd);
    for (size_t j = std::min(n_active, kMaxActive); j < order.size(); ++j) {
      const size_t q = order[j];
      const double slope = dot(g[q], d);
      if (slope < dd) alpha = std::min(alpha, (f[q] - fmin) / (dd - slope));
    }
    bool improved = false;
    for (int halving = 0; halving < 8 && !improved; ++halving, alpha *= 0.5) {
      Vec3d y = x + alpha * d;
      if (!place(y)) continue;
      double fy = INFINITY;
      for (size_t i = 0; i < nt && fy > fx; ++i) {
        auto p = corners[i];
        p[size_t(local[i])] = y;
        fy = std::min(fy, tet_quality(p, bias));
      }
      if (fy > fx + kMinGain) x = y, fx = fy, improved = true;
    }
    if (!improved) break;
  }
  return fx;
}

}  // namespace

Vec3d min_norm_in_hull(const std::vector<Vec3d>& g) {
  const size_t k = std::min(g.size(), kMaxActive);
  if (k == 0) return {0, 0, 0};
  Vec3d best = g[0];
  double bn = dot(best, best);
  const auto consider = [&](const Vec3d& p) {
    const double n = dot(p, p);
    if (n < bn) bn = n, best = p;
  };
  for (size_t a = 1; a < k; ++a) consider(g[a]);
  for (size_t a = 0; a < k; ++a)
    for (size_t b = a + 1; b < k; ++b) {
      const Vec3d e = g[b] - g[a];
      const double ee = dot(e, e);
      if (!(ee > 0)) continue;
      const double t = -dot(g[a], e) / ee;
      if (t > 0 && t < 1) consider(g[a] + t * e);
    }
  for (size_t a = 0; a < k; ++a)
    for (size_t b = a + 1; b < k; ++b)
      for (size_t c = b + 1; c < k; ++c) {
        const Vec3d e1 = g[b] - g[a], e2 = g[c] - g[a];
        const double a11 = dot(e1, e1), a12 = dot(e1, e2), a22 = dot(e2, e2);
        const double r1 = -dot(g[a], e1), r2 = -dot(g[a], e2);
        const double det = a11 * a22 - a12 * a12;
        if (!(det > 1e-14 * a11 * a22)) continue;
        const double s = (r1 * a22 - r2 * a12) / det, t = (a11 * r2 - a12 * r1) / det;
        if (s > 0 && t > 0 && s + t < 1) consider(g[a] + s * e1 + t * e2);
      }
  // Optimality: every point of the hull lies beyond the plane through `best` normal to it.
  // If one does not, the origin is inside the hull (the candidates are its faces).
  for (size_t j = 0; j < k; ++j)
    if (dot(g[j], best) < bn * (1 - 1e-9)) return {0, 0, 0};
  return best;
}

SmoothOutcome smooth_vertex(TetComplex& c, int32_t v, const SmoothSettings& set, SmoothScratch& s) {
  SmoothOutcome out;
  const bool boundary = c.on_boundary(v);
  if (boundary && !set.surface) return out;
  c.star(v, s.star);
  const size_t nt = s.star.size();
  if (nt == 0) return out;
  s.corners.resize(nt);
  s.local.resize(nt);
  s.bfaces.resize(nt);
  double shortest = INFINITY;
  const Vec3d x0 = c.position(v);
  for (size_t i = 0; i < nt; ++i) {
    const int32_t t = s.star[i];
    s.corners[i] = c.corners(t);
    s.local[i] = c.local_index(t, v);
    unsigned m = 0;
    for (int f = 0; f < 4; ++f) m |= c.boundary_face(t, f) ? 1u << f : 0u;
    s.bfaces[i] = m;
    for (const Vec3d& p : s.corners[i])
      if (!(p == x0)) shortest = std::min(shortest, std::sqrt(dot(p - x0, p - x0)));
  }
  Vec3d n{0, 0, 0};
  if (boundary) {
    if (!umbrella(c, v, s)) return out;
    for (const auto& w : s.umbrella) n = n + cross(c.position(w[0]) - x0, c.position(w[1]) - x0);
    const double len = std::sqrt(dot(n, n));
    if (!(len > 0)) return out;
    n = (1.0 / len) * n;
    if (!umbrella_over_plane(c, s, x0, n)) return out;
  }
  const double f0 = star_quality(s, x0, set.bias);
  out.old_worst = out.new_worst = f0;
  if (!(f0 > 0)) return out;

  Vec3d x = x0;
  const double fx = climb(s.corners, s.local, x, f0, set.bias, set.max_iterations, 0.25 * shortest, boundary ? &n : nullptr,
                          [&](Vec3d& y) {
                            if (!boundary) return true;
                            const auto p = set.surface->project(y, n, 0.5 * shortest, &out.evaluations);
                            if (!p) return false;
                            y = *p;
                            return umbrella_over_plane(c, s, y, n);
                          });
  if (!(fx > f0 + kMinGain)) return out;
  // Acceptance: the exact orientation and the limits for every tet of the star.
  for (size_t i = 0; i < nt; ++i) {
    auto p = s.corners[i];
    p[size_t(s.local[i])] = x;
    if (!admissible(p, s.bfaces[i], set.limits)) return out;
  }
  for (size_t i = 0; i < nt; ++i) {
    auto p = s.corners[i];
    const double before = orient6(p[0], p[1], p[2], p[3]);
    p[size_t(s.local[i])] = x;
    out.volume_change += (orient6(p[0], p[1], p[2], p[3]) - before) / 6.0;
  }
  if (!boundary) out.volume_change = 0;  // an interior move only redistributes volume
  c.set_position(v, x);
  out.moved = true;
  out.new_worst = fx;
  return out;
}

}  // namespace certimesh::improve

namespace certimesh::improve {

double optimize_point(const std::vector<std::array<Vec3d, 4>>& corners, const std::vector<int>& local, Vec3d& x, double bias,
                      int max_iterations) {
  double shortest = INFINITY, f0 = INFINITY;
  for (size_t i = 0; i < corners.size(); ++i) {
    auto p = corners[i];
    p[size_t(local[i])] = x;
    f0 = std::min(f0, tet_quality(p, bias));
    for (int k = 0; k < 4; ++k)
      if (k != local[i]) shortest = std::min(shortest, std::sqrt(dot(p[size_t(k)] - x, p[size_t(k)] - x)));
  }
  if (corners.empty() || !(f0 > 0)) return f0;
  return climb(corners, local, x, f0, bias, max_iterations, 0.25 * shortest, nullptr, [](Vec3d&) { return true; });
}

}  // namespace certimesh::improve
