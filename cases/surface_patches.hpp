// Surface-graded background grids (issue 17, thesis §3.6) as finite patches, and the scheme
// of their *uncut* tetrahedra.
//
// On a surface-graded grid the isosurface crosses level transitions, so every background
// class near a transition can have 0-labelled (warped) vertices. A tetrahedron whose four
// labels are + or 0 (at least one +) is output whole by any stencil table — the stencil of
// an all-nonnegative pattern is the tetrahedron itself — and each 0 vertex may have warped
// along any grid edge at it that leaves the tetrahedron (toward a negative neighbour),
// including the longer edges of larger neighbours (the second obstacle of §3.6). The
// uncut scheme is that case set: one whole class per congruence class of (tetrahedron,
// stars of its vertices) in the patch's core, every warp direction of the core grid, no
// rule. What a prover bound over it means:
//   * it is a bound over the uncut tetrahedra only — NOT a bound for the surface-graded
//     mesher, whose cut tetrahedra (stencils for non-BCC classes) it does not cover;
//   * every case set of a full scheme on this grid contains it, so no stencil table and no
//     tie-break rule on this grid can make `prove scheme` report a better bound for these
//     α: its witness is the obstruction (an over-approximating case model: each vertex
//     warps independently; the witness is not replayed through a mesher).
// α classes: an edge whose vector has three equal magnitudes is red (α_short), every other
// edge — black, and the blue face diagonals of graded grids, which the interior-graded
// mesher never cuts — uses α_long. That choice is part of the scheme, stated in its JSON.
#pragma once
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cases/scheme.hpp"

