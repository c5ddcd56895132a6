#include "cases/surface_patches.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_background.hpp"
#include "meshers/stuffing/stencil_table.hpp"

namespace certimesh::cases {
namespace {

using Tet = std::array<Vec3i, 4>;

Tet oriented(Tet t) {
  const int64_t o = orient6(t[0], t[1], t[2], t[3]);
  if (o == 0) throw std::logic_error("surface patch: a flat tetrahedron");
  if (o < 0) std::swap(t[2], t[3]);
  return t;
}

Vec3i mid(const Vec3i& a, const Vec3i& b) {
  if ((a.x + b.x) % 2 || (a.y + b.y) % 2 || (a.z + b.z) % 2) throw std::logic_error("surface patch: an edge midpoint off the leaf lattice");
  return {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
}

bool lex_less(const Vec3i& a, const Vec3i& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); }
struct VecLess {
  bool operator()(const Vec3i& a, const Vec3i& b) const { return lex_less(a, b); }
};

bool in_box(const Vec3i& p, const Vec3i& lo, const Vec3i& hi) {
  for (int a = 0; a < 3; ++a)
    if (p[a] < lo[a] || p[a] > hi[a]) return false;
  return true;
}

}  // namespace

std::vector<Tet> red_children(const Tet& t) {
  std::array<std::array<Vec3i, 4>, 4> m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (i != j) m[i][j] = mid(t[i], t[j]);
  std::vector<Tet> out;
  for (int i = 0; i < 4; ++i) {
    Tet c{t[i]};
    int k = 1;
    for (int j = 0; j < 4; ++j)
      if (j != i) c[k++] = m[i][j];
    out.push_back(c);
  }
  // The octahedron's vertices are the six midpoints; its three diagonals join the midpoints
  // of opposite edges. Take the diagonal whose length is a leaf black edge (axis-aligned).
  const std::array<std::array<int, 4>, 3> opposite{{{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}}};
  for (const auto& o : opposite) {
    const Vec3i a = m[o[0]][o[1]], b = m[o[2]][o[3]], d = b - a;
    if ((d.x != 0) + (d.y != 0) + (d.z != 0) != 1) continue;
    // The four other midpoints around the diagonal: the other two diagonals' ends,
    // alternating (consecutive ones are octahedron edges).
    std::vector<Vec3i> cyc;
    for (const auto& x : opposite)
      if (&x != &o) cyc.push_back(m[x[0]][x[1]]), cyc.push_back(m[x[2]][x[3]]);
    cyc = {cyc[0], cyc[2], cyc[1], cyc[3]};
    for (int i = 0; i < 4; ++i) out.push_back({a, b, cyc[size_t(i)], cyc[size_t((i + 1) % 4)]});
    return out;
  }
  throw std::logic_error("surface patch: no axis-aligned octahedron diagonal (not a BCC tetrahedron)");
}

namespace {

int64_t volume6(const Tet& t) { return orient6(t[0], t[1], t[2], t[3]); }

// The canonical key of a tetrahedron with its vertices' warp vectors, up to the 48 signed
// axis permutations, the 24 vertex orders and translation: congruent (tetrahedron, stars)
// have equal keys and equal case sets up to congruence. `order` (optional): the vertex order
// the key lists them in (key vertex k is t[order[k]]).
std::vector<int64_t> class_key(const Tet& t, const std::array<std::vector<Vec3i>, 4>& warps, const std::array<std::vector<int>, 4>& levels,
                               std::array<int, 4>* order_out = nullptr) {
  static const int perms3[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<int64_t> best;
  std::array<int, 4> order{0, 1, 2, 3};
  std::vector<std::array<int, 4>> orders;
  do orders.push_back(order);
  while (std::next_permutation(order.begin(), order.end()));
  for (const auto& pm : perms3)
    for (int sg = 0; sg < 8; ++sg) {
      const auto g = [&](const Vec3i& v) {
        Vec3i r;
        for (int a = 0; a < 3; ++a) r[a] = ((sg >> a) & 1 ? -1 : 1) * v[pm[a]];
        return r;
      };
      for (const auto& o : orders) {
        std::vector<int64_t> key;
        for (int k = 0; k < 4; ++k) {
          const Vec3i p = g(t[o[k]] - t[o[0]]);
          key.insert(key.end(), {p.x, p.y, p.z});
          std::vector<std::array<int64_t, 4>> w;
          for (size_t i = 0; i < warps[o[k]].size(); ++i) {
            const Vec3i d = g(warps[o[k]][i]);
            w.push_back({d.x, d.y, d.z, levels[o[k]][i]});
          }
          std::sort(w.begin(), w.end());
          key.push_back(int64_t(w.size()));
          for (const auto& d : w) key.insert(key.end(), {d[0], d[1], d[2]});
          for (const auto& d : w)
            if (d[3]) key.push_back(d[3]);
        }
        if (best.empty() || key < best) {
          best = key;
          if (order_out) *order_out = o;
        }
      }
    }
  return best;
}

}  // namespace

std::vector<Tet> green_children(const Tet& t, const std::vector<std::pair<int, int>>& split, std::string& kind) {
  std::vector<Tet> kids;
  if (split.empty()) {
    kids.push_back(t);
    kind = "BCC L1";
  } else if (split.size() == 1) {
    const auto [i, j] = split[0];
    const Vec3i m = mid(t[i], t[j]);
    Tet a = t, b = t;
    a[size_t(i)] = m;
    b[size_t(j)] = m;
    kids = {a, b};
    kind = "green-1 L1";
  } else if (split.size() == 3) {
    std::set<int> vs;
    for (const auto& [i, j] : split) vs.insert(i), vs.insert(j);
    if (vs.size() != 3) throw std::logic_error("red-green: three split edges not on one face");
    int d = 0;
    while (vs.count(d)) ++d;
    const std::vector<int> f(vs.begin(), vs.end());
    const Vec3i m01 = mid(t[f[0]], t[f[1]]), m12 = mid(t[f[1]], t[f[2]]), m02 = mid(t[f[0]], t[f[2]]);
    kids = {{t[d], t[f[0]], m01, m02}, {t[d], t[f[1]], m12, m01}, {t[d], t[f[2]], m02, m12}, {t[d], m01, m12, m02}};
    kind = "green-3 L1";
  } else if (split.size() == 2) {
    const auto [a0, a1] = split[0];
    const auto [b0, b1] = split[1];
    const Vec3i ma = mid(t[a0], t[a1]), mb = mid(t[b0], t[b1]);
    int shared = -1;
    for (int x : {a0, a1})
      if (x == b0 || x == b1) shared = x;
    if (shared < 0) {  // opposite edges: four tetrahedra around the segment joining the midpoints
      kids = {{t[a0], ma, t[b0], mb}, {t[a0], ma, mb, t[b1]}, {ma, t[a1], t[b0], mb}, {ma, t[a1], mb, t[b1]}};
      kind = "green-2o L1";
    } else {  // two edges of one face (a, b, c) sharing b, d opposite
      const int b = shared, a = a0 == b ? a1 : a0, c = b0 == b ? b1 : b0;
      int d = 0;
      while (d == a || d == b || d == c) ++d;
      const Vec3i mab = ma, mbc = mb;
      kids = {{t[d], mab, t[b], mbc}};
      // The quadrilateral (a, mab, mbc, c) is split by the diagonal from the
      // lexicographically smaller of a and c: both tetrahedra on the face decide alike.
      if (lex_less(t[a], t[c])) kids.insert(kids.end(), {{t[d], t[a], mab, mbc}, {t[d], t[a], mbc, t[c]}});
      else kids.insert(kids.end(), {{t[d], t[c], mbc, mab}, {t[d], t[c], mab, t[a]}});
      kind = "green-2f L1";
    }
  } else {
    throw std::logic_error("red-green: a split pattern the plane transition should not produce (" + std::to_string(split.size()) + " edges)");
  }
  return kids;
}

std::vector<int64_t> whole_class_key(const WholeClass& w, std::array<int, 4>* order) {
  // Scale: the largest power of two dividing every vertex difference and warp vector.
  int64_t g = 0;
  const auto add = [&g](const Vec3i& d) {
    for (int a = 0; a < 3; ++a) g = std::gcd(g, int64_t(std::abs(d[a])));
  };
  for (int k = 1; k < 4; ++k) add(w.v[size_t(k)] - w.v[0]);
  for (const auto& ws : w.warps)
    for (const auto& wp : ws) add(wp.D);
  int shift = 0;
  while (g > 0 && g % 2 == 0) g /= 2, ++shift;
  const auto down = [shift](const Vec3i& d) { return Vec3i{d.x >> shift, d.y >> shift, d.z >> shift}; };
  Tet t;
  std::array<std::vector<Vec3i>, 4> dirs;
  std::array<std::vector<int>, 4> codes;
  for (int k = 0; k < 4; ++k) {
    t[size_t(k)] = down(w.v[size_t(k)] - w.v[0]);
    for (const auto& wp : w.warps[size_t(k)]) {
      dirs[size_t(k)].push_back(down(wp.D));
      codes[size_t(k)].push_back(wp.scaled() ? 16 * wp.scale_num + wp.scale_den : 0);
    }
  }
  return class_key(t, dirs, codes, order);
}

Patch octree_transition_patch() {
  // Leaf cubes (keys at level 0) with z-keys 4..7 over an 8 × 8 square; the root (level 3)
  // spans keys 0..7, so its lower half has no leaves and the Weak Balance Condition grades
  // it: level-1 octants under z = 8, level-2 ones below.
  std::vector<Vec3i> leaves;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 4; z < 8; ++z) leaves.push_back({x, y, z});
  stuffing::OctreeOptions o;
  o.top_level = 3;
  const stuffing::GradedOctree tree(leaves, o);
  Patch p;
  p.name = "octree-transition";
  for (const auto& t : stuffing::background_grid(tree))
    p.tets.push_back({t.v, std::string(stuffing::kind_name(t.kind)) + " L" + std::to_string(t.level)});
  // Complete stars: away from the square's sides (the level-2 pattern repeats every 8) and
  // from its top (z = 16) and bottom (z = 0).
  p.core_lo = {4, 4, 4};
  p.core_hi = {12, 12, 14};
  return p;
}

Patch red_green_patch() {
  // Coarse BCC tetrahedra (black edge 4): around each pair of adjacent centres c, c + 4e_a,
  // the four tetrahedra on the edges of the square face between them.
  std::vector<Tet> coarse;
  for (int x = -2; x <= 18; x += 4)
    for (int y = -2; y <= 18; y += 4)
      for (int z = -14; z <= 14; z += 4) {
        const Vec3i c{x, y, z};
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3, e = (a + 2) % 3;
          Vec3i ea{0, 0, 0}, eb{0, 0, 0}, ee{0, 0, 0};
          ea[a] = 2, eb[b] = 2, ee[e] = 2;
          const Vec3i c2 = c + 2 * ea, f = c + ea;
          const Vec3i q[4] = {f + eb + ee, f - eb + ee, f - eb - ee, f + eb - ee};
          for (int i = 0; i < 4; ++i) coarse.push_back(oriented({c, c2, q[i], q[(i + 1) % 4]}));
        }
      }
  Patch p;
  p.name = "red-green";
  std::set<Vec3i, VecLess> red_vertices;
  std::vector<Tet> greens_todo;
  for (const Tet& t : coarse) {
    bool upper = true;
    for (const auto& v : t) upper &= v.z >= 0;
    if (!upper) {
      greens_todo.push_back(t);
      continue;
    }
    for (const Tet& c : red_children(t)) {
      p.tets.push_back({oriented(c), "red BCC L0"});
      for (const auto& v : c) red_vertices.insert(v);
    }
  }
  for (const Tet& t : greens_todo) {
    std::vector<std::pair<int, int>> split;
    for (const auto& e : kTetEdges)
      if (red_vertices.count(mid(t[e[0]], t[e[1]]))) split.push_back({e[0], e[1]});
    std::string kind;
    std::vector<Tet> kids = green_children(t, split, kind);
    int64_t sum = 0;
    for (auto& k : kids) {
      k = oriented(k);
      sum += volume6(k);
    }
    if (sum != std::abs(volume6(t))) throw std::logic_error("red-green: the children do not fill their parent");
    for (const auto& k : kids) p.tets.push_back({k, kind});
  }
  p.core_lo = {2, 2, -10};
  p.core_hi = {14, 14, 10};
  return p;
}

