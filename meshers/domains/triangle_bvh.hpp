// TriangleBvh: a bounding-volume hierarchy over a triangle surface, for closest-point and
// segment queries and exactly certified crossing counts (the triangle-surface cut function)
// and as the node tree of the fast winding number. Built by median splits on the longest axis of the centroids' box, with
// ties broken by triangle index, so the tree is a function of the input alone.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/vec3.hpp"

namespace certimesh {

class TriangleBvh {
 public:
  static constexpr int kLeafSize = 8;
  struct Node {
    Vec3d lo, hi;       // box of the node's triangles
    int32_t first = 0;  // leaf: first slot in order(); inner: index of the right child
    int32_t count = 0;  // leaf: number of triangles (> 0); inner: 0 (left child = this + 1)
    bool leaf() const { return count > 0; }
  };
  struct Closest {
    double distance_sq = 0;
    int32_t triangle = -1;
    Vec3d point;
  };
  // A crossing of segment a→b with a triangle's interior. `entering` is true when the
  // segment passes from the triangle's front (the side its normal points to) to its back,
  // where the winding number of a consistently oriented surface increases by one.
  struct Hit {
    double t;
    int32_t triangle;
    bool entering;
  };

  TriangleBvh() = default;
  TriangleBvh(const std::vector<Vec3d>& vertices, const std::vector<std::array<int32_t, 3>>& triangles);

  const std::vector<Node>& nodes() const { return nodes_; }
  // Triangle ids in leaf order: a leaf holds order()[first .. first + count).
  const std::vector<int32_t>& order() const { return order_; }
  // The corners of the triangle in leaf slot k (a copy, in leaf order, for locality).
  const std::array<Vec3d, 3>& corners(int32_t slot) const { return corners_[slot]; }

  // The nearest point of the surface to p (triangle −1 if there are no triangles).
  Closest closest(const Vec3d& p) const;
  // Every crossing of the open segment a→b with a triangle, sorted by t then triangle.
  // Returns false (and an unspecified `hits`) when some crossing is too close to call in
  // double precision: the segment grazes an edge, a vertex or a triangle's plane, or an
  // endpoint lies on a triangle.
  bool segment_hits(const Vec3d& a, const Vec3d& b, std::vector<Hit>& hits) const;

  // Sign queries of the triangle-surface cut function (its winding number counted along
  // lattice edges instead of summed at every point).
  //
  // The signed number of crossings of the closed segment [a, b] with the triangles (+1 where
  // it passes from a triangle's front, the side its normal points to, to its back), when
  // exact orientation predicates prove that it meets every triangle it meets transversally
  // in the interior — no touching of an edge, a vertex or a triangle's plane at an endpoint —
  // and both endpoints are clear of every triangle (clear_of_triangle: far enough that the
  // closest-point distance and the winding number's nearby solid angles are computed
  // reliably there). Otherwise nullopt.
  std::optional<int> certified_crossings(const Vec3d& a, const Vec3d& b) const;
  // Is p clear of every triangle, so that closest(p).distance_sq is surely positive? False
  // when unsure (p within clearance(p) of a triangle, or near a sliver's bounding box).
  bool clear_of_surface(const Vec3d& p) const;
  // orient3d_sign(c0, c1, c2, p) for the corners c of leaf slot k (exact: +1 on the front
  // of the triangle's plane), mostly from the slot's stored normal.
  int side_of_plane(int32_t slot, const Vec3d& p) const;
  // The margin of the two tests above: 1e-10 of the largest coordinate magnitude of the
  // triangles and p, some 10⁵ times the rounding error of a computed closest point.
  double clearance(const Vec3d& p) const;

