#include "meshers/improve/edge_removal.hpp"

#include <cmath>

#include "geometry/tet_measures.hpp"

namespace certimesh::improve {
namespace {

constexpr int kMaxRingVertices = 16;

Vec3d unit(const Vec3d& v) {
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? (1.0 / l) * v : Vec3d{0, 0, 0};
}

// Outward unit normal of face i of tet t.
Vec3d face_normal(const TetComplex& c, int32_t t, int i) {
  const auto p = c.corners(t);
  const auto& f = kTetFaces[size_t(i)];
  return unit(cross(p[size_t(f[1])] - p[size_t(f[0])], p[size_t(f[2])] - p[size_t(f[0])]));
}

double tet_volume(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& d) { return orient6(a, b, c, d) / 6.0; }

}  // namespace

bool propose_edge_removal(const TetComplex& c, int32_t a, int32_t b, int32_t t, const OpSettings& s, Operation& op) {
  thread_local EdgeRing r;
  if (!c.edge_ring(a, b, t, r)) return false;
  const int m = int(r.tets.size());
  if (m > s.max_ring || (r.closed && m < 3)) return false;
  if (!r.closed && (!s.change_boundary || m < 2)) return false;
  const int n = int(r.ring.size());  // polygon vertices: m (closed) or m + 1 (open)
  if (n > kMaxRingVertices) return false;

  double old_worst = INFINITY;
  for (int32_t q : r.tets) old_worst = std::min(old_worst, tet_quality(c.corners(q), s.bias));
  const double threshold = old_worst + s.min_gain;

  // Whether the ring side (u_x, u_{x+1}) lies on a boundary face with a (resp. b).
  bool side_a[kMaxRingVertices], side_b[kMaxRingVertices];
  for (int x = 0; x < m; ++x) {
    const int32_t q = r.tets[size_t(x)];
    side_a[x] = c.boundary_face(q, c.local_index(q, b));
    side_b[x] = c.boundary_face(q, c.local_index(q, a));
  }
  const auto boundary_side = [&](int x, int y, bool apex_a) {  // x < y
    if (y == x + 1) return apex_a ? side_a[x] : side_b[x];
    if (r.closed && x == 0 && y == n - 1) return apex_a ? side_a[n - 1] : side_b[n - 1];
    return !r.closed && x == 0 && y == n - 1;  // the new boundary triangles a/b u_0 u_m
  };
  Vec3d u[kMaxRingVertices];
  for (int x = 0; x < n; ++x) u[x] = c.position(r.ring[size_t(x)]);
  const Vec3d pa = c.position(a), pb = c.position(b);

  if (!r.closed) {
    // The surface's 2-2 flip: a new boundary edge u_0u_m, where the surface is nearly flat.
    if (c.tet_with_edge(r.ring.front(), r.ring.back()) != kNone) return false;
    const int32_t t0 = r.tets.front(), t1 = r.tets.back();
    const Vec3d normals[4] = {face_normal(c, t0, c.local_index(t0, r.ring[1])),
                              face_normal(c, t1, c.local_index(t1, r.ring[size_t(n - 2)])),
                              unit(cross(u[0] - pa, u[n - 1] - pa)), unit(cross(u[n - 1] - pb, u[0] - pb))};
    const double min_cos = std::cos(s.max_surface_bend_deg * (kPi / 180.0));
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (!(dot(normals[i], normals[j]) >= min_cos)) return false;
  }

  // Triangle (i, j, k), i < j < k, gives tets (a, u_i, u_j, u_k) and (b, u_k, u_j, u_i).
  const auto triangle_quality = [&](int i, int j, int k) {
    const std::array<Vec3d, 4> ta{pa, u[i], u[j], u[k]}, tb{pb, u[k], u[j], u[i]};
    const double qa = tet_quality(ta, s.bias);
    if (!(qa > threshold)) return -double(INFINITY);
    const double qb = tet_quality(tb, s.bias);
    if (!(qb > threshold)) return -double(INFINITY);
    const unsigned ma = (boundary_side(j, k, true) ? 2u : 0u) | (boundary_side(i, k, true) ? 4u : 0u) | (boundary_side(i, j, true) ? 8u : 0u);
    const unsigned mb = (boundary_side(i, j, false) ? 2u : 0u) | (boundary_side(i, k, false) ? 4u : 0u) | (boundary_side(j, k, false) ? 8u : 0u);
    if (!admissible(ta, ma, s.limits) || !admissible(tb, mb, s.limits)) return -double(INFINITY);
    return std::min(qa, qb);
  };
  double best[kMaxRingVertices][kMaxRingVertices];
  int choice[kMaxRingVertices][kMaxRingVertices];
  for (int i = 0; i + 1 < n; ++i) best[i][i + 1] = double(INFINITY);
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int k = i + len;
      double bv = -double(INFINITY);
      int bj = -1;
      for (int j = i + 1; j < k; ++j) {
        double v = std::min(best[i][j], best[j][k]);
        if (!(v > bv)) continue;
        v = std::min(v, triangle_quality(i, j, k));
        if (v > bv) bv = v, bj = j;
      }
      best[i][k] = bv;
      choice[i][k] = bj;
    }
  if (!(best[0][n - 1] > threshold)) return false;

  op = Operation{};
  op.old_tets = r.tets;
  stamp(c, op);
  op.old_worst = old_worst;
  op.new_worst = best[0][n - 1];
  op.boundary_changes = !r.closed;
  int stack[2 * kMaxRingVertices][2];
  int top = 0;
  stack[top][0] = 0, stack[top][1] = n - 1, ++top;
  while (top > 0) {
    --top;
    const int i = stack[top][0], k = stack[top][1];
    if (k - i < 2) continue;
    const int j = choice[i][k];
    op.new_tets.push_back({a, r.ring[size_t(i)], r.ring[size_t(j)], r.ring[size_t(k)]});
    op.new_tets.push_back({b, r.ring[size_t(k)], r.ring[size_t(j)], r.ring[size_t(i)]});
    stack[top][0] = i, stack[top][1] = j, ++top;
    stack[top][0] = j, stack[top][1] = k, ++top;
  }
  if (r.closed) {
    op.kind = m == 3 ? OpKind::Flip32 : m == 4 ? OpKind::Flip44 : OpKind::EdgeRemoval;
  } else {
    op.kind = m == 2 ? OpKind::BoundaryFlip22 : OpKind::BoundaryEdgeRemoval;
    // The mesh gains (or loses) the tet between the old and the new boundary triangles.
    double before = 0, after = 0;
    for (int32_t q : r.tets) {
      const auto p = c.corners(q);
      before += tet_volume(p[0], p[1], p[2], p[3]);
    }
    for (const Tet& T : op.new_tets)
      after += tet_volume(c.position(T[0]), c.position(T[1]), c.position(T[2]), c.position(T[3]));
    op.volume_change = after - before;
  }
  return true;
}

}  // namespace certimesh::improve
