// LatticeGrid: the BCC lattice points of a box, stored densely by parity.
//
// The box is [lo, lo + 2(n−1)] in doubled coordinates with lo even. Even points are
// lo + 2(x,y,z); odd points are lo + (1,1,1) + 2(x,y,z); both sub-grids have n.x·n.y·n.z
// slots (the last odd layer lies beyond the box and is never used). Neighbour and edge
// lookups are constant index offsets, so hot loops never touch coordinates. Points whose
// sub-grid coordinates are within `kMargin` of the border are never expanded, so every
// neighbour of a processed point exists.
//
// The cut-point and warping steps (cut_points.cpp, warping.cpp) are written once over a
// lattice *topology*: LatticeGrid (dense, uniform mesher) and SparseLattice (the graded
// background grid's vertices and edges) both provide
//   size(), degree(i), neighbor_at(i, k), edge_at(i, k, &owner), color_at(i, k),
//   length_at(i, k), odd_end_at(i, k), world(i), lookup(p), for_each_in_order(fn)
// where k runs over i's incident edges in tie-break order (the uniform grid: k is the
// bcc::kDirections index).
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/bcc_lattice.hpp"

namespace certimesh::stuffing {

class LatticeGrid {
 public:
  static constexpr int kMargin = 2;

  LatticeGrid() = default;
  LatticeGrid(const Vec3i& lo_even, const Vec3i& n, const Vec3d& origin, double h);

  int64_t size() const { return 2 * per_parity_; }
  int64_t edge_count() const { return size() * bcc::kOwnedDirections; }
  const Vec3i& lo() const { return lo_; }
  const Vec3i& dims() const { return n_; }
  double h() const { return h_; }
  const Vec3d& origin() const { return origin_; }

  bool contains(const Vec3i& p) const;          // lattice point with a slot in the grid
  bool interior(const Vec3i& p) const;          // ... and at least kMargin from the border
  int64_t index(const Vec3i& p) const;          // requires contains(p)
  Vec3i coords(int64_t idx) const;
  int parity(int64_t idx) const { return idx >= per_parity_ ? 1 : 0; }
  Vec3d world(const Vec3i& p) const { return {origin_.x + 0.5 * h_ * double(p.x), origin_.y + 0.5 * h_ * double(p.y), origin_.z + 0.5 * h_ * double(p.z)}; }
  Vec3d world(int64_t idx) const { return world(coords(idx)); }

  // Index of the neighbour of idx in direction d (bcc::kDirections), idx interior.
  int64_t neighbor(int64_t idx, int d) const { return idx + delta_[parity(idx)][d]; }
  // Edge id of the grid edge from idx in direction d, and whether idx owns it (the cut
  // point's stored fraction is measured from the owner).
  int64_t edge(int64_t idx, int d, bool* owner) const {
    if ((d & 1) == 0) {
      *owner = true;
      return idx * bcc::kOwnedDirections + d / 2;
    }
    *owner = false;
    return neighbor(idx, d) * bcc::kOwnedDirections + (d ^ 1) / 2;
  }
  // For the BCC tetrahedron (even anchor, orientation o): index offsets of its 4 vertices
  // from the anchor, and for each of its 6 edges the owning vertex and owned slot.
  struct TetLookup {
    std::array<int64_t, 4> vertex;
    std::array<uint8_t, 6> edge_owner;  // tetrahedron vertex 0..3
    std::array<uint8_t, 6> edge_slot;   // owned direction slot 0..6
    std::array<bool, 6> owner_is_first; // owner is kTetEdgeVertices[e][0]
  };
  const TetLookup& tet(int o) const { return tets_[o]; }
  // Even anchors whose 12 tetrahedra lie in the grid's interior, in index order.
  bool anchor_ok(int64_t even_idx) const;

  // --- the lattice-topology interface (see the top of this file) ---
  static constexpr int degree(int64_t) { return 14; }
  int64_t neighbor_at(int64_t i, int d) const { return neighbor(i, d); }
  int64_t edge_at(int64_t i, int d, bool* owner) const { return edge(i, d, owner); }
  static constexpr int color_at(int64_t, int d) { return d >= 6 ? 1 : 0; }  // 0 black, 1 red
  double length_at(int64_t, int d) const { return d >= 6 ? red_len_ : h_; }
  bool odd_end_at(int64_t i, int) const { return parity(i) == 1; }
  int64_t lookup(const Vec3i& p) const { return contains(p) ? index(p) : -1; }
  // Every slot by ascending doubled z, then y, then x (the default warping order).
  template <class F>
  void for_each_in_order(F&& fn) const {
    for (int64_t kz = 0; kz < 2 * n_.z; ++kz) {
      const int64_t par = kz & 1, z = kz >> 1;
      for (int64_t y = 0; y < n_.y; ++y)
        for (int64_t x = 0; x < n_.x; ++x) fn(par * per_parity_ + (z * n_.y + y) * n_.x + x);
    }
  }

