// Options of the isosurface-stuffing meshers (uniform and graded share them).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/warping_rule.hpp"

namespace certimesh::stuffing {

enum class CutMethod { Bisection, Linear };
enum class DomainSearch { Continuation, Scan };
enum class QuadrupleZero { Discard, Heuristic, Keep, Detect };
enum class ExtraOctants { None, Thesis, Diagonal };

struct StuffingOptions {
  double spacing = 0.1;                 // H: black-edge length of the BCC grid (world units)
  Vec3d origin{0, 0, 0};                // world position of lattice point (0,0,0)
  double alpha_long = 0.24999;          // default: Table 3.1 row 3 ...
  double alpha_short = 0.40173;
  std::optional<int> alpha_row = 3;     // ... recorded so heuristics can use its bounds
  bool ordered_warping = false;
  WarpingConventions warping;           // the thesis's; other values are test mutations
  CutMethod cut = CutMethod::Bisection;
  double bisection_tolerance = 1e-12;   // cut point within this·H of the zero (bracket width)
  DomainSearch search = DomainSearch::Continuation;
  QuadrupleZero quadruple_zero = QuadrupleZero::Discard;
  // Acceptance bounds for the quadruple-zero heuristic when α is not a table row.
  std::optional<AngleBounds> heuristic_bounds;
  bool double_sided = false;
  std::optional<std::pair<Vec3d, Vec3d>> box;  // double-sided: world box, snapped outward to the lattice
  // Warping order: these lattice points (doubled coordinates) first, then the default order.
  std::vector<Vec3i> order_first;
  double memory_limit_bytes = 0;        // 0: 80% of physical memory
  // Graded mesher (§3.5) only: the extra leaf octants that protect half-pyramids. Thesis: a
  // leaf with a violated centre and a face with two violated opposite corners gets the leaf
  // across that face (§3.5.3). Diagonal (default): two violated opposite corners suffice; with
  // it every dihedral and plane-angle bound of Table 3.2 holds for graded meshes
  // (reports/table-3.2-graded.md), which the thesis's rule does not give. None: only to show
  // what they prevent.
  ExtraOctants graded_extra_octants = ExtraOctants::Diagonal;
  // Graded mesher only: the coarsest octant level (≥ 1; −1: none), so no background
  // tetrahedron is wider than 2^max_level · H: more tetrahedra, better shaped and finer inside.
  // Weak Balance holds as always.
  int graded_max_level = -1;
  // Graded mesher only: how gently the octree grades, in layers per size (≥ 1; −1: as fast as
  // the Weak Balance Condition allows). Every octant of level ≥ 2 within this many octants of
  // its own width from one that holds a leaf is split (OctreeOptions::grading_layers), so
  // sizes double at most once per N layers: more tetrahedra, better graded. Weak Balance
  // holds as always.
  int graded_grading_rate = -1;
};

// The warping rule of these options (their α, ordering and conventions).
WarpingRule warping_rule(const StuffingOptions& o);

// Validates ranges (α ∈ (0, 0.5], H > 0, ...) and throws InputError with one clear line.
void validate(const StuffingOptions& o);

// ω_v of Corollary 5 (unit grid): every point farther than ω_v·H from the zero-surface is
// classified correctly by the mesh.
double corollary5_omega_v(double alpha_long, double alpha_short);

}  // namespace certimesh::stuffing
