#include "meshers/stuffing/alpha_table.hpp"

#include <cmath>
#include <limits>

#include "geometry/errors.hpp"

namespace certimesh::stuffing {

const std::array<AlphaRow, kAlphaRows>& alpha_rows() {
  static const std::array<AlphaRow, kAlphaRows> rows{{
      {1, 0.26649, 0.36918, false, false, false, "maximum dihedral angle"},
      {2, 0.28511, 0.39882, false, false, false, "minimum dihedral angle"},
      {3, 0.24999, 0.40173, false, false, true, "maximum dihedral angle"},
      {4, 0.24999, 0.41189, false, false, true, "minimum dihedral angle"},
      {5, 0.24999, 0.42978, true, false, true, "minimum dihedral angle, ordered warping"},
      {6, 0.21509, 0.35900, false, true, true, "max dihedral, double-sided"},
      {7, 0.22383, 0.39700, false, true, true, "min dihedral, double-sided"},
      {8, 0.22385, 0.40501, true, true, true, "min dihedral, double-sided, ordered warping"},
      {9, 0.23926, 0.27376, false, false, true, "max exposed plane angle"},
      {10, 0.23463, 0.29505, true, false, true, "max exposed plane angle, ordered warping"},
      {11, 0.36378, 0.33951, false, false, false, "min exposed plane angle"},
      {12, 0.24999, 0.35464, false, false, true, "min exposed plane angle"},
      {13, 0.23573, 0.5, true, false, true, "min exposed plane angle, ordered warping"},
      // certimesh search-alpha --objective min_dihedral --safe --double-sided (issue 13): row 7's setting
      {14, 0.225705, 0.395125, false, true, true, "min dihedral, double-sided (certimesh's α search)"},
  }};
  return rows;
}

const AlphaRow& alpha_row(int row) {
  if (row < 1 || row > kAlphaRows)
    throw InputError("alpha row " + std::to_string(row) + " is not a row of the α table (1.." + std::to_string(kAlphaRows) + "; 1..13 are Table 3.1's)");
  return alpha_rows()[size_t(row - 1)];
}

namespace {
// The graded statements restate the thesis's rows only.
void require_thesis_row(int row) {
  alpha_row(row);  // validates
  if (!is_thesis_row(row))
    throw InputError("alpha row " + std::to_string(row) + " is certimesh's, not the thesis's: it has no graded statement (rows 1..13)");
}
}  // namespace

const AngleBounds& published_bounds(int row) {
  constexpr double na = std::numeric_limits<double>::quiet_NaN();
  static const std::array<AngleBounds, kAlphaRows> table{{
      {8.9716, 158.7403, 11.9072, 150.9944, 12.0162, 147.6786},
      {10.7843, 164.7373, 9.0454, 154.9845, 9.0454, 154.9845},
      {9.0551, 160.5331, 8.7614, 155.7053, 8.7614, 155.7053},
      {9.3171, 161.6432, 7.7810, 158.2252, 7.7810, 158.2252},
      {9.7766, 163.5685, 10.5695, 149.7137, 15.1645, 138.1929},
      {6.4917, 164.1013, 8.8535, 157.8278, 13.0689, 145.1886},
      {7.6872, 168.0481, 9.2237, 155.0594, 9.2237, 154.5340},
      {7.8653, 168.0572, 9.5400, 154.6644, 14.4726, 135.7164},
      {5.3440, 163.8969, 6.2646, 158.2960, 11.8387, 124.9195},
      {5.8017, 162.1673, 7.2694, 158.0368, 12.1108, 124.0867},
      {na, na, 10.4741, 149.6794, 15.1285, 149.5205},
      {7.8390, 160.5447, 10.4213, 153.7863, 13.5241, 144.1259},
      {7.4904, 169.1465, 9.2685, 145.4921, 16.4299, 144.9032},
      // Row 14 (certimesh's): `certimesh prove table-3.2 --rows 14` at 1e-5°, rounded outward.
      {7.7070, 168.8989, 9.4080, 154.9065, 9.4080, 154.0700},
  }};
  alpha_row(row);  // validates
  return table[size_t(row - 1)];
}

const AngleBounds& published_graded_bounds(int row) {
  static const std::array<AngleBounds, 13> table = [] {
    std::array<AngleBounds, 13> t{};
    for (int r = 1; r <= 13; ++r) t[size_t(r - 1)] = published_bounds(r);
    t[10].max_plane = 158.1918;  // row 11, daggered
    t[12].max_plane = 147.0470;  // row 13, daggered
    return t;
  }();
  require_thesis_row(row);
  return table[size_t(row - 1)];
}

const AngleBounds& graded_guaranteed_bounds(int row) {
  static const std::array<AngleBounds, 13> table = [] {
    std::array<AngleBounds, 13> t{};
    for (int r = 1; r <= 13; ++r) t[size_t(r - 1)] = published_bounds(r);
    t[4].min_exposed_plane = 14.3153;   // row 5
    t[9].max_exposed_plane = 124.5745;  // row 10
    t[12].min_exposed_plane = 11.9767;  // row 13
    return t;
  }();
  require_thesis_row(row);
  return table[size_t(row - 1)];
}

const AngleBounds& graded_double_sided_bounds(int row) {
  if (!alpha_row(row).double_sided)
    throw InputError("double-sided graded bounds are proven for the double-sided rows 6-8 of Table 3.1 only, not row " + std::to_string(row));
  return graded_guaranteed_bounds(row);
}

const std::array<PublishedKind, 4>& published_table33() {
  static const std::array<PublishedKind, 4> t{{{"BCC", {60, 60, 60, 60, 90, 90}, 0.645},
                                               {"bisected", {45, 60, 60, 90, 90, 90}, 1.118},
                                               {"quadrisected", {45, 45, 60, 90, 90, 90}, 0.866},
                                               {"half-pyramid", {45, 45, 60, 60, 90, 120}, 0.866}}};
  return t;
}

bool published_asterisk(int row, int column) {
  alpha_row(row);  // validates (certimesh's rows carry no asterisk)
  // Table 3.2: row 1 max dihedral, row 2 min dihedral, rows 9 and 10 max exposed plane,
  // row 11 min and max exposed plane.
  return (row == 1 && column == 1) || (row == 2 && column == 0) || ((row == 9 || row == 10) && column == 5) || (row == 11 && (column == 4 || column == 5));
}

}  // namespace certimesh::stuffing
