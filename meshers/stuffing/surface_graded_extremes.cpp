#include "meshers/stuffing/surface_graded_extremes.hpp"

#include <cmath>
#include <limits>

#include "geometry/tet_measures.hpp"

namespace certimesh::stuffing {

std::array<ColumnExtreme, 6> column_extremes(const SurfaceGradedParts& p) {
  std::array<ColumnExtreme, 6> x;
  for (int c = 0; c < 6; ++c) x[size_t(c)].angle_deg = std::numeric_limits<double>::quiet_NaN();
  const auto see = [&](int column, double a, int32_t tet) {
    ColumnExtreme& e = x[size_t(column)];
    const bool lower = column % 2 == 0;
    if (!(std::isnan(e.angle_deg) || (lower ? a < e.angle_deg : a > e.angle_deg))) return;
    e.angle_deg = a;
    e.output_tet = tet;
    e.background_tet = p.source[size_t(tet)];
    e.scheme_class = p.source_class[size_t(tet)];
  };
  const auto& V = p.mesh.vertices;
  for (size_t t = 0; t < p.mesh.tets.size(); ++t) {
    const auto& T = p.mesh.tets[t];
    for (const auto& e : kTetEdges) {
      const double a = dihedral_deg(V[size_t(T[size_t(e[0])])], V[size_t(T[size_t(e[1])])], V[size_t(T[size_t(e[2])])], V[size_t(T[size_t(e[3])])]);
      see(0, a, int32_t(t));
      see(1, a, int32_t(t));
    }
    for (const auto& f : kTetFaces)
      for (int k = 0; k < 3; ++k) {
        const double a = plane_deg(V[size_t(T[size_t(f[k])])], V[size_t(T[size_t(f[(k + 1) % 3])])], V[size_t(T[size_t(f[(k + 2) % 3])])]);
        see(2, a, int32_t(t));
        see(3, a, int32_t(t));
      }
  }
  for (size_t b = 0; b < p.mesh.boundary.size(); ++b) {
    const auto& tri = p.mesh.boundary[b];
    for (int k = 0; k < 3; ++k) {
      const double a = plane_deg(V[size_t(tri[size_t(k)])], V[size_t(tri[size_t((k + 1) % 3)])], V[size_t(tri[size_t((k + 2) % 3)])]);
      see(4, a, p.boundary_tet[b]);
      see(5, a, p.boundary_tet[b]);
    }
  }
  return x;
}

}  // namespace certimesh::stuffing
