#include "verifier/lattice/theorem14_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "verifier/interval/rounding.hpp"

namespace certimesh::verifier::lattice::t14 {

namespace {
using V = Vec3i;

// All integer arithmetic below is checked (cadd, csub, cmul): an overflow throws.
i128 idot(const V& a, const V& b) { return cadd(cadd(cmul(a.x, b.x), cmul(a.y, b.y)), cmul(a.z, b.z)); }
int64_t to_i64(i128 v) {
  if (v > i128(INT64_MAX) || v < i128(INT64_MIN)) throw_i128_overflow("narrowing to int64");
  return int64_t(v);
}
V icross(const V& a, const V& b) {
  return {to_i64(csub(cmul(a.y, b.z), cmul(a.z, b.y))), to_i64(csub(cmul(a.z, b.x), cmul(a.x, b.z))), to_i64(csub(cmul(a.x, b.y), cmul(a.y, b.x)))};
}
V isub(const V& a, const V& b) { return {to_i64(csub(a.x, b.x)), to_i64(csub(a.y, b.y)), to_i64(csub(a.z, b.z))}; }
i128 igcd(i128 a, i128 b) {
  a = a < 0 ? -a : a;
  b = b < 0 ? -b : b;
  while (b) {
    const i128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}
// Outward-rounded enclosures for the search windows (Interval: safe in any rounding mode).
Interval enclosure(i128 v) {
  if (v < 0) return -enclosure(cmul(-1, v));  // (the low word of a negative v would lose its digits)
  const uint64_t hi = uint64_t(v >> 64), lo = uint64_t(v);
  return Interval(hi) * 0x1p64 + Interval(lo);  // hi·2^64 exact; each conversion and the sum outward
}
Interval enclosure(const Q6& q) {
  double lo = 0, hi = 0;
  q.enclose(lo, hi);
  return Interval(lo, hi);
}

// The integer range [floor(inf(c − w)), ceil(sup(c + w))] on one axis: it holds every real
// within w of c (both enclosures).
std::pair<int64_t, int64_t> window_axis(const Interval& c, const Interval& w) {
  const double lo = std::floor((c - w).lower()), hi = std::ceil((c + w).upper());
  if (!(lo > -0x1p62 && hi < 0x1p62)) throw std::overflow_error("theorem 14: search window out of range");
  return {int64_t(lo), int64_t(hi)};
}

}  // namespace

std::array<std::pair<int64_t, int64_t>, 3> sphere_window(const std::array<i128, 3>& centre_num, i128 D, i128 R2N) {
  if (D == 0) throw std::invalid_argument("sphere_window: degenerate sphere");
  const Interval d = abs(enclosure(D));
  const Interval r = sqrt(enclosure(R2N)) / d + Interval(1.0);  // radius + 1
  std::array<std::pair<int64_t, int64_t>, 3> w;
  for (int a = 0; a < 3; ++a) w[a] = window_axis(enclosure(D < 0 ? -centre_num[a] : centre_num[a]) / d, r);
  return w;
}

namespace {

std::string q6point(const std::array<Q6, 3>& p) { return "(" + p[0].str() + ", " + p[1].str() + ", " + p[2].str() + ")"; }

// The circumcircle of a triangle abc (integer points) in exact scaled form: centre O/δ with
// δ = 2|n|², n = (b−a)×(c−a); power of x: P0'(x) = |δx − O|² − |δa − O|² (sign = outside);
// height h'(x) = n·(δx − O) (sign = side of the plane).
struct Circle {
  V n;
  i128 delta = 0;
  std::array<i128, 3> O{};
  i128 rho2 = 0;  // |δa − O|²
  i128 P0(const V& x) const {
    i128 s = 0;
    for (int i = 0; i < 3; ++i) {
      const i128 d = csub(cmul(delta, x[i]), O[i]);
      s = cadd(s, cmul(d, d));
    }
    return csub(s, rho2);
  }
  i128 h(const V& x) const {
    i128 s = 0;
    for (int i = 0; i < 3; ++i) s = cadd(s, cmul(n[i], csub(cmul(delta, x[i]), O[i])));
    return s;
  }
  i128 nO() const { return cadd(cadd(cmul(n.x, O[0]), cmul(n.y, O[1])), cmul(n.z, O[2])); }
  i128 O2() const { return cadd(cadd(cmul(O[0], O[0]), cmul(O[1], O[1])), cmul(O[2], O[2])); }
};
Circle circle(const V& a, const V& b, const V& c) {
  Circle k;
  const V u = isub(b, a), v = isub(c, a);
  k.n = icross(u, v);
  const i128 nn = idot(k.n, k.n);
  k.delta = cmul(2, nn);
  const V nu = icross(k.n, u), vn = icross(v, k.n);
  const i128 uu = idot(u, u), vv = idot(v, v);
  for (int i = 0; i < 3; ++i) k.O[i] = cadd(cadd(cmul(k.delta, a[i]), cmul(vv, nu[i])), cmul(uu, vn[i]));
  i128 s = 0;
  for (int i = 0; i < 3; ++i) {
    const i128 d = csub(cmul(k.delta, a[i]), k.O[i]);
    s = cadd(s, cmul(d, d));
  }
  k.rho2 = s;
  return k;
}

// Twice the area of the convex hull of 2-D integer points (monotone chain).
i128 hull_area2(std::vector<std::pair<i128, i128>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return 0;
  const auto cr = [](const std::pair<i128, i128>& o, const std::pair<i128, i128>& a, const std::pair<i128, i128>& b) {
    return csub(cmul(csub(a.first, o.first), csub(b.second, o.second)), cmul(csub(a.second, o.second), csub(b.first, o.first)));
  };
  std::vector<std::pair<i128, i128>> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cr(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cr(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  i128 a = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const auto& P = h[i];
    const auto& Q = h[(i + 1) % h.size()];
    a = cadd(a, csub(cmul(P.first, Q.second), cmul(P.second, Q.first)));
  }
  return a < 0 ? -a : a;
}

}  // namespace

std::string point_str(const V& v) { return "(" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z) + ")"; }

Geometry build_geometry(int id, double sigma_scale) {
  if (id < 1 || id > 4) throw std::invalid_argument("theorem 14: case must be 1..4");
  Geometry g;
  g.id = id;
  static const char* names[] = {"", "I³", "I²×J", "I×J²", "J³"};
  g.name = names[id];
  for (int i = 0; i < 3; ++i) g.J[i] = i >= 4 - id;  // case 1: III, 2: IIJ, 3: IJJ, 4: JJJ
  // σ = (2+√6)/4 exactly, or a dyadic rational σ·scale for the shrunk-σ tests.
  Q6 sigma = Q6::make(2, 1, 4);
  std::string sname = "σ";
  if (sigma_scale != 1.0) {
    const long double s = ((2.0L + std::sqrt(6.0L)) / 4.0L) * (long double)sigma_scale;
    sigma = Q6::rational(i128(std::llround(s * (1 << 24))), i128(1) << 24);
    sname = "σ'";
  }
  for (int i = 0; i < 3; ++i) {
    g.m[i] = g.J[i] ? 4 : 3;
    AxisRange r;
    if (!g.J[i]) {  // I = (σ, 3/2]
      r.lo = sigma;
      r.lo_open = true;
      r.hi = Q6::rational(3, 2);
      g.lo_name[i] = sname;
      g.hi_name[i] = "3/2";
    } else {  // J = [3−σ, 2]
      r.lo = Q6::rational(3) - sigma;
      r.hi = Q6::rational(2);
      g.lo_name[i] = "3−" + sname;
      g.hi_name[i] = "2";
    }
    g.box[i] = r;
    r.lo.enclose(g.blo_lo[i], g.blo_hi[i]);
    r.hi.enclose(g.bhi_lo[i], g.bhi_hi[i]);
  }
  // Face vertices: exactly one coordinate on the hole box [0, m], the others strictly inside.
  for (int x = 0; x <= g.m[0]; ++x)
    for (int y = 0; y <= g.m[1]; ++y)
      for (int z = 0; z <= g.m[2]; ++z) {
        const V q{x, y, z};
        int ext = 0, in = 0;
        for (int i = 0; i < 3; ++i) {
          if (q[i] == 0 || q[i] == g.m[i]) ++ext;
          else ++in;
        }
        if (g.removed(q)) ++g.removed_count;
        if (ext == 1 && in == 2) g.F.push_back(q);
      }
  // Hull facets: every plane through three face vertices with all of them on one side.
  std::set<std::tuple<int64_t, int64_t, int64_t, i128>> seen;
  const int nF = int(g.F.size());
  for (int i = 0; i < nF; ++i)
    for (int j = i + 1; j < nF; ++j)
      for (int k = j + 1; k < nF; ++k) {
        V n = icross(isub(g.F[j], g.F[i]), isub(g.F[k], g.F[i]));
        if (n == V{0, 0, 0}) continue;
        const int64_t gg = int64_t(igcd(igcd(n.x, n.y), n.z));
        n = V{n.x / gg, n.y / gg, n.z / gg};
        i128 d = idot(n, g.F[i]);
        bool pos = false, neg = false;
        for (int l = 0; l < nF && !(pos && neg); ++l) {
          const i128 s = csub(idot(n, g.F[l]), d);
          pos = pos || s > 0;
          neg = neg || s < 0;
        }
        if (pos && neg) continue;
        if (pos) {
          n = V{-n.x, -n.y, -n.z};
          d = -d;
        }
        if (!seen.insert({n.x, n.y, n.z, d}).second) continue;
        Facet f;
        f.n = n;
        f.d = d;
        for (int l = 0; l < nF; ++l)
          if (idot(n, g.F[l]) == d) f.pts.push_back(l);
        g.facets.push_back(f);
      }
  // p-tetrahedra: triangles of each facet with no facet point strictly inside the circumcircle.
  for (int fi = 0; fi < int(g.facets.size()); ++fi) {
    const Facet& f = g.facets[fi];
    const int k = int(f.pts.size());
    for (int i = 0; i < k; ++i)
      for (int j = i + 1; j < k; ++j)
        for (int l = j + 1; l < k; ++l) {
          V a = g.F[f.pts[i]], b = g.F[f.pts[j]], c = g.F[f.pts[l]];
          V n = icross(isub(b, a), isub(c, a));
          if (n == V{0, 0, 0}) continue;
          if (idot(n, f.n) < 0) std::swap(b, c);
          const Circle cc = circle(a, b, c);
          bool empty = true;
          for (int t = 0; t < k && empty; ++t)
            if (cc.P0(g.F[f.pts[t]]) < 0) empty = false;
          if (empty) g.star.push_back({a, b, c, fi});
        }
  }
  return g;
}

Connectivity check_connectivity(const Geometry& g) {
  Connectivity out;
  bool failed = false, undecided = false;
  // (0) The removed points are exactly the lattice points of R(p, 0) for every p of the
  // box (only for the theorem's σ; the shrunk-σ tests keep the same points on purpose):
  // along an axis, the integers within σ of p_i are {1, 2} on I and {1, 2, 3} on J.
  // Checked through the ends of the ranges: p_i − σ ∈ (0, 1) and p_i + σ ∈ [m−1, m).
  // (Done symbolically in Q(√6).)
  {
    const Q6 sigma = g.J[0] ? Q6::rational(3) - g.box[0].lo : g.box[0].lo;  // σ of this geometry
    for (int i = 0; i < 3; ++i) {
      const AxisRange& r = g.box[i];
      const Q6 lo_m = r.lo - sigma, hi_m = r.hi - sigma, lo_p = r.lo + sigma, hi_p = r.hi + sigma;
      const bool lower_ok = (r.lo_open ? lo_m.sign() >= 0 : lo_m.sign() > 0) && cmp(hi_m, Q6::rational(1)) < 0;
      const bool upper_ok = cmp(lo_p, Q6::rational(g.m[i] - 1)) >= 0 && cmp(hi_p, Q6::rational(g.m[i])) < 0;
      if (!lower_ok || !upper_ok) {
        undecided = true;  // the proof below would be about another point set
        out.notes.push_back("axis " + std::to_string(i) + ": R(p,0) does not remove exactly the points 1.." + std::to_string(g.m[i] - 1) +
                            " for every p of the range (σ = " + sigma.str() + ")");
      }
    }
  }
  // (1) p strictly inside every facet plane: d − n·p > 0.
  for (const Facet& f : g.facets) {
    const SepQuad q{0, {-i128(f.n.x), -i128(f.n.y), -i128(f.n.z)}, f.d};
    ++out.checks;
    if (!strictly_positive(q, g.box).strictly_positive) {
      failed = true;
      std::array<Q6, 3> p;
      violating_point(q, g.box, true, p);
      out.notes.push_back("p = " + q6point(p) + " is not strictly inside the facet plane " + point_str(f.n) + "·x = " + i128_str(f.d));
    }
  }
  // (2) Every facet is tiled by the Delaunay cells of its points (twice-areas, projected).
  for (int fi = 0; fi < int(g.facets.size()); ++fi) {
    const Facet& f = g.facets[fi];
    int drop = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(f.n[i]) > std::abs(f.n[drop])) drop = i;
    const auto proj = [&](const V& v) {
      const int a = (drop + 1) % 3, b = (drop + 2) % 3;
      return std::pair<i128, i128>{v[a], v[b]};
    };
    std::vector<std::pair<i128, i128>> all;
    for (int t : f.pts) all.push_back(proj(g.F[t]));
    const i128 area = hull_area2(all);
    std::set<std::vector<int>> cells;
    for (const StarTet& s : g.star) {
      if (s.facet != fi) continue;
      const Circle cc = circle(s.a, s.b, s.c);
      std::vector<int> on;
      for (int t : f.pts)
        if (cc.P0(g.F[t]) == 0) on.push_back(t);
      cells.insert(on);
    }
    i128 sum = 0;
    for (const auto& cell : cells) {
      std::vector<std::pair<i128, i128>> pts;
      for (int t : cell) pts.push_back(proj(g.F[t]));
      sum = cadd(sum, hull_area2(pts));
    }
    if (sum != area) {
      undecided = true;
      out.notes.push_back("facet " + point_str(f.n) + "·x = " + i128_str(f.d) + ": Delaunay cells do not tile it");
    }
  }
  // (3) For each p-tetrahedron, every other point of S is strictly outside its circumsphere.
  std::set<V, bool (*)(const V&, const V&)> reported(lex_less);
  for (const StarTet& s : g.star) {
    const Facet& f = g.facets[s.facet];
    const Circle cc = circle(s.a, s.b, s.c);
    const i128 d = cc.delta;
    // Search window: the centre is o + t·n with t = P0'(p)/(2δ h'(p)); bound t over the box.
    const SepQuad P0q{cmul(d, d), {cmul(-2, d, cc.O[0]), cmul(-2, d, cc.O[1]), cmul(-2, d, cc.O[2])}, csub(cc.O2(), cc.rho2)};
    const SepQuad hq{0, {cmul(d, cc.n.x), cmul(d, cc.n.y), cmul(d, cc.n.z)}, -cc.nO()};
    // Exact extremes over the box (Q(√6)), then outward-rounded arithmetic (Interval): the
    // window is never smaller than the real one.
    const Q6 P0min = strictly_positive(P0q, g.box).infimum, P0max = -strictly_positive(-P0q, g.box).infimum;
    const Q6 hmax = -strictly_positive(-hq, g.box).infimum;  // h' < 0 on the box
    if (hmax.sign() >= 0) {
      failed = true;
      out.notes.push_back("p on the outer side of a p-tetrahedron face");
      continue;
    }
    const Interval absP0 = Interval(0.0, std::max(abs(enclosure(P0min)).upper(), abs(enclosure(P0max)).upper()));
    const Interval dd = enclosure(d);
    const Interval tmax = Interval((absP0 / (Interval(2.0) * dd * -enclosure(hmax))).upper());
    const Interval nlen = sqrt(enclosure(idot(cc.n, cc.n)));
    const Interval R = sqrt(enclosure(cc.rho2) / (dd * dd) + square(tmax * nlen));
    const Interval win = tmax * nlen + R + Interval(2.0);
    std::array<int64_t, 3> lo{}, hi{};
    for (int i = 0; i < 3; ++i) std::tie(lo[i], hi[i]) = window_axis(enclosure(cc.O[i]) / dd, win);
    for (int64_t x = lo[0]; x <= hi[0]; ++x)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t z = lo[2]; z <= hi[2]; ++z) {
          const V q{x, y, z};
          if (g.removed(q) || q == s.a || q == s.b || q == s.c) continue;
          const i128 hqv = cc.h(q), P0v = cc.P0(q);
          ++out.checks;
          if (hqv == 0 && P0v == 0) {  // on the circle: must be one of the facet's points
            bool in_facet = false;
            for (int t : f.pts) in_facet = in_facet || g.F[t] == q;
            if (!in_facet) {
              failed = true;
              out.notes.push_back("lattice point " + point_str(q) + " is on the circumcircle of facet triangle " + point_str(s.a) + point_str(s.b) +
                                  point_str(s.c) + " (cospherical with p for every p)");
            }
            continue;
          }
          // G(p) = P0'(p) h'(q) − P0'(q) h'(p) > 0  <=>  q strictly outside sphere(p, a, b, c).
          SepQuad G;
          G.M = cmul(hqv, d, d);
          for (int i = 0; i < 3; ++i) G.N[i] = csub(cmul(cmul(-2, d, hqv), cc.O[i]), cmul(P0v, d, cc.n[i]));
          G.C = cadd(cmul(hqv, csub(cc.O2(), cc.rho2)), cmul(P0v, cc.nO()));
          if (strictly_positive(G, g.box).strictly_positive) continue;
          failed = true;
          if (reported.insert(q).second && out.notes.size() < 12) {
            std::array<Q6, 3> p;
            const bool found = violating_point(G, g.box, true, p);
            out.notes.push_back("lattice point " + point_str(q) + " is " + (found && eval(G, p).sign() == 0 ? "on" : "strictly inside") +
                                " the circumsphere of (p, " + point_str(s.a) + ", " + point_str(s.b) + ", " + point_str(s.c) + ") at p = " +
                                (found ? q6point(p) : std::string("(not located)")) + " ≈ (" +
                                (found ? std::to_string(double(p[0].approx())) + ", " + std::to_string(double(p[1].approx())) + ", " +
                                             std::to_string(double(p[2].approx()))
                                       : std::string("?")) +
                                "): p connects to a point off the hull of the box face vertices");
          }
        }
  }
  out.outcome = failed ? Outcome::Counterexample : undecided ? Outcome::Undecided : Outcome::Proven;
  return out;
}

