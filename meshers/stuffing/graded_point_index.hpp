// PointIndex: a set of lattice points (or cube keys) with dense ids, for the graded mesher.
//
// The keys live in one vector in insertion order (their ids 0, 1, 2, ...); an
// open-addressing table with linear probing maps a key to its id. A slot is 16 bytes: the
// key packed into one 64-bit word (21 bits per coordinate, the range of every lattice this
// mesher builds) and the id + 1 (0: empty), so a probe compares keys without reading the
// key vector: one cache miss per look-up, not two. A key outside the packed range switches
// the table to hash tags checked against the key vector (any integers, slower). No per-key
// heap node, iteration in insertion order (deterministic whatever the hash), and ids that
// never change: arrays indexed by id hold a key's data (ProbeValues' values, the background
// grid's vertex ids).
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
    uint64_t w = 0;
    if (!word(p, &w)) return -1;  // packed table: every key packs, p does not
    for (uint64_t i = home(w);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.id1 == 0) return -1;
      if (s.word == w && (packed_ || keys_[s.id1 - 1] == p)) return int32_t(s.id1 - 1);
    }
  }
  bool contains(const Vec3i& p) const { return find(p) >= 0; }
  // Starts loading the table slot find(p) reads first: a caller with several independent
  // look-ups prefetches them all, then finds, so their cache misses overlap. Always inlined:
  // GCC 12's interprocedural analysis takes a call whose only effect is a prefetch for one
  // without effect and deletes it (no prefetch reached the binary).
  [[gnu::always_inline]] void prefetch(const Vec3i& p) const {
    uint64_t w = 0;
    if (!slots_.empty() && word(p, &w)) __builtin_prefetch(&slots_[home(w)]);
  }
  size_t count(const Vec3i& p) const { return contains(p) ? 1 : 0; }
  // (id of p, whether p was new).
  std::pair<int32_t, bool> insert(const Vec3i& p) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow(slots_.empty() ? 64 : 2 * slots_.size());
    uint64_t w = 0;
    if (!word(p, &w)) {
      unpack();
      word(p, &w);
    }
    uint64_t i = home(w);
    for (;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.id1 == 0) break;
      if (s.word == w && (packed_ || keys_[s.id1 - 1] == p)) return {int32_t(s.id1 - 1), false};
    }
    return {append(p, w, i), true};
  }
  // insert() of each key in order, prefetching the table slot of a key a few ahead: a batch
  // of keys scattered over a large table waits on memory once per key otherwise. ids
  // (optional) receives each key's id, so a caller reads the keys' data without finding
  // them again.
  void insert_all(const std::vector<Vec3i>& keys, std::vector<int32_t>* ids = nullptr);

  void reserve(size_t n);
  void clear();
  size_t size() const { return keys_.size(); }
  bool empty() const { return keys_.empty(); }
  const Vec3i& operator[](size_t id) const { return keys_[id]; }
  const std::vector<Vec3i>& keys() const { return keys_; }
  const_iterator begin() const { return keys_.begin(); }
  const_iterator end() const { return keys_.end(); }
  // Bytes held (keys and table), for memory estimates.
  size_t bytes() const { return keys_.capacity() * sizeof(Vec3i) + slots_.capacity() * sizeof(Slot); }

 private:
  struct Slot {
    uint64_t word = 0;  // the packed key, or (unpacked table) its hash
    uint32_t id1 = 0;   // id + 1; 0: empty
  };
  static constexpr uint64_t kMul = 0x9E3779B97F4A7C15ull;  // Fibonacci hashing: the product's top bits
  static constexpr int64_t kPackHalf = int64_t(1) << 20;   // packed coordinates: [−2^20, 2^20)
  static bool packs(int64_t c) { return c >= -kPackHalf && c < kPackHalf; }
  static uint64_t hash(const Vec3i& p) {
    uint64_t h = uint64_t(p.x) * 0x9E3779B97F4A7C15ull ^ uint64_t(p.y) * 0xC2B2AE3D27D4EB4Full ^ uint64_t(p.z) * 0x165667B19E3779F9ull;
    h ^= h >> 31;
    return h * 0xD6E8FEB86659FD93ull;
  }
  // The slot word of p; false when the table is packed and p does not pack.
  bool word(const Vec3i& p, uint64_t* w) const {
    if (!packed_) {
      *w = hash(p);
      return true;
    }
    if (!packs(p.x) || !packs(p.y) || !packs(p.z)) return false;
    *w = uint64_t(p.x + kPackHalf) | uint64_t(p.y + kPackHalf) << 21 | uint64_t(p.z + kPackHalf) << 42;
    return true;
  }
  // The first slot to probe for word w. Packed: the 4×4×4 block of keys around the key
  // shares a run of 64 slots (its place in the block after a hashed start), so keys that
  // are near in space are near in the table and a pass in spatial order stays in cache.
  uint64_t home(uint64_t w) const {
    if (!packed_) return w * kMul >> shift_;
    constexpr uint64_t kLow = 3 | 3 << 21 | uint64_t(3) << 42;
    const uint64_t local = (w & 3) | (w >> 19 & 12) | (w >> 38 & 48);
    return (((w & ~kLow) * kMul >> shift_) + local) & mask_;
  }
  int32_t append(const Vec3i& p, uint64_t w, uint64_t slot);
  void grow(size_t capacity);
  void unpack();  // to hash words, for a key that does not pack

  std::vector<Vec3i> keys_;
  std::vector<Slot> slots_;  // power-of-two size, at most half full
  uint64_t mask_ = 0;
  int shift_ = 64;
  bool packed_ = true;
};

}  // namespace certimesh::stuffing
