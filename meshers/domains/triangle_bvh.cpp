#include "meshers/domains/triangle_bvh.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include "geometry/exact_orientation.hpp"
#include "meshers/domains/evaluation_threads.hpp"

namespace certimesh {
namespace {

double box_distance_sq(const Vec3d& p, const Vec3d& lo, const Vec3d& hi) {
  double d = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = p[a] < lo[a] ? lo[a] - p[a] : (p[a] > hi[a] ? p[a] - hi[a] : 0.0);
    d += e * e;
  }
  return d;
}

// Does segment a + t·d, t ∈ [0, 1], meet the box (slab test, padded by `pad`)?
bool segment_meets_box(const Vec3d& a, const Vec3d& d, const Vec3d& lo, const Vec3d& hi, double pad) {
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    const double l = lo[k] - pad, h = hi[k] + pad;
    if (d[k] == 0) {
      if (a[k] < l || a[k] > h) return false;
      continue;
    }
    double u = (l - a[k]) / d[k], v = (h - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

double norm(const Vec3d& v) { return std::sqrt(dot(v, v)); }
double max_abs(const Vec3d& v) { return std::max(std::fabs(v.x), std::max(std::fabs(v.y), std::fabs(v.z))); }

// Does the box [lo, hi] meet the box [qlo, qhi]? Exact comparisons.
bool boxes_meet(const Vec3d& lo, const Vec3d& hi, const Vec3d& qlo, const Vec3d& qhi) {
  return lo.x <= qhi.x && qlo.x <= hi.x && lo.y <= qhi.y && qlo.y <= hi.y && lo.z <= qhi.z && qlo.z <= hi.z;
}

// The bounding box of a triangle's corners (exact min and max).
std::array<Vec3d, 2> triangle_box(const std::array<Vec3d, 3>& c) {
  std::array<Vec3d, 2> box;
  for (int a = 0; a < 3; ++a)
    box[0][a] = std::min(c[0][a], std::min(c[1][a], c[2][a])), box[1][a] = std::max(c[0][a], std::max(c[1][a], c[2][a]));
  return box;
}

// Is p more than r outside the box along some axis?
bool outside_box(const Vec3d& p, const std::array<Vec3d, 2>& box, double r) {
  for (int a = 0; a < 3; ++a)
    if (p[a] + r < box[0][a] || p[a] - r > box[1][a]) return true;
  return false;
}

// clear_of_triangle's test by the plane, for p inside the widened box.
bool clear_of_plane(const Vec3d& p, const std::array<Vec3d, 3>& c, double r) {
  // The plane estimate h = n·(p − c0) is off by a few ulps of |e1||e2||p − c0|, that is by
  // about 1e-12 of the coordinates once sin θ ≥ 1e-3 (|n|² ≥ 1e-6 |e1|²|e2|²): r is 1e-10.
  const Vec3d e1 = c[1] - c[0], e2 = c[2] - c[0], n = cross(e1, e2);
  const double nn = dot(n, n);
  if (!(nn >= 1e-6 * dot(e1, e1) * dot(e2, e2))) return false;
  const double h = dot(n, p - c[0]);
  return h * h > 4 * r * r * nn;
}

}  // namespace

bool clear_of_triangle(const Vec3d& p, const std::array<Vec3d, 3>& c, double r) {
  return outside_box(p, triangle_box(c), r) || clear_of_plane(p, c, r);
}

bool TriangleBvh::clear_of_slot(const Vec3d& p, int32_t k, double r) const {
  return outside_box(p, boxes_[size_t(k)], r) || clear_of_plane(p, corners_[size_t(k)], r);
}

Vec3d closest_point_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3d bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double den = d1 - d3;
    return den > 0 ? a + (d1 / den) * ab : a;
  }
  const Vec3d cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double den = d2 - d6;
    return den > 0 ? a + (d2 / den) * ac : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0 ? b + ((d4 - d3) / den) * (c - b) : b;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // degenerate triangle: the nearest of its three edges' endpoints
    const Vec3d* best = &a;
    for (const Vec3d* q : {&b, &c})
      if (dot(p - *q, p - *q) < dot(p - *best, p - *best)) best = q;
    return *best;
  }
  const double denom = 1.0 / sum;
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