LatticeTets lattice_tetrahedra(const Geometry& g) {
  LatticeTets out;
  bool have_min = false, have_max = false, have_ratio = false;
  const auto consider = [&](const Tet& t, const std::string& src, const std::string& where) {
    const Circumsphere s = circumsphere(t);
    const TetFacts f = tet_facts(t, s);
    const std::string tet = src.rfind("unit cube", 0) == 0 ? src : src + " " + point_str(t.v[0]) + point_str(t.v[1]) + point_str(t.v[2]) + point_str(t.v[3]);
    if (!have_min || compare_cos(f.cos_min_dihedral(), out.min_angle.cos) > 0) {
      out.min_angle = {f.cos_min_dihedral(), {}, tet, where};
      have_min = true;
    }
    if (!have_max || compare_cos(f.cos_max_dihedral(), out.max_angle.cos) < 0) {
      out.max_angle = {f.cos_max_dihedral(), {}, tet, where};
      have_max = true;
    }
    if (!have_ratio || out.max_ratio.ratio2 < f.radius_edge2) {
      out.max_ratio = {{}, f.radius_edge2, tet, where};
      have_ratio = true;
    }
  };
  // (a) Unit cubes: every 4 affinely independent vertices of a unit cube (the Delaunay
  // tetrahedra of SC_0 away from the hole, present for every p).
  std::vector<V> cube;
  for (int i = 0; i < 8; ++i) cube.push_back(V{i & 1, (i >> 1) & 1, (i >> 2) & 1});
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      for (int c = b + 1; c < 8; ++c)
        for (int d = c + 1; d < 8; ++d) {
          const Tet t{{cube[a], cube[b], cube[c], cube[d]}};
          if (circumsphere(t).degenerate()) continue;
          consider(t, "unit cube (*)", "every p");
        }
  // (b) Non-cube empty spheres: all their points are box face vertices. Radius bound: an
  // empty open ball has R <= √3 + diam(X)/2 (two internally tangent balls of radius > √3/2
  // at opposite ends each hold a lattice point, which must be removed).
  i128 diam2 = 0;
  for (int i = 0; i < 3; ++i) diam2 += i128(g.m[i] - 2) * (g.m[i] - 2);
  const i128 r3 = certimesh::lattice::isqrt(3 * diam2) + 1;  // > √(3·diam²) = √3·diam
  const i128 bound4 = 12 + diam2 + 4 * r3;                    // >= 4 (√3 + diam/2)²
  std::set<std::tuple<i128, i128, i128, i128, i128>> seen;
  const int n = int(g.F.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k)
        for (int l = k + 1; l < n; ++l) {
          const Tet t{{g.F[i], g.F[j], g.F[k], g.F[l]}};
          const Circumsphere s = circumsphere(t);
          if (s.degenerate()) continue;
          if (cmul(4, s.R2N) > cmul(bound4, s.D, s.D)) continue;  // not empty (radius bound)
          i128 gg = igcd(igcd(igcd(s.centre_num[0], s.centre_num[1]), s.centre_num[2]), s.D);
          const auto key = std::make_tuple(s.centre_num[0] / gg, s.centre_num[1] / gg, s.centre_num[2] / gg, s.D / gg, s.R2N / (gg * gg));
          if (!seen.insert(key).second) continue;
          // Exact emptiness against S \ {p} and the points on the sphere.
          bool empty = true;
          std::vector<V> on;
          const auto w = sphere_window(s.centre_num, s.D, s.R2N);
          std::array<int64_t, 3> lo{}, hi{};
          for (int a = 0; a < 3; ++a) std::tie(lo[a], hi[a]) = w[a];
          for (int64_t x = lo[0]; x <= hi[0] && empty; ++x)
            for (int64_t y = lo[1]; y <= hi[1] && empty; ++y)
              for (int64_t z = lo[2]; z <= hi[2] && empty; ++z) {
                const V q{x, y, z};
                if (g.removed(q)) continue;
                const int sg = insphere_sign(s, q);
                if (sg < 0) empty = false;
                else if (sg == 0) on.push_back(q);
              }
          if (!empty) continue;
          for (const V& q : on)
            if (std::find(g.F.begin(), g.F.end(), q) == g.F.end()) {
              out.consistent = false;
              out.notes.push_back("empty sphere through a non-face vertex " + point_str(q) + " (contradicts the Voronoi-cube argument)");
            }
          // Can p be outside (or on) it? E(p) = |Dp − N|² − R2N >= 0 for some p of the box.
          SepQuad E;
          E.M = cmul(s.D, s.D);
          for (int a = 0; a < 3; ++a) E.N[a] = cmul(-2, s.D, s.centre_num[a]);
          E.C = csub(cadd(cadd(cmul(s.centre_num[0], s.centre_num[0]), cmul(s.centre_num[1], s.centre_num[1])), cmul(s.centre_num[2], s.centre_num[2])),
                     s.R2N);
          if (strictly_positive(-E, g.box).strictly_positive) {
            ++out.spheres_always_containing_p;
            continue;
          }
          ++out.spheres_kept;
          const bool always = strictly_positive(E, g.box).strictly_positive;
          const std::string where = always ? "every p (p strictly outside its sphere)" : "p outside or on its sphere (part of the box)";
          const int m = int(on.size());
          for (int a = 0; a < m; ++a)
            for (int b = a + 1; b < m; ++b)
              for (int c = b + 1; c < m; ++c)
                for (int d = c + 1; d < m; ++d) {
                  const Tet t{{on[a], on[b], on[c], on[d]}};
                  if (circumsphere(t).degenerate()) continue;
                  ++out.tets_kept;
                  consider(t, "lattice tetrahedron", where);
                }
        }
  out.min_angle_is_30 = angle_equals(out.min_angle.cos, kCos30);
  return out;
}

}  // namespace certimesh::verifier::lattice::t14
