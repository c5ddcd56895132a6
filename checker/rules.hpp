// The placement rules of isosurface stuffing's proof (thesis §3.3, §3.1.3, §3.6), as the
// checker states them, independently of cases/:
//   * + and − vertices are not warped: they sit at their lattice points;
//   * a cut point survives only on the central part [α, 1 − α] of a +/− edge (α by the
//     edge's colour: α_long on black, α_short on red edges); an end of that part is open
//     when a cut exactly there violates the endpoint it is α from;
//   * a cut exactly α from an endpoint violates it only under the midpoint convention: red
//     edge, α_short = ½, the endpoint on Z³+(½,½,½) (§3.6); so with α_short = ½ no red cut
//     survives and no BCC tetrahedron keeps a red edge labelled + at one end, − at the other;
//   * a vertex labelled 0 lies on its asterisk: on each of its seven lines (one per pair of
//     opposite grid directions) within α of the lattice point (closed at α where a cut
//     there violates it). Along a line toward another vertex labelled 0 of the same BCC
//     tetrahedron, the line splits in the half toward it and the half away;
//   * no two vertices warp toward each other along their common edge (no mutual warp);
//   * ordered warping: no vertex warps toward a vertex labelled 0 (it either warped, or is
//     exactly zero, and an edge with a zero end carries no cut);
//   * quadruple-zero BCC tetrahedra are output only by the double-sided rows;
//   * no cut point on an edge adjoining a warped vertex: cuts lie only on edges labelled +
//     and − (checked on every stencil reference).
#pragma once
#include <array>
#include <cstdint>

namespace certimesh::check {

// Table 3.1 of the thesis (α as the decimal printed there, ordered warping, double-sided),
// rows 1..13, and certimesh's row 14 (issue 13's α search: row 7's setting, safe, any order,
// double-sided, at α = (0.225705, 0.395125)), stated here independently of meshers/.
struct Table31Row {
  double alpha_long, alpha_short;
  bool ordered, double_sided;
};
inline constexpr int kTable31Rows = 14;
const Table31Row& table31(int row);  // row 1..kTable31Rows

inline constexpr std::array<std::array<int64_t, 3>, 7> kOwnedDirections{{{2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {1, -1, -1}}};
inline constexpr std::array<std::array<int, 2>, 6> kEdgeVertices{{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

inline int parity(const std::array<int64_t, 3>& p) { return int(p[0] & 1); }
inline bool is_black(const std::array<int64_t, 3>& d) { return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] == 4; }

struct RowRules {
  double alpha_long = 0, alpha_short = 0;
  bool ordered = false, double_sided = false;
  // A cut exactly α from an endpoint violates it (the midpoint convention).
  bool takes_alpha(bool black, bool odd_end) const { return !black && alpha_short == 0.5 && odd_end; }
  double alpha(bool black) const { return black ? alpha_long : alpha_short; }
  // Does a cut survive anywhere on an edge from v (parity odd_v) of this colour?
  bool cut_survives(bool black, bool odd_v) const {
    const double a = alpha(black);
    const bool odd_w = black ? odd_v : !odd_v;
    if (a > 1 - a) return false;
    return a < 1 - a || (!takes_alpha(black, odd_v) && !takes_alpha(black, odd_w));
  }
};

}  // namespace certimesh::check
