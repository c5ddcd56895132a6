// How graded the surface of a surface-graded mesh is (issue 17): its boundary triangles
// grouped by the level of the background tetrahedron they were cut from, with each group's
// mean triangle size. The sizing field acts through those levels (black edge 2^level·H), so
// the ratio of the coarsest group's mean longest edge to the finest's is the surface grading
// the field produced — measured on the triangles, not read off the field. Single triangles
// are no measure of it: a cut point near a lattice vertex makes a small triangle at any level.
#pragma once
#include <cstdint>
#include <vector>

#include "meshers/stuffing/surface_graded_stuffer.hpp"

namespace certimesh::stuffing {

struct SurfaceSizeLevel {
  int level = 0;
  int64_t triangles = 0;
  double mean_longest_edge = 0;  // world units
  double mean_area = 0;
};

struct SurfaceSizes {
  std::vector<SurfaceSizeLevel> levels;  // ascending; only levels with boundary triangles
  double min_longest_edge = 0, max_longest_edge = 0;
  // The coarsest level's mean longest edge over the finest's (1 for one level, 0 for none).
  double ratio() const;
};

SurfaceSizes surface_sizes(const SurfaceGradedParts& p);

}  // namespace certimesh::stuffing
