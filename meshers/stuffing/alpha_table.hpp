// Table 3.1 (the α parameters) and the *published* Table 3.2 of the thesis, extended by the
// rows certimesh's α search found (issue 13): row 14 is row 7's setting (safe, any order,
// double-sided, min dihedral) at the α `certimesh search-alpha` proved better (7.7070° against
// the thesis's 7.6872°, reports/alpha-search.md). Rows 1–13 are the thesis's; a row past 13
// has no thesis value, and its "published" bounds are certimesh's own statement, the proof's
// bounds rounded outward to 4 decimals, gated against reports/table-3.2.json like the others.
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

// Rows of Table 3.1 (the thesis's) and of the extended table (with certimesh's rows).
inline constexpr int kThesisAlphaRows = 13;
inline constexpr int kAlphaRows = 14;

struct AlphaRow {
  int row;                 // 1..kAlphaRows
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

// Column c (0..5, in the order of the fields above) of a set of bounds.
inline double column_bound(const AngleBounds& b, int c) {
  const double v[6] = {b.min_dihedral, b.max_dihedral, b.min_plane, b.max_plane, b.min_exposed_plane, b.max_exposed_plane};
  return v[c];
}

const std::array<AlphaRow, kAlphaRows>& alpha_rows();
const AlphaRow& alpha_row(int row);  // throws InputError outside 1..kAlphaRows
inline bool is_thesis_row(int row) { return row >= 1 && row <= kThesisAlphaRows; }
// Table 3.2 of the thesis (rows 1–13); rows past 13: certimesh's proven bounds (see above).
const AngleBounds& published_bounds(int row);
// The graded statements below exist for the thesis's rows 1–13 only (InputError otherwise):
// they restate §3.5.3's claim about Table 3.2's rows; a row of certimesh's has none.
// The thesis's bounds for graded meshes (§3.5.3): Table 3.2 with the two daggered entries
// deteriorated (row 11 max plane 158.1918°, row 13 max plane 147.0470°). The asterisked
// entries hold only with the extra leaf octants that protect half-pyramids.
const AngleBounds& published_graded_bounds(int row);
// certimesh's proven bounds for graded meshes with the diagonal extra octants (the graded
// mesher's default), the thresholds of `stuff --graded --check-bounds`: Table 3.2, except
// three exposed-plane entries (rows 5, 10, 13) where level-1 background tetrahedra may do
// worse. tests/test_table32_graded.cpp gates them against reports/table-3.2-graded.json.
const AngleBounds& graded_guaranteed_bounds(int row);
// certimesh's proven bounds for double-sided graded meshes (`stuff --graded --double-sided`,
// both regions graded, every quadruple-zero tetrahedron kept), on the double-sided rows
// 6–8 only (InputError otherwise): they equal Table 3.2's, the same test gates them.
const AngleBounds& graded_double_sided_bounds(int row);
// Table 3.3: the four kinds of graded background tetrahedra (reference data).
struct PublishedKind {
  const char* kind;                   // "BCC", "bisected", "quadrisected", "half-pyramid"
  std::array<double, 6> dihedral_deg; // ascending
  double radius_edge;                 // printed as ≈ this, to 3 decimals
};
const std::array<PublishedKind, 4>& published_table33();
// Table 3.2's asterisked entries (column index 0..5 in AngleBounds order).
bool published_asterisk(int row, int column);

}  // namespace certimesh::stuffing
