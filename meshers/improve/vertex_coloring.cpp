#include "meshers/improve/vertex_coloring.hpp"

#include <algorithm>

namespace certimesh::improve {

std::vector<std::vector<int32_t>> color_vertices(const TetComplex& c, const std::vector<int32_t>& vertices) {
  std::vector<int32_t> color(size_t(c.num_vertices()), -1);
  std::vector<std::vector<int32_t>> classes;
  std::vector<int32_t> nbrs;
  std::vector<uint8_t> used;
  for (int32_t v : vertices) {
    c.neighbors(v, nbrs);
    used.assign(classes.size() + 1, 0);
    for (int32_t w : nbrs)
      if (color[size_t(w)] >= 0) used[size_t(color[size_t(w)])] = 1;
    const int32_t k = int32_t(std::find(used.begin(), used.end(), 0) - used.begin());
    color[size_t(v)] = k;
    if (size_t(k) == classes.size()) classes.emplace_back();
    classes[size_t(k)].push_back(v);
  }
  return classes;
}

}  // namespace certimesh::improve
