// The graded extension of the case enumerator (thesis §3.5.3): the background tetrahedra
// of a graded grid that are not leaf BCC tetrahedra, with every way warping can move them.
//
// What the graded mesher guarantees, and this enumeration relies on (each fact below is
// stated in reports/table-3.2-graded.md):
//   * Only leaf BCC tetrahedra meet the isosurface: every other background tetrahedron that
//     the mesher keeps has four vertices that were positive lattice points before warping.
//     (Continuation Condition; a lattice point with f = 0 makes all eight leaf cubes around
//     it leaves, so it is never a vertex of another kind.) So such a tetrahedron is output
//     whole; a vertex is either fixed, or warped toward a negative neighbour along a cut
//     leaf edge, to where the warping rule lets it land (stuffing::WarpingRule::landing:
//     less than α of that edge, ≤ α where the midpoint convention gives it the cut).
//   * A cut leaf edge vu has all of its leaf BCC tetrahedra (its "fan") in the grid. So v can
//     warp along leaf direction d only if that fan can coexist with the tetrahedron T:
//       - level 0 (T is a half-pyramid in a leaf cube o over a face s): no fan tetrahedron
//         overlaps T's interior, and none needs the cube across s, which is not a leaf
//         (s is shared with a larger octant or the boundary);
//       - level ≥ 1 (T lies where no leaf is): no leaf cube the fan needs overlaps T's interior.
//     Every fan cube has v as a corner, so the level ≥ 1 test depends only on T's cone at v:
//     a level-L tetrahedron (L ≥ 2) is similar to the level-1 one of its kind with the same
//     admissible directions and warps 2^(1−L) times as long, so level 1 covers every L ≥ 1.
//   * Rule extra-octants: the triangle with two red edges and one blue edge that two leaf
//     half-pyramids share never has all three vertices warped (a warped point was violated,
//     and a leaf with a violated centre and two violated opposite corners of a face gets a
//     leaf across that face, so that face has no half-pyramids).
//   * Rule diagonal-octants (certimesh's stronger protection, when the mesher uses it): a
//     leaf half-pyramid never has both ends of its blue diagonal warped.
//   * Rule red-target-neighbours-warp (ordered warping, α_short = 1/2): see GradedSpec.
// Leaf BCC tetrahedra are the uniform grid's, covered by enumerate_cases.
//
// Double-sided graded meshes (stuffing::stuff_graded with double_sided): region 2 is the
// inside of −f, and every fact above holds for it with the signs swapped — a kept region-2
// tetrahedron that is no leaf BCC tetrahedron has four negative vertices before warping,
// each fixed or warped toward a positive neighbour along a cut leaf edge whose fan is in the
// grid, landing where WarpingRule::landing says (the rule does not look at signs); the
// Continuation Condition, the extra leaf octants and the fans do not look at signs either,
// and the grid is the same on both sides (the octree is one, graded both ways from its
// leaves). Ordered warping's red-target-neighbours-warp holds for region 2 too: a negative
// vertex warps (first loop) only toward an unviolated positive point q, which never warps;
// with α_short = 1/2 a cut red edge uq with u negative violates u (not q), so u is eligible
// in the first loop for as long as it has not warped, and warps. Near the box every
// background tetrahedron is a leaf BCC tetrahedron (the two layers of leaves along its
// faces), no lattice point outside the box is cut or warped, and every fan of a cut edge in
// the box lies within those layers, so the box adds no case. What double-sided adds: a
// tetrahedron with four warped vertices is kept (on one side), as the double-sided rows keep
// quadruple-zero BCC tetrahedra. So the region-2 cases are the region-1 cases, and
// GradedSpec::double_sided adds the four-warped ones.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cases/enumerator.hpp"

namespace certimesh::cases {

enum class GradedKind : uint8_t { BCC, Bisected, Quadrisected, HalfPyramid };
const char* graded_kind_name(GradedKind k);  // "BCC", "bisected", "quadrisected", "half-pyramid"

// One congruence class of non-leaf-BCC background tetrahedra, placed in leaf-lattice doubled
// coordinates (a leaf cube has width 2; a level-L octant 2^(L+1), corners at its multiples).
struct GradedClass {
  GradedKind kind{};
  int level = 0;                    // 0, or 1 standing for every level ≥ 1
  std::string tag;                  // "hp0", "hp1", "bi1", "qu1", "bcc1" (case ids)
  std::array<Vec3i, 4> v{};         // positively oriented
  bool has_base_cube = false;       // level-0 half-pyramid: the cube across its base ...
  Vec3i base_cube{};                // ... (its centre), which is not a leaf
  int protected_face = -1;          // kTetFaces index of the red-red-blue face (level 0)
  int diagonal_mask = 0;            // level 0: the vertices of the blue diagonal (bit per vertex)
  std::array<std::vector<int>, 4> warp_directions;  // admissible bcc::kDirections per vertex
};

// The five classes, with their admissible warp directions derived as described above.
const std::vector<GradedClass>& graded_classes();

// The graded rules (on by default): extra-octants (above), and red-target-neighbours-warp:
// with ordered warping and α_short = 1/2, a vertex of T that is a red neighbour of the
// point another vertex warps toward is itself warped (that point never warped, so no cut
// violated it; every cut red edge violates an end, so its positive red neighbours are
// violated by surviving cuts and warp).
struct GradedSpec {
  bool extra_octants = true;
  bool red_target_neighbours_warp = true;
  // diagonal-octants (certimesh's stronger extra-octant rule, off by default): a leaf with a
  // face s with two opposite violated corners gets the leaf across s, whatever its centre;
  // so a leaf half-pyramid never has both ends of its blue diagonal warped.
  bool diagonal_octants = false;
  // Double-sided meshes (the double-sided rows 6–8): tetrahedra with all four vertices
  // warped are kept too (one-sided, a kept tetrahedron has a positive vertex).
  bool double_sided = false;
};

// Every case of the five classes for the row. Each case has `graded_class` set; a face is a
// surface face when its three vertices are warped. `removed_by_rule["extra-octants"]`
// counts what the rule removes.
Enumeration enumerate_graded_cases(const RowSpec& row, const GradedSpec& g = {});

// Exact (integer) test: do the interiors of tetrahedra a and b intersect?
bool tet_interiors_overlap(const std::array<Vec3i, 4>& a, const std::array<Vec3i, 4>& b);
// ... of a tetrahedron and the leaf cube (width 2) centred at the odd point c?
bool tet_cube_interiors_overlap(const std::array<Vec3i, 4>& t, const Vec3i& c);
// The leaf BCC tetrahedra around leaf edge (v, v + kDirections[d]) and the leaf cubes
// (odd centres) they lie in.
struct LeafFan {
  std::vector<std::array<Vec3i, 4>> tets;
  std::vector<Vec3i> cubes;
};
LeafFan leaf_fan(const Vec3i& v, int d);

}  // namespace certimesh::cases
