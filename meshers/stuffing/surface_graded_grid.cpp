#include "meshers/stuffing/surface_graded_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_point_index.hpp"
#include "meshers/stuffing/kuhn_grid.hpp"

namespace certimesh::stuffing {
namespace {

using Tet = std::array<Vec3i, 4>;

cases::WholeClass bare(const Tet& t) {
  cases::WholeClass w;
  w.v = t;
  return w;
}

bool even_mid(const Vec3i& a, const Vec3i& b) { return (a.x + b.x) % 2 == 0 && (a.y + b.y) % 2 == 0 && (a.z + b.z) % 2 == 0; }
Vec3i mid(const Vec3i& a, const Vec3i& b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2}; }

struct Leaf {
  Tet t;
  int level;
};

}  // namespace

SchemeShapes::SchemeShapes(const cases::Scheme& s) : name_(s.name) {
  for (const auto& w : s.whole) {
    const auto key = cases::whole_class_key(bare(w.v));
    if (by_key_.emplace(key, int(tags_.size())).second) {
      tags_.push_back(w.tag);
      kinds_.push_back(w.kind);
    }
  }
}

int SchemeShapes::classify(const std::array<Vec3i, 4>& t) const {
  std::vector<int64_t> raw;
  for (int k = 1; k < 4; ++k) {
    const Vec3i d = t[size_t(k)] - t[0];
    raw.insert(raw.end(), {d.x, d.y, d.z});
  }
  const auto it = by_raw_.find(raw);
  if (it != by_raw_.end()) return it->second;
  const auto k = by_key_.find(cases::whole_class_key(bare(t)));
  const int shape = k == by_key_.end() ? -1 : k->second;
  by_raw_.emplace(raw, shape);
  return shape;
}

Vec3d SurfaceGradedGrid::world(int32_t v, const SurfaceGradedGridOptions& o) const { return o.world(vertices[size_t(v)]); }

std::string SurfaceGradedGridOptions::where(const Vec3i& p) const {
  const Vec3d w = world(p);
  return "(" + std::to_string(w.x) + ", " + std::to_string(w.y) + ", " + std::to_string(w.z) + ")";
}

FineAt::FineAt(const SurfaceGradedGridOptions& o) {
  if (!o.fine_at_level.empty() && o.fine_at_level.size() != o.fine_at.size()) throw std::logic_error("surface-graded grid: fine_at_level and fine_at differ in size");
  for (size_t i = 0; i < o.fine_at.size(); ++i) {
    const int8_t l = o.fine_at_level.empty() ? int8_t(0) : o.fine_at_level[i];
    const auto [id, fresh] = at_.insert(o.fine_at[i]);
    if (fresh) level_.push_back(l);
    else level_[size_t(id)] = std::min(level_[size_t(id)], l);  // listed twice: the finer
  }
}

bool FineAt::forces(const std::array<Vec3i, 4>& t, int level) const {
  for (const auto& v : t) {
    const int32_t id = at_.find(v);
    if (id >= 0 && level_[size_t(id)] < level) return true;
  }
  return false;
}

std::array<Vec3i, 4> oriented_tet(std::array<Vec3i, 4> t) {
  const int64_t o = orient6(t[0], t[1], t[2], t[3]);
  if (o == 0) throw std::logic_error("surface-graded grid: a flat tetrahedron");
  if (o < 0) std::swap(t[2], t[3]);
  return t;
}

void append_classified(SurfaceGradedGrid& g, PointIndex& ids, const std::array<Vec3i, 4>& t, int level, const std::string& closure,
                       const SchemeShapes& shapes, const SurfaceGradedGridOptions& o) {
  const int s = shapes.classify(t);
  if (s < 0)
    throw InputError(std::string(o.family == GridFamily::Kuhn ? "surface-graded Kuhn grid" : "surface-graded grid") + ": a level-" + std::to_string(level) +
                     " " + closure + " background tetrahedron at " + o.where(t[0]) + " matches no class of scheme " + shapes.scheme_name());
  std::array<int32_t, 4> v;
  for (int k = 0; k < 4; ++k) v[size_t(k)] = ids.insert(t[size_t(k)]).first;
  g.tets.push_back(v);
  g.shape.push_back(s);
  g.level.push_back(int8_t(level));
  g.closure.push_back(closure);
}

