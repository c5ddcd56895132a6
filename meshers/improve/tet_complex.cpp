#include "meshers/improve/tet_complex.hpp"

#include <algorithm>
#include <cstdio>

#include "geometry/errors.hpp"
#include "geometry/exact_orientation.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh::improve {
namespace {

using Key = std::array<int32_t, 3>;

Key sorted_key(int32_t a, int32_t b, int32_t c) {
  if (a > b) std::swap(a, b);
  if (b > c) std::swap(b, c);
  if (a > b) std::swap(a, b);
  return {a, b, c};
}

Key face_key(const Tet& t, int i) {
  const auto& f = kTetFaces[size_t(i)];
  return sorted_key(t[size_t(f[0])], t[size_t(f[1])], t[size_t(f[2])]);
}

// 1 if (f0, f1, f2) is an even permutation of its sorted order, else 0: two tets on one
// face see it in opposite cyclic orders exactly when they lie on opposite sides.
int cyclic_parity(int32_t f0, int32_t f1, int32_t f2) {
  int inversions = (f0 > f1) + (f0 > f2) + (f1 > f2);
  return (inversions + 1) & 1;
}

}  // namespace

std::array<int, 2> other_two_even(int ia, int ib) {
  int c = -1, d = -1;
  for (int k = 0; k < 4; ++k)
    if (k != ia && k != ib) (c < 0 ? c : d) = k;
  // Parity of the permutation (ia, ib, c, d) of (0, 1, 2, 3).
  const int p[4] = {ia, ib, c, d};
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
  if (inversions & 1) std::swap(c, d);
  return {c, d};
}

TetComplex TetComplex::from_mesh(const TetMesh& mesh, const std::string& where) {
  TetComplex c;
  const size_t nv = mesh.vertices.size(), nt = mesh.tets.size();
  if (nt > size_t(INT32_MAX / 4)) throw InputError(where + ": too many tetrahedra");
  c.pos_ = mesh.vertices;
  c.boundary_.assign(nv, 0);
  c.vtet_.assign(nv, kNone);
  c.tv_ = mesh.tets;
  c.tn_.assign(nt, Tet{kNone, kNone, kNone, kNone});
  c.gen_.assign(nt, 0);
  c.live_tets_ = int64_t(nt);
  for (size_t t = 0; t < nt; ++t) {
    const Tet& T = c.tv_[t];
    for (int i = 0; i < 4; ++i) {
      if (T[size_t(i)] < 0 || size_t(T[size_t(i)]) >= nv)
        throw InputError(where + ": tetrahedron " + std::to_string(t) + " refers to vertex " + std::to_string(T[size_t(i)]) + " outside the mesh");
      for (int j = 0; j < i; ++j)
        if (T[size_t(i)] == T[size_t(j)]) throw InputError(where + ": tetrahedron " + std::to_string(t) + " repeats a vertex");
    }
    if (orient3d_sign(c.pos_[size_t(T[0])], c.pos_[size_t(T[1])], c.pos_[size_t(T[2])], c.pos_[size_t(T[3])]) <= 0)
      throw InputError(where + ": tetrahedron " + std::to_string(t) + " is inverted or flat (improvement needs a valid mesh)");
    for (int32_t v : T) c.vtet_[size_t(v)] = int32_t(t);
  }
  // Faces grouped by their smallest vertex (counting sort), then sorted within each group.
  struct Rec {
    int32_t b, c, tet;
    int8_t local, parity;
  };
  std::vector<int64_t> start(nv + 1, 0);
  for (const Tet& T : c.tv_)
    for (int i = 0; i < 4; ++i) ++start[size_t(face_key(T, i)[0]) + 1];
  for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<Rec> recs(nt * 4);
  std::vector<int64_t> fill(start.begin(), start.end() - 1);
  for (size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 4; ++i) {
      const Tet& T = c.tv_[t];
      const auto& f = kTetFaces[size_t(i)];
      const Key k = face_key(T, i);
      recs[size_t(fill[size_t(k[0])]++)] = {k[1], k[2], int32_t(t), int8_t(i),
                                            int8_t(cyclic_parity(T[size_t(f[0])], T[size_t(f[1])], T[size_t(f[2])]))};
    }
  for (size_t v = 0; v < nv; ++v) {
    auto first = recs.begin() + start[v], last = recs.begin() + start[v + 1];
    std::sort(first, last, [](const Rec& x, const Rec& y) {
      return x.b != y.b ? x.b < y.b : x.c != y.c ? x.c < y.c : x.tet != y.tet ? x.tet < y.tet : x.local < y.local;
    });
    for (auto it = first; it != last;) {
      auto e = it;
      while (e != last && e->b == it->b && e->c == it->c) ++e;
      const auto n = e - it;
      if (n > 2)
        throw InputError(where + ": a face (" + std::to_string(v) + ", " + std::to_string(it->b) + ", " + std::to_string(it->c) +
                         ") has more than two tetrahedra");
      if (n == 2) {
        const Rec &x = it[0], &y = it[1];
        if (x.parity == y.parity)
          throw InputError(where + ": tetrahedra " + std::to_string(x.tet) + " and " + std::to_string(y.tet) + " overlap on a face (same orientation)");
        c.tn_[size_t(x.tet)][size_t(x.local)] = y.tet;
        c.tn_[size_t(y.tet)][size_t(y.local)] = x.tet;
      } else {
        c.boundary_[size_t(v)] = c.boundary_[size_t(it->b)] = c.boundary_[size_t(it->c)] = 1;
      }
      it = e;
    }
  }
  return c;
}

