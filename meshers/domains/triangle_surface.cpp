#include "meshers/domains/triangle_surface.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "geometry/errors.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/io/mesh_io.hpp"

namespace certimesh {
namespace {

double norm(const Vec3d& v) { return std::sqrt(dot(v, v)); }

struct EdgeUse {
  int32_t lo, hi;    // undirected edge
  int32_t triangle;
  bool forward;      // the triangle runs lo → hi
};

// Directed-edge uses sorted by (lo, hi, triangle), so grouped by undirected edge: counted
// into one bucket per lo vertex (in triangle order), each bucket then sorted by (hi, triangle).
std::vector<EdgeUse> edge_uses(const std::vector<std::array<int32_t, 3>>& tris, size_t vertices) {
  std::vector<int32_t> start(vertices + 1, 0);
  for (const auto& t : tris)
    for (int e = 0; e < 3; ++e) ++start[size_t(std::min(t[e], t[(e + 1) % 3])) + 1];
  for (size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  std::vector<int32_t> next(start.begin(), start.end() - 1);
  std::vector<EdgeUse> uses(tris.size() * 3);
  for (int32_t t = 0; t < int32_t(tris.size()); ++t)
    for (int e = 0; e < 3; ++e) {
      const int32_t u = tris[t][e], v = tris[t][(e + 1) % 3];
      uses[size_t(next[size_t(std::min(u, v))]++)] = {std::min(u, v), std::max(u, v), t, u < v};
    }
  for (size_t v = 0; v < vertices; ++v)
    std::sort(uses.begin() + start[v], uses.begin() + start[v + 1],
              [](const EdgeUse& x, const EdgeUse& y) { return x.hi != y.hi ? x.hi < y.hi : x.triangle < y.triangle; });
  return uses;
}

template <class F>
void for_each_edge(const std::vector<EdgeUse>& uses, F&& f) {
  for (size_t i = 0; i < uses.size();) {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    f(i, j);
    i = j;
  }
}

}  // namespace

TriangleSurface::TriangleSurface(std::vector<Vec3d> vertices, std::vector<std::array<int32_t, 3>> triangles, std::string name)
    : name_(std::move(name)), vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  report_.input_triangles = int64_t(triangles_.size());
  for (const Vec3d& v : vertices_)
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) throw InputError(name_ + ": a vertex has a non-finite coordinate");
  for (const auto& t : triangles_)
    for (int32_t i : t)
      if (i < 0 || i >= int32_t(vertices_.size())) throw InputError(name_ + ": a triangle refers to vertex " + std::to_string(i) + ", which does not exist");
  clean_and_orient();
  if (triangles_.empty()) throw InputError(name_ + ": no triangle of positive area");
  box_ = {vertices_[triangles_[0][0]], vertices_[triangles_[0][0]]};
  for (const auto& t : triangles_)
    for (int32_t i : t)
      for (int a = 0; a < 3; ++a) {
        box_.lo[a] = std::min(box_.lo[a], vertices_[i][a]);
        box_.hi[a] = std::max(box_.hi[a], vertices_[i][a]);
      }
  bvh_ = TriangleBvh(vertices_, triangles_);
  wn_ = FastWindingNumber(bvh_);
  find_seeds();
}

