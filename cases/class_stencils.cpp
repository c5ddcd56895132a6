#include "cases/class_stencils.hpp"

#include <algorithm>
#include <map>

#include "geometry/bcc_lattice.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/stencil_table.hpp"

namespace certimesh::cases {
namespace {

using stuffing::Sign;

Sign sign(int pattern, int k) { return stuffing::pattern_sign(pattern, k); }

// The refs' points at twice the class's coordinates: cut points at their edges' midpoints.
Vec3i point2(const std::array<Vec3i, 4>& v, uint8_t r) {
  if (r < stuffing::kCutRef0) return 2 * v[r];
  const auto [i, j] = bcc::kTetEdgeVertices[r - stuffing::kCutRef0];
  return v[size_t(i)] + v[size_t(j)];
}

// The class vertices a ref lies on (one vertex, or an edge's two ends), as a bit mask.
int support(uint8_t r) {
  if (r < stuffing::kCutRef0) return 1 << r;
  const auto [i, j] = bcc::kTetEdgeVertices[r - stuffing::kCutRef0];
  return 1 << i | 1 << j;
}

bool on_cut_surface(int pattern, uint8_t r) { return r >= stuffing::kCutRef0 || sign(pattern, r) == Sign::Zero; }

uint8_t cut_ref(int i, int j) { return uint8_t(stuffing::kCutRef0 + bcc::tet_edge_index(std::min(i, j), std::max(i, j))); }

// Eight times the kept region's share of the class's volume (labels ±1 and 0 interpolated
// linearly, so the kept region is {f ≥ 0}): one + vertex keeps (1/2)^(number of −) of it,
// one − vertex removes (1/2)^(number of +), ++−− keeps half (f ↦ −f is an affine symmetry).
int64_t kept_eighths(int pattern) {
  int plus = 0, minus = 0;
  for (int k = 0; k < 4; ++k) plus += sign(pattern, k) == Sign::Plus, minus += sign(pattern, k) == Sign::Minus;
  if (plus == 1) return int64_t(8) >> minus;
  if (minus == 1) return 8 - (int64_t(8) >> plus);
  return 4;  // ++−−
}

// The (+, +, −) faces of a pattern: the two + vertices and the − one.
std::vector<std::array<int, 3>> quad_faces(int pattern) {
  std::vector<std::array<int, 3>> out;
  for (const auto& f : kTetFaces) {
    std::vector<int> plus, minus;
    for (int i = 0; i < 3; ++i) {
      const Sign s = sign(pattern, f[size_t(i)]);
      if (s == Sign::Plus) plus.push_back(f[size_t(i)]);
      if (s == Sign::Minus) minus.push_back(f[size_t(i)]);
    }
    if (plus.size() == 2 && minus.size() == 1) out.push_back({plus[0], plus[1], minus[0]});
  }
  return out;
}

bool has_edge(const StencilTets& t, uint8_t a, uint8_t b) {
  for (const auto& x : t)
    if (std::count(x.begin(), x.end(), a) && std::count(x.begin(), x.end(), b)) return true;
  return false;
}

int64_t norm2(const Vec3i& d) { return d.x * d.x + d.y * d.y + d.z * d.z; }

bool diagonals_allowed(const std::array<Vec3i, 4>& v, int pattern, const StencilTets& t, DiagonalRule rule) {
  if (rule == DiagonalRule::Any) return true;
  for (const auto& [a, b, c] : quad_faces(pattern)) {
    const int64_t la = norm2(v[size_t(a)] - v[size_t(c)]), lb = norm2(v[size_t(b)] - v[size_t(c)]);
    if (la == lb) continue;  // a tie: the mesher's tie-break, every choice proven
    // The longer cut edge's cut point is on the diagonal, whose other end is the other + vertex.
    const bool ok = la > lb ? has_edge(t, uint8_t(b), cut_ref(a, c)) : has_edge(t, uint8_t(a), cut_ref(b, c));
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::vector<int> cut_patterns() {
  std::vector<int> out;
  for (int p = 0; p < stuffing::kPatterns; ++p) {
    bool plus = false, minus = false;
    for (int k = 0; k < 4; ++k) plus |= sign(p, k) == Sign::Plus, minus |= sign(p, k) == Sign::Minus;
    if (plus && minus) out.push_back(p);
  }
  return out;
}

std::vector<uint8_t> kept_refs(int pattern) {
  std::vector<uint8_t> out;
  for (int k = 0; k < 4; ++k)
    if (sign(pattern, k) != Sign::Minus) out.push_back(uint8_t(k));
  for (int e = 0; e < 6; ++e) {
    const auto [i, j] = bcc::kTetEdgeVertices[e];
    const Sign a = sign(pattern, i), b = sign(pattern, j);
    if ((a == Sign::Plus && b == Sign::Minus) || (a == Sign::Minus && b == Sign::Plus)) out.push_back(uint8_t(stuffing::kCutRef0 + e));
  }
  return out;
}

std::string triangulation_error(const std::array<Vec3i, 4>& v, int pattern, const StencilTets& t) {
  const std::vector<uint8_t> kept = kept_refs(pattern);
  if (t.empty()) return "no tetrahedra";
  std::map<std::array<uint8_t, 3>, int> faces;  // sorted face → orientation sum (+1 / −1 per use)
  int64_t vol = 0;
  std::vector<bool> used(10, false);
  for (const auto& x : t) {
    for (uint8_t r : x) {
      if (std::find(kept.begin(), kept.end(), r) == kept.end()) return "ref " + std::to_string(r) + " is not a kept point of the pattern";
      used[r] = true;
    }
    const int64_t o = orient6(point2(v, x[0]), point2(v, x[1]), point2(v, x[2]), point2(v, x[3]));
    if (o <= 0) return "a tetrahedron is not positively oriented";
    vol += o;
    for (const auto& f : kTetFaces) {
      std::array<uint8_t, 3> a{x[size_t(f[0])], x[size_t(f[1])], x[size_t(f[2])]}, s = a;
      std::sort(s.begin(), s.end());
      // Even permutations of the sorted triple carry orientation +1.
      const bool even = (a == std::array<uint8_t, 3>{s[0], s[1], s[2]}) || (a == std::array<uint8_t, 3>{s[1], s[2], s[0]}) ||
                        (a == std::array<uint8_t, 3>{s[2], s[0], s[1]});
      faces[s] += even ? 1 : -1;
    }
  }
  for (uint8_t r : kept)
    if (!used[r]) return "kept point " + std::to_string(r) + " is not used";
  for (const auto& [f, n] : faces) {
    if (n == 0) continue;  // shared by two tetrahedra, opposite orientations
    if (n != 1 && n != -1) return "a face is used more than twice with one orientation";
    bool on_face = false;
    for (int l = 0; l < 4; ++l) on_face |= ((support(f[0]) | support(f[1]) | support(f[2])) & (1 << l)) == 0;
    const bool on_surface = on_cut_surface(pattern, f[0]) && on_cut_surface(pattern, f[1]) && on_cut_surface(pattern, f[2]);
    if (!on_face && !on_surface) return "a boundary face lies inside the kept region";
  }
  if (vol != kept_eighths(pattern) * orient6(v[0], v[1], v[2], v[3])) return "the volumes do not add up to the kept region's";
  return "";
}

std::vector<StencilTets> allowed_triangulations(const std::array<Vec3i, 4>& v, int pattern, DiagonalRule rule) {
  const std::vector<uint8_t> kept = kept_refs(pattern);
  std::vector<std::array<uint8_t, 4>> cand;
  const size_t n = kept.size();
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      for (size_t c = b + 1; c < n; ++c)
        for (size_t d = c + 1; d < n; ++d) {
          std::array<uint8_t, 4> x{kept[a], kept[b], kept[c], kept[d]};
          const int64_t o = orient6(point2(v, x[0]), point2(v, x[1]), point2(v, x[2]), point2(v, x[3]));
          if (o == 0) continue;
          if (o < 0) std::swap(x[2], x[3]);
          cand.push_back(x);
        }
  std::vector<StencilTets> out;
  const auto consider = [&](const StencilTets& t) {
    if (triangulation_error(v, pattern, t).empty() && diagonals_allowed(v, pattern, t, rule)) out.push_back(t);
  };
  const size_t m = cand.size();
  for (size_t a = 0; a < m; ++a) {
    consider({cand[a]});
    for (size_t b = a + 1; b < m; ++b) {
      consider({cand[a], cand[b]});
      for (size_t c = b + 1; c < m; ++c) consider({cand[a], cand[b], cand[c]});
    }
  }
  return out;
}

std::vector<std::array<int, 3>> quadrilateral_faces(int pattern) { return quad_faces(pattern); }

std::vector<uint8_t> face_diagonals(int pattern, const StencilTets& t) {
  std::vector<uint8_t> out;
  for (const auto& [a, b, c] : quad_faces(pattern)) out.push_back(has_edge(t, uint8_t(a), cut_ref(b, c)) ? uint8_t(a) : uint8_t(b));
  return out;
}

uint8_t surface_faces(int pattern, const std::array<uint8_t, 4>& t) {
  uint8_t m = 0;
  for (int f = 0; f < 4; ++f) {
    bool all = true;
    for (int i = 0; i < 3; ++i) all &= on_cut_surface(pattern, t[size_t(kTetFaces[f][size_t(i)])]);
    if (all) m |= uint8_t(1 << f);
  }
  return m;
}

}  // namespace certimesh::cases