namespace {

int64_t norm2(const Vec3i& d) { return int64_t(d.x) * d.x + int64_t(d.y) * d.y + int64_t(d.z) * d.z; }

}  // namespace

std::array<std::array<Vec3i, 4>, 2> kuhn_bisect(const std::array<Vec3i, 4>& t) {
  int best = -1;
  int64_t l = -1;
  bool tie = false;
  for (int e = 0; e < 6; ++e) {
    const int64_t n = norm2(t[kTetEdges[e][1]] - t[kTetEdges[e][0]]);
    if (n > l) l = n, best = e, tie = false;
    else if (n == l) tie = true;
  }
  if (tie) throw std::logic_error("kuhn bisection: the longest edge is not unique");
  const int a = kTetEdges[best][0], b = kTetEdges[best][1];
  const Vec3i m = mid(t[a], t[b]);
  Tet c0 = t, c1 = t;
  c0[size_t(a)] = m;
  c1[size_t(b)] = m;
  return {c0, c1};
}

// By the sorted squared edge lengths relative to the shortest: K (1,1,1,2,2,3), C (3,3,3,4,4,8), B (1,2,2,3,3,4).
std::string sommerville_class(const std::array<Vec3i, 4>& t) {
  std::vector<int64_t> l;
  for (const auto& e : kTetEdges) l.push_back(norm2(t[e[1]] - t[e[0]]));
  std::sort(l.begin(), l.end());
  const auto is = [&](std::array<int64_t, 6> r) {
    for (int i = 0; i < 6; ++i)
      if (l[size_t(i)] * r[0] != r[size_t(i)] * l[0]) return false;
    return true;
  };
  if (is({1, 1, 1, 2, 2, 3})) return "K";
  if (is({3, 3, 3, 4, 4, 8})) return "C";
  if (is({1, 2, 2, 3, 3, 4})) return "B";
  throw std::logic_error("kuhn bisection: a tetrahedron outside the Sommerville cycle");
}

