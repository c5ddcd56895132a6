#include "meshers/stuffing/graded_background.hpp"

#include <stdexcept>

#include "geometry/bcc_lattice.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/stuffing/sorted_key_cursors.hpp"

namespace certimesh::stuffing {
namespace {

// Octants per slab of the parallel pass.
constexpr int64_t kSlab = 256;

constexpr int kSquare[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // a square's corners in cyclic order

// The corner bits (GradedOctree::vertex) of corner i, in cyclic order, of an octant's face
// across axis a on side t.
int face_corner(int a, int t, int i) { return t << a | kSquare[i][0] << (a + 1) % 3 | kSquare[i][1] << (a + 2) % 3; }

// The BCC tetrahedron's role code for face axis a and face edge i (only the octant below a
// shared face, t = 1, makes one).
uint8_t bcc_role_code(int a, int i) { return uint8_t(4 * a + i); }

// A BCC tetrahedron given by coordinates, its two octant corners first: its role (the one
// (anchor, orientation) pair of bcc_lattice.hpp, anchored at the lower corner).
BccRole bcc_role_of(const std::array<Vec3i, 4>& t) {
  const Vec3i v = t[1] - t[0];
  const int axis = v.x != 0 ? 0 : (v.y != 0 ? 1 : 2);
  const int lo = v[axis] > 0 ? 0 : 1;
  const int64_t s = (v[axis] < 0 ? -v[axis] : v[axis]) / 2;
  for (int q = 0; q < 4; ++q) {
    const auto& off = bcc::kOrientations[size_t(4 * axis + q)].offset;
    for (int sw = 0; sw < 2; ++sw)
      if (t[size_t(2 + sw)] - t[size_t(lo)] == s * off[2] && t[size_t(3 - sw)] - t[size_t(lo)] == s * off[3]) return {4 * axis + q, {lo, 1 - lo, 2 + sw, 3 - sw}};
  }
  throw std::logic_error("graded background: a BCC tetrahedron matches no orientation");
}

// One slab's tetrahedra. A vertex reference is a vertex id, or −(k + 1) for the slab's k-th
// new vertex (a fan centre on the roots' boundary, see below).
struct Slab {
  std::vector<std::array<int32_t, 4>> tets;
  std::vector<BackgroundKind> kinds;
  std::vector<uint8_t> bcc_roles;
  std::vector<Vec3i> new_vertices;
};

// A vertex: its reference and coordinates.
struct V {
  int32_t id;
  Vec3i p;
};

// One level's octants by their place in (z, y, x) order, the order the pass meets them: the
// pass reads their data in sequence, not scattered by CubeSet id (a cache miss per octant
// and neighbour otherwise).
struct Level {
  std::vector<Vec3i> keys;                    // the octants' keys
  std::vector<int32_t> place;                 // per CubeSet id: its place
  std::vector<std::array<int32_t, 9>> ids;    // vertex ids (GradedOctree::vertex order)
  std::vector<uint8_t> children;              // bit k set iff child k exists
  std::vector<std::array<int32_t, 8>> child_place;  // child k's place in the level below (if it exists)
};

// The same-size neighbours of one level's octants, met in (z, y, x) order: across face
// (a, t) in slot 2a + t, diagonally across an edge in slot edge_slot (the place of
// K + offset is its index in the level's sorted keys).
using NeighbourSweep = SortedKeyCursors<18>;
// The slot of the octant diagonally across an edge along axis a, on side sb (0: −, 1: +)
// of axis (a + 1) % 3 and sc of axis (a + 2) % 3.
int edge_slot(int a, int sb, int sc) { return 6 + 4 * a + 2 * sb + sc; }

struct Emitter {
  const std::vector<Level>& levels;

  // bcc_role: the role code of a BCC tetrahedron (a, b its octant corners), else kNotBcc.
  void emit(Slab& out, V a, V b, V c, V d, BackgroundKind kind, uint8_t bcc_role = kNotBcc) const {
    const int64_t o = orient6(a.p, b.p, c.p, d.p);
    if (o == 0) throw std::logic_error("graded background: a flat tetrahedron");
    if (o < 0) std::swap(c, d);
    out.tets.push_back({a.id, b.id, c.id, d.id});
    out.kinds.push_back(kind);
    out.bcc_roles.push_back(bcc_role);
  }

  // Fig. 3.23 for the level-L octant at place i; `near` finds its same-size neighbours
  // (called with ascending i).
  void octant_tets(int L, int64_t i_octant, NeighbourSweep& near, Slab& out) const {
    const Level& lv = levels[size_t(L)];
    const Vec3i& K = lv.keys[size_t(i_octant)];
    const auto& ids = lv.ids[size_t(i_octant)];
    const int64_t W = GradedOctree::width(L), half = W / 2;
    const Vec3i P = GradedOctree::min_corner(L, K);
    const V c{ids[8], GradedOctree::centre(L, K)};
    // o's parent (a virtual one above the roots): its corners and centre.
    const Vec3i PP = GradedOctree::min_corner(L + 1, {K.x >> 1, K.y >> 1, K.z >> 1});
    const auto parent_vertex = [&](const Vec3i& q) {
      if (q == PP + Vec3i{W, W, W}) return true;
      for (int a = 0; a < 3; ++a)
        if (q[a] != PP[a] && q[a] != PP[a] + 2 * W) return false;
      return true;
    };
    // Every look-up up front, prefetched together so that their cache misses overlap: at
    // level ≥ 1 the vertex at each face's centre and each edge's midpoint (at level 0
    // neither is a lattice point).
    Vec3i face_centre[3][2], edge_mid[12];
    for (int a = 0; a < 3; ++a)
      for (int t = 0; t < 2; ++t) face_centre[a][t] = P + axis_vector(a, t * W) + axis_vector((a + 1) % 3, half) + axis_vector((a + 2) % 3, half);
    int n_mid = 0;
    int mid_of[8][8];  // the edge between corners k1 and k2: its index in edge_mid
    for (int k = 0; k < 8; ++k)
      for (int a = 0; a < 3; ++a)
        if (!((k >> a) & 1)) {
          mid_of[k][k | 1 << a] = mid_of[k | 1 << a][k] = n_mid;
          edge_mid[n_mid++] = GradedOctree::vertex(L, K, k) + axis_vector(a, half);
        }
    int32_t neighbour_id[3][2];  // the place of the same-size neighbour across face (a, t), or −1
    for (int a = 0; a < 3; ++a)
      for (int t = 0; t < 2; ++t) neighbour_id[a][t] = near.find(2 * a + t, K + axis_vector(a, t ? 1 : -1));
    int32_t centre_id[3][2], mid_id[12];
    if (L == 0) {
      for (auto& row : centre_id) row[0] = row[1] = -1;
      for (int32_t& x : mid_id) x = -1;
    } else {
      // A face centre or edge midpoint q of o has one coordinate that is a multiple of W and
      // one whose lowest bit is W/2, so q is no octant's centre; it is a vertex iff it is a
      // corner of an octant of level < L, and then (every octant's parent exists, checked
      // in graded_background) of that octant's level-(L − 1) ancestor, one of the 8 cubes
      // of the level below that meet at q. Its id is that child's corner id (the id a
      // look-up of q among the vertices finds), read from the octree's own tables.
      const Level& below = levels[size_t(L) - 1];
      const auto child_corner = [&](int32_t place, int child, int corner) -> int32_t {
        if (place < 0 || !(lv.children[size_t(place)] >> child & 1)) return -1;
        return below.ids[size_t(lv.child_place[size_t(place)][size_t(child)])][size_t(corner)];
      };
      // The cubes at a face centre: the 4 children of o on the face, the 4 of the
      // neighbour across it (none if that neighbour does not exist: it would be their
      // parent). Child c on face (a, t) meets the face centre at its corner c ^ other.
      for (int a = 0; a < 3; ++a) {
        const int other = 7 ^ (1 << a);
        for (int t = 0; t < 2; ++t) {
          int32_t id = -1;
          for (int i = 0; i < 4 && id < 0; ++i) id = child_corner(int32_t(i_octant), face_corner(a, t, i), face_corner(a, t, i) ^ other);
          for (int i = 0; i < 4 && id < 0; ++i) id = child_corner(neighbour_id[a][t], face_corner(a, 1 - t, i), face_corner(a, 1 - t, i) ^ other);
          centre_id[a][t] = id;
        }
      }
      // The cubes at an edge midpoint: 2 children each of o, of the neighbours across o's
      // two faces at the edge, and of the octant diagonally across the edge (looked for
      // only when the other 6 are missing). The children at corners k and k | 1 << a of an
      // octant meet the midpoint of its edge from k along a at corners k | 1 << a and k.
      for (int k = 0; k < 8; ++k)
        for (int a = 0; a < 3; ++a) {
          if ((k >> a) & 1) continue;
          const auto at_edge = [&](int32_t place, int k0) {
            const int32_t id = child_corner(place, k0, k0 | 1 << a);
            return id >= 0 ? id : child_corner(place, k0 | 1 << a, k0);
          };
          const int e = mid_of[k][k | 1 << a];
          int32_t id = at_edge(int32_t(i_octant), k);
          for (int b = 0; b < 3 && id < 0; ++b)
            if (b != a) id = at_edge(neighbour_id[b][(k >> b) & 1], k ^ 1 << b);
          if (id < 0) {
            const int b = (a + 1) % 3, c = (a + 2) % 3, sb = (k >> b) & 1, sc = (k >> c) & 1;
            const int32_t diagonal = near.find(edge_slot(a, sb, sc), K + axis_vector(b, sb ? 1 : -1) + axis_vector(c, sc ? 1 : -1));
            id = at_edge(diagonal, k ^ 1 << b ^ 1 << c);
          }
          mid_id[e] = id;
        }
    }
    for (int a = 0; a < 3; ++a) {
      for (int t = 0; t < 2; ++t) {
        V d{centre_id[a][t], face_centre[a][t]};
        const int32_t id2 = neighbour_id[a][t];
        if (d.id < 0 && id2 >= 0 && t == 0) continue;  // created by the octant on the lower side
        V q[4], m[4];
        int qk[4];
        for (int i = 0; i < 4; ++i) {
          qk[i] = face_corner(a, t, i);
          q[i] = {ids[size_t(qk[i])], GradedOctree::vertex(L, K, qk[i])};
        }
        for (int i = 0; i < 4; ++i) {
          const int k1 = qk[i], k2 = qk[(i + 1) % 4];
          m[i] = {mid_id[mid_of[k1][k2]], edge_mid[mid_of[k1][k2]]};
        }
        bool centred = d.id >= 0;
        if (!centred && id2 < 0) {
          // s lies on a larger octant or on the boundary. With the Weak Balance Condition an
          // edge of s can then have a midpoint vertex only on the boundary of the roots'
          // region; half-pyramids would leave it hanging, so s is fanned from its centre
          // (a new vertex on that boundary) as if the centre were a vertex.
          for (const V& mi : m) centred |= mi.id >= 0;
          if (centred) {
            out.new_vertices.push_back(d.p);
            d.id = -int32_t(out.new_vertices.size());
          }
        }
        if (!centred) {
          if (id2 >= 0) {
            const V c2{lv.ids[size_t(id2)][8], c.p + axis_vector(a, W)};
            for (int i = 0; i < 4; ++i) {
              const V &p0 = q[i], &p1 = q[(i + 1) % 4];
              if (m[i].id < 0) {
                emit(out, p0, p1, c, c2, BackgroundKind::BCC, bcc_role_code(a, i));
              } else {
                emit(out, p0, m[i], c, c2, BackgroundKind::Bisected);
                emit(out, p1, m[i], c, c2, BackgroundKind::Bisected);
              }
            }
          } else {
            int i0 = -1;
            for (int i = 0; i < 4 && i0 < 0; ++i)
              if (parent_vertex(q[i].p)) i0 = i;
            if (i0 < 0) throw std::logic_error("graded background: no face diagonal adjoins the parent");
            const V &q0 = q[i0], &q1 = q[(i0 + 1) % 4], &q2 = q[(i0 + 2) % 4], &q3 = q[(i0 + 3) % 4];
            emit(out, c, q0, q1, q2, BackgroundKind::HalfPyramid);
            emit(out, c, q0, q2, q3, BackgroundKind::HalfPyramid);
          }
        } else {
          for (int i = 0; i < 4; ++i) {
            const V &p0 = q[i], &p1 = q[(i + 1) % 4];
            if (m[i].id < 0) {
              emit(out, p0, p1, d, c, BackgroundKind::Bisected);
              continue;
            }
            for (const V* p : {&p0, &p1}) {
              // The child at corner p: p's offset from P is 0 or W = 2^(L+1) per axis.
              const int k = int((p->p.x - P.x) >> (L + 1) | ((p->p.y - P.y) >> (L + 1)) << 1 | ((p->p.z - P.z) >> (L + 1)) << 2);
              if (!(lv.children[size_t(i_octant)] >> k & 1)) emit(out, *p, m[i], d, c, BackgroundKind::Quadrisected);
            }
          }
        }
      }
    }
  }
};

}  // namespace

std::string_view kind_name(BackgroundKind k) {
  switch (k) {
    case BackgroundKind::BCC: return "BCC";
    case BackgroundKind::Bisected: return "bisected";
    case BackgroundKind::Quadrisected: return "quadrisected";
    case BackgroundKind::HalfPyramid: return "half-pyramid";
  }
  return "?";
}

const BccRole& bcc_role(uint8_t code) {
  // The level-0 octant at the origin's BCC tetrahedra, as octant_tets makes them.
  static const std::array<BccRole, 12> roles = [] {
    std::array<BccRole, 12> r{};
    const Vec3i c = GradedOctree::centre(0, {0, 0, 0});
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 4; ++i) {
        std::array<Vec3i, 4> t{GradedOctree::vertex(0, {0, 0, 0}, face_corner(a, 1, i)), GradedOctree::vertex(0, {0, 0, 0}, face_corner(a, 1, (i + 1) % 4)), c,
                               c + axis_vector(a, GradedOctree::width(0))};
        if (orient6(t[0], t[1], t[2], t[3]) < 0) std::swap(t[2], t[3]);
        r[bcc_role_code(a, i)] = bcc_role_of(t);
      }
    return r;
  }();
  if (code >= roles.size()) throw std::logic_error("graded background: not a BCC role code");
  return roles[code];
}

BackgroundGrid graded_background(const GradedOctree& tree) {
  // The vertices: every corner and centre of every octant (ids in insertion order, octants
  // in (z, y, x) order per level: near keys one after another in the table).
  // Sized for 2.5 vertices per octant (2.28-2.30 on bunny00, the sphere and the torus): a
  // table at most half full, for bunny00 at 200 cells half the slots a reserve of 3 gave
  // (fewer cache and TLB misses per insert); more vertices only grow it.
  PointIndex vertices;
  vertices.reserve(size_t(tree.octant_count()) * 5 / 2);
  std::vector<Level> levels(size_t(tree.top_level()) + 1);
  for (int L = 0; L <= tree.top_level(); ++L) {
    const CubeSet& set = tree.level(L);
    Level& lv = levels[size_t(L)];
    lv.place = zyx_ranks(set.keys());
    lv.keys.resize(set.size());
    for (size_t id = 0; id < set.size(); ++id) lv.keys[size_t(lv.place[id])] = set[id];
    lv.ids.resize(set.size());
    for (size_t i = 0; i < lv.keys.size(); ++i) {
      // The table slots of an octant two ahead start loading (its misses overlap these).
      if (i + 2 < lv.keys.size())
        for (int k = 0; k < 9; ++k) vertices.prefetch(GradedOctree::vertex(L, lv.keys[i + 2], k));
      for (int k = 0; k < 9; ++k) lv.ids[i][size_t(k)] = vertices.insert(GradedOctree::vertex(L, lv.keys[i], k)).first;
    }
  }
  // Which children each octant has and their places, from the level below (one look-up per
  // octant there, in place of one per quadrisected candidate and per face centre and edge
  // midpoint in octant_tets).
  levels[0].children.assign(levels[0].keys.size(), 0);
  for (int L = 1; L <= tree.top_level(); ++L) {
    Level& lv = levels[size_t(L)];
    lv.children.assign(lv.keys.size(), 0);
    lv.child_place.resize(lv.keys.size());
    // Child c of K has key 2K + c: per c, the children's keys grow with K.
    SortedKeyCursors<8> below(levels[size_t(L) - 1].keys);
    size_t found = 0;
    for (size_t p = 0; p < lv.keys.size(); ++p)
      for (int c = 0; c < 8; ++c) {
        const int32_t j = below.find(c, 2 * lv.keys[p] + Vec3i{c & 1, (c >> 1) & 1, (c >> 2) & 1});
        if (j < 0) continue;
        lv.children[p] |= uint8_t(1 << c);
        lv.child_place[p][size_t(c)] = j;
        ++found;
      }
    if (found != levels[size_t(L) - 1].keys.size()) throw std::logic_error("graded background: an octant without its parent");
  }
  const Emitter emitter{levels};
  BackgroundGrid out;
  out.tets.reserve(size_t(tree.octant_count()) * 16);  // the slabs' estimate (13-14 per octant on the bench's inputs)
  out.kinds.reserve(out.tets.capacity());
  out.bcc_roles.reserve(out.tets.capacity());
  out.levels.reserve(out.tets.capacity());
  PointIndex fan_centres;
  for (int L = 0; L <= tree.top_level(); ++L) {
    const int64_t n = int64_t(levels[size_t(L)].keys.size());
    std::vector<Slab> slabs(size_t((n + kSlab - 1) / kSlab));
    // The first slab appends to the grid's own arrays (nothing else touches them before the
    // join): with one thread it is the whole level, neither copied nor held twice.
    const size_t level_start = out.tets.size();
    const auto lend = [&] {
      if (slabs.empty()) return;
      std::swap(slabs[0].tets, out.tets);
      std::swap(slabs[0].kinds, out.kinds);
      std::swap(slabs[0].bcc_roles, out.bcc_roles);
    };
    lend();
    parallel_chunks(n, evaluation_threads(), kSlab, [&](int64_t b, int64_t e) {
      Slab& s = slabs[size_t(b / kSlab)];
      const size_t room = s.tets.size() + size_t(16 * (e - b));  // 13-14 per octant on the bench's inputs
      s.tets.reserve(room);
      s.kinds.reserve(room);
      s.bcc_roles.reserve(room);
      NeighbourSweep near(levels[size_t(L)].keys);
      for (int64_t i = b; i < e; ++i) emitter.octant_tets(L, i, near, s);
    });
    lend();  // back: out holds the first slab's tetrahedra after the levels before
    for (size_t k_slab = 0; k_slab < slabs.size(); ++k_slab) {
      const Slab& s = slabs[k_slab];
      // The slab's new vertices get ids after every octant vertex.
      std::vector<int32_t> new_id(s.new_vertices.size());
      for (size_t k = 0; k < s.new_vertices.size(); ++k) new_id[k] = int32_t(vertices.size()) + fan_centres.insert(s.new_vertices[k]).first;
      // Appended whole (the first slab is in place); only a slab with new vertices (rare)
      // has references to resolve.
      const size_t at = k_slab == 0 ? level_start : out.tets.size();
      if (k_slab > 0) {
        out.tets.insert(out.tets.end(), s.tets.begin(), s.tets.end());
        out.kinds.insert(out.kinds.end(), s.kinds.begin(), s.kinds.end());
        out.bcc_roles.insert(out.bcc_roles.end(), s.bcc_roles.begin(), s.bcc_roles.end());
      }
      if (!new_id.empty())
        for (size_t k = at; k < out.tets.size(); ++k)
          for (int32_t& v : out.tets[k])
            if (v < 0) v = new_id[size_t(-v - 1)];
      out.levels.resize(out.tets.size(), int8_t(L));
    }
  }
  // Vertex ids in (z, y, x) order.
  std::vector<Vec3i> all = vertices.keys();
  all.insert(all.end(), fan_centres.begin(), fan_centres.end());
  const std::vector<int32_t> rank = zyx_ranks(all);
  out.vertices.resize(all.size());
  for (size_t i = 0; i < all.size(); ++i) out.vertices[size_t(rank[i])] = all[i];
  for (auto& t : out.tets)
    for (int32_t& v : t) v = rank[size_t(v)];
  out.leaf_points.resize(tree.level(0).size());
  for (size_t i = 0; i < out.leaf_points.size(); ++i)
    for (int k = 0; k < kCubeProbes; ++k) out.leaf_points[i][size_t(k)] = rank[size_t(levels[0].ids[size_t(levels[0].place[i])][size_t(k)])];
  return out;
}

std::vector<BackgroundTet> background_grid(const GradedOctree& tree) {
  const BackgroundGrid g = graded_background(tree);
  std::vector<BackgroundTet> out(g.tets.size());
  for (size_t t = 0; t < g.tets.size(); ++t) {
    for (int k = 0; k < 4; ++k) out[t].v[size_t(k)] = g.vertices[size_t(g.tets[t][size_t(k)])];
    out[t].kind = g.kinds[t];
    out[t].level = g.levels[t];
  }
  return out;
}

}  // namespace certimesh::stuffing
