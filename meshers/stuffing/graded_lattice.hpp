// The leaf lattice of the graded mesher: the corners and centres of the leaf cubes and the
// edges of the leaf BCC tetrahedra (each leaf's 12 cube edges and 8 centre–corner edges,
// and the centre–centre edge to each face neighbour that is a leaf).
//
// Only these edges can carry cut points: the mesher rejects a surface that crosses any
// other background tetrahedron (graded_stuffer.hpp), and every edge of a leaf BCC
// tetrahedron is one of them. So cut points and warping (cut_points.cpp, warping.cpp) run
// on a SparseLattice with these edges alone — the extra-octant rule's lattice, and the
// mesh's, whose coarser background vertices are points without edges: a point without a
// cut edge is never violated, and at every leaf point the order of its edges (by
// bcc::kDirections, one edge per direction) is the order they have among all background
// edges, so warping does exactly what it does on the whole background grid.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "meshers/stuffing/graded_octree.hpp"
#include "meshers/stuffing/lattice_grid.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {

// The leaf BCC edges of `points` points (leaf_points: the leaves' probes' ids among them) as
// SparseLattice's neighbour table: per point and bcc::kDirections direction, the point the
// leaf edge that way leads to, or −1.
std::vector<std::array<int32_t, 14>> leaf_neighbours(const CubeSet& leaves, const LeafPoints& leaf_points, size_t points);

struct LeafLattice {
  SparseLattice lattice;   // the leaves' corners and centres in (z, y, x) order, leaf_neighbours
  LeafPoints leaf_points;
  // Its cut points as compute_cut_points left them (PointState's edge_cut and cuts), when
  // from_function computed them: a lattice with these edges and more points without edges
  // (the mesh's) has exactly these cut points.
  std::vector<int32_t> edge_cut;
  std::vector<CutPoint> cuts;
  // Or, lattice left empty (from_function's last round looked only near the leaves it had
  // just added), the fractions of every cut leaf edge: compute_cut_points with this cache
  // gives a lattice with the leaf edges the same cut points without evaluating f.
  CutCache cache;
};
// The leaves' lattice, its points found among `probes` (which evaluated every probe of every
// leaf; std::logic_error otherwise), not in a hash table of their own. origin, h: the mesh
// lattice's (world positions and edge lengths). probe_ids (optional) receives each lattice
// point's id in probes (for ProbeValues::value).
LeafLattice leaf_lattice(const CubeSet& leaves, const ProbeValues& probes, const Vec3d& origin, double h, std::vector<int32_t>* probe_ids = nullptr);

}  // namespace certimesh::stuffing
