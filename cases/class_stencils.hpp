// Stencils for cut background classes of any shape (issue 17, scheme format 3): how a
// background tetrahedron with a sign pattern is split into output tetrahedra, the same
// rules as stuffing::StencilTable's for the BCC lattice, for a tetrahedron given by its four
// exact vertices.
//
// Refs are StencilTable's: 0..3 the class's vertices, 4..9 the cut point on tetrahedron
// edge (ref − 4) in bcc::kTetEdgeVertices order. For a pattern with at least one + and one −
// vertex the kept region is the hull of the + and 0 vertices and the cut points of the +/−
// edges; a triangulation of it is valid when (checked exactly, cut points at their edges'
// midpoints, where they are the zero set of the linear interpolant of the labels):
//   * every tetrahedron is positively oriented;
//   * every face is either shared by two of its tetrahedra (with opposite orientations) or
//     lies on the kept region's boundary (on one face of the class, or on the cut surface:
//     three 0 vertices or cut points);
//   * the volumes add up to the kept region's (an exact fraction of the class's);
//   * every kept point is a vertex of it.
// A face of the class labelled (+, +, −) is a quadrilateral (a, b, cut(b,−), cut(a,−)) in
// the kept region; its diagonal is what neighbouring classes must agree on (the third
// obstacle of §3.6). DiagonalRule says which diagonals a scheme allows:
//   Any            both (the stencils hold for every consistent tie-break)
//   LongerCutEdge  the diagonal that adjoins the cut point of the longer of the two cut
//                  edges — at midpoint cuts the shorter diagonal, and on a BCC face with a
//                  truncated black edge exactly the meshers' rule; where the two cut edges
//                  are equally long both diagonals stay allowed (the tie-break, e.g. the
//                  Parity Rule or a global vertex order, is the mesher's: every choice is
//                  proven).
// The quadrilateral on the cut surface of a prism (pattern ++−−) is inside the class: any
// diagonal that admits a triangulation is allowed by both rules.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"

namespace certimesh::cases {

using StencilTets = std::vector<std::array<uint8_t, 4>>;  // one triangulation, refs as above

enum class DiagonalRule { Any, LongerCutEdge };

// Patterns (stuffing pattern indices) with at least one + and one − vertex: the cut ones.
std::vector<int> cut_patterns();
// The kept points of a cut pattern, as refs.
std::vector<uint8_t> kept_refs(int pattern);
// Empty if `t` is a valid triangulation of the kept region of `pattern` in the tetrahedron
// `v` (positively oriented), else why not.
std::string triangulation_error(const std::array<Vec3i, 4>& v, int pattern, const StencilTets& t);
// Every valid triangulation (1 to 3 tetrahedra) whose (+, +, −) face diagonals `rule`
// allows, in a fixed order (the lexicographic order of their sorted tetrahedra).
std::vector<StencilTets> allowed_triangulations(const std::array<Vec3i, 4>& v, int pattern, DiagonalRule rule);
// The (+, +, −) faces of a pattern, in kTetFaces order: {a, b, c}: its two + vertices (in the face's order)
// and c its − vertex (face_diagonals' order).
std::vector<std::array<int, 3>> quadrilateral_faces(int pattern);
// Which diagonal `t` takes on each (+, +, −) face of the pattern (in kTetFaces order): the
// + vertex it leaves from (the other end is the cut point on the other + vertex's edge).
// Triangulations with equal signatures agree with every neighbour alike.
std::vector<uint8_t> face_diagonals(int pattern, const StencilTets& t);
// The faces of output tetrahedron `t` (kTetFaces order) whose three points lie on the cut
// surface (0 vertices or cut points): the faces that can be exposed.
uint8_t surface_faces(int pattern, const std::array<uint8_t, 4>& t);

}  // namespace certimesh::cases
