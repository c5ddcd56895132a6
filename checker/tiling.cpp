#include "checker/tiling.hpp"

#include <algorithm>
#include <functional>

namespace certimesh::check {

std::optional<std::string> tiling_defect(const std::vector<DyadicBox>& boxes, int dims) {
  if (boxes.empty()) return "no leaf";
  for (size_t i = 0; i < boxes.size(); ++i)
    for (int j = 0; j < dims; ++j)
      if (boxes[i].depth[j] > 62 || (boxes[i].index[j] >> boxes[i].depth[j]) != 0) return "leaf " + std::to_string(i) + " lies outside the unit box";
  std::vector<uint32_t> ids(boxes.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = uint32_t(i);
  // Recursion over [begin, end) of ids, all inside the node (depth, index).
  std::optional<std::string> defect;
  const std::function<void(size_t, size_t, DyadicBox)> visit = [&](size_t begin, size_t end, DyadicBox node) {
    if (defect) return;
    if (begin == end) {
      defect = "a gap (no leaf covers a part of the box)";
      return;
    }
    // Split where every leaf here is finer: the children then partition the node, each leaf
    // lies in exactly one (a bisection tree's node is always split so; several levels may
    // merge into one step, which changes nothing).
    unsigned mask = (1u << dims) - 1;
    for (size_t a = begin; a < end; ++a)
      for (int j = 0; j < dims; ++j)
        if (boxes[ids[a]].depth[j] <= node.depth[j]) mask &= ~(1u << j);
    if (mask == 0) {
      if (end - begin == 1) {
        bool equal = true;
        for (int j = 0; j < dims; ++j) equal &= boxes[ids[begin]].depth[j] == node.depth[j];
        if (equal) return;
      }
      defect = "leaf " + std::to_string(ids[begin]) + " and the leaves beside it overlap (or are not a bisection tiling)";
      return;
    }
    // The child of a leaf: the bits below the node's depth in the split dimensions.
    const auto child = [&](uint32_t id) {
      unsigned c = 0;
      for (int j = 0; j < dims; ++j)
        if (mask >> j & 1) c |= unsigned(boxes[id].index[j] >> (boxes[id].depth[j] - node.depth[j] - 1) & 1) << j;
      return c;
    };
    std::sort(ids.begin() + long(begin), ids.begin() + long(end), [&](uint32_t x, uint32_t y) { return child(x) < child(y); });
    size_t a = begin;
    for (unsigned c = 0; c < (1u << dims); ++c) {
      if (c & ~mask) continue;
      size_t b = a;
      while (b < end && child(ids[b]) == c) ++b;
      DyadicBox sub = node;
      for (int j = 0; j < dims; ++j)
        if (mask >> j & 1) {
          ++sub.depth[j];
          sub.index[j] = node.index[j] * 2 + (c >> j & 1);
        }
      visit(a, b, sub);
      if (defect) return;
      a = b;
    }
  };
  visit(0, ids.size(), DyadicBox{});
  return defect;
}

}  // namespace certimesh::check