Patch kuhn_bisection_patch(int generations, int start) {
  if (generations < 1 || generations > 6 || start < 0 || start > 3) throw std::logic_error("kuhn bisection: generations 1..6, start 0..3");
  constexpr int kSide = 8, kLayers = 3;  // cube side; cube layers above and below z = 0
  struct GTet {
    Tet t;
    int gen;
  };
  // The Kuhn triangulation: each cube split into the six tetrahedra along its (1,1,1)
  // diagonal, one per axis order (a monotone lattice path from corner to corner).
  std::vector<GTet> tets;
  static const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int z = -kLayers; z < kLayers; ++z)
    for (const auto& o : orders) {
      Tet t;
      Vec3i p{0, 0, z * kSide};
      t[0] = p;
      for (int i = 0; i < 3; ++i) {
        p[o[i]] += kSide;
        t[size_t(i + 1)] = p;
      }
      tets.push_back({oriented(t), 0});
    }
  // Periodic in x and y (period kSide): vertices and hanging midpoints are compared mod it.
  const auto wrap = [](Vec3i v) {
    v.x = ((v.x % kSide) + kSide) % kSide;
    v.y = ((v.y % kSide) + kSide) % kSide;
    return v;
  };
  std::set<Vec3i, VecLess> verts;
  for (const auto& g : tets)
    for (const auto& v : g.t) verts.insert(wrap(v));
  const auto split = [&](size_t i) {
    const auto kids = kuhn_bisect(tets[i].t);
    const int gen = tets[i].gen + 1;
    for (const auto& v : kids[0]) verts.insert(wrap(v));
    tets[i] = {oriented(kids[0]), gen};
    tets.push_back({oriented(kids[1]), gen});
  };
  for (bool again = true; again;) {
    again = false;
    for (size_t i = 0; i < tets.size(); ++i) {
      const Tet& t = tets[i].t;
      const int64_t zsum = int64_t(t[0].z) + t[1].z + t[2].z + t[3].z;
      const int target = start + (zsum > 0 ? generations : 0);
      bool hanging = false;
      for (const auto& e : kTetEdges) {
        const Vec3i a = t[e[0]], b = t[e[1]];
        if ((a.x + b.x) % 2 == 0 && (a.y + b.y) % 2 == 0 && (a.z + b.z) % 2 == 0 && verts.count(wrap(mid(a, b)))) hanging = true;
      }
      if (tets[i].gen < target || hanging) {
        split(i);
        again = true;
        --i;  // re-examine the first child in place
      }
    }
  }
  Patch p;
  p.name = "kuhn-bisection-g" + std::to_string(generations) + "-s" + std::to_string(start);
  for (int tx = -1; tx <= 1; ++tx)
    for (int ty = -1; ty <= 1; ++ty)
      for (const auto& g : tets) {
        Tet t = g.t;
        for (auto& v : t) v = v + Vec3i{(tx + 1) * kSide, (ty + 1) * kSide, 0};
        p.tets.push_back({t, sommerville_class(t) + " G" + std::to_string(g.gen)});
      }
  p.core_lo = {kSide, kSide, -(kLayers - 1) * kSide};
  p.core_hi = {2 * kSide, 2 * kSide, (kLayers - 1) * kSide};
  p.translate_step = kSide;
  p.uniform_bcc = false;
  return p;
}

