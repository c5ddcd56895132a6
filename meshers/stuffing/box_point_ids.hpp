// BoxPointIds: the ids of lattice points in a box, held in small bricks allocated where
// points are, for ProbeValues. A look-up reads a directory entry and a brick slot — both
// near the previous ones for points near in space, as a cube's probes and a batch's cubes
// are — in place of a hash-table probe, and the table never grows by rehashing.
//
// Only points whose three coordinates have one parity are held (a leaf cube's corners: all
// even; its centre: all odd, in doubled coordinates); the caller indexes every other point,
// and those outside the box, elsewhere. The ids are the caller's: this only stores them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"

namespace certimesh::stuffing {

class BoxPointIds {
 public:
  // Holds the points of lo..hi (inclusive) from now on, none yet; false (holds none) when
  // the box's directory would take more than kMaxBricks entries.
  bool reset(const Vec3i& lo, const Vec3i& hi) {
    dir_.clear();
    slots_.clear();
    for (int a = 0; a < 3; ++a) {
      if (hi[a] < lo[a]) return false;
      lo_[a] = lo[a] & ~int64_t(1);  // even: (p − lo_) / 2 and p's parity in one shift
      cells_[a] = ((hi[a] - lo_[a]) >> 1) + 1;
    }
    const double bricks = double((cells_.x + 3) >> 2) * double((cells_.y + 3) >> 2) * double((cells_.z + 3) >> 2);
    if (bricks > double(kMaxBricks)) return false;
    bx_ = (cells_.x + 3) >> 2;
    bxy_ = bx_ * ((cells_.y + 3) >> 2);
    dir_.assign(size_t(bricks), -1);
    return true;
  }
  // Whether p is one this holds: in the box, its coordinates of one parity.
  bool holds(const Vec3i& p) const {
    if (dir_.empty() || (((p.x ^ p.y) | (p.x ^ p.z)) & 1) != 0) return false;
    for (int a = 0; a < 3; ++a) {
      const int64_t d = p[a] - lo_[a];
      if (d < 0 || (d >> 1) >= cells_[a]) return false;
    }
    return true;
  }
  // p's id, or −1 (p held: holds(p)).
  int32_t find(const Vec3i& p) const {
    const int32_t b = dir_[brick(p)];
    return b < 0 ? -1 : slots_[size_t(b) * kBrickSlots + local(p)];
  }
  // p's id slot (p held), −1 until the caller stores an id; allocates p's brick.
  int32_t& slot(const Vec3i& p) {
    int32_t& b = dir_[brick(p)];
    if (b < 0) b = new_brick();
    return slots_[size_t(b) * kBrickSlots + local(p)];
  }
  // Starts loading p's slot (p held), when its brick exists. Always inlined, as
  // PointIndex::prefetch (GCC would delete the call).
  [[gnu::always_inline]] void prefetch(const Vec3i& p) const {
    const int32_t b = dir_[brick(p)];
    if (b >= 0) __builtin_prefetch(&slots_[size_t(b) * kBrickSlots + local(p)]);
  }

 private:
  // A brick: 4×4×4 cells of two lattice points each (even, odd), 512 bytes.
  static constexpr size_t kBrickSlots = 128;
  static constexpr int64_t kMaxBricks = int64_t(1) << 22;  // a 16 MB directory
  // Out of line: slot() stays small enough to inline in a caller's loop.
  [[gnu::noinline]] int32_t new_brick() {
    slots_.resize(slots_.size() + kBrickSlots, -1);
    return int32_t(slots_.size() / kBrickSlots - 1);
  }
  size_t brick(const Vec3i& p) const {
    const int64_t x = (p.x - lo_.x) >> 3, y = (p.y - lo_.y) >> 3, z = (p.z - lo_.z) >> 3;
    return size_t(x + bx_ * y + bxy_ * z);
  }
  size_t local(const Vec3i& p) const {
    const int64_t x = (p.x - lo_.x) >> 1 & 3, y = (p.y - lo_.y) >> 1 & 3, z = (p.z - lo_.z) >> 1 & 3;
    return size_t(2 * (x | y << 2 | z << 4) + (p.x & 1));
  }
  Vec3i lo_{0, 0, 0}, cells_{0, 0, 0};
  int64_t bx_ = 0, bxy_ = 0;
  std::vector<int32_t> dir_;    // per brick of the box: its number in slots_, or −1
  std::vector<int32_t> slots_;  // kBrickSlots per allocated brick: ids, −1: none
};

}  // namespace certimesh::stuffing
