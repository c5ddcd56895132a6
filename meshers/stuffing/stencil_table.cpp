#include "meshers/stuffing/stencil_table.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

#include "geometry/fnv1a.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh::stuffing {
namespace {

using Tri = std::array<uint8_t, 3>;

// Rotate an oriented triangle so its smallest reference comes first (orientation kept).
Tri canonical(Tri t) {
  while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  return t;
}
Tri reversed(const Tri& t) { return canonical({t[0], t[2], t[1]}); }

struct Builder {
  const bcc::TetOrientation& orient;
  std::array<Sign, 4> sign;
  const StencilRules& rules;

  bool kept(int v) const { return sign[v] != Sign::Minus; }
  bool has_cut(int i, int j) const {
    return (sign[i] == Sign::Plus && sign[j] == Sign::Minus) || (sign[i] == Sign::Minus && sign[j] == Sign::Plus);
  }
  static uint8_t cut_ref(int i, int j) { return uint8_t(kCutRef0 + bcc::tet_edge_index(i, j)); }
  bool on_surface(uint8_t r) const { return is_cut_ref(r) || sign[r] == Sign::Zero; }

  // Position of a reference with every cut point at fraction k[e]/4 along its edge (from
  // the lower-numbered vertex), in units of 1/4 of a doubled coordinate. Exact integers.
  Vec3i position(uint8_t r, const std::array<int, 6>& k) const {
    if (!is_cut_ref(r)) return 4 * orient.offset[r];
    const int e = r - kCutRef0;
    const auto [i, j] = bcc::kTetEdgeVertices[e];
    return (4 - k[e]) * orient.offset[i] + k[e] * orient.offset[j];
  }

  // Orientation sign of a candidate tetrahedron, required to be the same for every
  // placement of its cut points in {1/4, 1/2, 3/4}; 0 if degenerate or sign-changing.
  int stable_orientation(const std::array<uint8_t, 4>& t) const {
    std::array<int, 4> cut_edges{};
    int ncut = 0;
    for (uint8_t r : t)
      if (is_cut_ref(r)) cut_edges[ncut++] = r - kCutRef0;
    int combos = 1;
    for (int i = 0; i < ncut; ++i) combos *= 3;
    int seen = 0;
    std::array<int, 6> k{2, 2, 2, 2, 2, 2};
    for (int code = 0; code < combos; ++code) {
      int c = code;
      for (int i = 0; i < ncut; ++i, c /= 3) k[cut_edges[i]] = 1 + c % 3;
      const int64_t o = orient6(position(t[0], k), position(t[1], k), position(t[2], k), position(t[3], k));
      const int s = (o > 0) - (o < 0);
      if (s == 0 || (seen != 0 && s != seen)) return 0;
      seen = s;
    }
    return seen;
  }

  // The kept polygon on BCC face (i, j, k), outward orientation preserved.
  std::vector<uint8_t> face_polygon(const std::array<int, 3>& f) const {
    std::vector<uint8_t> poly;
    for (int n = 0; n < 3; ++n) {
      const int v = f[n], w = f[(n + 1) % 3];
      if (kept(v)) poly.push_back(uint8_t(v));
      if (has_cut(v, w)) poly.push_back(cut_ref(v, w));
    }
    return poly;
  }

  // The diagonal (as two references) that splits a quadrilateral on a BCC face. The quad
  // has two + vertices a, b and cut points on edges a–x and b–x of the face (a, b, x).
  std::array<uint8_t, 2> face_diagonal(const std::vector<uint8_t>& quad, const std::array<int, 3>& f) const {
    std::vector<int> verts;
    for (uint8_t r : quad)
      if (!is_cut_ref(r)) verts.push_back(r);
    const int a = verts[0], b = verts[1];
    const int x = f[0] != a && f[0] != b ? f[0] : (f[1] != a && f[1] != b ? f[1] : f[2]);
    const auto color = [](int i, int j) { return bcc::tet_edge_color(bcc::tet_edge_index(i, j)); };
    if (color(a, b) == bcc::EdgeColor::Black) {
      // Parity Rule: c = cut on b–x, d = cut on a–x, diagonals ac and bd. Count the
      // coordinates of a greater than c's (the sign of each difference is the same for
      // every c on the open edge, so the midpoint decides: 2a > b + x).
      const Vec3i& pa = orient.offset[a];
      const Vec3i& pb = orient.offset[b];
      const Vec3i& px = orient.offset[x];
      int greater = 0;
      for (int i = 0; i < 3; ++i) greater += (2 * pa[i] > pb[i] + px[i]) ? 1 : 0;
      const bool even_lattice = bcc::parity(pa) == 0 || rules.no_parity_reversal;
      bool choose_ac = even_lattice ? (greater % 2 == 1) : (greater % 2 == 0);
      if (rules.flip_parity_rule) choose_ac = !choose_ac;
      if (rules.naive_whole_black_diagonal) choose_ac = std::tie(pa.x, pa.y, pa.z) < std::tie(pb.x, pb.y, pb.z);
      return choose_ac ? std::array<uint8_t, 2>{uint8_t(a), cut_ref(b, x)} : std::array<uint8_t, 2>{uint8_t(b), cut_ref(a, x)};
    }
    // Truncated black edge: the diagonal adjoins its cut point.
    const int black_end = color(a, x) == bcc::EdgeColor::Black ? a : b;
    const int other = black_end == a ? b : a;
    std::array<uint8_t, 2> d{cut_ref(black_end, x), uint8_t(other)};
    if (rules.flip_truncated_black) d = {cut_ref(other, x), uint8_t(black_end)};
    return d;
  }

