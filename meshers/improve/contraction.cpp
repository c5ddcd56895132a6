#include "meshers/improve/contraction.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "geometry/tet_measures.hpp"

namespace certimesh::improve {
namespace {

// The vertex at infinity the boundary is coned to.
constexpr int32_t kOmega = INT32_MAX;

struct Link {
  std::vector<int32_t> v;
  std::vector<std::array<int32_t, 2>> e;
  std::vector<std::array<int32_t, 3>> t;
  void finish() {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
  }
};

std::array<int32_t, 2> edge(int32_t x, int32_t y) { return x < y ? std::array<int32_t, 2>{x, y} : std::array<int32_t, 2>{y, x}; }

Link link_of(const TetComplex& c, int32_t v) {
  thread_local std::vector<int32_t> st;
  c.star(v, st);
  Link L;
  for (int32_t t : st) {
    const Tet& T = c.tet(t);
    const int lv = c.local_index(t, v);
    std::array<int32_t, 3> o;
    int k = 0;
    for (int i = 0; i < 4; ++i)
      if (i != lv) o[size_t(k++)] = T[size_t(i)];
    std::sort(o.begin(), o.end());
    L.v.insert(L.v.end(), o.begin(), o.end());
    L.e.push_back({o[0], o[1]});
    L.e.push_back({o[0], o[2]});
    L.e.push_back({o[1], o[2]});
    L.t.push_back(o);
    for (int i = 0; i < 4; ++i) {
      if (i == lv || !c.boundary_face(t, i)) continue;
      std::array<int32_t, 2> pq;
      int m = 0;
      for (int j = 0; j < 4; ++j)
        if (j != i && j != lv) pq[size_t(m++)] = T[size_t(j)];
      pq = edge(pq[0], pq[1]);
      L.v.push_back(kOmega);
      L.e.push_back({pq[0], kOmega});
      L.e.push_back({pq[1], kOmega});
      L.t.push_back({pq[0], pq[1], kOmega});
    }
  }
  L.finish();
  return L;
}

template <class T>
std::vector<T> intersection(const std::vector<T>& x, const std::vector<T>& y) {
  std::vector<T> out;
  std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(out));
  return out;
}

Vec3d unit(const Vec3d& v) {
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? (1.0 / l) * v : Vec3d{0, 0, 0};
}

std::array<Vec3d, 4> corners_of(const TetComplex& c, const Tet& T, int32_t moved, const Vec3d& p) {
  std::array<Vec3d, 4> out;
  for (int i = 0; i < 4; ++i) out[size_t(i)] = T[size_t(i)] == moved ? p : c.position(T[size_t(i)]);
  return out;
}

}  // namespace

bool link_condition(const TetComplex& c, int32_t a, int32_t b) {
  const int32_t t = c.tet_with_edge(a, b);
  if (t == kNone) return false;
  EdgeRing r;
  if (!c.edge_ring(a, b, t, r)) return false;
  Link ab;
  ab.v = r.ring;
  const size_t sides = r.closed ? r.ring.size() : r.ring.size() - 1;
  for (size_t i = 0; i < sides; ++i) ab.e.push_back(edge(r.ring[i], r.ring[(i + 1) % r.ring.size()]));
  if (!r.closed) {
    ab.v.push_back(kOmega);
    ab.e.push_back({r.ring.front(), kOmega});
    ab.e.push_back({r.ring.back(), kOmega});
  }
  ab.finish();
  const Link la = link_of(c, a), lb = link_of(c, b);
  return intersection(la.v, lb.v) == ab.v && intersection(la.e, lb.e) == ab.e && intersection(la.t, lb.t).empty();
}

