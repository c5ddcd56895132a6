// Table 3.1 (the α parameters) and the *published* Table 3.2 of the thesis.
//
// Table 3.2 here is reference data only: the mesher's quadruple-zero heuristic uses a row's
// published bounds as its acceptance thresholds (as §3.1.4 prescribes) and the tests compare
// meshes against them. The proof engine never reads these numbers; it derives its bounds
// from the stencil table and interval arithmetic, and only its *report* sets them side by side.
#pragma once
#include <array>
#include <optional>
#include <string>

namespace certimesh::stuffing {

struct AlphaRow {
  int row;                 // 1..13
  double alpha_long;       // black (axis-aligned) edges
  double alpha_short;      // red (diagonal) edges
  bool ordered_warping;    // the row's bounds need ordered warping (§3.1.3)
  bool double_sided;       // the row's bounds include all quadruple-zero tetrahedra
  bool safe;               // no BCC tetrahedron can invert
  const char* optimizes;   // Table 3.1's "what is optimized"
};

// Angle bounds in degrees; NaN where the thesis prints n/a (row 11's dihedral columns).
struct AngleBounds {
  double min_dihedral, max_dihedral, min_plane, max_plane, min_exposed_plane, max_exposed_plane;
};

const std::array<AlphaRow, 13>& alpha_rows();
const AlphaRow& alpha_row(int row);  // throws InputError outside 1..13
const AngleBounds& published_bounds(int row);

}  // namespace certimesh::stuffing
