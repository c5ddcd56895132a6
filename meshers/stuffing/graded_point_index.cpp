#include "meshers/stuffing/graded_point_index.hpp"

#include <bit>
#include <stdexcept>

namespace certimesh::stuffing {

int32_t PointIndex::append(const Vec3i& p, uint64_t w, uint64_t slot) {
  if (keys_.size() >= size_t(INT32_MAX)) throw std::length_error("PointIndex: more than 2^31 - 1 keys");
  keys_.push_back(p);
  slots_[slot] = {w, uint32_t(keys_.size())};
  return int32_t(keys_.size() - 1);
}

void PointIndex::insert_all(const std::vector<Vec3i>& keys, std::vector<int32_t>* ids) {
  constexpr size_t kAhead = 8;
  if (ids) ids->resize(keys.size());
  for (size_t k = 0; k < keys.size(); ++k) {
    if (k + kAhead < keys.size()) prefetch(keys[k + kAhead]);
    const int32_t id = insert(keys[k]).first;
    if (ids) (*ids)[k] = id;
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
  shift_ = 64;
  packed_ = true;
}

void PointIndex::grow(size_t capacity) {
  slots_.assign(capacity, Slot{});
  mask_ = capacity - 1;
  shift_ = 64 - std::countr_zero(capacity);
  for (size_t id = 0; id < keys_.size(); ++id) {
    uint64_t w = 0;
    word(keys_[id], &w);
    uint64_t i = home(w);
    while (slots_[i].id1 != 0) i = (i + 1) & mask_;
    slots_[i] = {w, uint32_t(id + 1)};
  }
}

void PointIndex::unpack() {
  packed_ = false;
  grow(slots_.size());
}

}  // namespace certimesh::stuffing
