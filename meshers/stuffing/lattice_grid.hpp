// LatticeGrid: the BCC lattice points of a box, stored densely by parity.
//
// The box is [lo, lo + 2(n−1)] in doubled coordinates with lo even. Even points are
// lo + 2(x,y,z); odd points are lo + (1,1,1) + 2(x,y,z); both sub-grids have n.x·n.y·n.z
// slots (the last odd layer lies beyond the box and is never used). Neighbour and edge
// lookups are constant index offsets, so hot loops never touch coordinates. Points whose
// sub-grid coordinates are within `kMargin` of the border are never expanded, so every
// neighbour of a processed point exists.
#pragma once
#include <array>
#include <cstdint>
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

 private:
  Vec3i lo_{}, n_{};
  Vec3d origin_{};
  double h_ = 1;
  int64_t per_parity_ = 0;
  std::array<std::array<int64_t, 14>, 2> delta_{};
  std::array<TetLookup, 12> tets_{};
};

}  // namespace certimesh::stuffing
