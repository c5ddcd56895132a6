#include "meshers/stuffing/graded_octree.hpp"

#include <algorithm>
#include <cmath>
#include <unistd.h>

#include "geometry/errors.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

int64_t floor_div(int64_t v, int64_t w) {
  const int64_t q = v / w;
  return (v % w != 0 && ((v < 0) != (w < 0))) ? q - 1 : q;
}

std::string cube_where(const Vec3i& c) {
  return "leaf cube (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

// The level-L cube keys whose closed cube contains point m (doubled coordinates): 1, 2, 4
// or 8 keys.
struct CubeList {
  std::array<Vec3i, 8> key;
  int n = 0;
  const Vec3i* begin() const { return key.data(); }
  const Vec3i* end() const { return key.data() + n; }
};
CubeList cubes_containing(int L, const Vec3i& m) {
  const int64_t W = GradedOctree::width(L);
  std::array<std::array<int64_t, 2>, 3> opt{};
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) {
    const int64_t fl = floor_div(m[a], W);
    if (fl * W == m[a]) {
      opt[a] = {fl - 1, fl};
      n[a] = 2;
    } else {
      opt[a] = {fl, fl};
      n[a] = 1;
    }
  }
  CubeList out;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) out.key[size_t(out.n++)] = {opt[0][i], opt[1][j], opt[2][k]};
  return out;
}

double physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 8e9;
}

}  // namespace

double ProbeValues::at(const Vec3i& p) {
  const auto it = map_.find(p);
  if (it != map_.end()) return it->second;
  const double v = eval_(p);
  map_.emplace(p, v);
  return v;
}

bool crossing_cube(const Vec3i& cube, ProbeValues& f) {
  bool nonneg = false, nonpos = false;
  const double c = f.at(cube_centre(cube));
  nonneg |= c >= 0;
  nonpos |= c <= 0;
  for (int k = 0; k < 8; ++k) {
    const double v = f.at(cube_corner(cube, k));
    nonneg |= v >= 0;
    nonpos |= v <= 0;
  }
  return nonneg && nonpos;
}

int64_t enforce_continuation_condition(CubeSet& leaves, ProbeValues& f, const CubeRange& range) {
  std::vector<Vec3i> work(leaves.begin(), leaves.end());
  int64_t added = 0;
  const auto add = [&](const Vec3i& n) {
    if (!leaves.insert(n).second) return;
    if (!range.contains(n))
      throw InputError("the isosurface reaches the border of the box the cut function declares as its bounds (" + cube_where(n) + ")");
    work.push_back(n);
    ++added;
  };
  while (!work.empty()) {
    const Vec3i o = work.back();
    work.pop_back();
    const double c = f.at(cube_centre(o));
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = f.at(cube_corner(o, k));
    // A face with a nonpositive and a nonnegative vertex: the same-size leaf across it.
    for (int a = 0; a < 3; ++a)
      for (int t = 0; t < 2; ++t) {
        bool nonpos = false, nonneg = false;
        for (int k = 0; k < 8; ++k)
          if (((k >> a) & 1) == t) {
            nonpos |= v[k] <= 0;
            nonneg |= v[k] >= 0;
          }
        if (nonpos && nonneg) add(o + axis_vector(a, t ? 1 : -1));
      }
    // A corner whose sign is opposite the centre's, or either zero: the three leaves incident
    // on that corner that share a face with o.
    for (int k = 0; k < 8; ++k) {
      if (!((v[k] > 0 && c < 0) || (v[k] < 0 && c > 0) || v[k] == 0 || c == 0)) continue;
      for (int a = 0; a < 3; ++a) add(o + axis_vector(a, ((k >> a) & 1) ? 1 : -1));
    }
  }
  return added;
}