 private:
  // A triangle while the tree is built: its centroid and id, moved by the median splits.
  struct BuildItem {
    Vec3d c;
    int32_t id;
  };
  // Appends the subtree of items [begin, end) to out (its root first), splitting the work
  // over `threads` threads; the same nodes for any count.
  static void build(std::vector<Node>& out, int32_t begin, int32_t end, std::vector<BuildItem>& items, int threads);
  // Calls slot(k) for every leaf slot whose triangle box meets [lo, hi] (and some near it:
  // see wide_) until it returns false; false when stopped. Every caller tests the slots'
  // own boxes, so the extra slots change nothing but time.
  template <class F>
  bool every_slot_near(const Vec3d& lo, const Vec3d& hi, F&& slot) const;
  std::vector<Node> nodes_;
  // The tree again for every_slot_near, eight children to a node in two cache lines (three
  // binary levels collapsed), their boxes quantized to 16 bits per axis by one monotone map
  // for every coordinate, node's and query's alike (quantum()): where exact boxes meet, the
  // quantized ones meet too, so a walk visits every leaf whose box meets the query box (and
  // some more near it), reading about a third of the nodes of the binary tree's walk. A
  // child c is the wide node child[c] when child[c] ≥ 0, else the leaf wide_leaves_[~child[c]].
  // Quanta are stored less 32768 (signed), the eight children's in a vector: one signed
  // 16-bit comparison tests an axis of all of them.
  static constexpr int kWide = 8;
  using Quanta = int16_t __attribute__((vector_size(2 * kWide)));
  struct alignas(64) WideNode {
    Quanta lo[3], hi[3];  // [axis][child]
    int32_t child[kWide];
  };
  // A leaf: its slots [first, first + count) (count 0: an unused child) and their triangle
  // boxes quantized the same way, slot by slot in the lanes: the walk skips a slot whose
  // quantized box misses the query's, which its exact box misses too.
  static_assert(kLeafSize <= kWide);
  struct alignas(64) WideLeaf {
    Quanta lo[3], hi[3];
    int32_t first, count;
  };
  std::vector<WideNode> wide_;
  std::vector<WideLeaf> wide_leaves_;
  Vec3d quantum_origin_, quantum_scale_;
  // floor((x − origin) · scale) on axis a, clamped to [0, 65535]: nondecreasing in x.
  int32_t quantum(double x, int a) const;
  std::vector<int32_t> order_;
  std::vector<std::array<Vec3d, 3>> corners_;
  // Per leaf slot, what segment_hits computes of each triangle whatever the segment: the
  // normal n = (c1 − c0) × (c2 − c0), |n|, |c1 − c0| and |c2 − c0|.
  struct Plane {
    Vec3d n;
    double n_len, e1_len, e2_len;
  };
  std::vector<Plane> planes_;
  // Per leaf slot, its triangle's box (lo, hi: the corners' exact min and max), which the
  // sign queries read before the corners.
  std::vector<std::array<Vec3d, 2>> boxes_;
  // Per leaf slot, for side_of_plane: per component of n, |u_i v_j| + |u_j v_i| (u = c1 − c0,
  // v = c2 − c0, the products of that component's two terms), and whether every nonzero
  // component of u and v lies in orient3d_sign's range [2^-320, 2^320].
  struct PlanePermanent {
    Vec3d parts;
    bool in_range;
  };
  std::vector<PlanePermanent> permanents_;
  // clear_of_triangle(p, corners(k), r), its box test on boxes_.
  bool clear_of_slot(const Vec3d& p, int32_t k, double r) const;
  double scale_ = 0;   // the largest |coordinate| of a corner
  double extent_ = 0;  // the root box's |Δx| + |Δy| + |Δz|, at least any node's
  enum class HitTest { kMissed, kHit, kUnsure };
  // segment_hits' test of the triangle in leaf slot k (d = b − a, len = |d|); a hit is
  // appended to hits.
  HitTest test_triangle(const Vec3d& a, const Vec3d& b, const Vec3d& d, double len, int32_t k, std::vector<Hit>& hits) const;
};

// Is p farther than 2r from triangle c — outside its bounding box widened by r, or farther
// than 2r from its plane by a floating-point estimate accurate to far better than r — so
// that a closest point computed on c (within rounding of c) cannot be p? A sliver (sine of
// its angle at c[0] below 1e-3) has no reliable plane estimate: only the box decides.
bool clear_of_triangle(const Vec3d& p, const std::array<Vec3d, 3>& c, double r);

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection §5.1.5).
Vec3d closest_point_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c);

}  // namespace certimesh
