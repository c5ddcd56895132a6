#include "cases/graded_cases.hpp"

#include <algorithm>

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

const Scheme& interior_graded_scheme() {
  static const Scheme scheme = [] {
    Scheme s;
    s.name = "interior-graded";
    for (int r = 1; r <= 13; ++r) s.rows.push_back(r);
    for (const GradedClass& g : graded_classes()) {
      WholeClass w;
      w.tag = g.tag;
      w.kind = graded_kind_name(g.kind);
      w.level = g.level;
      w.v = g.v;
      for (int k = 0; k < 4; ++k)
        for (int d : g.warp_directions[k]) {
          Warp wp;
          wp.D = bcc::kDirections[d];
          wp.leaf_direction = d;
          wp.color = bcc::direction_color(d);
          wp.odd_end = bcc::parity(g.v[k]) == 1;
          w.warps[k].push_back(wp);
        }
      if (g.protected_face >= 0)
        for (int i = 0; i < 3; ++i) w.protected_mask |= 1 << kTetFaces[g.protected_face][i];
      w.diagonal_mask = g.diagonal_mask;
      s.whole.push_back(w);
    }
    WholeRules thesis, none, diagonal;
    none.extra_octants = false;
    diagonal.diagonal_octants = true;
    s.variants = {{"thesis", thesis}, {"none", none}, {"diagonal", diagonal}};
    return s;
  }();
  return scheme;
}

Enumeration enumerate_graded_cases(const RowSpec& row, const GradedSpec& g) {
  return enumerate_whole_cases(interior_graded_scheme(), row, WholeRules{g.extra_octants, g.diagonal_octants, g.red_target_neighbours_warp});
}

}  // namespace certimesh::cases
