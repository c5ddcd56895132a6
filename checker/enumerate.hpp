// The checker's own enumeration of the uniform cases (rules.hpp): every output tetrahedron
// of every stencil entry with every placement of its vertices, and the placements of a
// lone BCC tetrahedron for the safety decision. Cases are keyed as FORMAT.md lists them:
// (orientation, pattern, tetrahedron, four placement codes).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "checker/exact.hpp"
#include "checker/rules.hpp"
#include "checker/stencil.hpp"

namespace certimesh::check {

inline int pattern_sign(int pattern, int vertex) {
  for (int i = 0; i < vertex; ++i) pattern /= 3;
  return pattern % 3 - 1;
}

inline uint64_t uniform_key(int o, int pattern, int tet, const std::array<uint8_t, 4>& code) {
  uint64_t k = uint64_t(o) << 56 | uint64_t(pattern) << 48 | uint64_t(tet) << 40;
  for (int i = 0; i < 4; ++i) k |= uint64_t(code[i]) << (8 * (3 - i));
  return k;
}

// Every case of the row, as sorted keys.
std::vector<uint64_t> enumerate_uniform(const Stencil& st, const RowRules& r);

// A placement code with the BCC vertex a half-line points at (−1: none).
struct Placed {
  uint8_t code = 0;
  int8_t toward = -1;
};
// The asterisk of BCC vertex k of orientation o (its lattice point P), given which of the
// four BCC vertices are labelled 0.
std::vector<Placed> asterisk(const Stencil& st, int o, int k, const std::array<bool, 4>& zero, const RowRules& r);

// The closed point set of a placement of a stencil reference, and whether each end belongs
// to the open set the vertex ranges over (for the exact safety decision).
struct PlacementSet {
  XSeg seg;
  bool point = false;
  bool e0_closed = true, e1_closed = true;
};
PlacementSet placement_set(const Stencil& st, const Scale& sc, const RowRules& r, int o, uint8_t ref, uint8_t code);
// The same for a vertex at lattice point P (graded classes): fixed, or an asterisk half.
PlacementSet placement_at(const Scale& sc, const RowRules& r, const std::array<int64_t, 3>& P, uint8_t code);

struct Safety {
  bool safe = true, approaches_degenerate = false;
  int64_t checked = 0;
};
// Can a BCC tetrahedron invert (any signs, any vertices warped)? Exact.
Safety decide_safety(const Stencil& st, const RowRules& r, int threads);

}  // namespace certimesh::check
