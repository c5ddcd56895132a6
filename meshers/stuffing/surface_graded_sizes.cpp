#include "meshers/stuffing/surface_graded_sizes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace certimesh::stuffing {

double SurfaceSizes::ratio() const {
  if (levels.empty()) return 0;
  return levels.back().mean_longest_edge / levels.front().mean_longest_edge;
}

SurfaceSizes surface_sizes(const SurfaceGradedParts& p) {
  if (p.boundary_tet.size() != p.mesh.boundary.size() || p.source.size() != p.mesh.tets.size())
    throw std::logic_error("surface_sizes: parts without the boundary's source tetrahedra");
  SurfaceSizes r;
  std::map<int, SurfaceSizeLevel> by_level;
  bool first = true;
  for (size_t b = 0; b < p.mesh.boundary.size(); ++b) {
    const auto& t = p.mesh.boundary[b];
    const Vec3d a = p.mesh.vertices[size_t(t[0])], c = p.mesh.vertices[size_t(t[1])], d = p.mesh.vertices[size_t(t[2])];
    const Vec3d e1 = c - a, e2 = d - c, e3 = a - d;
    const double longest = std::sqrt(std::max({dot(e1, e1), dot(e2, e2), dot(e3, e3)}));
    const Vec3d n = cross(e1, d - a);
    const int level = p.grid.level[size_t(p.source[size_t(p.boundary_tet[b])])];
    SurfaceSizeLevel& l = by_level[level];
    l.level = level;
    ++l.triangles;
    l.mean_longest_edge += longest;
    l.mean_area += 0.5 * std::sqrt(dot(n, n));
    r.min_longest_edge = first ? longest : std::min(r.min_longest_edge, longest);
    r.max_longest_edge = first ? longest : std::max(r.max_longest_edge, longest);
    first = false;
  }
  for (auto& [level, l] : by_level) {
    l.mean_longest_edge /= double(l.triangles);
    l.mean_area /= double(l.triangles);
    r.levels.push_back(l);
  }
  return r;
}

}  // namespace certimesh::stuffing
