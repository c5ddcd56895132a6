// Surface-graded isosurface stuffing (issue 17, thesis §3.6): `certimesh stuff
// --graded-surface [--size-field EXPR|FILE]`.
//
// The background grid is a red-green refinement of the BCC lattice graded by a sizing field
// (surface_graded_grid.hpp), each tetrahedron one of a scheme's classes. Then the steps of
// §3.1: f at every grid vertex, a cut point on every edge with a + and a − end (the one
// cut_points.cpp), and warping under the scheme's `local-size` warp limit — a vertex v is
// violated by a cut at fraction t from it on edge e iff
// WarpingRule::violates_quarters(t, colour(e), parity(v), local_size_quarters(|e|², h(v)²)),
// the very rule cases::uncut_scheme writes into the scheme as alpha_scale, and warps to its
// nearest violating cut (§3.1.3 unordered warping, vertices in grid order, ties by the
// rule). An edge is red (α_short) when its three coordinate differences have one magnitude,
// else black (α_long), as in the scheme.
//
// After warping, a background tetrahedron with a + vertex and no − vertex is output whole
// (its warped vertices where they landed); one with + and − vertices is cut and needs its
// class's stencils. The mesher reads none for a red-green class (the scheme format it was
// written against has stencils only for the uniform BCC lattice, its `stuffed` part; a
// scheme's cut-class stencils are not applied yet), so every cut tetrahedron is refused:
// stuff_surface_graded throws UnstenciledCut naming the classes (exit 1), never writing a
// mesh without them. stuff_surface_graded_parts returns the uncut part and the refused cut
// tetrahedra for tests and measurements — not a mesh of the domain.
#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "cases/scheme.hpp"
#include "mesh/tet_mesh.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/size_field.hpp"
#include "meshers/stuffing/stuffing_options.hpp"
#include "meshers/stuffing/surface_graded_edges.hpp"
#include "meshers/stuffing/surface_graded_grid.hpp"

namespace certimesh::stuffing {

struct SurfaceGradedOptions {
  StuffingOptions stuffing;  // spacing (the finest H), origin, α, cut method and tolerance
  int top_level = 4;         // the coarsest level: black edge 2^top_level·H
};

struct SurfaceGradedParts {
  SurfaceGradedGridOptions grid_options;
  SurfaceGradedGrid grid;
  std::vector<uint8_t> digit;       // per grid vertex after warping (0 −, 1 zero, 2 +)
  std::vector<Vec3d> position;      // per grid vertex after warping
  std::vector<int32_t> warped_along;  // per grid vertex: the neighbour whose edge it warped along, or −1
  std::vector<int8_t> warp_quarters;  // per grid vertex: that edge's local_size_quarters (0: not warped)
  TetMesh uncut;                    // the uncut tetrahedra with a + vertex, whole, warped
  std::vector<int32_t> uncut_tets;  // their grid tetrahedron ids (uncut.tets order)
  std::vector<int32_t> cut_tets;    // grid tetrahedra with a + and a − vertex after warping
  std::map<std::string, int64_t> cut_by_class;  // cut tetrahedra per class tag
  // Uncut output tetrahedra with a warped vertex whose class with its vertices' stars (every
  // grid edge leaving it, with its local-size alpha_scale: cases::whole_class_key) is not a
  // whole class of the scheme: their warps are outside the proven case model.
  std::vector<int32_t> uncovered_tets;
  int64_t cut_points = 0, warped = 0, evaluations = 0;
};

// The cut-class refusal (exit 1): what() is one line naming the classes and counts.
struct UnstenciledCut : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The scheme's shapes must cover the grid (InputError otherwise, surface_graded_grid.hpp);
// bad options and NaN are InputError.
SurfaceGradedParts stuff_surface_graded_parts(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme);

// The class of grid tetrahedron t with its vertices' stars, as cases::uncut_scheme models it
// under the local-size limit (for coverage checks against a scheme's whole classes).
cases::WholeClass star_class(const SurfaceGradedGrid& g, const RedGreenEdges& edges, int32_t t);

// The one-line refusal for parts with cut or uncovered tetrahedra ("" when there are none).
std::string refusal(const SurfaceGradedParts& p, const std::string& scheme_name);

// The mesh, or UnstenciledCut when a tetrahedron is cut (always, until the scheme format has
// stencils for red-green classes).
TetMesh stuff_surface_graded(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme);

}  // namespace certimesh::stuffing
