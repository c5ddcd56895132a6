// Optimization-based smoothing of one vertex on the worst-quality objective (Freitag and
// Ollivier-Gooch 1997; Klingner and Shewchuk 2007 §3): the objective is the minimum of the
// biased dihedral qualities (tet_quality.hpp) over the vertex's star — a max-min problem,
// non-smooth where two angles tie. Each step takes the *active set* (the angle functions
// within a small margin of the minimum), the steepest ascent direction of their minimum
// (the point of least norm in the convex hull of their gradients), a step length
// predicted by where the linear model of a non-active function reaches the minimum, and
// halves it until the minimum truly rises.
//
// A boundary vertex moves in the tangent plane of its boundary umbrella (the gradients
// projected onto it) and every trial point is projected back onto the zero-surface
// (surface_projection.hpp); it moves only while its umbrella stays a graph over that plane
// (no boundary triangle turns over), so the boundary keeps its topology and stays embedded.
// Boundary vertices whose boundary link is not one cycle do not move.
//
// The move is accepted only if the star's worst quality strictly rises and every star
// tetrahedron is admissible (exact orientation, AngleBounds): never an inverted tet.
#pragma once
#include <cstdint>
#include <vector>

#include "meshers/improve/surface_projection.hpp"
#include "meshers/improve/tet_complex.hpp"
#include "meshers/improve/tet_quality.hpp"

namespace certimesh::improve {

struct SmoothSettings {
  double bias = kDefaultBias;
  AngleBounds limits = kNoBounds;
  const SurfaceProjector* surface = nullptr;  // null: boundary vertices stay where they are
  int max_iterations = 16;
};

struct SmoothOutcome {
  bool moved = false;
  double old_worst = 0, new_worst = 0;  // the star's worst quality before and after (radians)
  double volume_change = 0;            // of the mesh (nonzero for boundary vertices only)
  int64_t evaluations = 0;             // cut-function calls
};

// Reusable buffers, one per thread.
struct SmoothScratch {
  std::vector<int32_t> star;
  std::vector<std::array<Vec3d, 4>> corners;
  std::vector<int> local;
  std::vector<unsigned> bfaces;
  std::vector<std::array<int32_t, 2>> umbrella;
};

// Smooths v in place (only v's position changes). Safe to run concurrently for vertices
// that share no tetrahedron.
SmoothOutcome smooth_vertex(TetComplex& c, int32_t v, const SmoothSettings& s, SmoothScratch& scratch);

// The same climb for a point that is not (yet) a vertex — a vertex to be inserted: `corners`
// are the tets of its star with the point at index `local`. Moves x (an interior point, no
// surface) to where the star's worst quality is larger and returns that quality; x stays
// where it was (and the quality at x is returned) if nothing is better. Orientation and
// limits are the caller's to check.
double optimize_point(const std::vector<std::array<Vec3d, 4>>& corners, const std::vector<int>& local, Vec3d& x, double bias,
                      int max_iterations);

// The point of least norm in the convex hull of g (at most 10 points are used: the caller
// passes the most active first); zero when the origin is in the hull.
Vec3d min_norm_in_hull(const std::vector<Vec3d>& g);

}  // namespace certimesh::improve