void TriangleSurface::clean_and_orient() {
  // Merge exactly coincident vertices (STL and many OBJ files repeat them per triangle).
  std::vector<int32_t> idx(vertices_.size());
  std::iota(idx.begin(), idx.end(), 0);
  const auto less = [&](int32_t a, int32_t b) {
    const Vec3d &p = vertices_[a], &q = vertices_[b];
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    if (p.z != q.z) return p.z < q.z;
    return a < b;
  };
  std::sort(idx.begin(), idx.end(), less);
  std::vector<int32_t> canon(vertices_.size());
  for (size_t k = 0; k < idx.size(); ++k) {
    const bool same = k > 0 && vertices_[idx[k]] == vertices_[idx[k - 1]];
    canon[idx[k]] = same ? canon[idx[k - 1]] : idx[k];
    report_.merged_vertices += same;
  }
  // Drop zero-area triangles.
  std::vector<std::array<int32_t, 3>> kept;
  kept.reserve(triangles_.size());
  for (auto t : triangles_) {
    for (int32_t& i : t) i = canon[i];
    const Vec3d n = cross(vertices_[t[1]] - vertices_[t[0]], vertices_[t[2]] - vertices_[t[0]]);
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(dot(n, n) > 0)) {
      ++report_.degenerate_dropped;
      continue;
    }
    kept.push_back(t);
  }
  triangles_.swap(kept);
  const int32_t n = int32_t(triangles_.size());

  // Neighbours across manifold edges, with whether the two run the edge the same way:
  // triangle t's are nbr[first[t] .. first[t + 1]), in edge order.
  std::vector<EdgeUse> uses = edge_uses(triangles_, vertices_.size());
  std::vector<int32_t> first(static_cast<size_t>(n) + 1, 0);
  for_each_edge(uses, [&](size_t i, size_t j) {
    if (j - i != 2) return;
    ++first[size_t(uses[i].triangle) + 1];
    ++first[size_t(uses[i + 1].triangle) + 1];
  });
  for (int32_t t = 0; t < n; ++t) first[t + 1] += first[t];
  std::vector<std::pair<int32_t, bool>> nbr(static_cast<size_t>(first[n]));
  std::vector<int32_t> fill(first.begin(), first.end() - 1);
  for_each_edge(uses, [&](size_t i, size_t j) {
    if (j - i != 2) return;
    const bool same = uses[i].forward == uses[i + 1].forward;
    nbr[size_t(fill[uses[i].triangle]++)] = {uses[i + 1].triangle, same};
    nbr[size_t(fill[uses[i + 1].triangle]++)] = {uses[i].triangle, same};
  });
  // Breadth-first orientation per component; keep the majority's orientation.
  std::vector<int32_t> comp(static_cast<size_t>(n), -1);
  std::vector<uint8_t> flip(static_cast<size_t>(n), 0);
  std::vector<int32_t> queue;
  for (int32_t s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    const int32_t c = int32_t(report_.components++);
    queue.assign(1, s);
    comp[s] = c;
    size_t flipped = 0;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int32_t t = queue[q];
      for (int32_t k = first[t]; k < first[t + 1]; ++k) {
        const auto [u, same] = nbr[size_t(k)];
        if (comp[u] >= 0) continue;
        comp[u] = c;
        flip[u] = uint8_t(flip[t] ^ uint8_t(same));
        flipped += flip[u];
        queue.push_back(u);
      }
    }
    if (2 * flipped > queue.size())
      for (int32_t t : queue) flip[t] ^= 1;
  }
  for (int32_t t = 0; t < n; ++t)
    if (flip[t]) {
      std::swap(triangles_[t][1], triangles_[t][2]);
      ++report_.reoriented;
    }
  component_.swap(comp);

  // Topology after the repair: a flip reverses all three of a triangle's directed edges.
  for (EdgeUse& u : uses) u.forward ^= flip[u.triangle] != 0;
  for_each_edge(uses, [&](size_t i, size_t j) {
    if (j - i == 1) ++report_.boundary_edges;
    else if (j - i > 2) ++report_.nonmanifold_edges;
    else if (uses[i].forward == uses[i + 1].forward) ++report_.orientation_conflicts;
  });
  report_.closed = n > 0 && report_.boundary_edges == 0 && report_.nonmanifold_edges == 0 && report_.orientation_conflicts == 0;

  // A globally inverted surface encloses negative volume: flip it whole.
  if (n == 0) return;
  const Vec3d o = vertices_[triangles_[0][0]];
  double vol = 0;
  for (const auto& t : triangles_) vol += triple(vertices_[t[0]] - o, vertices_[t[1]] - o, vertices_[t[2]] - o) / 6.0;
  if (vol < 0) {
    for (auto& t : triangles_) std::swap(t[1], t[2]);
    report_.inverted = true;
    vol = -vol;
  }
  report_.volume = vol;
}