GridCover grid_cover(const SurfaceGradedGridOptions& o, double reach, double cell) {
  const double half = 0.5 * o.spacing;
  GridCover c;
  for (int a = 0; a < 3; ++a) {
    const double l = ((a == 0 ? o.lo.x : a == 1 ? o.lo.y : o.lo.z) - (a == 0 ? o.origin.x : a == 1 ? o.origin.y : o.origin.z)) / half;
    const double u = ((a == 0 ? o.hi.x : a == 1 ? o.hi.y : o.hi.z) - (a == 0 ? o.origin.x : a == 1 ? o.origin.y : o.origin.z)) / half;
    if (!(std::abs(l) < 1e12 && std::abs(u) < 1e12) || l > u) throw InputError("surface-graded grid: the box is empty or too large for the spacing");
    c.reach_lo[size_t(a)] = l - reach;
    c.reach_hi[size_t(a)] = u + reach;
    c.lo[size_t(a)] = int64_t(std::floor(c.reach_lo[size_t(a)] / cell)) - 1;
    c.hi[size_t(a)] = int64_t(std::ceil(c.reach_hi[size_t(a)] / cell)) + 1;
  }
  return c;
}

SurfaceGradedGrid surface_graded_grid(const SizeField& h, const SurfaceGradedGridOptions& o, const SchemeShapes& shapes) {
  return o.family == GridFamily::Kuhn ? kuhn_grid(h, o, shapes) : red_green_grid(h, o, shapes);
}

