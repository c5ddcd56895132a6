// The surface-graded mesher's map from its grid tetrahedra onto a scheme's whole classes,
// vertex for vertex (issue 17): the congruence cases/scheme.hpp's format 3 says a class
// stands for — the tetrahedron with its vertices' grid stars and their alpha_scales, up to
// translation, the 48 signed axis permutations, vertex order and powers of two
// (cases::whole_class_key, the one key the scheme derivation uses). The mesher applies a
// class's stencils through this correspondence: class vertex k is the grid tetrahedron's
// vertex `vertex[k]`, so cut ref 4 + e is the cut point on the grid edge between the images
// of kTetEdgeVertices[e].
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "cases/scheme.hpp"

namespace certimesh::stuffing {

class SchemeClassMap {
 public:
  explicit SchemeClassMap(const cases::Scheme& s);
  struct Match {
    int cls = -1;                     // index into the scheme's whole classes, −1: none
    std::array<int, 4> vertex{};      // class vertex k ↔ the tetrahedron's vertex vertex[k]
  };
  // star: a grid tetrahedron with its vertices' stars (stuffing::star_class), vertices in
  // the grid tetrahedron's order.
  Match match(const cases::WholeClass& star) const;

 private:
  std::map<std::vector<int64_t>, Match> by_key_;             // key → class, its key order
  mutable std::map<std::vector<int64_t>, Match> by_raw_;     // memo: translated star → match
};

}  // namespace certimesh::stuffing
