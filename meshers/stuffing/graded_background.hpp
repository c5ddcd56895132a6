// The graded background grid (thesis §3.5.1, Fig. 3.23) of a weakly balanced octree: BCC,
// bisected BCC, quadrisected BCC tetrahedra and half-pyramids (Table 3.3).
//
// Fig. 3.23, per octant o with centre c and each square face s of o:
//   * no vertex at the centre of s, and s shared with an octant o' of o's size (centre c'):
//     per edge e of s, the BCC tetrahedron conv(e ∪ {c, c'}), or, if e's midpoint m is a
//     vertex, the bisected tetrahedra conv({p, m, c, c'}) for both endpoints p of e;
//   * no vertex at the centre of s, s shared with a larger octant or the boundary: two
//     half-pyramids filling conv(s ∪ {c}), split by the diagonal of s that adjoins a corner
//     or the centre of o's parent;
//   * a vertex d at the centre of s: per edge e, the bisected tetrahedron conv(e ∪ {d, c}),
//     or, if e's midpoint m is a vertex, the quadrisected conv({p, m, d, c}) for each
//     endpoint p of e at which o has no child.
// The figure creates a tetrahedron that spans two octants from both; here only the octant
// on the lower side of the shared face creates it, so every tetrahedron appears once.
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/stuffing/graded_octree.hpp"

namespace certimesh::stuffing {

enum class BackgroundKind : uint8_t { BCC, Bisected, Quadrisected, HalfPyramid };
// "BCC", "bisected", "quadrisected", "half-pyramid".
std::string_view kind_name(BackgroundKind k);
inline constexpr int kBackgroundKinds = 4;

// The grid with vertex ids, in a deterministic order: octants by level, then (z, y, x), each
// octant's tetrahedra as Fig. 3.23 lists them. The octants are processed in parallel
// (evaluation_threads()), in slabs of that order, which are joined in order: the grid is the
// same for every thread count.
struct BackgroundGrid {
  std::vector<Vec3i> vertices;               // leaf-lattice doubled coordinates, (z, y, x) order
  // Vertex ids, positively oriented; a BCC tetrahedron's two octant corners first and the
  // two centres last (the stencil pass reads its orientation off that order).
  std::vector<std::array<int32_t, 4>> tets;
  std::vector<BackgroundKind> kinds;         // per tetrahedron
  std::vector<uint8_t> bcc_roles;            // per tetrahedron: a BCC one's bcc_role code, else kNotBcc
  std::vector<int8_t> levels;                // log2(width / w) of the octant that created it
  LeafPoints leaf_points;                    // per leaf: its corners' and centre's vertex ids
};
BackgroundGrid graded_background(const GradedOctree& tree);

// A BCC background tetrahedron's place in the BCC grid: its bcc::kOrientations entry and,
// per vertex of that entry, the index in the tetrahedron's ids of the vertex playing it.
// Fig. 3.23 makes a BCC tetrahedron from an octant's face axis and an edge of that face,
// and a translate or a scaling of the octant changes neither its orientation nor the order
// of its vertices, so the 12 codes are worked out once and the stencil pass reads them in
// place of matching coordinates.
struct BccRole {
  int orientation;
  std::array<int, 4> order;
};
inline constexpr uint8_t kNotBcc = 0xFF;
const BccRole& bcc_role(uint8_t code);  // code < 12

// One background tetrahedron by its coordinates (tests, the proof's case model).
struct BackgroundTet {
  std::array<Vec3i, 4> v;  // leaf-lattice doubled coordinates, positively oriented
  BackgroundKind kind;
  int8_t level;            // log2(width / w) of the octant that created it
};
// graded_background's tetrahedra, in its order.
std::vector<BackgroundTet> background_grid(const GradedOctree& tree);

}  // namespace certimesh::stuffing
