// The graded case model (thesis §3.5.3), re-derived as far as the checker can from the
// certificate's five background classes: each class's shape (its exact dihedral angles are
// those of its kind in Table 3.3), and each vertex's admissible warp directions by exact
// integer overlap tests of the leaf BCC fan around the warp's edge, as the model states
// them (cases/graded_cases.hpp, whose statements — not code — are followed here):
//   level 0 (a half-pyramid in a leaf cube over a face s): direction d is admissible at v
//     if no leaf BCC tetrahedron of the fan of edge (v, v + d) overlaps the class's interior
//     and none lies in the cube across s (which is not a leaf);
//   level ≥ 1: if no leaf cube the fan lies in overlaps the class's interior.
// Then the cases: every set of warped vertices but all four; the extra-octant rule (the
// red-red-blue face of a level-0 half-pyramid never has its three vertices warped), the
// diagonal-octant rule (never both ends of its blue diagonal), each warped vertex on the
// half of an admissible direction's asterisk line toward the neighbour, and, with ordered
// warping and α_short = ½, a vertex that is a red neighbour of another's target is warped.
// What is taken from the certificate as given: that the five classes are the non-leaf
// background tetrahedra of a graded grid up to symmetry and scale (§3.5.2), and which face
// is protected (red-red-blue) and which vertices are the blue diagonal (checked: the face
// has two red edges and a blue one, the diagonal is the blue edge).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "checker/reader.hpp"
#include "checker/rules.hpp"
#include "checker/stencil.hpp"

namespace certimesh::check {

struct GradedClass {
  uint8_t kind = 0, level = 0;  // kind: 0 BCC, 1 bisected, 2 quadrisected, 3 half-pyramid
  std::string tag;
  std::array<std::array<int64_t, 3>, 4> v{};
  bool has_base_cube = false;
  std::array<int64_t, 3> base_cube{};
  int protected_face = -1;
  uint8_t diagonal_mask = 0;
  std::array<std::vector<uint8_t>, 4> directions;  // admissible, as FORMAT.md's direction indices
};

std::vector<GradedClass> read_graded_classes(ByteReader& r);
// Throws Rejection("graded case model", ...) where a class's shape, protected face or
// admissible directions differ from what the checker derives.
void check_graded_classes(const std::vector<GradedClass>& classes, const Stencil& st);

inline uint64_t graded_key(int cls, const std::array<uint8_t, 4>& code) {
  uint64_t k = uint64_t(cls) << 32;
  for (int i = 0; i < 4; ++i) k |= uint64_t(code[i]) << (8 * (3 - i));
  return k;
}
// rules: bit 0 extra-octants, 1 red-target-neighbours-warp, 2 diagonal-octants.
std::vector<uint64_t> enumerate_graded(const std::vector<GradedClass>& classes, const RowRules& r, uint8_t rules);
// The direction vector of FORMAT.md's direction index d (0..13).
std::array<int64_t, 3> direction(int d);
// The placement code of a warp along direction d.
inline uint8_t warp_code(int d) { return uint8_t(2 + 3 * (d / 2) + (d % 2 == 0 ? 1 : 2)); }

}  // namespace certimesh::check