namespace certimesh::cases {

struct PatchTet {
  std::array<Vec3i, 4> v;  // leaf-lattice doubled coordinates
  std::string kind;        // e.g. "half-pyramid L0", "green-3 L1"
};

struct Patch {
  std::string name;
  std::vector<PatchTet> tets;
  Vec3i core_lo{}, core_hi{};  // tetrahedra with every vertex in this box have complete stars
  // Translate each class by a multiple of this (> 0) toward the origin before it goes into
  // the scheme (keeps coordinates in the scheme's range; 0: absolute patch coordinates, or
  // steps of 2 under a WarpLimit other than Full, whose scaled classes need the room).
  int translate_step = 0;
  // The grid away from transitions is the BCC lattice (octree, red-green), so a cut scheme's
  // stuffed part is the meshers' Parity-Rule table; false (Kuhn): the patch's own uniform
  // classes, whole and cut, stand for it.
  bool uniform_bcc = true;
};

// (a) The thesis's octree grid (Fig. 3.23, the meshers' own stuffing::background_grid) with
// a planar level transition: a slab of leaf cubes over a weakly balanced coarse region
// (leaf width 2, level-1 width 4, level-2 width 8), as the isosurface crosses it when the
// surface is graded too.
Patch octree_transition_patch();

// (b) Red-green refinement of the BCC lattice (Molino, Bridson, Teran and Fedkiw 2003): a
// coarse BCC grid (black edge 4) whose tetrahedra in z ≥ 0 are red-refined (1:8, the
// octahedron split along the diagonal that joins the black edges' midpoints, which gives
// the half-size BCC tetrahedra), and the green closure of the tetrahedra below: 1 split edge
// → 2 tetrahedra; 2 opposite split edges → 4; 2 split edges of one face → 3 (the
// quadrilateral split from its lexicographically smaller corner, so both tetrahedra on the
// face agree); 3 split edges on a face → 4; any other split pattern throws. Children's
// volumes are checked to add up to the parent's.
Patch red_green_patch();

// (c) Our own design: the Kuhn (Freudenthal) triangulation of cubes of side 8, graded by
// longest-edge bisection with conforming closure (Rivara): a bisection always splits the
// unique longest edge, so every tetrahedron is in the Sommerville (Maubach) cycle
// K → C → B → K/2 of three similarity classes (dihedral angles K: 45,45,60,90,90,90;
// B: 45,60,60,90,90,90; C: 45,45,60,60,90,120 — C is the octree's half-pyramid, so this
// design does NOT avoid the 120° angle; reports/surface-grading.md), and neighbours differ
// by a few bisection generations (size ratio 2^(1/3) per generation), not a factor 2 at once.
// Every tetrahedron with its centroid above z = 0 is bisected `generations` times (3: one
// halving of the cube size, 6: two), then the hanging midpoints are closed. The patch is one
// x-y period (8) of the periodic grid, tiled 3 × 3; the core is the central tile.
// `start`: bisections applied to the whole coarse grid first (0: K, 1: C, 2: B), so the
// transition can start at each class of the cycle; 3: K again, but not the Kuhn grid — three
// bisections of the Kuhn grid give half-size cubes whose (1,1,1) diagonals all meet at the
// centres and corners of the original cubes (vertex degrees 10 and 26, not 14), a grid that
// three more bisections reproduce at half the size. So every transition after the first of a
// multi-level grid is the start-3 one (the surface-graded mesher's Kuhn grid starts there,
// meshers/stuffing/kuhn_grid.hpp), the start-0 one only the first.
Patch kuhn_bisection_patch(int generations, int start);

// Longest-edge bisection, the one the Kuhn patch and the surface-graded mesher's Kuhn grid
// (meshers/stuffing/kuhn_grid.hpp) share: the two children of t split at the midpoint of its
// unique longest edge (std::logic_error on a tie; the midpoint must be a lattice point).
std::array<std::array<Vec3i, 4>, 2> kuhn_bisect(const std::array<Vec3i, 4>& t);
// "K", "C" or "B": the tetrahedron's class in the Sommerville cycle (std::logic_error outside it).
std::string sommerville_class(const std::array<Vec3i, 4>& t);

// How far a vertex may warp along an edge longer than its own shortest one (format 2's
// alpha_scale, the second obstacle of §3.6):
//   Full        α of the edge's class (format 1; the thesis's rule);
//   LevelScaled α·2^-j, j the largest integer with 2^j·h(v) ≤ |e| (h(v): v's shortest grid
//               edge, j ≤ 3): the warp moves v by at most about α times its own local size.
//               The edge's other end keeps its own threshold (an asymmetric α);
//   LocalSize   α·p/4, p the largest integer in [1, 4] with p·|e| ≤ 4·b(v), b(v) = (2/√3)·h(v)
//               the black edge length of a BCC lattice whose red edge is v's shortest: v warps
//               at most α·b(v), whatever the edge (an absolute threshold at v's local size,
//               rounded down to quarters so the mesher's table is exact and the scaled class
//               stays in the coordinate range); uniform BCC edges keep their whole α;
//   Forbid      no warp along an edge with j ≥ 1: a vertex that has a shorter edge does not
//               warp along a longer one at all.
enum class WarpLimit { Full, LevelScaled, LocalSize, Forbid };

// The red (1:8) children of a BCC tetrahedron (vertices in leaf-lattice doubled
// coordinates, any order): its four corner tetrahedra and the octahedron split along the
// diagonal joining the midpoints of its two black (axis-aligned) edges — eight half-size BCC
// tetrahedra (not oriented). Throws std::logic_error on a tetrahedron that is not BCC.
std::vector<std::array<Vec3i, 4>> red_children(const std::array<Vec3i, 4>& t);

// The green closure of a tetrahedron whose edges `split` (vertex index pairs in kTetEdges
// order) have their midpoints as grid vertices: none → t itself ("BCC L1"); one →
// 2 ("green-1"); two opposite → 4 ("green-2o"); two of one face → 3, the quadrilateral split
// from its lexicographically smaller corner so both tetrahedra on the face agree
// ("green-2f"); three of one face → 4 ("green-3"). `kind` gets the name (with " L1"). The
// children are not oriented. Any other pattern throws std::logic_error: a red-green grid
// red-refines such tetrahedra instead. The one closure the red-green patch and the
// surface-graded mesher (meshers/stuffing/surface_graded_grid.hpp) share.
std::vector<std::array<Vec3i, 4>> green_children(const std::array<Vec3i, 4>& t, const std::vector<std::pair<int, int>>& split, std::string& kind);

// A canonical key of a whole class (tetrahedron and warps, with their alpha_scale) up to
// the 48 signed axis permutations, the 24 vertex orders, translation and scale by powers of
// two: congruent classes — e.g. a red-green transition at any level — have equal keys and
// equal case sets up to similarity. A class with no warps keys its shape alone. `order`
// (optional): the vertex order the key lists w's vertices in, so two classes with equal keys
// correspond vertex for vertex — vertex order_a[k] of one to vertex order_b[k] of the other
// (a congruence carrying stars and alpha_scales along; the mesher maps its tetrahedra onto
// the scheme's classes by it).
std::vector<int64_t> whole_class_key(const WholeClass& w, std::array<int, 4>* order = nullptr);

Scheme uncut_scheme(const Patch& p, const std::string& description, WarpLimit limit = WarpLimit::Full);

// The same classes with their cut part (format 3, cases/scheme.hpp): each class edge's α
// class and end thresholds under `limit` (full or local-size: the rule the warps use, applied
// to the class's own edges) and, per cut pattern, every triangulation `rule` allows
// (cases/class_stencils.hpp). Whole and cut cases of every class, and as the stuffed part
// the uniform BCC region at every level (the meshers' Parity-Rule table, all enumerator
// rules) when the patch's uniform region is BCC (Patch::uniform_bcc): a full surface-graded
// scheme. `clamp`: every class edge clamped (cases/scheme.hpp).
Scheme cut_scheme(const Patch& p, const std::string& description, WarpLimit limit, DiagonalRule rule, bool clamp);

// The scheme as a certimesh-scheme/1, /2 or /3 JSON document (the lowest that fits) (parse_scheme reads it back).
nlohmann::ordered_json scheme_json(const Scheme& s);

}  // namespace certimesh::cases