std::vector<Vec3i> extra_octants_for(const CubeSet& leaves, const PointSet& violated, bool need_violated_centre) {
  CubeSet add;
  for (const Vec3i& o : leaves) {
    if (need_violated_centre && !violated.count(cube_centre(o))) continue;
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int t = 0; t < 2; ++t) {
        // The face's corners in cyclic order: (0,0), (1,0), (1,1), (0,1) on axes (b, c).
        Vec3i q[4];
        const int bc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int i = 0; i < 4; ++i) q[i] = cube_corner(o, (t << a) | (bc[i][0] << b) | (bc[i][1] << c));
        const bool diag0 = violated.count(q[0]) && violated.count(q[2]);
        const bool diag1 = violated.count(q[1]) && violated.count(q[3]);
        if (!diag0 && !diag1) continue;
        const Vec3i n = o + axis_vector(a, t ? 1 : -1);
        if (!leaves.count(n)) add.insert(n);
      }
    }
  }
  std::vector<Vec3i> out(add.begin(), add.end());
  std::sort(out.begin(), out.end(), ZyxLess{});
  return out;
}

GradedOctree::GradedOctree(const std::vector<Vec3i>& leaves, const OctreeOptions& o) {
  build(CubeSet(leaves.begin(), leaves.end()), o);
}

void GradedOctree::build(const CubeSet& leaves, const OctreeOptions& o) {
  int top = o.top_level;
  if (top < 0) {
    top = 0;
    if (!leaves.empty()) {
      Vec3i lo = *leaves.begin(), hi = lo;
      for (const Vec3i& c : leaves)
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], c[a]);
          hi[a] = std::max(hi[a], c[a]);
        }
      const auto spans_two = [&](int L) {
        for (int a = 0; a < 3; ++a)
          if ((hi[a] >> L) - (lo[a] >> L) > 1) return false;
        return true;
      };
      while (!spans_two(top)) ++top;
    }
  }
  if (top > 40) throw InputError("graded octree: top level " + std::to_string(top) + " is too deep");
  levels_.assign(size_t(top) + 1, {});
  levels_[0] = leaves;
  for (int L = 1; L <= top; ++L)
    for (const Vec3i& k : levels_[size_t(L) - 1]) levels_[size_t(L)].insert({k.x >> 1, k.y >> 1, k.z >> 1});
  if (!o.weak_balance) return;
  // Weak Balance Condition (§3.5.4): an octant o that intersects an edge e of the octree
  // shorter than half o's width gets every child that intersects e's interior. e's open
  // segment lies in the open cell, face or edge of a coarser grid that contains its
  // midpoint, so "intersects e's interior" = "contains e's midpoint" (closed cubes).
  bool changed = true;
  while (changed) {
    changed = false;
    for (int l = 0; l + 2 <= top; ++l) {
      const std::vector<Vec3i> keys = sorted_level(l);
      for (const Vec3i& q : keys) {
        const Vec3i P = min_corner(l, q);
        const int64_t W = width(l);
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          for (int sb = 0; sb < 2; ++sb)
            for (int sc = 0; sc < 2; ++sc) {
              const Vec3i m = P + axis_vector(a, W / 2) + axis_vector(b, sb * W) + axis_vector(c, sc * W);
              for (int L = top; L >= l + 2; --L)
                for (const Vec3i& K : cubes_containing(L, m)) {
                  if (!levels_[size_t(L)].count(K)) continue;
                  for (const Vec3i& C : cubes_containing(L - 1, m)) {
                    if ((C.x >> 1) != K.x || (C.y >> 1) != K.y || (C.z >> 1) != K.z) continue;
                    if (levels_[size_t(L) - 1].insert(C).second) {
                      changed = true;
                      ++stats_.balance_added;
                    }
                  }
                }
            }
        }
      }
    }
  }
}

int64_t GradedOctree::octant_count() const {
  int64_t n = 0;
  for (const auto& l : levels_) n += int64_t(l.size());
  return n;
}

std::vector<Vec3i> GradedOctree::sorted_level(int L) const {
  std::vector<Vec3i> out(levels_[size_t(L)].begin(), levels_[size_t(L)].end());
  std::sort(out.begin(), out.end(), ZyxLess{});
  return out;
}

