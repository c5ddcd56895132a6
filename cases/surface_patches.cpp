#include "cases/surface_patches.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_background.hpp"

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

// The red (1:8) children of a BCC tetrahedron: four corner tetrahedra and the octahedron
// split along the diagonal joining the midpoints of the two black (axis-aligned) edges.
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

int64_t volume6(const Tet& t) { return orient6(t[0], t[1], t[2], t[3]); }

// The canonical key of a tetrahedron with its vertices' warp vectors, up to the 48 signed
// axis permutations, the 24 vertex orders and translation: congruent (tetrahedron, stars)
// have equal keys and equal case sets up to congruence.
std::vector<int64_t> class_key(const Tet& t, const std::array<std::vector<Vec3i>, 4>& warps) {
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
          std::vector<Vec3i> w;
          for (const auto& d : warps[o[k]]) w.push_back(g(d));
          std::sort(w.begin(), w.end(), lex_less);
          key.push_back(int64_t(w.size()));
          for (const auto& d : w) key.insert(key.end(), {d.x, d.y, d.z});
        }
        if (best.empty() || key < best) best = key;
      }
    }
  return best;
}

}  // namespace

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
    std::vector<Tet> kids;
    std::string kind;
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

Scheme uncut_scheme(const Patch& p, const std::string& description) {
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
    const Tet t = oriented(pt.v);
    std::array<std::vector<Vec3i>, 4> dirs;
    for (int k = 0; k < 4; ++k)
      for (const auto& u : star[t[k]])
        if (std::find(t.begin(), t.end(), u) == t.end()) dirs[k].push_back(u - t[k]);
    // Translates of one another (most of a periodic patch) share the canonical key: look it
    // up by the translated raw form first.
    std::vector<int64_t> raw;
    for (int k = 0; k < 4; ++k) {
      const Vec3i q = t[k] - t[0];
      raw.insert(raw.end(), {q.x, q.y, q.z, int64_t(dirs[k].size())});
      for (const auto& d : dirs[k]) raw.insert(raw.end(), {d.x, d.y, d.z});
    }
    auto it = canonical.find(raw);
    if (it == canonical.end()) it = canonical.emplace(raw, class_key(t, dirs)).first;
    if (!seen.insert(it->second).second) continue;
    WholeClass w;
    std::string kind = pt.kind;
    std::replace(kind.begin(), kind.end(), ' ', '-');
    w.tag = kind + "." + std::to_string(per_kind[kind]++);
    w.kind = pt.kind;
    w.level = pt.kind.back() - '0';
    w.v = t;
    for (int k = 0; k < 4; ++k)
      for (const auto& D : dirs[k]) {
        Warp wp;
        wp.D = D;
        wp.leaf_direction = bcc::direction_index(D);
        const bool red = std::abs(D.x) == std::abs(D.y) && std::abs(D.y) == std::abs(D.z);
        wp.color = wp.leaf_direction >= 0 ? bcc::direction_color(wp.leaf_direction) : red ? bcc::EdgeColor::Red : bcc::EdgeColor::Black;
        wp.odd_end = bcc::parity(t[k]) == 1;
        w.warps[k].push_back(wp);
      }
    s.whole.push_back(w);
  }
  return s;
}

nlohmann::ordered_json scheme_json(const Scheme& s) {
  using J = nlohmann::ordered_json;
  J j;
  j["format"] = "certimesh-scheme/1";
  j["name"] = s.name;
  j["description"] = s.description;
  J rows = J::array();
  for (int r : s.rows) rows.push_back(r);
  j["rows"] = rows;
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
        if (wp.leaf_direction >= 0) l.push_back(d);
        else l.push_back({{"d", d}, {"class", wp.color == bcc::EdgeColor::Red ? "red" : "black"}, {"odd_end", wp.odd_end}});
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
    j["whole_classes"].push_back(c);
  }
  j["variants"] = J::array();
  for (const auto& v : s.variants)
    j["variants"].push_back({{"name", v.name}, {"extra-octants", v.rules.extra_octants}, {"diagonal-octants", v.rules.diagonal_octants},
                             {"red-target-neighbours-warp", v.rules.red_target_neighbours_warp}});
  return j;
}

}  // namespace certimesh::cases
