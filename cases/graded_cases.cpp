#include "cases/graded_cases.hpp"

#include <algorithm>
#include <bit>

#include "geometry/tet_measures.hpp"

namespace certimesh::cases {
namespace {

Vec3i axis(int a, int64_t s) {
  Vec3i e{0, 0, 0};
  e[a] = s;
  return e;
}

// Weak separation along n: one set lies in a closed half-space whose complement holds the
// other set's interior side. Both sets are given by their vertices.
template <size_t N, size_t M>
bool separated(const Vec3i& n, const std::array<Vec3i, N>& a, const std::array<Vec3i, M>& b) {
  if (n == Vec3i{0, 0, 0}) return false;
  int64_t amin = dot(n, a[0]), amax = amin, bmin = dot(n, b[0]), bmax = bmin;
  for (const auto& p : a) {
    amin = std::min(amin, dot(n, p));
    amax = std::max(amax, dot(n, p));
  }
  for (const auto& p : b) {
    bmin = std::min(bmin, dot(n, p));
    bmax = std::max(bmax, dot(n, p));
  }
  return amax <= bmin || bmax <= amin;
}

std::array<Vec3i, 4> face_normals(const std::array<Vec3i, 4>& t) {
  std::array<Vec3i, 4> n;
  for (int f = 0; f < 4; ++f) n[f] = cross(t[kTetFaces[f][1]] - t[kTetFaces[f][0]], t[kTetFaces[f][2]] - t[kTetFaces[f][0]]);
  return n;
}
std::array<Vec3i, 6> edge_vectors(const std::array<Vec3i, 4>& t) {
  std::array<Vec3i, 6> e;
  for (int k = 0; k < 6; ++k) e[k] = t[kTetEdges[k][1]] - t[kTetEdges[k][0]];
  return e;
}

std::array<Vec3i, 4> oriented(std::array<Vec3i, 4> t) {
  if (orient6(t[0], t[1], t[2], t[3]) < 0) std::swap(t[2], t[3]);
  return t;
}

std::vector<int> admissible(const GradedClass& g, int k) {
  std::vector<int> out;
  for (int d = 0; d < 14; ++d) {
    const LeafFan fan = leaf_fan(g.v[k], d);
    bool ok = true;
    if (g.level == 0) {
      for (const auto& t : fan.tets) ok &= !tet_interiors_overlap(t, g.v);
      for (const auto& c : fan.cubes) ok &= !(g.has_base_cube && c == g.base_cube);
    } else {
      for (const auto& c : fan.cubes) ok &= !tet_cube_interiors_overlap(g.v, c);
    }
    if (ok) out.push_back(d);
  }
  return out;
}

GradedClass make_class(GradedKind kind, int level, const char* tag, std::array<Vec3i, 4> v) {
  GradedClass g;
  g.kind = kind;
  g.level = level;
  g.tag = tag;
  g.v = oriented(v);
  return g;
}

std::vector<GradedClass> build_classes() {
  std::vector<GradedClass> out;
  // Level 0: a half-pyramid in the leaf cube centred (1,1,1) over its face z = 0, split
  // along the diagonal (0,0,0)–(2,2,0). Every leaf half-pyramid is the image of this one
  // under a symmetry of the BCC lattice (the cube's 48 symmetries act transitively on the
  // 24 half-pyramids of a cube, and translations by even vectors move cubes).
  {
    const Vec3i c{1, 1, 1}, p1{0, 0, 0}, p2{2, 0, 0}, p3{2, 2, 0};
    GradedClass g = make_class(GradedKind::HalfPyramid, 0, "hp0", {c, p1, p2, p3});
    g.has_base_cube = true;
    g.base_cube = {1, 1, -1};
    for (int f = 0; f < 4; ++f) {
      std::array<Vec3i, 3> face{g.v[kTetFaces[f][0]], g.v[kTetFaces[f][1]], g.v[kTetFaces[f][2]]};
      const auto has = [&](const Vec3i& p) { return std::find(face.begin(), face.end(), p) != face.end(); };
      if (has(c) && has(p1) && has(p3)) g.protected_face = f;
    }
    for (int k = 0; k < 4; ++k)
      if (g.v[k] == p1 || g.v[k] == p3) g.diagonal_mask |= 1 << k;
    out.push_back(g);
  }
  // Level 1 (width-4 octants, corners at multiples of 4; centres even).
  out.push_back(make_class(GradedKind::HalfPyramid, 1, "hp1", {Vec3i{2, 2, 2}, Vec3i{0, 0, 0}, Vec3i{4, 0, 0}, Vec3i{4, 4, 0}}));
  out.push_back(make_class(GradedKind::Bisected, 1, "bi1", {Vec3i{4, 0, 0}, Vec3i{4, 2, 0}, Vec3i{2, 2, 2}, Vec3i{6, 2, 2}}));
  out.push_back(make_class(GradedKind::Quadrisected, 1, "qu1", {Vec3i{0, 0, 0}, Vec3i{2, 0, 0}, Vec3i{2, 2, 0}, Vec3i{2, 2, 2}}));
  out.push_back(make_class(GradedKind::BCC, 1, "bcc1", {Vec3i{4, 0, 0}, Vec3i{4, 4, 0}, Vec3i{2, 2, 2}, Vec3i{6, 2, 2}}));
  for (auto& g : out)
    for (int k = 0; k < 4; ++k) g.warp_directions[k] = admissible(g, k);
  return out;
}

}  // namespace

const char* graded_kind_name(GradedKind k) {
  switch (k) {
    case GradedKind::BCC: return "BCC";
    case GradedKind::Bisected: return "bisected";
    case GradedKind::Quadrisected: return "quadrisected";
    case GradedKind::HalfPyramid: return "half-pyramid";
  }
  return "?";
}

bool tet_interiors_overlap(const std::array<Vec3i, 4>& a, const std::array<Vec3i, 4>& b) {
  for (const auto& n : face_normals(a))
    if (separated(n, a, b)) return false;
  for (const auto& n : face_normals(b))
    if (separated(n, a, b)) return false;
  const auto ea = edge_vectors(a), eb = edge_vectors(b);
  for (const auto& x : ea)
    for (const auto& y : eb)
      if (separated(cross(x, y), a, b)) return false;
  return true;
}

bool tet_cube_interiors_overlap(const std::array<Vec3i, 4>& t, const Vec3i& c) {
  std::array<Vec3i, 8> box;
  for (int i = 0; i < 8; ++i) box[i] = c + Vec3i{(i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1};
  for (int a = 0; a < 3; ++a)
    if (separated(axis(a, 1), t, box)) return false;
  for (const auto& n : face_normals(t))
    if (separated(n, t, box)) return false;
  for (const auto& e : edge_vectors(t))
    for (int a = 0; a < 3; ++a)
      if (separated(cross(axis(a, 1), e), t, box)) return false;
  return true;
}

LeafFan leaf_fan(const Vec3i& v, int d) {
  LeafFan fan;
  const Vec3i D = bcc::kDirections[d], u = v + D;
  if (d < 6) {
    const int a = D.x ? 0 : (D.y ? 1 : 2), b1 = (a + 1) % 3, b2 = (a + 2) % 3;
    const Vec3i mid{(v.x + u.x) / 2, (v.y + u.y) / 2, (v.z + u.z) / 2};
    // The four points around the edge's midpoint, in cyclic order.
    const int64_t ring[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    std::array<Vec3i, 4> around;
    for (int i = 0; i < 4; ++i) around[i] = mid + axis(b1, ring[i][0]) + axis(b2, ring[i][1]);
    if (bcc::parity(v) == 0) {  // a cube edge: the four cubes around it
      for (int i = 0; i < 4; ++i) fan.tets.push_back({v, u, around[i], around[(i + 1) % 4]});
      fan.cubes.assign(around.begin(), around.end());
    } else {  // centre to centre through a face: the face's four edges
      for (int i = 0; i < 4; ++i) fan.tets.push_back({around[i], around[(i + 1) % 4], v, u});
      fan.cubes = {v, u};
    }
  } else {
    const Vec3i p = bcc::parity(v) == 0 ? v : u, c = bcc::parity(v) == 0 ? u : v, s = c - p;
    fan.cubes.push_back(c);
    for (int b = 0; b < 3; ++b) fan.cubes.push_back(c - axis(b, 2 * s[b]));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (b != a) fan.tets.push_back({p, p + axis(a, 2 * s[a]), c, c - axis(b, 2 * s[b])});
  }
  for (auto& t : fan.tets) t = oriented(t);
  return fan;
}

const std::vector<GradedClass>& graded_classes() {
  static const std::vector<GradedClass> classes = build_classes();
  return classes;
}

namespace {

// Rule red-target-neighbours-warp (ordered warping with α_short = 1/2): a positive vertex
// warps toward a negative point q only if q did not warp in the first loop, i.e. no initial
// cut violated q. With α_short = 1/2 every cut red edge violates an end, so each positive
// red neighbour u of q is violated by its cut toward q, which survives (q never warps): u
// warps too. A vertex of T that is a red neighbour of another vertex's target is warped.
bool red_target_neighbours_warped(const GradedClass& gc, const TetCase& c) {
  for (int k = 0; k < 4; ++k) {
    if (c.v[k].kind != PlacementKind::Zero) continue;
    const Vec3i q = gc.v[k] + c.v[k].seg.D;
    for (int u = 0; u < 4; ++u) {
      if (u == k || c.v[u].kind == PlacementKind::Zero) continue;
      const int d = bcc::direction_index(q - gc.v[u]);
      if (d >= 0 && bcc::direction_color(d) == bcc::EdgeColor::Red) return false;
    }
  }
  return true;
}

// Ordered warping where no red cut survives (α_short = 1/2 with the midpoint convention).
bool half_red_rule_applies(const RowSpec& row, const stuffing::WarpingRule& rule, const GradedSpec& g) {
  return g.red_target_neighbours_warp && rule.ordered() && (row.rules & kOrderedWarping) && !rule.cuts_survive(bcc::EdgeColor::Red);
}

void enumerate_graded_into(const RowSpec& row, const GradedSpec& g, std::vector<TetCase>* out, std::map<std::string, int64_t>* per_class,
                           int64_t* count) {
  const auto& classes = graded_classes();
  const stuffing::WarpingRule rule = warping_rule(row);
  const bool half_red = half_red_rule_applies(row, rule, g);
  for (size_t ci = 0; ci < classes.size(); ++ci) {
    const GradedClass& gc = classes[ci];
    int protected_mask = 0;
    if (gc.protected_face >= 0)
      for (int i = 0; i < 3; ++i) protected_mask |= 1 << kTetFaces[gc.protected_face][i];
    for (int w = 0; w < 16; ++w) {
      // One-sided, a kept tetrahedron has a positive vertex; double-sided, one with four warped
      // vertices is kept on one side.
      if (std::popcount(unsigned(w)) == 4 && !g.double_sided) continue;
      if (g.extra_octants && protected_mask && (w & protected_mask) == protected_mask) continue;
      if (g.diagonal_octants && gc.diagonal_mask && (w & gc.diagonal_mask) == gc.diagonal_mask) continue;
      std::array<std::vector<Placement>, 4> lists;
      for (int k = 0; k < 4; ++k) {
        if (!(w >> k & 1)) {
          Placement p;
          p.kind = PlacementKind::Plus;
          p.seg.P = gc.v[k];
          lists[k].push_back(p);
          continue;
        }
        for (int d : gc.warp_directions[k]) lists[k].push_back(asterisk_line(rule, gc.v[k], d).plus);
      }
      uint8_t faces = 0;
      for (int f = 0; f < 4; ++f) {
        bool all = true;
        for (int i = 0; i < 3; ++i) all &= (w >> kTetFaces[f][i] & 1) != 0;
        if (all) faces |= uint8_t(1 << f);
      }
      bool empty = false;
      for (const auto& l : lists) empty |= l.empty();
      if (empty) continue;
      const std::string key = gc.tag + " " + std::to_string(std::popcount(unsigned(w))) + " warped";
      std::array<size_t, 4> idx{};
      for (;;) {
        TetCase c;
        c.graded_class = int8_t(ci);
        c.orientation = -1;
        c.surface_faces = faces;
        for (int k = 0; k < 4; ++k) c.v[k] = lists[k][idx[k]];
        if (!half_red || red_target_neighbours_warped(gc, c)) {
          if (per_class) ++(*per_class)[key];
          if (count) ++*count;
          if (out) out->push_back(c);
        }
        int k = 0;
        while (k < 4 && ++idx[k] == lists[k].size()) idx[k++] = 0;
        if (k == 4) break;
      }
    }
  }
}

}  // namespace

Enumeration enumerate_graded_cases(const RowSpec& row, const GradedSpec& g) {
  Enumeration en;
  enumerate_graded_into(row, g, &en.cases, &en.per_class, nullptr);
  // What each graded rule removes: the enumeration with that rule flipped.
  const auto removed = [&](GradedSpec other, bool on_now) {
    int64_t n = 0;
    enumerate_graded_into(row, other, nullptr, nullptr, &n);
    return on_now ? n - int64_t(en.cases.size()) : int64_t(en.cases.size()) - n;
  };
  GradedSpec a = g, b = g, d = g;
  a.extra_octants = !g.extra_octants;
  b.red_target_neighbours_warp = !g.red_target_neighbours_warp;
  d.diagonal_octants = !g.diagonal_octants;
  en.removed_by_rule["extra-octants"] = removed(a, g.extra_octants);
  en.removed_by_rule["red-target-neighbours-warp"] = removed(b, g.red_target_neighbours_warp);
  en.removed_by_rule["diagonal-octants"] = removed(d, g.diagonal_octants);
  return en;
}

}  // namespace certimesh::cases