TriangleBvh::TriangleBvh(const std::vector<Vec3d>& vertices, const std::vector<std::array<int32_t, 3>>& triangles) {
  const int32_t n = int32_t(triangles.size());
  std::vector<BuildItem> items(static_cast<size_t>(n));
  for (int32_t i = 0; i < n; ++i) {
    const auto& t = triangles[i];
    items[i] = {(1.0 / 3.0) * (vertices[t[0]] + vertices[t[1]] + vertices[t[2]]), i};
    for (int32_t v : t) scale_ = std::max(scale_, max_abs(vertices[v]));
  }
  if (n == 0) return;
  nodes_.reserve(size_t(2 * (n / kLeafSize + 1)));
  build(nodes_, 0, n, items, evaluation_threads());
  order_.resize(size_t(n));
  corners_.resize(size_t(n));
  for (int32_t k = 0; k < n; ++k) {
    const auto& t = triangles[items[k].id];
    order_[k] = items[k].id;
    corners_[k] = {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
  }
  planes_.resize(size_t(n));
  boxes_.resize(size_t(n));
  permanents_.resize(size_t(n));
  for (int32_t k = 0; k < n; ++k) {
    const auto& c = corners_[k];
    const Vec3d u = c[1] - c[0], v = c[2] - c[0];
    const Vec3d nrm = cross(u, v);
    planes_[k] = {nrm, norm(nrm), norm(u), norm(v)};
    boxes_[size_t(k)] = triangle_box(c);
    bool in_range = true;
    for (const double x : {u.x, u.y, u.z, v.x, v.y, v.z}) in_range &= orient3d_filter_in_range(x);
    permanents_[size_t(k)] = {{std::fabs(u.y * v.z) + std::fabs(u.z * v.y), std::fabs(u.z * v.x) + std::fabs(u.x * v.z), std::fabs(u.x * v.y) + std::fabs(u.y * v.x)},
                              in_range};
  }
  // Boxes bottom-up (children follow their parent): a leaf's from its corners, an inner
  // node's from its children's, the same numbers as from all its corners (min and max).
  for (int32_t i = int32_t(nodes_.size()) - 1; i >= 0; --i) {
    Node& nd = nodes_[i];
    if (nd.leaf()) {
      nd.lo = nd.hi = corners_[nd.first][0];
      for (int32_t k = nd.first; k < nd.first + nd.count; ++k)
        for (const Vec3d& v : corners_[k])
          for (int a = 0; a < 3; ++a) nd.lo[a] = std::min(nd.lo[a], v[a]), nd.hi[a] = std::max(nd.hi[a], v[a]);
    } else {
      const Node &l = nodes_[i + 1], &r = nodes_[nd.first];
      for (int a = 0; a < 3; ++a) nd.lo[a] = std::min(l.lo[a], r.lo[a]), nd.hi[a] = std::max(l.hi[a], r.hi[a]);
    }
  }
  // The wide nodes: each binary inner node whose parent is not collapsed into it, with its
  // children and, where those are inner, theirs, and so on (up to kWide, in tree order).
  const Node& top = nodes_[0];
  for (int a = 0; a < 3; ++a) {
    const double scale = 65535.0 / (top.hi[a] - top.lo[a]);
    quantum_origin_[a] = top.lo[a];
    quantum_scale_[a] = std::isfinite(scale) ? scale : 0.0;  // a flat axis: every quantum 0
  }
  const auto add_leaf = [&](int32_t first, int32_t count) {
    WideLeaf l;
    l.first = first, l.count = count;
    for (int j = 0; j < kWide; ++j)
      for (int a = 0; a < 3; ++a) {
        l.lo[a][j] = j < count ? int16_t(quantum(boxes_[size_t(first + j)][0][a], a) - 32768) : int16_t(32767);
        l.hi[a][j] = j < count ? int16_t(quantum(boxes_[size_t(first + j)][1][a], a) - 32768) : int16_t(-32768);
      }
    wide_leaves_.push_back(l);
    return ~int32_t(wide_leaves_.size() - 1);
  };
  add_leaf(0, 0);
  if (top.leaf()) add_leaf(0, top.count);  // wide_leaves_[1]: the whole tree
  else {
    std::vector<int32_t> todo{0};  // binary nodes that head a wide node, by wide index
    for (size_t w = 0; w < todo.size(); ++w) {
      const Node& nd = nodes_[size_t(todo[w])];
      // Passes over the children, each opening its inner ones in order while they fit.
      std::vector<int32_t> kids{todo[w] + 1, nd.first}, opened;
      for (bool more = true; more && kids.size() < size_t(kWide);) {
        more = false;
        opened.clear();
        for (size_t j = 0; j < kids.size(); ++j) {
          const Node& kid = nodes_[size_t(kids[j])];
          if (!kid.leaf() && opened.size() + (kids.size() - j) < size_t(kWide)) {
            opened.push_back(kids[j] + 1), opened.push_back(kid.first);
            more = true;
          } else {
            opened.push_back(kids[j]);
          }
        }
        kids.swap(opened);
      }
      WideNode wn;
      for (int c = 0; c < kWide; ++c) {
        if (size_t(c) >= kids.size()) {
          for (int a = 0; a < 3; ++a) wn.lo[a][c] = 32767, wn.hi[a][c] = -32768;
          wn.child[c] = ~0;
          continue;
        }
        const Node& kid = nodes_[size_t(kids[size_t(c)])];
        for (int a = 0; a < 3; ++a) wn.lo[a][c] = int16_t(quantum(kid.lo[a], a) - 32768), wn.hi[a][c] = int16_t(quantum(kid.hi[a], a) - 32768);
        if (kid.leaf()) {
          wn.child[c] = add_leaf(kid.first, kid.count);
        } else {
          wn.child[c] = int32_t(todo.size());
          todo.push_back(kids[size_t(c)]);
        }
      }
      wide_.push_back(wn);
    }
  }
  const Node& root = nodes_[0];
  extent_ = std::fabs(root.hi.x - root.lo.x) + std::fabs(root.hi.y - root.lo.y) + std::fabs(root.hi.z - root.lo.z);
}

void TriangleBvh::build(std::vector<Node>& out, int32_t begin, int32_t end, std::vector<BuildItem>& items, int threads) {
  const int32_t id = int32_t(out.size());
  out.push_back({});
  if (end - begin <= kLeafSize) {
    out[id].first = begin;
    out[id].count = end - begin;
    return;
  }
  Vec3d clo = items[begin].c, chi = clo;
  for (int32_t k = begin + 1; k < end; ++k) {
    const Vec3d& c = items[k].c;
    clo = {std::min(clo.x, c.x), std::min(clo.y, c.y), std::min(clo.z, c.z)};
    chi = {std::max(chi.x, c.x), std::max(chi.y, c.y), std::max(chi.z, c.z)};
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
  const int32_t mid = begin + (end - begin) / 2;
  const auto key = [axis](const BuildItem& x) { return axis == 0 ? x.c.x : (axis == 1 ? x.c.y : x.c.z); };
  std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end, [&](const BuildItem& x, const BuildItem& y) {
    const double cx = key(x), cy = key(y);
    return cx < cy || (cx == cy && x.id < y.id);
  });
  if (threads < 2 || end - begin < 8192) {
    build(out, begin, mid, items, 1);
    out[id].first = int32_t(out.size());
    build(out, mid, end, items, 1);
    return;
  }
  // The two halves on their own threads, then in place: the left subtree follows its
  // parent, the right follows the left (a subtree's inner nodes point at their right child).
  std::vector<Node> half[2];
  parallel_chunks(2, 2, 1, [&](int64_t h, int64_t) {
    if (h == 0) build(half[0], begin, mid, items, threads / 2);
    else build(half[1], mid, end, items, threads - threads / 2);
  });
  for (const std::vector<Node>& part : half) {
    const int32_t base = int32_t(out.size());
    if (&part == &half[1]) out[id].first = base;
    for (Node nd : part) {
      if (!nd.leaf()) nd.first += base;
      out.push_back(nd);
    }
  }
}

TriangleBvh::Closest TriangleBvh::closest(const Vec3d& p) const {
  Closest best;
  best.distance_sq = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  // The stack holds each node with its box's distance, nearer child on top.
  struct Entry {
    int32_t node;
    double d2;
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, box_distance_sq(p, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry en = stack[--top];
    if (en.d2 >= best.distance_sq) continue;
    const Node& nd = nodes_[en.node];
    if (nd.leaf()) {
      for (int32_t k = nd.first; k < nd.first + nd.count; ++k) {
        const auto& c = corners_[k];
        const Vec3d q = closest_point_on_triangle(p, c[0], c[1], c[2]);
        const Vec3d d = p - q;
        const double d2 = dot(d, d);
        if (d2 < best.distance_sq || (d2 == best.distance_sq && order_[k] < best.triangle)) best = {d2, order_[k], q};
      }
      continue;
    }
    const int32_t l = en.node + 1, r = nd.first;
    const double dl = box_distance_sq(p, nodes_[l].lo, nodes_[l].hi), dr = box_distance_sq(p, nodes_[r].lo, nodes_[r].hi);
    if (dl < dr) {
      if (dr < best.distance_sq) stack[top++] = {r, dr};
      stack[top++] = {l, dl};
    } else {
      if (dl < best.distance_sq) stack[top++] = {l, dl};
      if (dr < best.distance_sq) stack[top++] = {r, dr};
    }
  }
  return best;
}

int32_t TriangleBvh::quantum(double x, int a) const {
  // Each step is nondecreasing in x (rounded subtraction and product, a positive scale), and
  // a NaN (scale 0 times an overflowed difference) maps to 0 like the rest of a flat axis.
  const double t = (x - quantum_origin_[a]) * quantum_scale_[a];
  if (!(t > 0)) return 0;
  return t >= 65535 ? 65535 : int32_t(t);
}

template <class F>
bool TriangleBvh::every_slot_near(const Vec3d& lo, const Vec3d& hi, F&& slot) const {
  if (nodes_.empty()) return true;
  const int32_t qlo[3] = {quantum(lo.x, 0), quantum(lo.y, 1), quantum(lo.z, 2)};
  const int32_t qhi[3] = {quantum(hi.x, 0), quantum(hi.y, 1), quantum(hi.z, 2)};
  Quanta wqlo[3], wqhi[3];
  for (int a = 0; a < 3; ++a) {
    const int16_t l = int16_t(qlo[a] - 32768), h = int16_t(qhi[a] - 32768);
    wqlo[a] = Quanta{} + l, wqhi[a] = Quanta{} + h;
  }
  const auto meeting = [&](const Quanta* blo, const Quanta* bhi) {
    return (blo[0] <= wqhi[0]) & (wqlo[0] <= bhi[0]) & (blo[1] <= wqhi[1]) & (wqlo[1] <= bhi[1]) & (blo[2] <= wqhi[2]) & (wqlo[2] <= bhi[2]);
  };
  const auto leaf = [&](const WideLeaf& l) {
    const Quanta meets = meeting(l.lo, l.hi);
    for (int j = 0; j < l.count; ++j)
      if (meets[j] && !slot(l.first + j)) return false;
    return true;
  };
  if (wide_.empty()) return leaf(wide_leaves_[1]);  // the root is a leaf
  // A pop pushes at most kWide − 1 more, and the median splits' depth is below 30 levels.
  int32_t stack[256];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const WideNode& w = wide_[size_t(stack[--top])];
    const Quanta meets = meeting(w.lo, w.hi);
    for (int c = 0; c < kWide; ++c) {
      if (!meets[c]) continue;
      if (w.child[c] >= 0) stack[top++] = w.child[c];
      else if (!leaf(wide_leaves_[size_t(~w.child[c])])) return false;
    }
  }
  return true;
}

TriangleBvh::HitTest TriangleBvh::test_triangle(const Vec3d& a, const Vec3d& b, const Vec3d& d, double len, int32_t k, std::vector<Hit>& hits) const {
  constexpr double kRel = 64 * DBL_EPSILON;
  const auto& c = corners_[k];
  const Plane& pl = planes_[k];
  const Vec3d& n = pl.n;
  const double nn = pl.n_len;
  if (nn == 0) return HitTest::kMissed;  // zero area: contributes nothing
  const Vec3d pa = a - c[0], pb = b - c[0];
  const double va = dot(n, pa), vb = dot(n, pb);
  // a is off the plane when |va| > ea = kRel·|n|·(|pa| + |e1| + |e2|); the 1-norm (times
  // 1.0001, above any rounding of the 2-norm) gives a larger ea: past it, a is off for sure.
  const double kn = kRel * nn;
  const auto off = [&](double v, const Vec3d& q) {
    if (std::fabs(v) > kn * (1.0001 * (std::fabs(q.x) + std::fabs(q.y) + std::fabs(q.z)) + pl.e1_len + pl.e2_len)) return true;
    return std::fabs(v) > kn * (norm(q) + pl.e1_len + pl.e2_len);
  };
  const bool a_off = off(va, pa), b_off = off(vb, pb);
  if (a_off && b_off && (va > 0) == (vb > 0)) return HitTest::kMissed;  // both strictly on one side
  // Which side of each edge line the segment's line passes.
  const Vec3d qa = c[0] - a, qb = c[1] - a, qc = c[2] - a;
  const double w0 = triple(d, qa, qb), w1 = triple(d, qb, qc), w2 = triple(d, qc, qa);
  // Each w_i's side decides: +1 above e_i = kRel·len·|q||q'|, −1 below −e_i, 0 between. A
  // bound of e_i from 1-norms (times 1.0001, above any rounding of the 2-norms; the products
  // round monotonically; below 1e150 no square overflows) gives the same side wherever |w_i|
  // exceeds it: only the rest need e_i's square roots.
  const double kl = kRel * len;
  const auto side = [kl](double w, const Vec3d& q, const Vec3d& q2) {
    const double l1 = std::fabs(q.x) + std::fabs(q.y) + std::fabs(q.z), l2 = std::fabs(q2.x) + std::fabs(q2.y) + std::fabs(q2.z);
    if (l1 < 1e150 && l2 < 1e150) {
      const double bound = kl * (1.0001 * l1) * (1.0001 * l2);
      if (w > bound) return 1;
      if (w < -bound) return -1;
    }
    const double e = kl * norm(q) * norm(q2);
    return w > e ? 1 : (w < -e ? -1 : 0);
  };
  const int s0 = side(w0, qa, qb), s1 = side(w1, qb, qc), s2 = side(w2, qc, qa);
  const bool all_pos = s0 > 0 && s1 > 0 && s2 > 0, all_neg = s0 < 0 && s1 < 0 && s2 < 0;
  const bool clearly_out = s0 * s1 < 0 || s1 * s2 < 0 || s0 * s2 < 0;
  if (clearly_out) return HitTest::kMissed;
  if (!all_pos && !all_neg) return HitTest::kUnsure;  // grazes an edge or a vertex
  if (!a_off || !b_off) return HitTest::kUnsure;      // an endpoint on the triangle's plane
  hits.push_back({va / (va - vb), order_[k], va > 0});
  return HitTest::kHit;
}

bool TriangleBvh::segment_hits(const Vec3d& a, const Vec3d& b, std::vector<Hit>& hits) const {
  hits.clear();
  if (nodes_.empty()) return true;
  const Vec3d d = b - a;
  const double len = norm(d);
  // The answer is defined by the slab traversal below: the triangles of the leaves whose
  // boxes, padded by 1e-9 of (segment length + box extent), the segment meets. A box
  // farther than twice its pad (plus the coordinates' rounding) from the segment's box along
  // an axis fails the slab test whatever its rounding, so the leaves whose boxes meet the
  // segment's box widened by `margin` include all of those: the same hits, found by cheap
  // comparisons. Only an unsure triangle needs the slab traversal (it may lie in a leaf
  // that traversal never opens).
  const Vec3d slo{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
  const Vec3d shi{std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
  const double margin = 2.5e-9 * (len + extent_) + 8 * DBL_EPSILON * (scale_ + max_abs(a) + max_abs(b));
  const auto by_hit = [](const Hit& x, const Hit& y) { return x.t < y.t || (x.t == y.t && x.triangle < y.triangle); };
  const Vec3d mlo = slo - Vec3d{margin, margin, margin}, mhi = shi + Vec3d{margin, margin, margin};
  // A triangle whose box (its corners' exact min and max) misses [mlo, mhi] has no point in
  // common with the segment: no crossing to find or to call unsure, so test_triangle is
  // skipped there (most of a leaf's triangles for a short lattice edge, whose box is thin).
  if (every_slot_near(mlo, mhi, [&](int32_t k) {
        const auto& box = boxes_[size_t(k)];
        return !boxes_meet(box[0], box[1], mlo, mhi) || test_triangle(a, b, d, len, k, hits) != HitTest::kUnsure;
      })) {
    std::sort(hits.begin(), hits.end(), by_hit);
    return true;
  }
  hits.clear();
  int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[stack[--top]];
    const double pad = 1e-9 * (len + std::fabs(nd.hi.x - nd.lo.x) + std::fabs(nd.hi.y - nd.lo.y) + std::fabs(nd.hi.z - nd.lo.z));
    if (!segment_meets_box(a, d, nd.lo, nd.hi, pad)) continue;
    if (!nd.leaf()) {
      stack[top++] = nd.first;
      stack[top++] = int32_t(&nd - nodes_.data()) + 1;
      continue;
    }
    for (int32_t k = nd.first; k < nd.first + nd.count; ++k)
      if (test_triangle(a, b, d, len, k, hits) == HitTest::kUnsure) return false;
  }
  std::sort(hits.begin(), hits.end(), by_hit);
  return true;
}

double TriangleBvh::clearance(const Vec3d& p) const { return 1e-10 * std::max(scale_, max_abs(p)); }

bool TriangleBvh::clear_of_surface(const Vec3d& p) const {
  const double r = clearance(p);
  return every_slot_near(p - Vec3d{r, r, r}, p + Vec3d{r, r, r}, [&](int32_t k) { return clear_of_slot(p, k, r); });
}

int TriangleBvh::side_of_plane(int32_t k, const Vec3d& p) const {
  // orient3d_sign's filter (geometry/exact_orientation.hpp) evaluated as n·w, n = u × v
  // stored: the same differences, products, one difference, products with w and two sums,
  // each monomial through the same 8 roundings, so the same bound C·P holds with the
  // permanent P = Σ |w_k|(|u_i v_j| + |u_j v_i|), and the same range guard. Within the bound
  // (or out of range) orient3d_sign decides: the exact sign either way.
  const PlanePermanent& pp = permanents_[size_t(k)];
  const auto& c = corners_[size_t(k)];
  const Vec3d w = p - c[0];
  bool in_range = pp.in_range;
  for (const double x : {w.x, w.y, w.z}) in_range &= orient3d_filter_in_range(x);
  if (in_range) {
    const Vec3d& n = planes_[size_t(k)].n;
    const double det = n.x * w.x + n.y * w.y + n.z * w.z;
    const double permanent = pp.parts.x * std::fabs(w.x) + pp.parts.y * std::fabs(w.y) + pp.parts.z * std::fabs(w.z);
    const double bound = kOrient3dFilterC * permanent;
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return orient3d_sign(c[0], c[1], c[2], p);
}

std::optional<int> TriangleBvh::certified_crossings(const Vec3d& a, const Vec3d& b) const {
  // Every triangle within r of an endpoint is examined (their clearance), and every
  // triangle that can meet the segment lies in a leaf whose box meets the segment's box.
  const double ra = clearance(a), rb = clearance(b), r = std::max(ra, rb);
  const Vec3d slo{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
  const Vec3d shi{std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
  const Vec3d wlo = slo - Vec3d{r, r, r}, whi = shi + Vec3d{r, r, r};
  int count = 0;
  const bool certain = every_slot_near(wlo, whi, [&](int32_t k) {
    const auto& box = boxes_[size_t(k)];
    // A triangle box apart from [wlo, whi] along an axis is apart from a and b widened by
    // their clearances (fl(a + ra) ≤ fl(shi + r): rounding is monotone), so both
    // clear_of_slot tests below would pass by their box test, and the box misses [slo, shi]:
    // the same answer, one box test in place of three.
    if (!boxes_meet(box[0], box[1], wlo, whi)) return true;
    if (!clear_of_slot(a, k, ra) || !clear_of_slot(b, k, rb)) return false;
    if (!boxes_meet(box[0], box[1], slo, shi)) return true;
    const auto& c = corners_[k];
    // Which side of the triangle's plane each endpoint lies (+1: the front).
    const int sa = side_of_plane(k, a), sb = side_of_plane(k, b);
    if (sa == 0 || sb == 0) return false;  // an endpoint on the plane
    if (sa == sb) return true;
    // The segment crosses the plane: inside the triangle exactly when the line through it
    // passes every edge on the same side.
    const int e0 = orient3d_sign(a, b, c[0], c[1]), e1 = orient3d_sign(a, b, c[1], c[2]), e2 = orient3d_sign(a, b, c[2], c[0]);
    if ((e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0)) {
      count += sa > 0 ? 1 : -1;
      return true;
    }
    return e0 * e1 < 0 || e1 * e2 < 0 || e2 * e0 < 0;  // misses; else through an edge or a vertex
  });
  if (!certain) return std::nullopt;
  return count;
}

}  // namespace certimesh
