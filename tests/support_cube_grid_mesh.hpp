// A grid of unit cubes, each split into the 6 Kuhn tetrahedra around its main diagonal:
// conforming across cubes, exactly known volume and topology. Test support for the writers,
// readers and quality checks (not a mesher).
#pragma once
#include <functional>

#include "mesh/tet_mesh.hpp"

namespace certimesh {

// nx*ny*nz cubes of side h with origin at 0; `keep(i, j, k)` (when given) selects cubes,
// e.g. a ring of cubes for a torus. Tets are positively oriented; boundary = one-owner
// faces; tet_region empty.
TetMesh cube_grid_mesh(int nx, int ny, int nz, double h = 1.0,
                       const std::function<bool(int, int, int)>& keep = {});

}  // namespace certimesh