void TriangleSurface::find_seeds() {
  // Per component, a few of its triangles (evenly spread in index order) shoot a ray
  // inward from their centroid; the midpoint to the next hit is a candidate. The deepest
  // candidate whose winding number is clearly inside is the component's seed (the first
  // of equals). Candidates are examined on the evaluation threads, chosen in order.
  const double diag = norm(box_.hi - box_.lo);
  const int32_t n = int32_t(triangles_.size());
  std::vector<std::vector<int32_t>> members(size_t(report_.components));
  for (int32_t t = 0; t < n; ++t) members[component_[t]].push_back(t);
  for (const auto& m : members) {
    constexpr size_t kTries = 12;
    const size_t tries = std::min(kTries, m.size());
    std::vector<double> depth(tries, 0.0);
    std::vector<Vec3d> cand(tries);
    // Threads only for a large component (a soup of many small ones would pay more to
    // start them than its queries cost).
    const int threads = m.size() >= 4096 ? evaluation_threads() : 1;
    parallel_chunks(int64_t(tries), threads, 1, [&](int64_t begin, int64_t end) {
      std::vector<TriangleBvh::Hit> hits;
      for (int64_t k = begin; k < end; ++k) {
        const auto& t = triangles_[m[size_t(k) * m.size() / tries]];
        const Vec3d a = vertices_[t[0]], b = vertices_[t[1]], c = vertices_[t[2]];
        const Vec3d nrm = cross(b - a, c - a);
        const Vec3d u = (1.0 / norm(nrm)) * nrm, centre = (1.0 / 3.0) * (a + b + c);
        const Vec3d from = centre - (1e-9 * diag) * u, to = centre - (2.0 * diag) * u;
        if (!bvh_.segment_hits(from, to, hits) || hits.empty()) continue;
        cand[k] = lerp(centre, lerp(from, to, hits[0].t), 0.5);
        if (winding_number(cand[k]) > 0.75) depth[k] = unsigned_distance(cand[k]);
      }
    });
    double best_depth = 0;
    Vec3d best{};
    for (size_t k = 0; k < tries; ++k)
      if (depth[k] > best_depth) best_depth = depth[k], best = cand[k];
    if (best_depth > 0) seeds_.push_back(best);
  }
}

double TriangleSurface::unsigned_distance(const Vec3d& p) const { return std::sqrt(bvh_.closest(p).distance_sq); }

double TriangleSurface::value(const Vec3d& p) const {
  const double d = unsigned_distance(p);
  return winding_number(p) >= 0.5 ? d : -d;
}

double TriangleSurface::sign(const Vec3d& p) const {
  if (!bvh_.clear_of_surface(p) && bvh_.closest(p).distance_sq == 0) return 0;  // value(p) is ±0
  const double w = winding_number(p);
  if (!report_.closed) return w >= 0.5 ? 1.0 : -1.0;
  // round(w) ≥ 1 exactly when w ≥ ½; fmax/fmin also map a NaN w to value()'s side (−).
  return w >= 0.5 ? std::fmax(std::round(w), 1.0) - 0.5 : std::fmin(std::round(w), 0.0) - 0.5;
}

std::optional<double> TriangleSurface::sign_along(const Vec3d& a, double sign_a, const Vec3d& b) const {
  if (!report_.closed || !(std::fabs(sign_a) >= 0.5)) return std::nullopt;
  const std::optional<int> n = bvh_.certified_crossings(a, b);
  if (!n) return std::nullopt;
  return sign_a + *n;
}