  static void split_quad(const std::vector<uint8_t>& q, const std::array<uint8_t, 2>& diag, std::vector<Tri>& out) {
    const auto at = [&](uint8_t r) { return int(std::find(q.begin(), q.end(), r) - q.begin()); };
    const int s = std::min(at(diag[0]), at(diag[1]));
    if (std::max(at(diag[0]), at(diag[1])) - s != 2) throw std::logic_error("stencil: diagonal is not a diagonal");
    out.push_back(canonical({q[s], q[(s + 1) % 4], q[(s + 2) % 4]}));
    out.push_back(canonical({q[s], q[(s + 2) % 4], q[(s + 3) % 4]}));
  }

  // Exhaustive search for positively oriented tetrahedra on the kept references whose
  // boundary is exactly `boundary` (interior faces cancel in pairs).
  bool triangulate(const std::vector<uint8_t>& kept_refs, const std::vector<Tri>& boundary, StencilEntry& out) const {
    std::vector<std::array<uint8_t, 4>> cand;
    const int n = int(kept_refs.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int c = b + 1; c < n; ++c)
          for (int d = c + 1; d < n; ++d) {
            std::array<uint8_t, 4> t{kept_refs[a], kept_refs[b], kept_refs[c], kept_refs[d]};
            const int s = stable_orientation(t);
            if (s == 0) continue;
            if (s < 0) std::swap(t[2], t[3]);
            cand.push_back(t);
          }
    const int need = n - 3;  // 4 → 1, 5 → 2, 6 → 3 tetrahedra
    std::vector<Tri> want = boundary;
    std::sort(want.begin(), want.end());
    std::vector<int> pick(need, 0);
    const auto check = [&]() {
      std::map<Tri, int> faces;
      for (int idx : pick)
        for (const auto& f : kTetFaces) {
          const Tri t = canonical({cand[idx][f[0]], cand[idx][f[1]], cand[idx][f[2]]});
          auto rev = faces.find(reversed(t));
          if (rev != faces.end()) {
            if (--rev->second == 0) faces.erase(rev);
          } else {
            ++faces[t];
          }
        }
      std::vector<Tri> got;
      for (const auto& [t, c] : faces)
        for (int i = 0; i < c; ++i) got.push_back(t);
      return got == want;
    };
    // Enumerate combinations pick[0] < pick[1] < ... of the candidates.
    const int m = int(cand.size());
    for (int i = 0; i < need; ++i) pick[i] = i;
    while (need <= m) {
      if (check()) {
        out.count = uint8_t(need);
        for (int i = 0; i < need; ++i) out.tets[i].ref = cand[pick[i]];
        return true;
      }
      int i = need - 1;
      while (i >= 0 && pick[i] == m - need + i) --i;
      if (i < 0) break;
      ++pick[i];
      for (int j = i + 1; j < need; ++j) pick[j] = pick[j - 1] + 1;
    }
    return false;
  }

  int* ambiguous;