TetMesh TetComplex::to_mesh() const {
  TetMesh m;
  std::vector<int32_t> index(pos_.size(), kNone);
  for (size_t v = 0; v < pos_.size(); ++v)
    if (vtet_[v] != kNone) {
      index[v] = int32_t(m.vertices.size());
      m.vertices.push_back(pos_[v]);
    }
  m.tets.reserve(size_t(live_tets_));
  for (size_t t = 0; t < tv_.size(); ++t) {
    if (tv_[t][0] == kNone) continue;
    const Tet& T = tv_[t];
    m.tets.push_back({index[size_t(T[0])], index[size_t(T[1])], index[size_t(T[2])], index[size_t(T[3])]});
    for (int i = 0; i < 4; ++i)
      if (tn_[t][size_t(i)] == kNone) {
        const auto& f = kTetFaces[size_t(i)];
        m.boundary.push_back({index[size_t(T[size_t(f[0])])], index[size_t(T[size_t(f[1])])], index[size_t(T[size_t(f[2])])]});
      }
  }
  return m;
}

std::array<Vec3d, 4> TetComplex::corners(int32_t t) const {
  const Tet& T = tv_[size_t(t)];
  return {pos_[size_t(T[0])], pos_[size_t(T[1])], pos_[size_t(T[2])], pos_[size_t(T[3])]};
}

int TetComplex::local_index(int32_t t, int32_t v) const {
  const Tet& T = tv_[size_t(t)];
  for (int i = 0; i < 4; ++i)
    if (T[size_t(i)] == v) return i;
  return -1;
}

