#include "verifier/lattice/tet_enumeration.hpp"

#include <algorithm>
#include <stdexcept>

namespace certimesh::verifier::lattice {

namespace lat = certimesh::lattice;

EnumerationStats enumerate_tetrahedra(const EnumerationSpec& spec, const std::function<void(const Tet&, const Circumsphere&)>& f) {
  EnumerationStats st;
  const auto reps = lat::coset_representatives(spec.vertices, spec.translations, spec.unit);
  st.coset_representatives = int64_t(reps.size());
  // Squared diameter bound (2R)² = 4R², rounded up to an integer: a superset, exact later.
  const i128 diam2 = (4 * spec.max_radius2.num + spec.max_radius2.den - 1) / spec.max_radius2.den;
  for (const Vec3i& a : reps) {
    std::vector<Vec3i> near;
    lat::for_each_point_in_ball(spec.vertices, spec.unit, a, diam2, [&](const Vec3i& p) {
      if (lex_less(a, p)) near.push_back(p);  // box order is lexicographic: `near` is sorted
    });
    const size_t n = near.size();
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        if (lat::norm2(near[j] - near[i]) > diam2) continue;
        for (size_t k = j + 1; k < n; ++k) {
          if (lat::norm2(near[k] - near[i]) > diam2 || lat::norm2(near[k] - near[j]) > diam2) continue;
          ++st.triples;
          const Tet t{{a, near[i], near[j], near[k]}};
          const Circumsphere s = circumsphere(t);
          if (s.degenerate()) {
            ++st.degenerate;
            continue;
          }
          if (spec.max_radius2 < s.radius2()) {
            ++st.too_large;
            continue;
          }
          ++st.tetrahedra;
          f(t, s);
        }
      }
  }
  return st;
}

LatticeSymmetry::LatticeSymmetry(const Lattice& vertices, const Lattice& translations, int unit)
    : vertices_(vertices), translations_(translations), unit_(unit), reps_(lat::coset_representatives(vertices, translations, unit)) {}

Tet LatticeSymmetry::canonical(const Tet& t) const {
  static const auto group = lat::cube_symmetries();
  Tet best{};
  bool first = true;
  for (const auto& g : group) {
    Tet im;
    for (int i = 0; i < 4; ++i) im.v[i] = g.apply(t.v[i]);
    im = sorted(im);
    const Vec3i lo = im.v[0];
    const Vec3i* rep = nullptr;
    for (const Vec3i& r : reps_)
      if (lat::contains(translations_, lo - r, unit_)) rep = &r;
    if (!rep) throw std::logic_error("LatticeSymmetry: a vertex is not in the vertex lattice");
    for (auto& v : im.v) v = v - lo + *rep;
    if (first || lex_less(im, best)) best = im;
    first = false;
  }
  return best;
}

Tet LatticeSymmetry::presentable(const Tet& t) const {
  static const auto group = lat::cube_symmetries();
  const int64_t P = lat::period(translations_, unit_);
  Tet best{};
  int64_t best_max = 0;
  bool first = true;
  for (const auto& g : group) {
    Tet im;
    for (int i = 0; i < 4; ++i) im.v[i] = g.apply(t.v[i]);
    Vec3i m = im.v[0];
    for (const auto& v : im.v)
      for (int i = 0; i < 3; ++i) m[i] = std::min(m[i], v[i]);
    // Translations s ∈ G with m + s ∈ [0, P)³.
    lat::for_each_point_in_box(translations_, unit_, -m, -m + Vec3i{P - 1, P - 1, P - 1}, [&](const Vec3i& s) {
      Tet c;
      int64_t mx = 0;
      for (int i = 0; i < 4; ++i) {
        c.v[i] = im.v[i] + s;
        mx = std::max({mx, c.v[i].x, c.v[i].y, c.v[i].z});
      }
      c = sorted(c);
      if (first || mx < best_max || (mx == best_max && lex_less(c, best))) {
        best = c;
        best_max = mx;
        first = false;
      }
    });
  }
  return best;
}

}  // namespace certimesh::verifier::lattice
