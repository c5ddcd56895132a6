// The background grid of the surface-graded mesher (issue 17): a red-green refinement of the
// BCC lattice (Molino, Bridson, Teran and Fedkiw 2003) graded by a sizing field, whose every
// tetrahedron is one of a scheme's classes.
//
//   red     a BCC tetrahedron of level k (black edge 2^k·H) → its eight half-size BCC
//           children (cases::red_children, the octahedron split along its black diagonal),
//           so every red tetrahedron is a BCC tetrahedron of the one lattice family;
//   size    starting from level `top_level` over the box, a red tetrahedron of level k > 0
//           is red-refined while h < 2^k·H at every one of its vertices (so a red
//           tetrahedron left at level k > 0 has a vertex where h ≥ 2^k·H; pass h/2 for
//           "h ≥ the black edge everywhere"). Every vertex, not any: where h is monotone
//           across a (001) lattice plane the refined region is then the tetrahedra with all
//           vertices on its fine side — the one planar transition of the scheme's red-green
//           patch, so a sizing field graded along an axis needs no balance refinement;
//   balance a red tetrahedron is red-refined as well when an edge of it is split twice (a
//           neighbour two levels finer), or its split edges form a pattern whose green
//           closure (cases::green_children) has a child of a shape the scheme lacks —
//           repeated (with the size rule on the new children) until nothing changes, so
//           only the scheme's shapes occur. Balanced are the tetrahedra within two level-K
//           black edges of the box (all a tetrahedron meeting the box and its vertices' stars
//           can touch); one more layer of level-K cells beyond is refined by size alone and
//           left out where it cannot be closed, so the cover's jagged outer boundary (no
//           transition of the scheme) does not cascade inward;
//   green   every other red tetrahedron with split edges is closed by cases::green_children,
//           the very closure the prover's red-green patch (cases::red_green_patch) uses.
// Each output tetrahedron is classified by its exact integer shape against the scheme's
// classes up to the 48 symmetries, vertex order, translation and powers of two
// (cases::whole_class_key of the class without warps); one that matches none is an
// InputError naming where — never meshed.
//
// Coordinates are the other meshers' doubled lattice coordinates at the finest level (world
// = origin + (H/2)·p): the level-0 red tetrahedra are exactly the uniform mesher's BCC
// tetrahedra.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cases/scheme.hpp"
#include "geometry/vec3.hpp"
#include "meshers/stuffing/graded_point_index.hpp"
#include "meshers/stuffing/grid_family.hpp"
#include "meshers/stuffing/size_field.hpp"

namespace certimesh::stuffing {

// The shapes of a scheme's classes.
class SchemeShapes {
 public:
  explicit SchemeShapes(const cases::Scheme& s);
  // The shape index of t (any order and orientation, doubled coordinates), or −1.
  int classify(const std::array<Vec3i, 4>& t) const;
  // The first class tag of the shape, its kind, how many shapes.
  const std::string& tag(int shape) const { return tags_[size_t(shape)]; }
  const std::string& kind(int shape) const { return kinds_[size_t(shape)]; }
  int size() const { return int(tags_.size()); }
  const std::string& scheme_name() const { return name_; }

 private:
  std::string name_;
  std::vector<std::string> tags_, kinds_;
  std::map<std::vector<int64_t>, int> by_key_;
  mutable std::map<std::vector<int64_t>, int> by_raw_;  // memo: vertex differences → shape
};

struct SurfaceGradedGridOptions {
  GridFamily family = GridFamily::RedGreen;
  double spacing = 0.1;   // H: the finest black-edge (red-green) or cube-edge (Kuhn) length (world)
  Vec3d origin{0, 0, 0};  // world position of lattice point (0,0,0)
  int top_level = 4;      // the coarsest level K ≥ 0: black edge 2^K·H
  Vec3d lo{0, 0, 0}, hi{0, 0, 0};  // world box the grid covers, balanced, with its tetrahedra's stars
  // Doubled coordinates: every tetrahedron above level 0 with a vertex here is refined as if
  // h were fine (the stuffer's retry around tetrahedra whose stars the scheme lacks).
  std::vector<Vec3i> fine_at;
  // Per fine_at point, the level it refines to instead of 0 (empty: 0 for every point): a
  // pinch round's grid at H/2^k keeps an earlier round's retry points at the level they had
  // (level k there is the earlier H), refining no more than that round did.
  std::vector<int8_t> fine_at_level;
  Vec3d world(const Vec3i& p) const {  // p in doubled finest-lattice coordinates
    const double h = 0.5 * spacing;
    return {origin.x + h * double(p.x), origin.y + h * double(p.y), origin.z + h * double(p.z)};
  }
  std::string where(const Vec3i& p) const;  // "(x, y, z)" of world(p), for messages
};

// The cells of size `cell` (doubled units) covering the box grown by `reach` (doubled units),
// one more cell on each side: cells lo[a] ≤ i < hi[a] along axis a; reach_lo/hi the grown
// box. InputError when the box is empty or too large for the spacing.
struct GridCover {
  std::array<int64_t, 3> lo{}, hi{};
  std::array<double, 3> reach_lo{}, reach_hi{};
  int64_t cells() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
};
GridCover grid_cover(const SurfaceGradedGridOptions& o, double reach, double cell);

// The forced refinement of SurfaceGradedGridOptions::fine_at, for both grid families.
class FineAt {
 public:
  explicit FineAt(const SurfaceGradedGridOptions& o);
  // Must a tetrahedron of `level` with vertices t be refined: is one of them a fine_at
  // point whose level is below it?
  bool forces(const std::array<Vec3i, 4>& t, int level) const;

 private:
  PointIndex at_;
  std::vector<int8_t> level_;  // by at_'s id
};

// t positively oriented (two vertices swapped if needed); std::logic_error when flat.
std::array<Vec3i, 4> oriented_tet(std::array<Vec3i, 4> t);

struct SurfaceGradedGrid {
  std::vector<Vec3i> vertices;                // doubled finest-lattice coordinates
  std::vector<std::array<int32_t, 4>> tets;   // positively oriented
  std::vector<int> shape;                     // per tetrahedron: its SchemeShapes index
  std::vector<int8_t> level;                  // per tetrahedron: its red parent's (Kuhn: K ancestor's) level
  std::vector<std::string> closure;           // per tetrahedron: "red" or the green kind (Kuhn: "K", "C", "B")
  int64_t size_refinements = 0, balance_refinements = 0;
  Vec3d world(int32_t v, const SurfaceGradedGridOptions& o) const;
};

// Appends t (positively oriented) to the grid with its shape, level and closure, numbering
// its vertices in `ids` (g.vertices is ids.keys() at the end); a shape the scheme lacks is
// an InputError naming where (the grid families' one classification).
void append_classified(SurfaceGradedGrid& g, PointIndex& ids, const std::array<Vec3i, 4>& t, int level, const std::string& closure,
                       const SchemeShapes& shapes, const SurfaceGradedGridOptions& o);

SurfaceGradedGrid red_green_grid(const SizeField& h, const SurfaceGradedGridOptions& o, const SchemeShapes& shapes);

// The grid of o.family: red_green_grid or kuhn_grid (meshers/stuffing/kuhn_grid.hpp).
SurfaceGradedGrid surface_graded_grid(const SizeField& h, const SurfaceGradedGridOptions& o, const SchemeShapes& shapes);

}  // namespace certimesh::stuffing