void TetComplex::star(int32_t v, std::vector<int32_t>& out) const {
  out.clear();
  const int32_t t0 = vtet_[size_t(v)];
  if (t0 == kNone) return;
  out.push_back(t0);
  // `out` is its own work list: tets before `next` have had their neighbours visited.
  for (size_t next = 0; next < out.size(); ++next) {
    const int32_t t = out[next];
    const Tet& T = tv_[size_t(t)];
    for (int i = 0; i < 4; ++i) {
      if (T[size_t(i)] == v) continue;  // the face opposite v does not contain v
      const int32_t n = tn_[size_t(t)][size_t(i)];
      if (n != kNone && std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    }
  }
}

void TetComplex::neighbors(int32_t v, std::vector<int32_t>& out) const {
  thread_local std::vector<int32_t> st;
  star(v, st);
  out.clear();
  for (int32_t t : st)
    for (int32_t w : tv_[size_t(t)])
      if (w != v) out.push_back(w);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

int32_t TetComplex::tet_with_edge(int32_t a, int32_t b) const {
  thread_local std::vector<int32_t> st;
  star(a, st);
  for (int32_t t : st)
    if (local_index(t, b) >= 0) return t;
  return kNone;
}

bool TetComplex::edge_ring(int32_t a, int32_t b, int32_t t, EdgeRing& out) const {
  out.a = a;
  out.b = b;
  out.tets.clear();
  out.ring.clear();
  out.closed = false;
  // Forward: from (a, b, u_i, u_{i+1}) across the face opposite u_i.
  int32_t cur = t;
  {
    const auto cd = other_two_even(local_index(t, a), local_index(t, b));
    out.ring.push_back(tv_[size_t(t)][size_t(cd[0])]);
  }
  for (;;) {
    const auto cd = other_two_even(local_index(cur, a), local_index(cur, b));
    out.tets.push_back(cur);
    out.ring.push_back(tv_[size_t(cur)][size_t(cd[1])]);
    const int32_t n = tn_[size_t(cur)][size_t(cd[0])];
    if (n == t) {
      out.closed = true;
      out.ring.pop_back();  // u_m is u_0 again
      return true;
    }
    if (n == kNone) break;
    if (out.tets.size() > 4096) return false;  // a corrupt ring; never in a valid complex
    cur = n;
  }
  // Open: walk backward from t across the face opposite u_{i+1}, prepending.
  std::vector<int32_t> back_tets, back_ring;
  cur = t;
  for (;;) {
    const auto cd = other_two_even(local_index(cur, a), local_index(cur, b));
    const int32_t n = tn_[size_t(cur)][size_t(cd[1])];
    if (n == kNone) break;
    const auto nd = other_two_even(local_index(n, a), local_index(n, b));
    back_tets.push_back(n);
    back_ring.push_back(tv_[size_t(n)][size_t(nd[0])]);
    if (back_tets.size() > 4096) return false;
    cur = n;
  }
  out.tets.insert(out.tets.begin(), back_tets.rbegin(), back_tets.rend());
  out.ring.insert(out.ring.begin(), back_ring.rbegin(), back_ring.rend());
  // A boundary edge with more than one fan of tets is non-manifold: leave it alone.
  thread_local std::vector<int32_t> st;
  star(a, st);
  size_t with_b = 0;
  for (int32_t s : st) with_b += local_index(s, b) >= 0;
  return with_b == out.tets.size();
}

int32_t TetComplex::allocate() {
  int32_t t;
  if (!free_.empty()) {
    t = free_.back();
    free_.pop_back();
  } else {
    t = int32_t(tv_.size());
    tv_.push_back({kNone, kNone, kNone, kNone});
    tn_.push_back({kNone, kNone, kNone, kNone});
    gen_.push_back(0);
  }
  ++gen_[size_t(t)];
  ++live_tets_;
  return t;
}

void TetComplex::release(int32_t t) {
  tv_[size_t(t)] = {kNone, kNone, kNone, kNone};
  tn_[size_t(t)] = {kNone, kNone, kNone, kNone};
  ++gen_[size_t(t)];
  free_.push_back(t);
  --live_tets_;
}

int32_t TetComplex::add_vertex(const Vec3d& p, bool on_boundary) {
  pos_.push_back(p);
  boundary_.push_back(on_boundary ? 1 : 0);
  vtet_.push_back(kNone);
  return int32_t(pos_.size() - 1);
}

bool TetComplex::replace(std::span<const int32_t> old_tets, std::span<const Tet> new_tets, bool boundary_may_change,
                         std::vector<int32_t>* created) {
  struct Outer {
    Key key;
    int32_t nbr;       // the tet outside, or kNone for a boundary face
    int8_t nbr_local;  // the face's index in nbr
    int32_t user = -1; // new face (tet * 4 + i) matched to it
  };
  thread_local std::vector<Outer> outer;
  thread_local std::vector<Key> new_keys;
  thread_local std::vector<int32_t> link;  // per new face: outer index, or −2 − (the new face it pairs with), or kNone
  outer.clear();
  const auto is_old = [&](int32_t t) { return std::find(old_tets.begin(), old_tets.end(), t) != old_tets.end(); };
  for (int32_t t : old_tets)
    for (int i = 0; i < 4; ++i) {
      const int32_t n = tn_[size_t(t)][size_t(i)];
      if (n != kNone && is_old(n)) continue;
      int8_t nl = -1;
      if (n != kNone)
        for (int j = 0; j < 4; ++j)
          if (tn_[size_t(n)][size_t(j)] == t) nl = int8_t(j);
      outer.push_back({face_key(tv_[size_t(t)], i), n, nl});
    }
  const size_t nf = new_tets.size() * 4;
  new_keys.resize(nf);
  link.assign(nf, kNone);
  for (size_t f = 0; f < nf; ++f) new_keys[f] = face_key(new_tets[f / 4], int(f % 4));
  for (size_t f = 0; f < nf; ++f) {
    if (link[f] != kNone) continue;
    bool matched = false;
    for (size_t o = 0; o < outer.size(); ++o)
      if (outer[o].key == new_keys[f]) {
        if (outer[o].user >= 0) return false;  // two new tets on one outer face
        outer[o].user = int32_t(f);
        link[f] = int32_t(o);
        matched = true;
        break;
      }
    if (matched) continue;
    for (size_t g = f + 1; g < nf; ++g)
      if (new_keys[g] == new_keys[f]) {
        if (link[g] != kNone) return false;
        link[f] = -2 - int32_t(g);
        link[g] = -2 - int32_t(f);
        matched = true;
        break;
      }
    if (!matched && !boundary_may_change) return false;  // a new boundary face
  }
  // A face three new tets share, or a new face shared by a new tet and an outer one as well.
  for (size_t f = 0; f < nf; ++f)
    if (link[f] < kNone) {
      const size_t g = size_t(-2 - link[f]);
      for (size_t h = 0; h < nf; ++h)
        if (h != f && h != g && new_keys[h] == new_keys[f]) return false;
    }
  for (const Outer& o : outer) {
    if (o.user >= 0) continue;
    if (o.nbr != kNone) return false;           // the outside would lose its neighbour
    if (!boundary_may_change) return false;     // a boundary face would disappear
  }
  // A new boundary face must not be a face some tet outside the cavity already has.
  if (boundary_may_change) {
    thread_local std::vector<int32_t> st;
    for (size_t f = 0; f < nf; ++f) {
      if (link[f] != kNone) continue;
      star(new_keys[f][0], st);
      for (int32_t s : st)
        if (!is_old(s) && local_index(s, new_keys[f][1]) >= 0 && local_index(s, new_keys[f][2]) >= 0) return false;
    }
  }

  // Commit.
  thread_local std::vector<int32_t> touched;
  touched.clear();
  for (int32_t t : old_tets)
    for (int32_t v : tv_[size_t(t)]) touched.push_back(v);
  for (int32_t t : old_tets) release(t);
  thread_local std::vector<int32_t> slots;
  slots.resize(new_tets.size());
  for (size_t j = 0; j < new_tets.size(); ++j) {
    slots[j] = allocate();
    tv_[size_t(slots[j])] = new_tets[j];
    for (int32_t v : new_tets[j]) {
      vtet_[size_t(v)] = slots[j];
      touched.push_back(v);
    }
  }
  for (size_t f = 0; f < nf; ++f) {
    const int32_t t = slots[f / 4];
    const int i = int(f % 4);
    if (link[f] == kNone) {
      tn_[size_t(t)][size_t(i)] = kNone;
    } else if (link[f] >= 0) {
      const Outer& o = outer[size_t(link[f])];
      tn_[size_t(t)][size_t(i)] = o.nbr;
      if (o.nbr != kNone) tn_[size_t(o.nbr)][size_t(o.nbr_local)] = t;
    } else {
      tn_[size_t(t)][size_t(i)] = slots[size_t(-2 - link[f]) / 4];
    }
  }
  // Vertices of the old tets that no new tet uses: inside the cavity (gone), or still held
  // by a tet outside it.
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (int32_t v : touched) {
    const int32_t t = vtet_[size_t(v)];
    if (t != kNone && alive(t) && local_index(t, v) >= 0) continue;
    vtet_[size_t(v)] = kNone;
    for (const Outer& o : outer)
      if (o.nbr != kNone && local_index(o.nbr, v) >= 0) vtet_[size_t(v)] = o.nbr;
    if (vtet_[size_t(v)] == kNone) boundary_[size_t(v)] = 0;
  }
  if (boundary_may_change) {
    thread_local std::vector<int32_t> st;
    for (int32_t v : touched) {
      if (vtet_[size_t(v)] == kNone) continue;
      star(v, st);
      bool b = false;
      for (int32_t t : st)
        for (int i = 0; i < 4 && !b; ++i) b = tv_[size_t(t)][size_t(i)] != v && tn_[size_t(t)][size_t(i)] == kNone;
      boundary_[size_t(v)] = b ? 1 : 0;
    }
  }
  if (created) created->insert(created->end(), slots.begin(), slots.end());
  return true;
}

std::string TetComplex::check() const {
  char buf[160];
  std::vector<uint8_t> on_bface(pos_.size(), 0);
  for (size_t t = 0; t < tv_.size(); ++t) {
    if (tv_[t][0] == kNone) continue;
    for (int i = 0; i < 4; ++i) {
      const int32_t n = tn_[t][size_t(i)];
      const Key k = face_key(tv_[t], i);
      if (n == kNone) {
        for (int32_t v : k) on_bface[size_t(v)] = 1;
        continue;
      }
      if (!alive(n)) return std::snprintf(buf, sizeof buf, "tet %zu face %d: dead neighbour %d", t, i, n), buf;
      int back = -1;
      for (int j = 0; j < 4; ++j)
        if (tn_[size_t(n)][size_t(j)] == int32_t(t)) back = j;
      if (back < 0) return std::snprintf(buf, sizeof buf, "tet %zu face %d: neighbour %d does not point back", t, i, n), buf;
      if (face_key(tv_[size_t(n)], back) != k) return std::snprintf(buf, sizeof buf, "tet %zu face %d: neighbour %d has another face", t, i, n), buf;
    }
  }
  for (size_t v = 0; v < pos_.size(); ++v) {
    const int32_t t = vtet_[v];
    if (t == kNone) continue;
    if (!alive(t) || local_index(t, int32_t(v)) < 0) return std::snprintf(buf, sizeof buf, "vertex %zu: its tet %d does not hold it", v, t), buf;
    if (on_bface[v] != boundary_[v]) return std::snprintf(buf, sizeof buf, "vertex %zu: boundary flag %d, boundary faces say %d", v, boundary_[v], on_bface[v]), buf;
  }
  int64_t live = 0;
  for (const Tet& T : tv_) live += T[0] != kNone;
  if (live != live_tets_) return "live tet count is off";
  return "";
}

}  // namespace certimesh::improve
