// Proposition 2 of the thesis, computed: e(L) (minimum distance) and r(L) (covering
// radius: the largest empty open ball, found at the Voronoi vertices) for SC_k, BCC_k
// and FCC_k. Nothing is typed in; the values come from geometry/lattices.hpp's exact
// searches, and are returned as exact squares in absolute units (2^k scaling included).
#pragma once
#include <string>
#include <vector>

#include "geometry/lattices.hpp"
#include "verifier/lattice/exact_tet.hpp"

namespace certimesh::verifier::lattice {

struct LatticeConstants {
  certimesh::lattice::Lattice lattice;
  Ratio e2;                    // e(L)², absolute units
  Ratio r2;                    // r(L)², absolute units
  std::string voronoi_vertex;  // a centre of a largest empty ball, e.g. "(1/2, 1/4, 0)"
  int64_t voronoi_candidates = 0;
};

// Exact e(L)² and r(L)² for L (computed on L's own finest grid, then scaled).
LatticeConstants lattice_constants(const certimesh::lattice::Lattice& L);

// r(L)² on a given grid (grid units²): the circumradius bound of Lemma 10 used by the checks.
Ratio covering_radius2_on_grid(const certimesh::lattice::Lattice& L, int unit);

// "(a, b, c)" with each coordinate 2^unit·p_i written as an exact fraction.
std::string point_str(const Vec3i& p, int unit);
std::string point_str(const std::array<i128, 3>& num, i128 den, int unit);

}  // namespace certimesh::verifier::lattice