namespace {

Scheme build_scheme(const Patch& p, const std::string& description, WarpLimit limit, const DiagonalRule* cut_rule, bool clamp) {
  std::map<Vec3i, std::set<Vec3i, VecLess>, VecLess> star;
  for (const auto& t : p.tets)
    for (const auto& e : kTetEdges) {
      star[t.v[e[0]]].insert(t.v[e[1]]);
      star[t.v[e[1]]].insert(t.v[e[0]]);
    }
  Scheme s;
  s.name = p.name + "-uncut";
  s.description = description;
  s.has_stuffed = false;
  for (int r = 1; r <= 13; ++r) s.rows.push_back(r);
  s.variants.push_back({"uncut", WholeRules{false, false, false}});
  std::set<std::vector<int64_t>> seen;
  std::map<std::vector<int64_t>, std::vector<int64_t>> canonical;
  std::map<std::string, int> per_kind;
  for (const auto& pt : p.tets) {
    bool core = true;
    for (const auto& v : pt.v) core &= in_box(v, p.core_lo, p.core_hi);
    if (!core) continue;
    Tet t = oriented(pt.v);
    std::array<std::vector<Vec3i>, 4> dirs;
    std::array<std::vector<int>, 4> levels;  // the warp's α scale, as 8 + quarters (WarpLimit)
    std::array<int64_t, 4> hs{};
    for (int k = 0; k < 4; ++k) {
      int64_t h = -1;
      for (const auto& u : star[t[k]]) {
        const int64_t n = norm2(u - t[k]);
        if (h < 0 || n < h) h = n;
      }
      hs[k] = h;
      for (const auto& u : star[t[k]]) {
        if (std::find(t.begin(), t.end(), u) != t.end()) continue;
        int j = 0;
        while (j < 3 && (int64_t(4) << (2 * j)) * h <= norm2(u - t[k])) ++j;
        if (limit == WarpLimit::Forbid && j > 0) continue;
        int code = 0;  // 0: unscaled; j in 1..3: 2^-j; 8 + p: p/4
        if (limit == WarpLimit::LevelScaled) code = j;
        if (limit == WarpLimit::LocalSize) {
          const int q = stuffing::local_size_quarters(norm2(u - t[k]), h);
          code = q == 4 ? 0 : 8 + q;
        }
        dirs[k].push_back(u - t[k]);
        levels[k].push_back(code);
      }
    }
    // Translates of one another (most of a periodic patch) share the canonical key: look it
    // up by the translated raw form first.
    std::vector<int64_t> raw;
    for (int k = 0; k < 4; ++k) {
      const Vec3i q = t[k] - t[0];
      raw.insert(raw.end(), {q.x, q.y, q.z, int64_t(dirs[k].size())});
      for (size_t i = 0; i < dirs[k].size(); ++i) raw.insert(raw.end(), {dirs[k][i].x, dirs[k][i].y, dirs[k][i].z, levels[k][i]});
    }
    auto it = canonical.find(raw);
    if (it == canonical.end()) it = canonical.emplace(raw, class_key(t, dirs, levels)).first;
    if (!seen.insert(it->second).second) continue;
    WholeClass w;
    std::string kind = pt.kind;
    std::replace(kind.begin(), kind.end(), ' ', '-');
    w.tag = kind + "." + std::to_string(per_kind[kind]++);
    w.kind = pt.kind;
    w.level = pt.kind.back() - '0';
    const int step = p.translate_step > 0 ? p.translate_step : limit == WarpLimit::Full ? 0 : 2;
    if (step > 0) {
      Vec3i lo = t[0];
      for (const auto& v : t)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]);
      for (int a = 0; a < 3; ++a) {
        const int q = lo[a] >= 0 ? lo[a] / step : -((-lo[a] + step - 1) / step);
        lo[a] = q * step;
      }
      for (auto& v : t) v = v - lo;
    }
    w.v = t;
    for (int k = 0; k < 4; ++k)
      for (size_t i = 0; i < dirs[k].size(); ++i) {
        const Vec3i D = dirs[k][i];
        Warp wp;
        wp.D = D;
        wp.leaf_direction = bcc::direction_index(D);
        const bool red = std::abs(D.x) == std::abs(D.y) && std::abs(D.y) == std::abs(D.z);
        wp.color = wp.leaf_direction >= 0 ? bcc::direction_color(wp.leaf_direction) : red ? bcc::EdgeColor::Red : bcc::EdgeColor::Black;
        wp.odd_end = bcc::parity(t[k]) == 1;
        const int code = levels[k][i];
        if (code >= 8) {
          const int g = std::gcd(code - 8, 4);
          wp.scale_num = (code - 8) / g;
          wp.scale_den = 4 / g;
        } else {
          wp.scale_den = 1 << code;
        }
        if (wp.scaled()) wp.leaf_direction = -1;
        w.warps[k].push_back(wp);
      }
    if (cut_rule) {
      for (int e = 0; e < 6; ++e) {
        const auto [i, j] = bcc::kTetEdgeVertices[e];
        const Vec3i D = t[size_t(j)] - t[size_t(i)];
        CutEdge& ce = w.edges[e];
        ce.clamp = clamp;
        ce.color = std::abs(D.x) == std::abs(D.y) && std::abs(D.y) == std::abs(D.z) ? bcc::EdgeColor::Red : bcc::EdgeColor::Black;
        const int ends[2] = {i, j};
        for (int end = 0; end < 2; ++end) {
          const int q = limit == WarpLimit::LocalSize ? stuffing::local_size_quarters(norm2(D), hs[size_t(ends[end])]) : 4;
          const int g = std::gcd(q, 4);
          ce.num[end] = q / g;
          ce.den[end] = 4 / g;
        }
      }
      for (int pat : cut_patterns()) w.stencils.push_back({pat, allowed_triangulations(w.v, pat, *cut_rule)});
      w.cut = true;
    }
    s.whole.push_back(w);
  }
  return s;
}

}  // namespace

