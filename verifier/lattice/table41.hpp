// Table 4.1: every tetrahedron, up to symmetry, with vertices in SC_k (resp. BCC_k) and
// no point of the next-coarser lattice BCC_{k+1} (resp. SC_k) strictly inside its
// circumsphere — computed by complete enumeration in exact arithmetic.
//
// Finiteness (Lemma 10): the open circumball of such a tetrahedron is empty of the coarser
// lattice C, so its radius is at most r(C), the covering radius (a larger open ball always
// contains a point of C). r(C)² is computed exactly (proposition2.hpp), and every
// tetrahedron with circumradius <= r(C) is enumerated modulo translations of C
// (tet_enumeration.hpp). Symmetry: translations of C and the cube group O_h map the fine
// lattice and C onto themselves, so emptiness, angles and ratios are constant on orbits.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "verifier/lattice/decimal.hpp"
#include "verifier/lattice/tet_classes.hpp"

namespace certimesh::verifier::lattice {

struct Table41Options {
  Lattice fine = certimesh::lattice::SC(0);
  std::optional<Lattice> coarse;      // default next_coarser(fine); tests mis-scale it
  int unit = 0;                       // grid 2^unit (SC_0 and BCC_1 are integer at 0)
  std::optional<Ratio> max_radius2;   // default r(coarse)² (Lemma 10); tests shrink it
};

struct Table41Row {
  std::string lattice;                 // "SC" | "BCC" (the kind of `fine`)
  Decimal min_dihedral, max_dihedral;  // degrees, correctly rounded to 4 places
  Decimal radius_edge;                 // correctly rounded to 4 places
  bool same_lattice_inside = false;    // a point of `fine` strictly inside (every orbit)
  bool same_lattice_inside_mixed = false;  // the orbits of this congruence class disagree
  Tet example;                         // grid units (unit of the part)
  TetFacts facts;                      // exact measures of the example
  int64_t orbits = 0, members = 0;
};

struct Table41Part {
  Lattice fine, coarse;
  int unit = 0;
  Ratio max_radius2;          // grid units²
  bool radius_from_lemma10 = true;
  EnumerationStats stats;
  int64_t empty_tetrahedra = 0;  // normal forms with no coarse point strictly inside
  int64_t orbits = 0;
  std::vector<Table41Row> rows;
  double seconds = 0;
};

Table41Part table41_part(const Table41Options& options);

// The thesis's table: SC_0 (coarser BCC_1) and BCC_1 (coarser SC_1), grid unit 1.
struct Table41 {
  std::vector<Table41Part> parts;
  size_t row_count() const { return parts.empty() ? 0 : parts[0].rows.size() + (parts.size() > 1 ? parts[1].rows.size() : 0); }
};
Table41 table41();

}  // namespace certimesh::verifier::lattice
