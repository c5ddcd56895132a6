// Table 3.3 of the thesis: the dihedral angles and radius-edge ratios of the four kinds of
// graded background tetrahedra, enclosed with MPFR intervals (128 bits) for the very
// tetrahedra the graded proof enumerates (cases/graded_cases.hpp) and the leaf BCC one.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace certimesh::verifier {

struct KindQuality {
  std::string kind;                                   // "BCC", "bisected", ...
  std::string tag;                                    // class tag ("leaf" for the BCC grid's)
  std::array<std::array<double, 2>, 6> dihedral_deg;  // enclosures, ascending
  std::array<double, 2> radius_edge;                  // enclosure
};

// One row per kind: BCC (leaf, orientation 0), bisected, quadrisected, half-pyramid.
std::vector<KindQuality> table33();

}  // namespace certimesh::verifier
