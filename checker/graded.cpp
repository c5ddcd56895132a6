#include "checker/graded.hpp"

#include <algorithm>
#include <bit>
#include <map>

namespace certimesh::check {
namespace {

using P3 = std::array<int64_t, 3>;
using Tet = std::array<P3, 4>;
P3 add(const P3& a, const P3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
int64_t dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P3 cross(const P3& a, const P3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
int64_t orient(const Tet& t) { return dot(sub(t[1], t[0]), cross(sub(t[2], t[0]), sub(t[3], t[0]))); }

constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};

// Weak separation of two point sets along n (their projections overlap at most in a point).
template <size_t A, size_t B>
bool separated(const P3& n, const std::array<P3, A>& a, const std::array<P3, B>& b) {
  if (n == P3{0, 0, 0}) return false;
  int64_t amin = dot(n, a[0]), amax = amin, bmin = dot(n, b[0]), bmax = bmin;
  for (const auto& p : a) amin = std::min(amin, dot(n, p)), amax = std::max(amax, dot(n, p));
  for (const auto& p : b) bmin = std::min(bmin, dot(n, p)), bmax = std::max(bmax, dot(n, p));
  return amax <= bmin || bmax <= amin;
}
std::array<P3, 6> edges(const Tet& t) {
  std::array<P3, 6> e;
  for (int k = 0; k < 6; ++k) e[k] = sub(t[kEdges[k][1]], t[kEdges[k][0]]);
  return e;
}
std::array<P3, 4> normals(const Tet& t) {
  std::array<P3, 4> n;
  for (int f = 0; f < 4; ++f) n[f] = cross(sub(t[kFaces[f][1]], t[kFaces[f][0]]), sub(t[kFaces[f][2]], t[kFaces[f][0]]));
  return n;
}
// Separating-axis tests, complete for convex polytopes: face normals, edge × edge.
bool interiors_overlap(const Tet& a, const Tet& b) {
  for (const auto& n : normals(a))
    if (separated(n, a, b)) return false;
  for (const auto& n : normals(b))
    if (separated(n, a, b)) return false;
  for (const auto& x : edges(a))
    for (const auto& y : edges(b))
      if (separated(cross(x, y), a, b)) return false;
  return true;
}
bool overlaps_cube(const Tet& t, const P3& c) {  // the leaf cube of width 2 centred at c
  std::array<P3, 8> q;
  for (int i = 0; i < 8; ++i) q[i] = add(c, P3{(i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1});
  const std::array<P3, 3> axes{P3{1, 0, 0}, P3{0, 1, 0}, P3{0, 0, 1}};
  for (const auto& a : axes)
    if (separated(a, t, q)) return false;
  for (const auto& n : normals(t))
    if (separated(n, t, q)) return false;
  for (const auto& e : edges(t))
    for (const auto& a : axes)
      if (separated(cross(a, e), t, q)) return false;
  return true;
}

// The leaf BCC tetrahedra with both v and u as vertices (the fan of the grid edge vu), from
// the BCC orientations: every BCC tetrahedron is an even anchor plus one orientation.
std::vector<Tet> fan(const Stencil& st, const P3& v, const P3& u) {
  std::vector<Tet> out;
  for (int64_t x = v[0] - 4; x <= v[0] + 4; ++x)
    for (int64_t y = v[1] - 4; y <= v[1] + 4; ++y)
      for (int64_t z = v[2] - 4; z <= v[2] + 4; ++z) {
        if ((x & 1) || (y & 1) || (z & 1)) continue;
        for (int o = 0; o < 12; ++o) {
          Tet t;
          bool hv = false, hu = false;
          for (int k = 0; k < 4; ++k) {
            t[k] = add(P3{x, y, z}, st.offset[o][k]);
            hv |= t[k] == v;
            hu |= t[k] == u;
          }
          if (hv && hu) out.push_back(t);
        }
      }
  return out;
}

// The multiset of a tetrahedron's dihedral angles, exactly, among 45°, 60°, 90°, 120°
// (−1: another angle): the angle between u×v and u×w at each edge (thesis §3.3.3).
std::vector<int> dihedral_angles(const Tet& t) {
  std::vector<int> out;
  for (const auto& e : kEdges) {
    const P3 u = sub(t[e[1]], t[e[0]]);
    const P3 n1 = cross(u, sub(t[e[2]], t[e[0]])), n2 = cross(u, sub(t[e[3]], t[e[0]]));
    const __int128 c = dot(n1, n2), N = __int128(dot(n1, n1)) * dot(n2, n2);
    int a = -1;
    if (c == 0) a = 90;
    else if (4 * c * c == N) a = c > 0 ? 60 : 120;
    else if (2 * c * c == N && c > 0) a = 45;
    out.push_back(a);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

P3 direction(int d) {
  static constexpr std::array<P3, 7> owned{{{2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {1, -1, -1}}};
  const P3& o = owned[size_t(d / 2)];
  return d % 2 ? P3{-o[0], -o[1], -o[2]} : o;
}

std::vector<GradedClass> read_graded_classes(ByteReader& r) {
  const unsigned n = r.u8();
  std::vector<GradedClass> out(n);
  for (auto& g : out) {
    g.kind = r.u8();
    g.level = r.u8();
    g.tag = r.str();
    for (auto& v : g.v)
      for (auto& c : v) c = r.svarint();
    g.has_base_cube = r.u8() != 0;
    for (auto& c : g.base_cube) c = r.svarint();
    g.protected_face = r.i8();
    g.diagonal_mask = r.u8();
    for (auto& dirs : g.directions) {
      const unsigned k = r.u8();
      if (k > 14) r.fail("more than 14 warp directions");
      for (unsigned i = 0; i < k; ++i) {
        const uint8_t d = r.u8();
        if (d >= 14) r.fail("warp direction beyond 13");
        dirs.push_back(d);
      }
    }
  }
  return out;
}

void check_graded_classes(const std::vector<GradedClass>& classes, const Stencil& st) {
  // The five classes of §3.5: a leaf half-pyramid, and at coarser levels a half-pyramid,
  // a bisected, a quadrisected and a BCC tetrahedron.
  static const std::map<std::pair<int, int>, std::vector<int>> kinds{
      {{3, 0}, {45, 45, 60, 60, 90, 120}}, {{3, 1}, {45, 45, 60, 60, 90, 120}}, {{1, 1}, {45, 60, 60, 90, 90, 90}},
      {{2, 1}, {45, 45, 60, 90, 90, 90}},  {{0, 1}, {60, 60, 60, 60, 90, 90}}};
  std::map<std::pair<int, int>, int> seen;
  for (const auto& g : classes) {
    const std::string name = "graded class " + g.tag;
    const auto it = kinds.find({g.kind, g.level});
    if (it == kinds.end() || seen[{g.kind, g.level}]++) throw Rejection("graded case model", name + ": not one of the five background classes");
    if (orient(g.v) <= 0) throw Rejection("graded case model", name + ": not positively oriented");
    if (dihedral_angles(g.v) != it->second) throw Rejection("graded case model", name + ": its dihedral angles are not those of its kind (Table 3.3)");
    for (const auto& p : g.v)
      if ((p[0] & 1) != (p[1] & 1) || (p[1] & 1) != (p[2] & 1)) throw Rejection("graded case model", name + ": a vertex off the leaf lattice");
    if (g.level == 0) {
      // The protected face: two red edges (length² 3) and the blue diagonal (length² 8),
      // whose ends are the diagonal mask; the base cube: the apex mirrored in the base.
      if (g.protected_face < 0 || g.protected_face > 3 || !g.has_base_cube) throw Rejection("graded case model", name + ": no protected face or base cube");
      const int* f = kFaces[g.protected_face];
      std::vector<int64_t> len;
      uint8_t blue = 0;
      for (int a = 0; a < 3; ++a) {
        const int i = f[a], j = f[(a + 1) % 3];
        const P3 e = sub(g.v[j], g.v[i]);
        len.push_back(dot(e, e));
        if (dot(e, e) == 8) blue = uint8_t(1u << i | 1u << j);
      }
      std::sort(len.begin(), len.end());
      if (len != std::vector<int64_t>{3, 3, 8} || blue != g.diagonal_mask) throw Rejection("graded case model", name + ": the protected face is not red-red-blue");
      int apex = -1;
      for (int k = 0; k < 4; ++k)
        if (g.v[k][0] & 1) apex = k;
      std::array<P3, 3> base;
      int nb = 0;
      for (int k = 0; k < 4; ++k)
        if (k != apex) base[size_t(nb++)] = g.v[k];
      if (apex < 0 || nb != 3) throw Rejection("graded case model", name + ": not a half-pyramid of a leaf cube");
      const P3 n = cross(sub(base[1], base[0]), sub(base[2], base[0]));
      const int64_t nn = dot(n, n), h = dot(sub(g.v[apex], base[0]), n);
      P3 mirror;
      for (int i = 0; i < 3; ++i) {
        const int64_t num = 2 * h * n[i];
        if (num % nn) throw Rejection("graded case model", name + ": the base cube is not a lattice cube");
        mirror[i] = g.v[apex][i] - num / nn;
      }
      if (mirror != g.base_cube) throw Rejection("graded case model", name + ": the cube across the base is not the recorded one");
    }
    // The admissible warp directions, re-derived.
    for (int k = 0; k < 4; ++k) {
      std::vector<uint8_t> mine;
      for (int d = 0; d < 14; ++d) {
        const P3 u = add(g.v[k], direction(d));
        const std::vector<Tet> f = fan(st, g.v[k], u);
        bool ok = !f.empty();
        for (const Tet& t : f) {
          for (const P3& p : t) {
            if (!(p[0] & 1)) continue;  // the odd vertices: the leaf cubes the tetrahedron lies in
            if (g.level == 0) ok &= !(g.has_base_cube && p == g.base_cube);
            else ok &= !overlaps_cube(g.v, p);
          }
          if (g.level == 0) ok &= !interiors_overlap(t, g.v);
        }
        if (ok) mine.push_back(uint8_t(d));
      }
      if (mine != g.directions[k])
        throw Rejection("graded case model", name + " vertex " + std::to_string(k) + ": the admissible warp directions differ from the certificate's");
    }
  }
  if (seen.size() != 5) throw Rejection("graded case model", "not all five background classes are listed");
}

std::vector<uint64_t> enumerate_graded(const std::vector<GradedClass>& classes, const RowRules& r, uint8_t rules) {
  const bool extra = rules & 1, diagonal = rules & 4;
  const bool red_rule = (rules & 2) && r.ordered && !(r.cut_survives(false, false) || r.cut_survives(false, true));
  std::vector<uint64_t> keys;
  for (size_t ci = 0; ci < classes.size(); ++ci) {
    const GradedClass& g = classes[ci];
    unsigned prot = 0;
    if (g.protected_face >= 0)
      for (int j : kFaces[g.protected_face]) prot |= 1u << j;
    for (unsigned w = 0; w < 15; ++w) {  // not all four warped: a kept tetrahedron has a positive vertex
      if (extra && prot && w == prot) continue;
      if (diagonal && g.diagonal_mask && (w & g.diagonal_mask) == g.diagonal_mask) continue;
      std::array<std::vector<int>, 4> lists;  // −1: fixed; else the warp direction
      bool empty = false;
      for (int k = 0; k < 4; ++k) {
        if (!(w >> k & 1)) lists[k] = {-1};
        else
          for (uint8_t d : g.directions[k]) lists[k].push_back(d);
        empty |= lists[k].empty();
      }
      if (empty) continue;
      std::array<size_t, 4> idx{};
      for (;;) {
        bool keep = true;
        if (red_rule)  // a red neighbour of another vertex's target is warped itself
          for (int k = 0; k < 4 && keep; ++k) {
            if (lists[k][idx[k]] < 0) continue;
            const P3 q = add(g.v[k], direction(lists[k][idx[k]]));
            for (int u = 0; u < 4 && keep; ++u) {
              if (u == k || lists[u][idx[u]] >= 0) continue;
              const P3 e = sub(q, g.v[u]);
              keep = !(std::abs(e[0]) == 1 && std::abs(e[1]) == 1 && std::abs(e[2]) == 1);
            }
          }
        if (keep) {
          std::array<uint8_t, 4> code;
          for (int k = 0; k < 4; ++k) code[k] = lists[k][idx[k]] < 0 ? 0 : warp_code(lists[k][idx[k]]);
          keys.push_back(graded_key(int(ci), code));
        }
        int k = 0;
        while (k < 4 && ++idx[k] == lists[k].size()) idx[k++] = 0;
        if (k == 4) break;
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace certimesh::check
