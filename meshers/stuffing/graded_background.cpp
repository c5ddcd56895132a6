#include "meshers/stuffing/graded_background.hpp"

#include <stdexcept>

#include "geometry/tet_measures.hpp"

namespace certimesh::stuffing {
namespace {

Vec3i midpoint(const Vec3i& a, const Vec3i& b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2}; }

}  // namespace

std::string_view kind_name(BackgroundKind k) {
  switch (k) {
    case BackgroundKind::BCC: return "BCC";
    case BackgroundKind::Bisected: return "bisected";
    case BackgroundKind::Quadrisected: return "quadrisected";
    case BackgroundKind::HalfPyramid: return "half-pyramid";
  }
  return "?";
}

std::vector<BackgroundTet> background_grid(const GradedOctree& tree) {
  // The vertices: every corner and centre of every octant.
  PointSet V;
  V.reserve(size_t(tree.octant_count()) * 3);
  for (int L = 0; L <= tree.top_level(); ++L)
    for (const Vec3i& K : tree.level(L)) {
      const Vec3i P = GradedOctree::min_corner(L, K);
      const int64_t W = GradedOctree::width(L);
      for (int k = 0; k < 8; ++k) V.insert({P.x + W * (k & 1), P.y + W * ((k >> 1) & 1), P.z + W * ((k >> 2) & 1)});
      V.insert(GradedOctree::centre(L, K));
    }
  std::vector<BackgroundTet> out;
  out.reserve(size_t(tree.octant_count()) * 12);
  const auto emit = [&](Vec3i a, Vec3i b, Vec3i c, Vec3i d, BackgroundKind kind, int L) {
    const int64_t o = orient6(a, b, c, d);
    if (o == 0) throw std::logic_error("graded background: a flat tetrahedron");
    if (o < 0) std::swap(c, d);
    out.push_back({{a, b, c, d}, kind, int8_t(L)});
  };
  constexpr int bc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // a square's corners in cyclic order
  for (int L = 0; L <= tree.top_level(); ++L) {
    const int64_t W = GradedOctree::width(L), half = W / 2;
    for (const Vec3i& K : tree.sorted_level(L)) {
      const Vec3i P = GradedOctree::min_corner(L, K), c = GradedOctree::centre(L, K);
      // o's parent (a virtual one above the roots): its corners and centre.
      const Vec3i PK{K.x >> 1, K.y >> 1, K.z >> 1};
      const Vec3i PP = GradedOctree::min_corner(L + 1, PK);
      const auto parent_vertex = [&](const Vec3i& q) {
        if (q == PP + Vec3i{W, W, W}) return true;
        for (int a = 0; a < 3; ++a)
          if (q[a] != PP[a] && q[a] != PP[a] + 2 * W) return false;
        return true;
      };
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, e = (a + 2) % 3;
        for (int t = 0; t < 2; ++t) {
          Vec3i q[4];
          for (int i = 0; i < 4; ++i) q[i] = P + axis_vector(a, t * W) + axis_vector(b, bc[i][0] * W) + axis_vector(e, bc[i][1] * W);
          const Vec3i d = P + axis_vector(a, t * W) + axis_vector(b, half) + axis_vector(e, half);
          const Vec3i K2 = K + axis_vector(a, t ? 1 : -1);
          // fn(p0, p1, m, m is a vertex) for each edge p0p1 of s, m its midpoint.
          const auto each_edge = [&](auto&& fn) {
            for (int i = 0; i < 4; ++i) {
              const Vec3i m = midpoint(q[i], q[(i + 1) % 4]);
              fn(q[i], q[(i + 1) % 4], m, V.count(m) > 0);
            }
          };
          bool centred = V.count(d) > 0;
          if (!centred && !tree.has(L, K2)) {
            // s lies on a larger octant or on the boundary. With the Weak Balance Condition an
            // edge of s can then have a midpoint vertex only on the boundary of the roots'
            // region; half-pyramids would leave it hanging, so s is fanned from its centre
            // (a new vertex on that boundary) as if the centre were a vertex.
            each_edge([&](const Vec3i&, const Vec3i&, const Vec3i&, bool has_midpoint) { centred |= has_midpoint; });
          }
          if (!centred) {
            if (tree.has(L, K2)) {
              if (t == 0) continue;  // created by the octant on the lower side
              const Vec3i c2 = c + axis_vector(a, W);
              each_edge([&](const Vec3i& p0, const Vec3i& p1, const Vec3i& m, bool has_midpoint) {
                if (!has_midpoint) {
                  emit(p0, p1, c, c2, BackgroundKind::BCC, L);
                } else {
                  emit(p0, m, c, c2, BackgroundKind::Bisected, L);
                  emit(p1, m, c, c2, BackgroundKind::Bisected, L);
                }
              });
            } else {
              int i0 = -1;
              for (int i = 0; i < 4 && i0 < 0; ++i)
                if (parent_vertex(q[i])) i0 = i;
              if (i0 < 0) throw std::logic_error("graded background: no face diagonal adjoins the parent");
              const Vec3i &q0 = q[i0], &q1 = q[(i0 + 1) % 4], &q2 = q[(i0 + 2) % 4], &q3 = q[(i0 + 3) % 4];
              emit(c, q0, q1, q2, BackgroundKind::HalfPyramid, L);
              emit(c, q0, q2, q3, BackgroundKind::HalfPyramid, L);
            }
          } else {
            each_edge([&](const Vec3i& p0, const Vec3i& p1, const Vec3i& m, bool has_midpoint) {
              if (!has_midpoint) {
                emit(p0, p1, d, c, BackgroundKind::Bisected, L);
                return;
              }
              for (const Vec3i* p : {&p0, &p1}) {
                const Vec3i child = 2 * K + Vec3i{((*p).x - P.x) / W, ((*p).y - P.y) / W, ((*p).z - P.z) / W};
                if (!tree.has(L - 1, child)) emit(*p, m, d, c, BackgroundKind::Quadrisected, L);
              }
            });
          }
        }
      }
    }
  }
  return out;
}

}  // namespace certimesh::stuffing