Scheme uncut_scheme(const Patch& p, const std::string& description, WarpLimit limit) { return build_scheme(p, description, limit, nullptr, false); }

Scheme cut_scheme(const Patch& p, const std::string& description, WarpLimit limit, DiagonalRule rule, bool clamp) {
  if (limit != WarpLimit::Full && limit != WarpLimit::LocalSize) throw std::logic_error("cut_scheme: warp limit full or local-size only");
  Scheme s = build_scheme(p, description, limit, &rule, clamp);
  s.name = p.name + "-cut";
  s.format = 3;
  s.variants = {{"cut", WholeRules{false, false, false}}};
  s.has_stuffed = p.uniform_bcc;  // the uniform BCC region at every level: the meshers' Parity-Rule table
  s.stuffed_rules = kAllRules;
  return s;
}

nlohmann::ordered_json scheme_json(const Scheme& s) {
  using J = nlohmann::ordered_json;
  J j;
  bool scaled = false;
  for (const auto& w : s.whole) scaled |= w.scale() != 1;
  bool cut = false;
  for (const auto& w : s.whole) cut |= w.cut;
  j["format"] = cut || s.format == 3 ? "certimesh-scheme/3" : scaled || s.format == 2 ? "certimesh-scheme/2" : "certimesh-scheme/1";
  j["name"] = s.name;
  j["description"] = s.description;
  J rows = J::array();
  for (int r : s.rows) rows.push_back(r);
  j["rows"] = rows;
  if (s.grid != stuffing::GridFamily::RedGreen) j["grid"] = stuffing::grid_family_name(s.grid);  // red-green files unchanged
  if (s.has_stuffed) {
    J rules = J::array();
    for (Rule r : all_rules())
      if (s.stuffed_rules & r) rules.push_back(rule_name(r));
    j["stuffed"] = {{"grid", "bcc"}, {"stencils", "parity-rule"}, {"rules", rules}};
  } else {
    j["stuffed"] = nullptr;
  }
  j["whole_classes"] = J::array();
  for (const auto& w : s.whole) {
    J c;
    c["tag"] = w.tag;
    c["kind"] = w.kind;
    c["level"] = w.level;
    for (const auto& v : w.v) c["vertices"].push_back({v.x, v.y, v.z});
    for (int k = 0; k < 4; ++k) {
      J l = J::array();
      for (const auto& wp : w.warps[k]) {
        const J d = {wp.D.x, wp.D.y, wp.D.z};
        if (wp.leaf_direction >= 0 && !wp.scaled()) {
          l.push_back(d);
          continue;
        }
        J o = {{"d", d}, {"class", wp.color == bcc::EdgeColor::Red ? "red" : "black"}, {"odd_end", wp.odd_end}};
        if (wp.scaled()) o["alpha_scale"] = {wp.scale_num, wp.scale_den};
        l.push_back(o);
      }
      c["warp_directions"].push_back(l);
    }
    const auto mask_list = [](int m) {
      J l = J::array();
      for (int k = 0; k < 4; ++k)
        if (m >> k & 1) l.push_back(k);
      return l;
    };
    if (w.protected_mask) c["protected_face"] = mask_list(w.protected_mask);
    if (w.diagonal_mask) c["diagonal"] = mask_list(w.diagonal_mask);
    if (w.cut) {
      for (const CutEdge& e : w.edges) {
        J x = {{"class", e.color == bcc::EdgeColor::Red ? "red" : "black"}, {"alpha_scale", {{e.num[0], e.den[0]}, {e.num[1], e.den[1]}}}};
        if (e.clamp) x["clamp"] = true;
        c["edges"].push_back(x);
      }
      for (const ClassStencil& st : w.stencils) {
        std::string signs;
        for (int k = 0; k < 4; ++k) {
          const stuffing::Sign g = stuffing::pattern_sign(st.pattern, k);
          signs += g == stuffing::Sign::Plus ? '+' : g == stuffing::Sign::Zero ? '0' : '-';
        }
        J tr = J::array();
        for (const auto& t : st.triangulations) {
          J l = J::array();
          for (const auto& x : t) l.push_back({x[0], x[1], x[2], x[3]});
          tr.push_back(l);
        }
        c["stencils"].push_back({{"signs", signs}, {"triangulations", tr}});
      }
    }
    j["whole_classes"].push_back(c);
  }
  j["variants"] = J::array();
  for (const auto& v : s.variants)
    j["variants"].push_back({{"name", v.name}, {"extra-octants", v.rules.extra_octants}, {"diagonal-octants", v.rules.diagonal_octants},
                             {"red-target-neighbours-warp", v.rules.red_target_neighbours_warp}});
  return j;
}

}  // namespace certimesh::cases