GradedOctree GradedOctree::from_function(const CutFunction& f, const StuffingOptions& o, ProbeValues& probes, Evaluator& eval, CutCache* cut_cache) {
  GradedOctreeStats st;
  const double h = o.spacing;
  const Box3 b = f.bounds();
  CubeRange range;
  for (int a = 0; a < 3; ++a) {
    const double l = (b.lo[a] - o.origin[a]) / h, u = (b.hi[a] - o.origin[a]) / h;
    if (!std::isfinite(l) || !std::isfinite(u) || std::fabs(l) > 1e9 || std::fabs(u) > 1e9)
      throw InputError("the domain's box does not fit a lattice at spacing " + std::to_string(h));
    range.lo[a] = int64_t(std::floor(l)) - 2;
    range.hi[a] = int64_t(std::floor(u)) + 2;
  }
  const double limit = o.memory_limit_bytes > 0 ? o.memory_limit_bytes : 0.8 * physical_memory();
  // Every cube and probe costs some hash-table bytes; a search that would exceed the limit
  // stops with an error instead of exhausting memory.
  constexpr double kBytesPerEntry = 160;
  const auto check_memory = [&](size_t entries, const char* what) {
    if (double(entries) * kBytesPerEntry > limit)
      throw InputError(std::string("graded octree: the ") + what + " needs more than the " + std::to_string(int64_t(limit / 1e6)) +
                       " MB this machine allows at spacing " + std::to_string(h));
  };
  // Cubes with a coordinate within one of the range's ends lie wholly outside the declared
  // bounds (at most touching them), where f must not be positive.
  const auto outside = [&](const Vec3i& c) {
    for (int a = 0; a < 3; ++a)
      if (c[a] <= range.lo[a] + 1 || c[a] >= range.hi[a] - 1) return true;
    return false;
  };
  const auto crossing_inside = [&](const Vec3i& c) {
    if (outside(c)) {
      bool positive = probes.at(cube_centre(c)) > 0;
      for (int k = 0; k < 8; ++k) positive |= probes.at(cube_corner(c, k)) > 0;
      if (positive) throw InputError("cut function is positive at " + cube_where(c) + ", outside the box it declares as its bounds");
    }
    return crossing_cube(c, probes);
  };

  // (a) Continuation over cubes.
  CubeSet leaves, visited;
  bool scan = o.search == DomainSearch::Scan;
  st.domain_search = scan ? "scan" : "continuation";
  if (!scan) {
    const auto seeds = f.seeds();
    if (seeds.empty()) {
      scan = true;
      st.domain_search = "scan (the cut function gives no seed points)";
    }
    std::vector<Vec3i> stack;
    for (const Vec3d& seed : seeds) {
      Vec3i c;
      for (int a = 0; a < 3; ++a) c[a] = int64_t(std::floor((seed[a] - o.origin[a]) / h));
      bool found = false;
      // Walk from the seed's cube along +x until a crossing cube.
      for (; range.contains(c); c.x += 1) {
        if (crossing_inside(c)) {
          found = true;
          break;
        }
      }
      if (!found) {
        scan = true;
        st.domain_search = "scan (a seed point has no crossing cube along +x)";
        break;
      }
      if (visited.insert(c).second) {
        leaves.insert(c);
        stack.push_back(c);
      }
    }
    while (!scan && !stack.empty()) {
      const Vec3i c = stack.back();
      stack.pop_back();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Vec3i n{c.x + dx, c.y + dy, c.z + dz};
            if (!range.contains(n) || !visited.insert(n).second) continue;
            if (crossing_inside(n)) {
              leaves.insert(n);
              stack.push_back(n);
            }
          }
      if (visited.size() % 4096 == 0) check_memory(visited.size() + probes.size(), "continuation");
    }
  }
  if (scan) {
    leaves.clear();
    double cubes = 1;
    for (int a = 0; a < 3; ++a) cubes *= double(range.hi[a] - range.lo[a] - 1);
    check_memory(size_t(3 * cubes), "scan of the bounds box");
    for (int64_t z = range.lo.z + 1; z < range.hi.z; ++z)
      for (int64_t y = range.lo.y + 1; y < range.hi.y; ++y)
        for (int64_t x = range.lo.x + 1; x < range.hi.x; ++x)
          if (crossing_inside({x, y, z})) leaves.insert({x, y, z});
  }
  st.crossing_cubes = int64_t(leaves.size());
  if (leaves.empty()) throw InputError("the cut function " + f.describe() + " has no zero-surface at spacing " + std::to_string(h) + " (no cube has a probe >= 0 and a probe <= 0)");

  // (b), (c): Continuation Condition, and the extra leaves that protect half-pyramids, until
  // neither adds a leaf.
  CutCache local_cuts;
  CutCache& cuts = cut_cache ? *cut_cache : local_cuts;
  while (true) {
    st.continuation_added += enforce_continuation_condition(leaves, probes, range);
    check_memory(leaves.size() + probes.size(), "octree");
    if (o.graded_extra_octants == ExtraOctants::None) break;
    // The leaf lattice: corners and centres of the leaves, with the leaf edges (cube edges,
    // centre–corner, centre–centre across faces between leaves).
    std::vector<Vec3i> pts;
    std::vector<std::array<Vec3i, 2>> raw_segs;
    for (const Vec3i& c : leaves) {
      const Vec3i m = cube_centre(c);
      for (int k = 0; k < 8; ++k) {
        raw_segs.push_back({m, cube_corner(c, k)});
        for (int a = 0; a < 3; ++a)
          if (!((k >> a) & 1)) raw_segs.push_back({cube_corner(c, k), cube_corner(c, k | (1 << a))});
      }
      for (int a = 0; a < 3; ++a)
        if (leaves.count(c + axis_vector(a, 1))) raw_segs.push_back({m, m + axis_vector(a, 2)});
    }
    std::vector<int32_t> index;
    {
      std::vector<Vec3i> ends;
      ends.reserve(2 * raw_segs.size());
      for (const auto& sg : raw_segs) {
        ends.push_back(sg[0]);
        ends.push_back(sg[1]);
      }
      pts = sorted_unique_points(ends, index);
    }
    std::vector<std::pair<int32_t, int32_t>> edges(raw_segs.size());
    for (size_t k = 0; k < raw_segs.size(); ++k) edges[k] = {index[2 * k], index[2 * k + 1]};
    const SparseLattice lat(pts, std::move(edges), o.origin, h);
    PointState ps;
    ps.value.resize(pts.size());
    ps.digit.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      ps.value[i] = probes.at(pts[i]);
      ps.digit[i] = digit_of(ps.value[i]);
    }
    ps.edge_cut.assign(size_t(lat.edge_count()), -1);
    ps.warped_to.assign(pts.size(), -1);
    compute_cut_points(ps, lat, eval, o.cut == CutMethod::Linear, o.bisection_tolerance, &cuts);
    const std::vector<uint8_t> vio = violated_points(ps, lat, warping_rule(o));
    PointSet violated;
    for (size_t i = 0; i < pts.size(); ++i)
      if (vio[i]) violated.insert(pts[i]);
    const std::vector<Vec3i> add = extra_octants_for(leaves, violated, o.graded_extra_octants == ExtraOctants::Thesis);
    if (add.empty()) break;
    for (const Vec3i& c : add) {
      if (!range.contains(c)) throw InputError("the isosurface reaches the border of the box the cut function declares as its bounds (" + cube_where(c) + ")");
      leaves.insert(c);
    }
    st.extra_octants += int64_t(add.size());
  }

  GradedOctree t;
  t.build(leaves, {});
  st.balance_added = t.stats_.balance_added;
  st.probe_evaluations = int64_t(probes.size());
  t.stats_ = st;
  return t;
}

}  // namespace certimesh::stuffing
