// Which output tetrahedron of a surface-graded mesh attains each of the six angle columns
// (min/max dihedral, plane and exposed plane angle), with the background tetrahedron and
// scheme class it comes from — what a witness replay (`stuff --graded-surface
// --lattice-config`) reports, so the tetrahedron attaining a column can be named.
#pragma once
#include <array>
#include <cstdint>

#include "meshers/stuffing/surface_graded_stuffer.hpp"

namespace certimesh::stuffing {

struct ColumnExtreme {
  double angle_deg = 0;        // the column's extreme over the mesh (NaN: nothing measured)
  int32_t output_tet = -1;     // the first output tetrahedron attaining it
  int32_t background_tet = -1;  // its grid tetrahedron (SurfaceGradedParts::source)
  int32_t scheme_class = -1;   // its matched whole class (SurfaceGradedParts::source_class)
};

// Columns in verifier::Column order: min/max dihedral, min/max plane, min/max exposed plane
// (the plane angles of the boundary triangles). Angles by geometry/tet_measures.hpp's
// dihedral_deg and plane_deg.
std::array<ColumnExtreme, 6> column_extremes(const SurfaceGradedParts& p);

}  // namespace certimesh::stuffing
