// THE stencil table of isosurface stuffing (thesis §3.1.4, Fig. 3.3).
//
// One entry per (BCC tetrahedron orientation, sign pattern): 12 × 81 entries, built once
// from the rules, never typed in:
//   * the region kept inside a BCC tetrahedron is the hull of its + and 0 vertices and of
//     the cut points on its +/− edges;
//   * a quadrilateral on a BCC face with a truncated black edge is split by the diagonal
//     that adjoins that edge's cut point;
//   * a quadrilateral with a whole black edge ab is split by the Parity Rule (reversed when
//     a, b lie on Z³+(½,½,½));
//   * the quadrilateral of the cut surface inside a prism (pattern ++−−) takes the diagonal
//     that admits a 3-tetrahedron split;
//   * the kept region is then split into 1–3 tetrahedra whose boundary is exactly those
//     triangles, found by exhaustive search and checked positively oriented.
// The same table is read by the uniform mesher, the graded mesher and the proof engine's
// case enumerator (cases/), so what is proved is what is emitted.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/bcc_lattice.hpp"

namespace certimesh::stuffing {

// Vertex sign digits of a pattern: pattern = Σ digit(s_i) · 3^i.
enum class Sign : int8_t { Minus = -1, Zero = 0, Plus = 1 };
inline constexpr int sign_digit(Sign s) { return int(s) + 1; }
inline constexpr int kPatterns = 81;
inline constexpr int pattern_of(Sign s0, Sign s1, Sign s2, Sign s3) {
  return sign_digit(s0) + 3 * sign_digit(s1) + 9 * sign_digit(s2) + 27 * sign_digit(s3);
}
inline constexpr Sign pattern_sign(int pattern, int vertex) {
  for (int i = 0; i < vertex; ++i) pattern /= 3;
  return Sign(pattern % 3 - 1);
}
// The same pattern with + and − exchanged (exterior meshing, double-sided).
inline constexpr int swapped_pattern(int pattern) {
  int out = 0, scale = 1;
  for (int i = 0; i < 4; ++i, scale *= 3, pattern /= 3) out += (2 - pattern % 3) * scale;
  return out;
}

// A vertex reference inside a BCC tetrahedron: 0..3 its vertices, 4..9 the cut point on
// tetrahedron edge (ref − 4) in bcc::kTetEdgeVertices order.
inline constexpr uint8_t kCutRef0 = 4;
inline constexpr bool is_cut_ref(uint8_t r) { return r >= kCutRef0; }

struct StencilTet {
  std::array<uint8_t, 4> ref;  // positively oriented
  uint8_t surface_faces;       // bit f set: face kTetFaces[f] has all three vertices on the zero-surface
};

struct StencilEntry {
  uint8_t count = 0;                 // 0..3 output tetrahedra
  bool quadruple_zero = false;       // all four vertices 0: the whole tetrahedron, policy decides
  std::array<StencilTet, 3> tets{};
};

// Which rules build the table. The defaults are the thesis's; the flips exist so mutation
// tests can show the proof engine notices a wrong rule.
struct StencilRules {
  bool flip_parity_rule = false;       // choose the other Parity-Rule diagonal
  bool flip_truncated_black = false;   // choose the diagonal away from the black edge's cut point
  // Apply the Z³ sense of the Parity Rule on Z³+(½,½,½) too (the thesis reverses it there,
  // so both sides of an isosurface can use the same stencils).
  bool no_parity_reversal = false;
  // Replace the Parity Rule by a naive one: the diagonal from the black edge's
  // lexicographically smaller end (so the prism's two diagonals can share an endpoint).
  bool naive_whole_black_diagonal = false;
};

class StencilTable {
 public:
  explicit StencilTable(const StencilRules& rules = {});
  // The table the meshers use (default rules), built once.
  static const StencilTable& standard();

  const StencilEntry& entry(int orientation, int pattern) const { return entries_[orientation * kPatterns + pattern]; }
  const StencilRules& rules() const { return rules_; }
  // FNV-1a over every entry: the proof's reference records it, CI compares it.
  uint64_t fingerprint() const { return fingerprint_; }
  std::string fingerprint_hex() const;
  // Entries where the rules left the cut-surface diagonal undetermined (the first valid one
  // was taken). Zero for the thesis's rules.
  int ambiguous_entries() const { return ambiguous_; }

 private:
  StencilRules rules_;
  std::array<StencilEntry, 12 * kPatterns> entries_{};
  uint64_t fingerprint_ = 0;
  int ambiguous_ = 0;
};

}  // namespace certimesh::stuffing