Box3 TriangleSurface::bounds() const {
  const double pad = 0.01 * norm(box_.hi - box_.lo) + 1e-300;
  return {box_.lo - Vec3d{pad, pad, pad}, box_.hi + Vec3d{pad, pad, pad}};
}

std::optional<double> TriangleSurface::crossing(const Vec3d& a, const Vec3d& b) const {
  thread_local std::vector<TriangleBvh::Hit> hits;
  if (!bvh_.segment_hits(a, b, hits)) return std::nullopt;
  if (hits.empty()) return report_.closed ? std::nullopt : film_crossing(a, b);
  // Closed: w is an integer off the surface and jumps by ±1 exactly at each crossing.
  if (report_.closed && hits.size() == 1) return hits[0].t;
  double w = winding_number(a);
  if (report_.closed) w = std::round(w);
  else if (std::fabs(w - 0.5) < 0.1) return std::nullopt;  // a on a hole's film
  const bool a_inside = w >= 0.5;
  std::optional<double> first;
  for (const auto& h : hits) {
    w += h.entering ? 1.0 : -1.0;
    // Off a closed surface w drifts between crossings: insist on a clear margin.
    if (!report_.closed && std::fabs(w - 0.5) < 0.1) return std::nullopt;
    if (!first && (w >= 0.5) != a_inside) first = h.t;
  }
  if (!first || (w >= 0.5) == a_inside) return std::nullopt;
  if (!report_.closed) {
    const double wb = winding_number(b);
    if (std::fabs(wb - w) > 0.1) return std::nullopt;
  }
  return first;
}

// No triangle between a and b, yet the sign changes: the segment crosses the film that
// spans a hole, where w is smooth. Regula falsi (Illinois) on w − ½ brackets the crossing
// to 1e-12 of the segment in a handful of evaluations where bisection needs forty.
std::optional<double> TriangleSurface::film_crossing(const Vec3d& a, const Vec3d& b) const {
  double lo = 0, hi = 1, glo = winding_number(a) - 0.5, ghi = winding_number(b) - 0.5;
  if (!(glo >= 0) == !(ghi >= 0)) return std::nullopt;  // the sides disagree with the signs
  int side = 0;
  for (int it = 0; it < 100 && hi - lo > 1e-12; ++it) {
    double t = (lo * ghi - hi * glo) / (ghi - glo);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    const double g = winding_number(lerp(a, b, t)) - 0.5;
    if ((g >= 0) == (glo >= 0)) {
      lo = t, glo = g;
      if (side == -1) ghi *= 0.5;
      side = -1;
    } else {
      hi = t, ghi = g;
      if (side == 1) glo *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (lo + hi);
}

std::string TriangleSurface::describe() const {
  const auto& r = report_;
  std::string s = "surface(" + std::filesystem::path(name_).filename().string() + ": " + std::to_string(triangles_.size()) + " triangles, ";
  s += r.closed ? "closed" : "open";
  if (r.boundary_edges) s += ", " + std::to_string(r.boundary_edges) + " boundary edges";
  if (r.nonmanifold_edges) s += ", " + std::to_string(r.nonmanifold_edges) + " non-manifold edges";
  if (r.degenerate_dropped) s += ", " + std::to_string(r.degenerate_dropped) + " zero-area dropped";
  if (r.reoriented) s += ", " + std::to_string(r.reoriented) + " reoriented";
  if (r.orientation_conflicts) s += ", " + std::to_string(r.orientation_conflicts) + " orientation conflicts";
  if (r.inverted) s += ", inverted (flipped)";
  return s + ")";
}

CutFunctionPtr load_triangle_surface(const std::string& path) {
  TetMesh m = read_mesh(path);
  if (m.boundary.empty()) throw InputError(path + ": no triangles");
  return std::make_shared<TriangleSurface>(std::move(m.vertices), std::move(m.boundary), path);
}

}  // namespace certimesh
