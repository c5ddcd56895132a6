// Surface-graded isosurface stuffing (issue 17, thesis §3.6): `certimesh stuff
// --graded-surface [--size-field EXPR|FILE]`.
//
// The background grid is a red-green refinement of the BCC lattice (surface_graded_grid.hpp)
// or the Kuhn triangulation graded by longest-edge bisection (kuhn_grid.hpp), graded by a
// sizing field, each tetrahedron one of a scheme's classes; all that follows is the same for
// both families (SurfaceGradedOptions::grid). Then the steps of
// §3.1: f at every grid vertex, a cut point on every edge with a + and a − end (the one
// cut_points.cpp), and warping under the scheme's `local-size` warp limit — a vertex v is
// violated by a cut at fraction t from it on edge e iff
// WarpingRule::violates_quarters(t, colour(e), parity(v), local_size_quarters(|e|², h(v)²)),
// the very rule cases::uncut_scheme writes into the scheme as alpha_scale, and warps to its
// nearest violating cut (§3.1.3 unordered warping, vertices in grid order — a lattice
// configuration's `order` (StuffingOptions::order_first) first —, ties by the rule). An edge is red (α_short) when its three coordinate differences have one magnitude,
// else black (α_long), as in the scheme.
//
// After warping, every background tetrahedron with a + vertex is matched with its vertices'
// stars to a whole class of the scheme (surface_graded_classes.hpp, the congruence format 3
// defines). One with no − vertex is output whole (its warped vertices where they landed);
// one with + and − vertices is cut: its class's stencil for its labels (read from the
// scheme, through the class's vertex correspondence), its cut points moved by the class
// edges' clamp (cases::clamp_cut, the prover's cut range), and among the stencil's proven
// triangulations the one whose diagonal on each (+, +, −) face is the one the face alone
// decides (longer cut edge; on a tie, from the lexicographically smaller + vertex), so the
// tetrahedra on both sides of a face agree. What is outside the scheme — a class with stars
// not in it, a class without stencils, class edges whose α or clamp differ from the
// mesher's, no triangulation with the required diagonals, a warped uncut tetrahedron not in
// the case model — is refused: stuff_surface_graded throws UnstenciledCut with one line
// (exit 1), never writing a mesh. stuff_surface_graded_parts returns the mesh and what was
// refused, for tests and measurements.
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
  int top_level = 4;         // the coarsest level: black (red-green) or cube (Kuhn) edge 2^top_level·H
  GridFamily grid = GridFamily::RedGreen;  // the background grid family
  // Retries: while tetrahedra are outside the scheme for their stars (cut ones matching no
  // class, warped uncut ones outside the case model), the grid is built again with every
  // tetrahedron above level 0 at their vertices refined, at most this many times (0: refuse
  // at once). Soundness does not depend on it: every round's output is checked whole.
  int refine_rounds = 8;
  // Pinch repair: while a round's output has nothing refused but its boundary pinches
  // (non-manifold vertices, surface_graded_pinches.hpp: a feature about one finest cell
  // thick, squeezed by the grid and warping), the domain is meshed again with the finest
  // spacing halved in balls around the pinches, at most this many times (H/2^N there; 0:
  // off). Soundness does not depend on it either: every round's output is checked whole.
  int pinch_rounds = 3;  // 0..kMaxPinchRounds
};

// The most pinch rounds: H/256 around a pinch, far below any feature a grid at H resolves.
inline constexpr int kMaxPinchRounds = 8;

