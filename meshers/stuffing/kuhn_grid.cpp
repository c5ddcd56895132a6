#include "meshers/stuffing/kuhn_grid.hpp"

#include <stdexcept>

#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_point_index.hpp"

namespace certimesh::stuffing {
namespace {

using Tet = std::array<Vec3i, 4>;

struct Leaf {
  Tet t;
  int gen;            // bisections below the top Kuhn cubes (3: the level-K grid)
  size_t k_ancestor;  // the K tetrahedron it was bisected from (itself when gen % 3 == 0)
  size_t child = 0;   // once bisected: its first child (the second follows it)
};

}  // namespace

SurfaceGradedGrid kuhn_grid(const SizeField& field, const SurfaceGradedGridOptions& o, const SchemeShapes& shapes) {
  if (!(o.spacing > 0) || o.top_level < 0 || o.top_level > 12) throw InputError("surface-graded Kuhn grid: need H > 0 and a top level in 0..12");
  // Doubled units: level-k cubes have side 2^(k+1); the top Kuhn cubes, three bisections
  // above level K, side E = 2^(K+2). Covered: the box and at least one top cube beyond it —
  // two level-K cubes, all a tetrahedron meeting the box (within one level-K cube of it) and
  // its vertices' stars (one more) can reach. No wider margin: the closure always closes,
  // so the cover's outer boundary cascades nothing inward (the red-green grid's reason for
  // its wider cover), and a star it cuts short would only be refused, never meshed.
  const int64_t E = int64_t(4) << o.top_level;
  const GridCover cover = grid_cover(o, 0, double(E));
  if (cover.cells() > 3'000'000) throw InputError("surface-graded Kuhn grid: too many top-level cubes; raise the top level or H");
  const int finest_gen = 3 * (o.top_level + 1);
  const auto level = [&](int gen) { return o.top_level + 1 - gen / 3; };
  std::vector<Leaf> leaves;
  static const int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int64_t x = cover.lo[0]; x < cover.hi[0]; ++x)
    for (int64_t y = cover.lo[1]; y < cover.hi[1]; ++y)
      for (int64_t z = cover.lo[2]; z < cover.hi[2]; ++z)
        for (const auto& ord : kOrders) {  // a monotone lattice path from corner to corner
          Vec3i p{x * E, y * E, z * E};
          Tet t;
          t[0] = p;
          for (int i = 0; i < 3; ++i) {
            p[ord[i]] += E;
            t[size_t(i + 1)] = p;
          }
          leaves.push_back({oriented_tet(t), 0, leaves.size()});
        }
  SurfaceGradedGrid g;
  PointIndex verts;
  for (const auto& l : leaves)
    for (const auto& v : l.t) verts.insert(v);
  std::vector<char> alive(leaves.size(), 1);
  const auto bisect = [&](size_t i) {
    if (leaves[i].gen >= finest_gen) throw std::logic_error("surface-graded Kuhn grid: a finest-level tetrahedron with a split edge");
    alive[i] = 0;
    const int gen = leaves[i].gen + 1;
    leaves[i].child = leaves.size();
    for (const Tet& c : cases::kuhn_bisect(leaves[i].t)) {
      for (const auto& v : c) verts.insert(v);
      leaves.push_back({oriented_tet(c), gen, gen % 3 == 0 ? leaves.size() : leaves[i].k_ancestor});
      alive.push_back(1);
    }
  };
  // A K tetrahedron refined to its eight K descendants: every leaf below it bisected until
  // three bisections below it (the closure may already have bisected some of them).
  const auto refine_k = [&](size_t a) {
    const int gen = leaves[a].gen;
    std::vector<size_t> todo{a};
    for (size_t k = 0; k < todo.size(); ++k) {
      const size_t j = todo[k];
      if (leaves[j].gen >= gen + 3) continue;
      if (alive[j]) bisect(j);
      todo.push_back(leaves[j].child);
      todo.push_back(leaves[j].child + 1);
    }
  };
  // Top: three bisections of every Kuhn cube's tetrahedra (the level-K grid, conforming).
  for (size_t i = 0; i < leaves.size(); ++i)
    if (leaves[i].gen < 3) bisect(i);
  // Size: breadth-first over the leaves not yet sized; a K leaf that refines is bisected
  // three times (its descendants appended, the K ones among them sized in turn). A closure
  // leaf at a `fine_at` vertex refines its K ancestor: the K descendants at the vertex are
  // then sized (forced) in turn down to level 0 (the point's fine_at_level), so every leaf at
  // a `fine_at` vertex ends a level-0 K tetrahedron — the retry refines closure tetrahedra too (a retry round that
  // refined only K ones added nothing where a closure tetrahedron held the vertex).
  const FineAt fine_at(o);
  const auto forced = [&](const Leaf& l) { return fine_at.forces(l.t, level(l.gen)); };
  size_t sized = 0;
  const auto size_pass = [&] {
    for (; sized < leaves.size(); ++sized) {
      const size_t i = sized;
      if (!alive[i] || leaves[i].gen >= finest_gen) continue;
      if (leaves[i].gen % 3 != 0) {
        if (forced(leaves[i])) {
          ++g.size_refinements;
          refine_k(leaves[i].k_ancestor);
        }
        continue;
      }
      // Every vertex fine (red-green's rule, surface_graded_grid.hpp): one planar transition
      // where h is monotone across a cube face.
      const double edge = o.spacing * double(int64_t(1) << level(leaves[i].gen));
      bool fine = true;
      for (const auto& v : leaves[i].t) fine = fine && field.at(o.world(v)) < edge;
      if (!(fine || forced(leaves[i]))) continue;
      ++g.size_refinements;
      refine_k(i);
    }
  };
  size_pass();
  // Closure: bisect every leaf with a grid vertex at an edge midpoint until none has one.
  const auto hanging = [&](const Tet& t) {
    for (const auto& e : kTetEdges) {
      const Vec3i a = t[size_t(e[0])], b = t[size_t(e[1])];
      if ((a.x + b.x) % 2 == 0 && (a.y + b.y) % 2 == 0 && (a.z + b.z) % 2 == 0 && verts.contains({(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2}))
        return true;
    }
    return false;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < leaves.size(); ++i) {
      if (!alive[i] || !hanging(leaves[i].t)) continue;
      bisect(i);
      ++g.balance_refinements;
      changed = true;
    }
    size_pass();
  }
  // Classification.
  PointIndex out_verts;
  for (size_t i = 0; i < leaves.size(); ++i) {
    if (!alive[i]) continue;
    append_classified(g, out_verts, leaves[i].t, level(leaves[i].gen), cases::sommerville_class(leaves[i].t), shapes, o);
  }
  g.vertices = out_verts.keys();
  return g;
}

}  // namespace certimesh::stuffing
