// Where a vertex of an output tetrahedron can lie (thesis §3.3, Fig. 3.8).
//
// Every placement is a segment with one parameter, in doubled lattice coordinates:
//   X(s) = P + s·D,  s ∈ [lo, hi],  lo and hi of the form a + b·α (α by edge colour),
// with each end open or closed. Lattice vertex labelled +: a point (lo = hi = 0). Cut point
// on edge ab: P = a, D = b − a, s ∈ [α, 1−α] (the central part). Vertex labelled 0: one
// line of its asterisk, P = the lattice point, D = a neighbour direction, s ∈ (−α, α), or
// one half of it, [0, α) toward that neighbour or (−α, 0] away from it.
#pragma once
#include <cstdint>
#include <string>

#include "geometry/bcc_lattice.hpp"

namespace certimesh::cases {

// a + b·α, exactly; α is the edge colour's parameter of the row being proved.
struct AlphaAffine {
  int8_t a = 0, b = 0;
  friend bool operator==(const AlphaAffine&, const AlphaAffine&) = default;
  friend auto operator<=>(const AlphaAffine&, const AlphaAffine&) = default;
};

enum class PlacementKind : uint8_t { Plus, Cut, Zero };

struct Segment {
  Vec3i P{}, D{};           // base point and direction (doubled coordinates)
  bcc::EdgeColor color{};   // which α the ends use
  AlphaAffine lo{}, hi{};   // parameter range
  bool lo_closed = true, hi_closed = true;
  bool is_point() const { return lo == hi; }
  friend bool operator==(const Segment&, const Segment&) = default;
};

struct Placement {
  PlacementKind kind{};
  Segment seg;
  // For a 0 vertex: the tetrahedron vertex (0..3) the segment points toward when it is a
  // half toward that vertex (the vertex warped toward it), else −1.
  int8_t toward_vertex = -1;
  // For a 0 vertex: the tetrahedron vertex (0..3) the segment points away from (a half
  // away from it), else −1. A full asterisk line along a tetrahedron edge has neither.
  int8_t away_from_vertex = -1;
  std::string label() const;  // e.g. "+", "cut", "0:x+", "0:r3", "0:(1,1,1)>"
};

}  // namespace certimesh::cases
