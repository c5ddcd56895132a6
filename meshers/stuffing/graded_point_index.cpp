#include "meshers/stuffing/graded_point_index.hpp"

#include <stdexcept>

namespace certimesh::stuffing {

std::pair<int32_t, bool> PointIndex::insert(const Vec3i& p) {
  if (2 * (keys_.size() + 1) > slots_.size()) grow(slots_.empty() ? 64 : 2 * slots_.size());
  const uint64_t h = hash(p);
  const uint64_t tag = h & kTagMask;
  uint64_t i = h & mask_;
  for (;; i = (i + 1) & mask_) {
    const uint64_t s = slots_[i];
    if (s == 0) break;
    if ((s & kTagMask) == tag && keys_[(s & kIdMask) - 1] == p) return {int32_t((s & kIdMask) - 1), false};
  }
  if (keys_.size() >= size_t(INT32_MAX)) throw std::length_error("PointIndex: more than 2^31 - 1 keys");
  keys_.push_back(p);
  slots_[i] = tag | uint64_t(keys_.size());
  return {int32_t(keys_.size() - 1), true};
}

void PointIndex::insert_all(const std::vector<Vec3i>& keys) {
  constexpr size_t kAhead = 8;
  for (size_t k = 0; k < keys.size(); ++k) {
    if (k + kAhead < keys.size() && !slots_.empty()) __builtin_prefetch(&slots_[hash(keys[k + kAhead]) & mask_]);
    insert(keys[k]);
  }
}

void PointIndex::reserve(size_t n) {
  keys_.reserve(n);
  size_t capacity = 64;
  while (capacity < 2 * n) capacity *= 2;
  if (capacity > slots_.size()) grow(capacity);
}

void PointIndex::clear() {
  keys_.clear();
  slots_.clear();
  mask_ = 0;
}

void PointIndex::place(uint64_t slot, uint64_t h) {
  for (uint64_t i = h & mask_;; i = (i + 1) & mask_)
    if (slots_[i] == 0) {
      slots_[i] = slot;
      return;
    }
}

void PointIndex::grow(size_t capacity) {
  slots_.assign(capacity, 0);
  mask_ = capacity - 1;
  for (size_t id = 0; id < keys_.size(); ++id) {
    const uint64_t h = hash(keys_[id]);
    place((h & kTagMask) | uint64_t(id + 1), h);
  }
}

}  // namespace certimesh::stuffing
