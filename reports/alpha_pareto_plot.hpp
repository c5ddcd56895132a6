// The SVG plot of proven Pareto fronts of α (`certimesh search-alpha --pareto ... --plot`):
// one series per front (a setting), drawn from the JSON that `search-alpha --pareto` writes
// (app/cmd_search_alpha.cpp: "pareto", "setting", "front", "steps", "thesis_rows").
//   x: the second column, y: the first (both in degrees), linear axes with ticks and labels;
//   each front's proven points (filled circles, joined in order of x), its certificate
//   staircase (dashed: no α of the region gives a pair beyond it, verifier/alpha/pareto.hpp),
//   and the thesis's Table 3.1 rows of that setting, proven at their α (diamonds, labelled
//   "row N"); a legend names every series.
#pragma once
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace certimesh::reports {

// Throws InputError when the fronts are empty or do not share the same two columns.
std::string pareto_svg(const std::vector<nlohmann::json>& fronts);

// The staircase of a front's certificate as (x, y) corners in degrees, left to right: for an
// α whose second column is at x, the first column cannot be better than y (verifier/alpha/
// pareto.hpp). Empty when the ends' certificates are missing.
std::vector<std::array<double, 2>> certificate_staircase(const nlohmann::json& front);

}  // namespace certimesh::reports