struct SurfaceGradedParts {
  SurfaceGradedGridOptions grid_options;
  SurfaceGradedGrid grid;
  std::vector<uint8_t> digit;       // per grid vertex after warping (0 −, 1 zero, 2 +)
  std::vector<Vec3d> position;      // per grid vertex after warping
  std::vector<int32_t> warped_along;  // per grid vertex: the neighbour whose edge it warped along, or −1
  std::vector<int8_t> warp_quarters;  // per grid vertex: that edge's local_size_quarters (0: not warped)
  TetMesh mesh;                     // the output: uncut tetrahedra whole, cut ones by stencils
  std::vector<int32_t> source;      // per output tetrahedron: the grid tetrahedron it comes from
  // Per output tetrahedron: the scheme's whole class its grid tetrahedron matched with its
  // vertices' stars (SchemeClassMap), or −1 (uncut and unwarped: not looked up).
  std::vector<int32_t> source_class;
  std::vector<int32_t> boundary_tet;  // per boundary triangle: the output tetrahedron it bounds
  std::vector<int32_t> uncut_tets;  // grid tetrahedra output whole
  std::vector<int32_t> cut_tets;    // grid tetrahedra with a + and a − vertex after warping
  std::map<std::string, int64_t> cut_by_class;  // cut tetrahedra per shape tag
  std::vector<int32_t> refused_tets;            // cut tetrahedra outside the scheme (not output)
  std::vector<int32_t> unmatched_tets;          // those of them whose class with stars is not in it
  std::map<std::string, int64_t> refused_by_reason;
  int64_t stencil_tets = 0;  // output tetrahedra from stencils
  int64_t clamped = 0;       // cut points the clamp moved
  int64_t open_faces = 0;    // boundary faces with a vertex off the cut surface (0: conforming)
  // Uncut output tetrahedra with a warped vertex whose class with its vertices' stars (every
  // grid edge leaving it, with its local-size alpha_scale: cases::whole_class_key) is not a
  // whole class of the scheme: their warps are outside the proven case model.
  std::vector<int32_t> uncovered_tets;
  int64_t cut_points = 0, warped = 0, evaluations = 0;
  int rounds = 0;  // retries run (SurfaceGradedOptions::refine_rounds); grid_options.fine_at: their vertices
  // Pinch repair (SurfaceGradedOptions::pinch_rounds): the rounds run, the pinches each
  // round repaired (pinches_repaired[k]: the output's non-manifold boundary vertices before
  // round k + 1), the finest spacing of the grid (grid_options.spacing: H/2^pinch_rounds),
  // and the output's own non-manifold boundary vertices (where: output vertex positions) —
  // empty when its boundary is a 2-manifold or anything was refused (not looked for then).
  int pinch_rounds = 0;
  std::vector<int64_t> pinches_repaired;
  std::vector<Vec3d> pinches;
  std::string pinch_refusal;  // why the next pinch round was refused (its refusal line), or ""
};

// The radius of a pinch round's balls, in finest spacings of the round that found the pinch:
// the pinch is a vertex of a finest cube (edge H) and its background tetrahedra span up to
// √3·H from it; a ball of 3H holds them, their stars and the sheet on either side, so the
// refined tetrahedra (all vertices in the ball, the size rule) cover the pinch's neighbourhood
// and the closure's transition band lies outside it.
inline constexpr double kPinchRadius = 3.0;

// The refusal (exit 1): what() is one line naming the reasons and counts.
struct UnstenciledCut : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The scheme's shapes must cover the grid (InputError otherwise, surface_graded_grid.hpp);
// bad options and NaN are InputError.
SurfaceGradedParts stuff_surface_graded_parts(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme);

// The class of grid tetrahedron t with its vertices' stars, as cases::uncut_scheme models it
// under the local-size limit (for coverage checks against a scheme's whole classes).
cases::WholeClass star_class(const SurfaceGradedGrid& g, const SurfaceGradedEdges& edges, int32_t t);

// Which of a cut class's proven triangulations the mesher outputs for its stencil `st`, the
// class's vertex k at grid point P[k] (doubled coordinates): the first whose diagonal on each
// (+, +, −) face is the one that face alone decides (longer cut edge; on a tie, from the
// lexicographically smaller + vertex); −1 when none is.
int mesher_triangulation(const cases::ClassStencil& st, const std::array<Vec3i, 4>& P);

// The one-line refusal for parts with refused, uncovered tetrahedra or open faces ("" when none).
std::string refusal(const SurfaceGradedParts& p, const std::string& scheme_name);

// The mesh, or UnstenciledCut when anything is outside the scheme.
TetMesh stuff_surface_graded(const CutFunction& f, const SizeField& h, const SurfaceGradedOptions& o, const cases::Scheme& scheme);

}  // namespace certimesh::stuffing