SurfaceGradedGrid red_green_grid(const SizeField& field, const SurfaceGradedGridOptions& o, const SchemeShapes& shapes) {
  if (!(o.spacing > 0) || o.top_level < 0 || o.top_level > 12) throw InputError("surface-graded grid: need H > 0 and a top level in 0..12");
  // Level-K BCC tetrahedra over the box: corners on E·Z³, centres on E·Z³ + E/2, E the
  // level's black edge in doubled units; around each pair of adjacent centres, the four
  // tetrahedra on the edges of the square face between them.
  // The grid is balanced over the box grown by two level-K black edges (`reach`, doubled
  // units): a tetrahedron with a vertex in the box lies within one black edge of it, and its
  // vertices' stars within two. Beyond that, one more layer of level-K cells, refined by size
  // alone, so the balanced region never sees the cover's jagged outer boundary (there a
  // tetrahedron misses neighbours, and the split edges it sees are no transition of the
  // scheme — balancing it cascades inward through the whole grid).
  const int64_t E = int64_t(2) << o.top_level;
  const GridCover cover = grid_cover(o, 2 * double(E), double(E));
  const auto& lo = cover.lo;
  const auto& hi = cover.hi;
  const auto& reach_lo = cover.reach_lo;
  const auto& reach_hi = cover.reach_hi;
  const auto within_reach = [&](const Tet& t) {
    for (int a = 0; a < 3; ++a) {
      const auto c = [&](const Vec3i& p) { return double(a == 0 ? p.x : a == 1 ? p.y : p.z); };
      const double mn = std::min({c(t[0]), c(t[1]), c(t[2]), c(t[3])}), mx = std::max({c(t[0]), c(t[1]), c(t[2]), c(t[3])});
      if (mx < reach_lo[size_t(a)] || mn > reach_hi[size_t(a)]) return false;
    }
    return true;
  };
  if (cover.cells() > 20'000'000) throw InputError("surface-graded grid: too many top-level tetrahedra; raise the top level or H");
  std::vector<Leaf> leaves;
  for (int64_t x = lo[0]; x < hi[0]; ++x)
    for (int64_t y = lo[1]; y < hi[1]; ++y)
      for (int64_t z = lo[2]; z < hi[2]; ++z) {
        const Vec3i c{x * E + E / 2, y * E + E / 2, z * E + E / 2};
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, e = (a + 2) % 3;
          Vec3i ea{0, 0, 0}, eb{0, 0, 0}, ee{0, 0, 0};
          ea[a] = E / 2, eb[b] = E / 2, ee[e] = E / 2;
          const Vec3i c2 = c + 2 * ea, f = c + ea;
          const Vec3i q[4] = {f + eb + ee, f - eb + ee, f - eb - ee, f + eb - ee};
          for (int i = 0; i < 4; ++i) leaves.push_back({oriented_tet({c, c2, q[i], q[(i + 1) % 4]}), o.top_level});
        }
      }
  SurfaceGradedGrid g;
  PointIndex verts;
  for (const auto& l : leaves)
    for (const auto& v : l.t) verts.insert(v);
  std::vector<char> alive(leaves.size(), 1);
  const auto refine = [&](size_t i) {
    alive[i] = 0;
    const int lv = leaves[i].level - 1;
    for (const Tet& c : cases::red_children(leaves[i].t)) {
      for (const auto& v : c) verts.insert(v);
      leaves.push_back({oriented_tet(c), lv});
      alive.push_back(1);
    }
  };
  // Size: breadth-first over the leaves not yet sized (new children are visited as they are
  // appended) — after the balance too, whose children can be fine enough to refine.
  const FineAt fine_at(o);
  size_t sized = 0;
  const auto size_pass = [&] {
    for (; sized < leaves.size(); ++sized) {
      const size_t i = sized;
      if (!alive[i] || leaves[i].level == 0) continue;
      // Every vertex fine (not any vertex, nor the centroid): where h is monotone across a
      // lattice plane the refined region is the tetrahedra with all vertices on its fine
      // side — bounded by a lattice plane, the transition of the scheme's red-green patch
      // (cases::red_green_patch), whose green closures are the scheme's classes. The
      // centroid alone gives that only for half the positions of the threshold (a BCC
      // tetrahedron straddling a (001) lattice plane has its centroid on it).
      const double edge = o.spacing * double(int64_t(1) << leaves[i].level);
      bool fine = true;
      for (const auto& v : leaves[i].t) fine = fine && field.at(o.world(v)) < edge;
      fine = fine || fine_at.forces(leaves[i].t, leaves[i].level);
      if (fine) {
        refine(i);
        ++g.size_refinements;
      }
    }
  };
  size_pass();
  // The split edges of a leaf, in kTetEdges order; false when an edge is split twice.
  const auto split_edges = [&](const Tet& t, std::vector<std::pair<int, int>>& split) {
    split.clear();
    for (const auto& e : kTetEdges) {
      const Vec3i a = t[size_t(e[0])], b = t[size_t(e[1])];
      if (!even_mid(a, b)) continue;
      const Vec3i m = mid(a, b);
      if (!verts.contains(m)) continue;
      split.push_back({e[0], e[1]});
      if ((even_mid(a, m) && verts.contains(mid(a, m))) || (even_mid(m, b) && verts.contains(mid(m, b)))) return false;
    }
    return true;
  };
  // Can the leaf be closed green with the scheme's shapes?
  const auto closable = [&](const Tet& t, const std::vector<std::pair<int, int>>& split) {
    if (split.empty()) return true;
    if (split.size() > 3) return false;
    if (split.size() == 3) {  // only three edges of one face
      int count[4] = {0, 0, 0, 0};
      for (const auto& [i, j] : split) ++count[i], ++count[j];
      for (int c : count)
        if (c == 1 || c == 3) return false;
    }
    std::string kind;
    for (const Tet& c : cases::green_children(t, split, kind))
      if (shapes.classify(c) < 0) return false;
    return true;
  };
  std::vector<std::pair<int, int>> split;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < leaves.size(); ++i) {
      if (!alive[i]) continue;
      const Tet t = leaves[i].t;
      if (!within_reach(t)) continue;
      if (!split_edges(t, split) || !closable(t, split)) {
        if (leaves[i].level == 0) throw std::logic_error("surface-graded grid: a finest-level tetrahedron with a split edge");
        refine(i);
        ++g.balance_refinements;
        changed = true;
      }
    }
    size_pass();
  }
  // Green closure and classification.
  PointIndex out_verts;
  for (size_t i = 0; i < leaves.size(); ++i) {
    if (!alive[i]) continue;
    const Tet& t = leaves[i].t;
    // Out of reach, a tetrahedron the scheme cannot close is left out (nothing the mesher
    // outputs, or a star it reads, touches it).
    const bool ok = split_edges(t, split) && closable(t, split);
    if (!ok && !within_reach(t)) continue;
    std::string kind = "red";
    std::vector<Tet> kids = split.empty() ? std::vector<Tet>{t} : cases::green_children(t, split, kind);
    if (split.empty()) kind = "red";
    for (const Tet& c : kids) append_classified(g, out_verts, oriented_tet(c), leaves[i].level, kind, shapes, o);
  }
  g.vertices = out_verts.keys();
  return g;
}

}  // namespace certimesh::stuffing