bool propose_contraction(const TetComplex& c, int32_t a, int32_t b, const OpSettings& s, const SurfaceProjector* surface, Operation& op,
                         int64_t* evaluations) {
  const int32_t t0 = c.tet_with_edge(a, b);
  if (t0 == kNone) return false;
  thread_local EdgeRing r;
  if (!c.edge_ring(a, b, t0, r)) return false;
  const bool boundary_edge = !r.closed;
  if (c.on_boundary(a) && c.on_boundary(b) && !boundary_edge) return false;  // would pinch the domain
  if (boundary_edge && !s.change_boundary) return false;
  if (!c.on_boundary(a) && c.on_boundary(b)) std::swap(a, b);  // keep the boundary vertex

  thread_local std::vector<int32_t> sa, sb;
  c.star(a, sa);
  c.star(b, sb);
  std::vector<int32_t> cavity = sa;
  cavity.insert(cavity.end(), sb.begin(), sb.end());
  std::sort(cavity.begin(), cavity.end());
  cavity.erase(std::unique(cavity.begin(), cavity.end()), cavity.end());
  double old_worst = INFINITY;
  for (int32_t t : cavity) old_worst = std::min(old_worst, tet_quality(c.corners(t), s.bias));
  const double threshold = old_worst + s.min_gain;

  const Vec3d pa = c.position(a), pb = c.position(b);
  std::vector<Vec3d> places;
  if (!c.on_boundary(a)) {
    places = {0.5 * (pa + pb), pa, pb};
  } else if (!boundary_edge) {
    places = {pa};
  } else {
    places = {pa, pb};
    if (surface) {
      // The midpoint onto the surface, along the mean normal of the two boundary faces at ab.
      const int32_t t1 = r.tets.front(), t2 = r.tets.back();
      const auto n1 = c.corners(t1), n2 = c.corners(t2);
      const auto& f1 = kTetFaces[size_t(c.local_index(t1, r.ring[1]))];
      const auto& f2 = kTetFaces[size_t(c.local_index(t2, r.ring[r.ring.size() - 2]))];
      const Vec3d m1 = unit(cross(n1[size_t(f1[1])] - n1[size_t(f1[0])], n1[size_t(f1[2])] - n1[size_t(f1[0])]));
      const Vec3d m2 = unit(cross(n2[size_t(f2[1])] - n2[size_t(f2[0])], n2[size_t(f2[2])] - n2[size_t(f2[0])]));
      const Vec3d n = unit(m1 + m2);
      if (dot(n, n) > 0)
        if (const auto p = surface->project(0.5 * (pa + pb), n, 0.5 * std::sqrt(dot(pb - pa, pb - pa)), evaluations)) places.push_back(*p);
    }
  }
  // The surviving tets (a for b), each with the old tet it comes from.
  std::vector<Tet> tets;
  std::vector<int32_t> origin;
  int old_boundary_faces = 0;
  for (int32_t t : cavity) {
    for (int f = 0; f < 4; ++f) old_boundary_faces += c.boundary_face(t, f);
    Tet T = c.tet(t);
    const int ia = c.local_index(t, a), ib = c.local_index(t, b);
    if (ia >= 0 && ib >= 0) continue;  // around ab: gone
    if (ib >= 0) T[size_t(ib)] = a;
    tets.push_back(T);
    origin.push_back(t);
  }
  if (tets.empty()) return false;
  // Cheap test first (most contractions fail it): some place beats the old worst in every
  // surviving tet. Then the topology (link condition, boundary faces).
  const auto beats = [&](const Vec3d& p) {
    for (const Tet& T : tets)
      if (!(tet_quality(corners_of(c, T, a, p), s.bias) > threshold)) return false;
    return true;
  };
  places.erase(std::remove_if(places.begin(), places.end(), [&](const Vec3d& p) { return !beats(p); }), places.end());
  if (places.empty() || !link_condition(c, a, b)) return false;
  // The boundary afterwards: the same faces (renamed), less the two at ab. A vertex b with no
  // tet off the edge would expose new faces instead: not a contraction.
  const std::vector<unsigned> masks = new_boundary_masks(c, cavity, tets);
  int new_boundary_faces = 0;
  for (size_t k = 0; k < tets.size(); ++k)
    for (int f = 0; f < 4; ++f) {
      const bool now = masks[k] >> f & 1u;
      new_boundary_faces += now;
      if (now && !c.boundary_face(origin[k], f)) return false;
    }
  if (new_boundary_faces != old_boundary_faces - (boundary_edge ? 2 : 0)) return false;
  const double min_cos = std::cos(s.max_surface_bend_deg * (kPi / 180.0));
  bool found = false;
  for (const Vec3d& p : places) {
    double worst = INFINITY;
    bool ok = true;
    for (size_t k = 0; k < tets.size() && ok; ++k) {
      const Tet& T = tets[k];
      const auto q = corners_of(c, T, a, p);
      const double quality = tet_quality(q, s.bias);
      ok = quality > threshold && admissible(q, masks[k], s.limits);
      // Where the surface changes, it must stay nearly as it was: each boundary face through
      // the new vertex within the bend limit of the face it was.
      if (boundary_edge)
        for (int f = 0; f < 4 && ok; ++f) {
          if (!(masks[k] >> f & 1u) || T[size_t(f)] == a) continue;
          const auto& fv = kTetFaces[size_t(f)];
          const auto old = c.corners(origin[k]);
          const Vec3d before = unit(cross(old[size_t(fv[1])] - old[size_t(fv[0])], old[size_t(fv[2])] - old[size_t(fv[0])]));
          const Vec3d after = unit(cross(q[size_t(fv[1])] - q[size_t(fv[0])], q[size_t(fv[2])] - q[size_t(fv[0])]));
          ok = dot(before, after) >= min_cos;
        }
      worst = std::min(worst, quality);
    }
    if (!ok || (found && !(worst > op.new_worst))) continue;
    op = Operation{};
    op.kind = OpKind::Contraction;
    op.old_tets = cavity;
    stamp(c, op);
    op.new_tets = tets;
    op.old_worst = old_worst;
    op.new_worst = worst;
    op.boundary_changes = boundary_edge;
    op.moved = a;
    op.point = p;
    double before = 0, after = 0;
    for (int32_t t : cavity) {
      const auto q = c.corners(t);
      before += orient6(q[0], q[1], q[2], q[3]) / 6;
    }
    for (const Tet& T : tets) {
      const auto q = corners_of(c, T, a, p);
      after += orient6(q[0], q[1], q[2], q[3]) / 6;
    }
    op.volume_change = boundary_edge ? after - before : 0;
    found = true;
  }
  return found;
}

}  // namespace certimesh::improve
