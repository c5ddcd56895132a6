// Stuffing options for a row of Table 3.1, shared by the mesher tests.
#pragma once
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/stuffing_options.hpp"

namespace certimesh::test_support {

// Row `row`'s α at spacing h, with the row's warping order unless `ordered` says otherwise.
inline stuffing::StuffingOptions row_options(int row, double h, int ordered = -1) {
  stuffing::StuffingOptions o;
  const auto& r = stuffing::alpha_row(row);
  o.spacing = h;
  o.alpha_long = r.alpha_long;
  o.alpha_short = r.alpha_short;
  o.alpha_row = row;
  o.ordered_warping = ordered < 0 ? r.ordered_warping : ordered != 0;
  return o;
}

}  // namespace certimesh::test_support