 private:
  Vec3i lo_{}, n_{};
  Vec3d origin_{};
  double h_ = 1, red_len_ = std::sqrt(3.0) / 2;
  int64_t per_parity_ = 0;
  std::array<std::array<int64_t, 14>, 2> delta_{};
  std::array<TetLookup, 12> tets_{};
};

// SparseLattice: an arbitrary set of lattice points (doubled coordinates, any integers) and
// the edges between them, e.g. the graded background grid. Points are indexed in the
// default warping order (ascending z, then y, then x); each point's incident edges are
// sorted by the bcc::kDirections index of their direction (longer edges of the same
// direction after shorter ones; directions that are no BCC direction, the blue edges,
// last). An edge along BCC direction d is owned by the endpoint it leaves in an even
// direction, as on the uniform grid, so both meshers measure a cut from the same end.
class SparseLattice {
 public:
  // 12 bytes: the adjacency is the lattice's largest array (most of its construction time is
  // writing it), so the small fields share one word.
  struct Edge {
    static constexpr int32_t kMaxSpan = (1 << 23) - 1;
    Edge() = default;
    // span ≤ kMaxSpan (make_edge checks), dir in [−1, 13].
    Edge(int32_t to_, int32_t id_, unsigned color_, bool owner_, bool odd_end_, int dir_, int32_t span_)
        : to(to_), id(id_), color(color_ & 3u), owner(owner_), odd_end(odd_end_), dir(dir_), span(uint32_t(span_) & uint32_t(kMaxSpan)) {}
    int32_t to;
    int32_t id;
    uint32_t color : 2;   // 0 black (axis), 1 red (body diagonal), 2 blue (face diagonal)
    bool owner : 1;
    bool odd_end : 1;     // red: this end is the centre of the octant (the Z³+(½,½,½) role)
    int32_t dir : 5;      // bcc::kDirections index of the unit direction, −1 for blue
    uint32_t span : 23;   // the largest |coordinate difference| (doubled units): the length's scale
  };
  static_assert(sizeof(Edge) == 12);
  // An edge's world length (from its colour and span, always computed the same way).
  double length(const Edge& e) const {
    const int32_t span = int32_t(e.span);
    return e.color == 0 ? h_ * double(span / 2) + (span % 2 ? h_ * 0.5 : 0.0) : (e.color == 1 ? red_len_ : blue_len_) * double(span);
  }
  SparseLattice() = default;
  // `points`: unique, sorted by (z, y, x). `edges`: index pairs, duplicates allowed.
  SparseLattice(std::vector<Vec3i> points, std::vector<std::pair<int32_t, int32_t>> edges, const Vec3d& origin, double h);
  // base with more points, none of them on an edge: `points` (unique, sorted by (z, y, x))
  // holds every point of base; the edges and their ids are base's.
  SparseLattice(const SparseLattice& base, std::vector<Vec3i> points);
  // At most one edge per BCC direction and point, the shortest (e.g. the graded mesher's
  // leaf lattice): neighbour[i][d] is the point at coords(i) + bcc::kDirections[d], or −1,
  // symmetric. The pair constructor's lattice for these edges, ids included, without its
  // bucketing and sorts: each point's edges are already in direction order.
  SparseLattice(std::vector<Vec3i> points, const std::vector<std::array<int32_t, 14>>& neighbour, const Vec3d& origin, double h);

  int64_t size() const { return int64_t(points_.size()); }
  int64_t edge_count() const { return edge_count_; }
  const Vec3i& coords(int64_t i) const { return points_[size_t(i)]; }
  double h() const { return h_; }
  const Vec3d& origin() const { return origin_; }
  Vec3d world(const Vec3i& p) const { return {origin_.x + 0.5 * h_ * double(p.x), origin_.y + 0.5 * h_ * double(p.y), origin_.z + 0.5 * h_ * double(p.z)}; }
  Vec3d world(int64_t i) const { return world(coords(i)); }
  int64_t lookup(const Vec3i& p) const;  // −1 when p is not a point
  // The edge between i and j, or nullptr.
  const Edge* find_edge(int64_t i, int64_t j) const;
  // All edges of i, in tie-break order.
  const Edge* edges_begin(int64_t i) const { return adj_.data() + first_[size_t(i)]; }
  const Edge* edges_end(int64_t i) const { return adj_.data() + first_[size_t(i) + 1]; }

  // --- the lattice-topology interface ---
  int degree(int64_t i) const { return int(first_[size_t(i) + 1] - first_[size_t(i)]); }
  int64_t neighbor_at(int64_t i, int k) const { return edges_begin(i)[k].to; }
  int64_t edge_at(int64_t i, int k, bool* owner) const {
    const Edge& e = edges_begin(i)[k];
    *owner = e.owner;
    return e.id;
  }
  int color_at(int64_t i, int k) const { return int(edges_begin(i)[k].color); }
  double length_at(int64_t i, int k) const { return length(edges_begin(i)[k]); }
  bool odd_end_at(int64_t i, int k) const { return edges_begin(i)[k].odd_end; }
  template <class F>
  void for_each_in_order(F&& fn) const {
    for (int64_t i = 0; i < size(); ++i) fn(i);
  }

 private:
  void sort_edges();  // each point's edges in tie-break order
  Edge make_edge(int32_t i, int32_t j, int32_t id) const;  // the edge from i to j
  std::vector<Vec3i> points_;
  std::vector<int64_t> first_{0};
  std::vector<Edge> adj_;
  int64_t edge_count_ = 0;
  Vec3d origin_{};
  double h_ = 1, red_len_ = 0, blue_len_ = 0;
};

// The world box [lo, hi] snapped outward to the lattice's even points, in doubled
// coordinates (lattice point (0,0,0) at `origin`, spacing h): the region a uniform grid
// covers and a double-sided mesh fills. InputError if it does not fit a lattice.
std::pair<Vec3i, Vec3i> snapped_box(const Vec3d& lo, const Vec3d& hi, const Vec3d& origin, double h);

// Lexicographic (z, y, x): the default warping order.
constexpr bool zyx_less(const Vec3i& a, const Vec3i& b) {
  if (a.z != b.z) return a.z < b.z;
  if (a.y != b.y) return a.y < b.y;
  return a.x < b.x;
}
struct ZyxLess {
  bool operator()(const Vec3i& a, const Vec3i& b) const { return zyx_less(a, b); }
};

}  // namespace certimesh::stuffing
