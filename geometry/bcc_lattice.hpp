// The BCC lattice in doubled integer coordinates, the one convention of the whole tree (the
// mesher, the case enumerator, lattice configurations and witnesses all use it).
//
// A lattice point is (i,j,k) with all three coordinates of one parity: all even is the
// cubical lattice Z³ (the thesis's black points), all odd is Z³+(½,½,½) (red points).
// World position = origin + (h/2)(i,j,k), h the length of a black edge.
//   black edge: same parity, ±2 along one axis (length h)
//   red edge:   (±1,±1,±1)                        (length h·√3/2)
// Every point has 14 neighbours; the BCC grid (the Delaunay triangulation of the lattice)
// has 12 tetrahedra per unit cell, all congruent. Everything here is exact integer data.
#pragma once
#include <array>
#include <cstdint>

#include "geometry/vec3.hpp"

namespace certimesh::bcc {

enum class EdgeColor : uint8_t { Black, Red };

inline constexpr bool is_lattice_point(const Vec3i& p) {
  const auto par = [](int64_t v) { return int(v & 1); };
  return par(p.x) == par(p.y) && par(p.y) == par(p.z);
}
// 0 for Z³ (even, black points), 1 for Z³+(½,½,½) (odd, red points).
inline constexpr int parity(const Vec3i& p) { return int(p.x & 1); }

// The 14 neighbour directions. 0..5 black (±x, ±y, ±z), 6..13 red (±1,±1,±1).
// Direction d and opposite(d) are negatives of each other.
inline constexpr std::array<Vec3i, 14> kDirections{{
    {2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2},
    {1, 1, 1}, {-1, -1, -1}, {1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, -1}, {1, -1, -1}, {-1, 1, 1}}};
inline constexpr int opposite(int d) { return d ^ 1; }
inline constexpr EdgeColor direction_color(int d) { return d < 6 ? EdgeColor::Black : EdgeColor::Red; }

// The 7 directions a point "owns" an edge in (one of each opposite pair): every grid edge
// is owned by exactly one endpoint. Owned direction slot s ∈ [0,7) is kDirections[2s].
inline constexpr int kOwnedDirections = 7;
inline constexpr int owned_direction(int slot) { return 2 * slot; }

// Colour of the edge between two lattice points, assuming they are grid neighbours.
inline constexpr EdgeColor edge_color(const Vec3i& a, const Vec3i& b) {
  return parity(a) == parity(b) ? EdgeColor::Black : EdgeColor::Red;
}

// The 12 BCC tetrahedron orientations, as offsets from an even anchor point p.
// Orientation o = 4·axis + q: vertices 0,1 are the even black edge p, p + 2e_axis;
// vertices 2,3 are consecutive corners of the square of odd points around that edge,
// p + e_axis + s·e_b + t·e_c, (s,t) walking (+,+) → (−,+) → (−,−) → (+,−) → (+,+)
// with (b, c) the other two axes in cyclic order. Vertices 2 and 3 form the odd black
// edge; the four other edges are red. Every BCC tetrahedron of the grid is exactly one
// (anchor, orientation) pair with an even anchor.
struct TetOrientation {
  std::array<Vec3i, 4> offset;  // doubled coordinates relative to the even anchor
};

inline constexpr std::array<TetOrientation, 12> make_orientations() {
  std::array<TetOrientation, 12> out{};
  constexpr int sq[5][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {1, 1}};
  for (int axis = 0; axis < 3; ++axis) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    for (int q = 0; q < 4; ++q) {
      TetOrientation t{};
      t.offset[0] = {0, 0, 0};
      t.offset[1] = {0, 0, 0};
      t.offset[1][axis] = 2;
      for (int k = 0; k < 2; ++k) {
        Vec3i v{0, 0, 0};
        v[axis] = 1;
        v[b] = sq[q + k][0];
        v[c] = sq[q + k][1];
        t.offset[2 + k] = v;
      }
      out[4 * axis + q] = t;
    }
  }
  return out;
}
inline constexpr std::array<TetOrientation, 12> kOrientations = make_orientations();

// The six edges of every orientation's tetrahedron, as vertex pairs. Edge 0 = (0,1) is the
// even black edge, edge 5 = (2,3) the odd black edge, edges 1..4 are red.
inline constexpr std::array<std::array<int, 2>, 6> kTetEdgeVertices{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
inline constexpr int tet_edge_index(int i, int j) {
  if (i > j) { const int t = i; i = j; j = t; }
  for (int e = 0; e < 6; ++e)
    if (kTetEdgeVertices[e][0] == i && kTetEdgeVertices[e][1] == j) return e;
  return -1;
}
inline constexpr EdgeColor tet_edge_color(int e) { return (e == 0 || e == 5) ? EdgeColor::Black : EdgeColor::Red; }

// Index of direction vector d in kDirections, or -1.
inline constexpr int direction_index(const Vec3i& d) {
  for (int i = 0; i < 14; ++i)
    if (kDirections[i] == d) return i;
  return -1;
}

}  // namespace certimesh::bcc
