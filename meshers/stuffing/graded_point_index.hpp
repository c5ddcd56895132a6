// PointIndex: a set of lattice points (or cube keys) with dense ids, for the graded mesher.
//
// The keys live in one vector in insertion order (their ids 0, 1, 2, ...); an
// open-addressing table with linear probing maps a key to its id. A slot is one 64-bit word:
// the id + 1 in the low half (0: empty) and the key's hash in the high half, so a probe
// rarely reads a key it does not match. No per-key heap node, iteration in insertion order
// (deterministic whatever the hash), and ids that never change: arrays indexed by id hold a
// key's data (ProbeValues' values, the background grid's vertex ids).
#pragma once
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

#include "geometry/vec3.hpp"

namespace certimesh::stuffing {

class PointIndex {
 public:
  using const_iterator = std::vector<Vec3i>::const_iterator;

  PointIndex() = default;
  PointIndex(std::initializer_list<Vec3i> keys) : PointIndex(keys.begin(), keys.end()) {}
  template <class It>
  PointIndex(It begin, It end) {
    for (; begin != end; ++begin) insert(*begin);
  }

  // The id of p, or −1.
  int32_t find(const Vec3i& p) const {
    if (slots_.empty()) return -1;
    const uint64_t h = hash(p);
    const uint64_t tag = h & kTagMask;
    for (uint64_t i = h & mask_;; i = (i + 1) & mask_) {
      const uint64_t s = slots_[i];
      if (s == 0) return -1;
      if ((s & kTagMask) == tag && keys_[(s & kIdMask) - 1] == p) return int32_t((s & kIdMask) - 1);
    }
  }
  bool contains(const Vec3i& p) const { return find(p) >= 0; }
  size_t count(const Vec3i& p) const { return contains(p) ? 1 : 0; }
  // (id of p, whether p was new).
  std::pair<int32_t, bool> insert(const Vec3i& p);
  // insert() of each key in order, prefetching the table slot of a key a few ahead: a batch
  // of keys scattered over a large table waits on memory once per key otherwise.
  void insert_all(const std::vector<Vec3i>& keys);

  void reserve(size_t n);
  void clear();
  size_t size() const { return keys_.size(); }
  bool empty() const { return keys_.empty(); }
  const Vec3i& operator[](size_t id) const { return keys_[id]; }
  const std::vector<Vec3i>& keys() const { return keys_; }
  const_iterator begin() const { return keys_.begin(); }
  const_iterator end() const { return keys_.end(); }
  // Bytes held (keys and table), for memory estimates.
  size_t bytes() const { return keys_.capacity() * sizeof(Vec3i) + slots_.capacity() * sizeof(uint64_t); }

  static uint64_t hash(const Vec3i& p) {
    uint64_t h = uint64_t(p.x) * 0x9E3779B97F4A7C15ull ^ uint64_t(p.y) * 0xC2B2AE3D27D4EB4Full ^ uint64_t(p.z) * 0x165667B19E3779F9ull;
    h ^= h >> 31;
    h *= 0xD6E8FEB86659FD93ull;
    return h ^ (h >> 32);
  }

 private:
  static constexpr uint64_t kIdMask = 0xFFFFFFFFull;
  static constexpr uint64_t kTagMask = ~kIdMask;
  void grow(size_t capacity);
  void place(uint64_t slot, uint64_t h);

  std::vector<Vec3i> keys_;
  std::vector<uint64_t> slots_;  // power-of-two size, at most half full
  uint64_t mask_ = 0;
};

}  // namespace certimesh::stuffing
