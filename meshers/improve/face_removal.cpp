#include "meshers/improve/face_removal.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/tet_measures.hpp"

namespace certimesh::improve {
namespace {

constexpr size_t kMaxFaces = 8;

// A sandwiched face: tets ta = (a, face) and tb = (b, face); v listed counter-clockwise
// seen from b (ta's outward order), so (a, b, v_k, v_{k+1}) is positively oriented.
struct SFace {
  int32_t ta, tb;
  std::array<int32_t, 3> v;
};

SFace make_face(const TetComplex& c, int32_t ta, int32_t a, int32_t tb) {
  const int i = c.local_index(ta, a);
  const auto& f = kTetFaces[size_t(i)];
  const Tet& T = c.tet(ta);
  return {ta, tb, {T[size_t(f[0])], T[size_t(f[1])], T[size_t(f[2])]}};
}

struct Evaluation {
  bool ok = false;
  double worst = -INFINITY;
  std::vector<Tet> tets;
  std::vector<unsigned> masks;
};

// The tets around ab that replace the sandwich `faces`: one per directed boundary edge,
// if the faces form a disk whose every vertex is on its boundary cycle.
Evaluation evaluate(const TetComplex& c, int32_t a, int32_t b, const std::vector<SFace>& faces, double bias) {
  Evaluation e;
  struct DEdge {
    int32_t u, v, w;  // directed u → v of the face with third vertex w
    size_t face;
  };
  std::vector<DEdge> edges;
  for (size_t k = 0; k < faces.size(); ++k)
    for (int j = 0; j < 3; ++j) edges.push_back({faces[k].v[size_t(j)], faces[k].v[size_t((j + 1) % 3)], faces[k].v[size_t((j + 2) % 3)], k});
  std::vector<DEdge> rim;
  for (const DEdge& d : edges) {
    bool inner = false;
    for (const DEdge& o : edges) inner = inner || (o.u == d.v && o.v == d.u);
    if (!inner) rim.push_back(d);
  }
  std::vector<int32_t> verts;
  for (const SFace& f : faces) verts.insert(verts.end(), f.v.begin(), f.v.end());
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  if (rim.size() != verts.size()) return e;  // a vertex inside the disk, or not a disk
  // One cycle through every rim edge.
  size_t at = 0;
  for (size_t steps = 1; steps <= rim.size(); ++steps) {
    size_t next = rim.size();
    for (size_t j = 0; j < rim.size(); ++j)
      if (rim[j].u == rim[at].v) next = j;
    if (next == rim.size()) return e;
    at = next;
    if (at == 0 && steps != rim.size()) return e;
  }
  if (at != 0) return e;
  const Vec3d pa = c.position(a), pb = c.position(b);
  e.worst = INFINITY;
  for (const DEdge& d : rim) {
    const std::array<Vec3d, 4> p{pa, pb, c.position(d.u), c.position(d.v)};
    e.worst = std::min(e.worst, tet_quality(p, bias));
    const SFace& f = faces[d.face];
    // Face (b, u, v) was tb's face opposite w; face (a, u, v) was ta's.
    e.masks.push_back((c.boundary_face(f.tb, c.local_index(f.tb, d.w)) ? 1u : 0u) | (c.boundary_face(f.ta, c.local_index(f.ta, d.w)) ? 2u : 0u));
    e.tets.push_back({a, b, d.u, d.v});
  }
  e.ok = true;
  return e;
}

}  // namespace

bool propose_face_removal(const TetComplex& c, int32_t t, int i, const OpSettings& s, Operation& op) {
  const int32_t n = c.neighbor(t, i);
  if (n == kNone) return false;
  const int32_t a = c.tet(t)[size_t(i)];
  int32_t b = kNone;
  for (int32_t w : c.tet(n))
    if (c.local_index(t, w) < 0) b = w;
  std::vector<SFace> faces{make_face(c, t, a, n)};
  double old_worst = std::min(tet_quality(c.corners(t), s.bias), tet_quality(c.corners(n), s.bias));
  bool found = false;
  double best_gain_worst = -INFINITY;
  for (;;) {
    const Evaluation e = evaluate(c, a, b, faces, s.bias);
    if (e.ok && e.worst > old_worst + s.min_gain && e.worst > best_gain_worst) {
      bool admissible_all = true;
      for (size_t k = 0; k < e.tets.size() && admissible_all; ++k) {
        const Tet& T = e.tets[k];
        admissible_all = admissible({c.position(T[0]), c.position(T[1]), c.position(T[2]), c.position(T[3])}, e.masks[k], s.limits);
      }
      if (admissible_all) {
        found = true;
        best_gain_worst = e.worst;
        op = Operation{};
        op.kind = faces.size() == 1 ? OpKind::Flip23 : OpKind::MultiFaceRemoval;
        for (const SFace& f : faces) op.old_tets.push_back(f.ta), op.old_tets.push_back(f.tb);
        stamp(c, op);
        op.new_tets = e.tets;
        op.old_worst = old_worst;
        op.new_worst = e.worst;
      }
    }
    if (faces.size() >= kMaxFaces) break;
    // Grow by the adjacent sandwiched face whose disk leaves the best worst tet.
    std::optional<SFace> pick;
    double pick_worst = -INFINITY, pick_old = old_worst;
    for (const SFace& f : faces)
      for (int j = 0; j < 3; ++j) {
        const int32_t w = f.v[size_t((j + 2) % 3)];
        const int32_t na = c.neighbor(f.ta, c.local_index(f.ta, w));
        if (na == kNone || c.local_index(na, b) >= 0) continue;
        const int32_t nb = c.neighbor(na, c.local_index(na, a));
        if (nb == kNone) continue;
        bool apex_b = c.local_index(nb, b) >= 0, known = false;
        for (const SFace& g : faces) known = known || g.ta == na;
        if (!apex_b || known) continue;
        std::vector<SFace> grown = faces;
        grown.push_back(make_face(c, na, a, nb));
        const Evaluation e = evaluate(c, a, b, grown, s.bias);
        if (e.ok && e.worst > pick_worst) {
          pick_worst = e.worst;
          pick = grown.back();
          pick_old = std::min({old_worst, tet_quality(c.corners(na), s.bias), tet_quality(c.corners(nb), s.bias)});
        }
      }
    if (!pick) break;
    faces.push_back(*pick);
    old_worst = pick_old;
  }
  return found;
}

}  // namespace certimesh::improve