  StencilEntry build() const {
    StencilEntry e;
    const int plus = int(std::count(sign.begin(), sign.end(), Sign::Plus));
    const int zero = int(std::count(sign.begin(), sign.end(), Sign::Zero));
    if (plus == 0) {
      if (zero == 4) {
        e.quadruple_zero = true;
        e.count = 1;
        e.tets[0].ref = {0, 1, 2, 3};
        e.tets[0].surface_faces = 0xF;
      }
      return e;
    }
    std::vector<uint8_t> kept_refs;
    for (int v = 0; v < 4; ++v)
      if (kept(v)) kept_refs.push_back(uint8_t(v));
    for (int ed = 0; ed < 6; ++ed) {
      const auto [i, j] = bcc::kTetEdgeVertices[ed];
      if (has_cut(i, j)) kept_refs.push_back(cut_ref(i, j));
    }
    // Boundary triangles on the four BCC faces.
    std::vector<Tri> boundary;
    std::vector<std::array<uint8_t, 2>> directed;  // directed edges of the face polygons
    for (const auto& f4 : kTetFaces) {
      const std::array<int, 3> f{f4[0], f4[1], f4[2]};
      const auto poly = face_polygon(f);
      if (poly.size() < 3) continue;
      if (poly.size() == 3) boundary.push_back(canonical({poly[0], poly[1], poly[2]}));
      else if (poly.size() == 4) split_quad(poly, face_diagonal(poly, f), boundary);
      else throw std::logic_error("stencil: face polygon with more than four vertices");
      for (size_t n = 0; n < poly.size(); ++n) directed.push_back({poly[n], poly[(n + 1) % poly.size()]});
    }
    // The cut surface: the loop of face-polygon edges with no reverse, walked backwards.
    std::vector<std::array<uint8_t, 2>> loop;
    for (const auto& d : directed)
      if (std::find(directed.begin(), directed.end(), std::array<uint8_t, 2>{d[1], d[0]}) == directed.end())
        loop.push_back({d[1], d[0]});
    std::vector<uint8_t> cut_poly;
    if (!loop.empty()) {
      cut_poly.push_back(loop[0][0]);
      while (cut_poly.size() < loop.size()) {
        const uint8_t last = cut_poly.back();
        const auto it = std::find_if(loop.begin(), loop.end(), [&](const auto& d) { return d[0] == last; });
        if (it == loop.end()) throw std::logic_error("stencil: cut surface is not one loop");
        cut_poly.push_back((*it)[1]);
      }
    }
    std::vector<std::vector<Tri>> options;
    if (cut_poly.empty()) {
      options.push_back(boundary);
    } else if (cut_poly.size() == 3) {
      options.push_back(boundary);
      options.back().push_back(canonical({cut_poly[0], cut_poly[1], cut_poly[2]}));
    } else if (cut_poly.size() == 4) {
      // Interior quadrilateral of the ++−− prism: its diagonal is free (no neighbour
      // shares it); take the one that admits a 3-tetrahedron split.
      for (int s = 0; s < 2; ++s) {
        options.push_back(boundary);
        split_quad(cut_poly, {cut_poly[s], cut_poly[s + 2]}, options.back());
      }
    } else {
      throw std::logic_error("stencil: cut surface with more than four vertices");
    }
    int found = 0;
    for (const auto& b : options) {
      StencilEntry trial;
      if (triangulate(kept_refs, b, trial)) {
        if (found++ == 0) e = trial;
      }
    }
    if (found == 0) throw std::logic_error("stencil: no triangulation matches the diagonal rules");
    if (found > 1) ++*ambiguous;  // both cut-surface diagonals work: the first is taken
    for (int t = 0; t < e.count; ++t) {
      uint8_t mask = 0;
      for (int f = 0; f < 4; ++f) {
        const auto& fv = kTetFaces[f];
        const auto& r = e.tets[t].ref;
        if (on_surface(r[fv[0]]) && on_surface(r[fv[1]]) && on_surface(r[fv[2]])) mask |= uint8_t(1u << f);
      }
      e.tets[t].surface_faces = mask;
    }
    return e;
  }
};

}  // namespace

StencilTable::StencilTable(const StencilRules& rules) : rules_(rules) {
  Fnv1a h;
  const auto mix = [&](uint64_t v) { h.word(v); };
  for (int o = 0; o < 12; ++o)
    for (int p = 0; p < kPatterns; ++p) {
      Builder b{bcc::kOrientations[o], {pattern_sign(p, 0), pattern_sign(p, 1), pattern_sign(p, 2), pattern_sign(p, 3)}, rules_, &ambiguous_};
      StencilEntry& e = entries_[o * kPatterns + p];
      e = b.build();
      mix(uint64_t(o * kPatterns + p));
      mix(e.count);
      mix(e.quadruple_zero);
      for (int t = 0; t < e.count; ++t) {
        for (uint8_t r : e.tets[t].ref) mix(r);
        mix(e.tets[t].surface_faces);
      }
    }
  fingerprint_ = h.value();
}

const StencilTable& StencilTable::standard() {
  static const StencilTable table;
  return table;
}

std::string StencilTable::fingerprint_hex() const {
  return Fnv1a::hex16(fingerprint_);
}

}  // namespace certimesh::stuffing
