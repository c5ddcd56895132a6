#include "meshers/stuffing/surface_graded_classes.hpp"

#include "cases/surface_patches.hpp"

namespace certimesh::stuffing {
namespace {

// The star as written (translated to its first vertex): equal raw keys, equal matches.
std::vector<int64_t> raw_key(const cases::WholeClass& w) {
  std::vector<int64_t> raw;
  for (int k = 0; k < 4; ++k) {
    const Vec3i d = w.v[size_t(k)] - w.v[0];
    raw.insert(raw.end(), {d.x, d.y, d.z, int64_t(w.warps[size_t(k)].size())});
    for (const auto& wp : w.warps[size_t(k)]) raw.insert(raw.end(), {wp.D.x, wp.D.y, wp.D.z, wp.scale_num, wp.scale_den});
  }
  return raw;
}

}  // namespace

SchemeClassMap::SchemeClassMap(const cases::Scheme& s) {
  for (size_t c = 0; c < s.whole.size(); ++c) {
    Match m;
    m.cls = int(c);
    by_key_.emplace(cases::whole_class_key(s.whole[c], &m.vertex), m);  // the first class of a key wins
  }
}

SchemeClassMap::Match SchemeClassMap::match(const cases::WholeClass& star) const {
  const std::vector<int64_t> raw = raw_key(star);
  const auto memo = by_raw_.find(raw);
  if (memo != by_raw_.end()) return memo->second;
  std::array<int, 4> order{};
  const auto key = cases::whole_class_key(star, &order);
  Match m;
  const auto it = by_key_.find(key);
  if (it != by_key_.end()) {
    // Key vertex k is class vertex it->second.vertex[k] and the star's vertex order[k].
    m.cls = it->second.cls;
    for (int k = 0; k < 4; ++k) m.vertex[size_t(it->second.vertex[size_t(k)])] = order[size_t(k)];
  }
  by_raw_.emplace(raw, m);
  return m;
}

}  // namespace certimesh::stuffing
