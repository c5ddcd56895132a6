// The case enumeration of a scheme's whole classes (cases/scheme.hpp).
#include <algorithm>
#include <bit>
#include <numeric>

#include "cases/scheme.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh::cases {
namespace {

// Rule red-target-neighbours-warp: no unwarped vertex of the class is a red leaf neighbour
// of the point another vertex warps toward (see cases/graded_cases.hpp for why the
// interior-graded mesher guarantees it).
bool red_target_neighbours_warped(const WholeClass& wc, const TetCase& c) {
  for (int k = 0; k < 4; ++k) {
    if (c.v[k].kind != PlacementKind::Zero) continue;
    const Vec3i q = wc.v[k] + c.v[k].seg.D;
    for (int u = 0; u < 4; ++u) {
      if (u == k || c.v[u].kind == PlacementKind::Zero) continue;
      const int d = bcc::direction_index(q - wc.v[u]);
      if (d >= 0 && bcc::direction_color(d) == bcc::EdgeColor::Red) return false;
    }
  }
  return true;
}

// The warp of class vertex k along its class edge toward vertex u, at k's threshold.
Warp edge_warp(const WholeClass& wc, int k, int u) {
  const int e = bcc::tet_edge_index(k, u);
  const int end = bcc::kTetEdgeVertices[e][0] == k ? 0 : 1;
  Warp w;
  w.D = wc.v[u] - wc.v[k];
  w.color = wc.edges[e].color;
  w.odd_end = bcc::parity(wc.v[k]) == 1;
  w.scale_num = wc.edges[e].num[end];
  w.scale_den = wc.edges[e].den[end];
  w.leaf_direction = w.scaled() ? -1 : bcc::direction_index(w.D);
  return w;
}

// The cut point on class edge e (between a + and a − vertex): anywhere it survives, from
// (num0/den0)·α of the edge at its first vertex to (num1/den1)·α before its second (a
// clamped edge: from α to 1 − α)
// (closed ends: a superset of the mesher's, which opens an end only at a midpoint
// convention). With m = lcm(den0, den1) the segment is scale·v_i + s·(scale/m)·(v_j − v_i),
// s ∈ [m·num0/den0·α, m − m·num1/den1·α].
Placement cut_point(const WholeClass& wc, int e, int scale) {
  const CutEdge& ce = wc.edges[e];
  const auto [i, j] = bcc::kTetEdgeVertices[e];
  const CutRange r = cut_range(ce);
  Placement p;
  p.kind = PlacementKind::Cut;
  p.seg.P = scale * wc.v[i];
  p.seg.D = (scale / r.m) * (wc.v[j] - wc.v[i]);
  p.seg.color = ce.color;
  p.seg.lo = {0, int8_t(r.lo)};
  p.seg.hi = {int8_t(r.m), int8_t(-r.hi)};
  return p;
}

// The cut cases of one stencil alternative of a class (cases/scheme.hpp, format 3).
void enumerate_alternative_into(const WholeClass& wc, const stuffing::WarpingRule& rule, size_t stencil, size_t alt, std::vector<TetCase>* out,
                                std::map<std::string, int64_t>* per_class, int64_t* count) {
  const int sc = wc.scale();
  const ClassStencil& st = wc.stencils[stencil];
  // Each vertex's placements under this pattern (the − ones are never output).
  std::array<std::vector<Placement>, 4> vertex;
  for (int k = 0; k < 4; ++k) {
    const stuffing::Sign sg = stuffing::pattern_sign(st.pattern, k);
    if (sg == stuffing::Sign::Plus) {
      Placement p;
      p.kind = PlacementKind::Plus;
      p.seg.P = sc * wc.v[k];
      vertex[k].push_back(p);
    } else if (sg == stuffing::Sign::Zero) {
      for (const Warp& d : wc.warps[k]) vertex[k].push_back(warp_placement(rule, wc.v[k], d, sc));
      // Along a class edge toward a − vertex, or — where warps may aim at points that warp
      // later (unordered warping) — toward a 0 vertex that was − then.
      for (int u = 0; u < 4; ++u) {
        const stuffing::Sign su = stuffing::pattern_sign(st.pattern, u);
        if (u != k && (su == stuffing::Sign::Minus || (su == stuffing::Sign::Zero && rule.warps_toward_warping_points())))
          vertex[k].push_back(warp_placement(rule, wc.v[k], edge_warp(wc, k, u), sc));
      }
      if (vertex[k].empty()) {  // nowhere to warp: an exact zero at its lattice point
        Placement p;
        p.kind = PlacementKind::Zero;
        p.seg.P = sc * wc.v[k];
        vertex[k].push_back(p);
      }
    }
  }
  for (size_t t = 0; t < st.triangulations[alt].size(); ++t) {
    const auto& refs = st.triangulations[alt][t];
    std::array<std::vector<Placement>, 4> lists;
    for (int k = 0; k < 4; ++k)
      lists[k] = stuffing::is_cut_ref(refs[k]) ? std::vector<Placement>{cut_point(wc, refs[k] - stuffing::kCutRef0, sc)} : vertex[refs[k]];
    std::array<size_t, 4> idx{};
    for (;;) {
      TetCase c;
      c.class_tag = wc.tag;
      c.orientation = int(alt);
      c.pattern = st.pattern;
      c.tet = int(t);
      c.surface_faces = surface_faces(st.pattern, refs);
      for (int k = 0; k < 4; ++k) c.v[k] = lists[k][idx[k]];
      if (per_class) ++(*per_class)[wc.tag + " cut"];
      if (count) ++*count;
      if (out) out->push_back(std::move(c));
      int k = 0;
      while (k < 4 && ++idx[k] == lists[k].size()) idx[k++] = 0;
      if (k == 4) break;
    }
  }
}

void enumerate_cut_into(const WholeClass& wc, const stuffing::WarpingRule& rule, std::vector<TetCase>* out, std::map<std::string, int64_t>* per_class,
                        int64_t* count) {
  for (size_t i = 0; i < wc.stencils.size(); ++i)
    for (size_t a = 0; a < wc.stencils[i].triangulations.size(); ++a) enumerate_alternative_into(wc, rule, i, a, out, per_class, count);
}

void enumerate_into(const Scheme& s, const RowSpec& row, const WholeRules& rules, std::vector<TetCase>* out,
                    std::map<std::string, int64_t>* per_class, int64_t* count) {
  const stuffing::WarpingRule rule = warping_rule(row);
  // The rule applies only where it is sound: ordered warping with no surviving red cut.
  const bool half_red =
      rules.red_target_neighbours_warp && rule.ordered() && (row.rules & kOrderedWarping) && !rule.cuts_survive(bcc::EdgeColor::Red);
  for (const WholeClass& wc : s.whole) {
    const int sc = wc.scale();
    for (int w = 0; w < 16; ++w) {
      if (std::popcount(unsigned(w)) == 4) continue;  // a kept tetrahedron has a positive vertex
      if (rules.extra_octants && wc.protected_mask && w == wc.protected_mask) continue;
      if (rules.diagonal_octants && wc.diagonal_mask && (w & wc.diagonal_mask) == wc.diagonal_mask) continue;
      std::array<std::vector<Placement>, 4> lists;
      for (int k = 0; k < 4; ++k) {
        if (!(w >> k & 1)) {
          Placement p;
          p.kind = PlacementKind::Plus;
          p.seg.P = sc * wc.v[k];
          lists[k].push_back(p);
          continue;
        }
        for (const Warp& d : wc.warps[k]) lists[k].push_back(warp_placement(rule, wc.v[k], d, sc));
        // A cut class (format 3) knows its own edges' thresholds: under unordered warping a
        // warped vertex may have warped toward another warped one, then still negative.
        if (wc.cut && rule.warps_toward_warping_points())
          for (int u = 0; u < 4; ++u)
            if (u != k && (w >> u & 1)) lists[k].push_back(warp_placement(rule, wc.v[k], edge_warp(wc, k, u), sc));
      }
      bool empty = false;
      for (const auto& l : lists) empty |= l.empty();
      if (empty) continue;
      uint8_t faces = 0;
      for (int f = 0; f < 4; ++f) {
        bool all = true;
        for (int i = 0; i < 3; ++i) all &= (w >> kTetFaces[f][i] & 1) != 0;
        if (all) faces |= uint8_t(1 << f);
      }
      const std::string key = wc.tag + " " + std::to_string(std::popcount(unsigned(w))) + " warped";
      std::array<size_t, 4> idx{};
      for (;;) {
        TetCase c;
        c.class_tag = wc.tag;
        c.orientation = -1;
        c.surface_faces = faces;
        for (int k = 0; k < 4; ++k) c.v[k] = lists[k][idx[k]];
        if (!half_red || red_target_neighbours_warped(wc, c)) {
          if (per_class) ++(*per_class)[key];
          if (count) ++*count;
          if (out) out->push_back(std::move(c));
        }
        int k = 0;
        while (k < 4 && ++idx[k] == lists[k].size()) idx[k++] = 0;
        if (k == 4) break;
      }
    }
    if (wc.cut) enumerate_cut_into(wc, rule, out, per_class, count);
  }
}

}  // namespace

CutRange cut_range(const CutEdge& e) {
  CutRange r;
  r.m = std::lcm(e.den[0], e.den[1]);
  r.lo = e.clamp ? r.m : r.m / e.den[0] * e.num[0];
  r.hi = e.clamp ? r.m : r.m / e.den[1] * e.num[1];
  return r;
}

double clamp_cut(const CutEdge& e, double t, double alpha) {
  const CutRange r = cut_range(e);
  return std::clamp(t, r.lo_fraction(alpha), r.hi_fraction(alpha));
}

Placement warp_placement(const stuffing::WarpingRule& rule, const Vec3i& P, const Warp& w, int scale) {
  if (w.leaf_direction >= 0 && !w.scaled() && scale == 1) return asterisk_line(rule, P, w.leaf_direction).plus;
  const stuffing::FractionRange land = rule.landing(w.color, w.odd_end);
  Placement p;
  p.kind = PlacementKind::Zero;
  p.seg.P = scale * P;
  p.seg.D = (scale / w.scale_den * w.scale_num) * w.D;
  p.seg.color = w.color;
  p.seg.lo = {land.lo.one, land.lo.alpha};
  p.seg.lo_closed = land.lo.closed;
  p.seg.hi = {land.hi.one, land.hi.alpha};
  p.seg.hi_closed = land.hi.closed;
  return p;
}

Enumeration enumerate_alternative_cases(const WholeClass& wc, const RowSpec& row, size_t stencil, size_t alt) {
  Enumeration en;
  enumerate_alternative_into(wc, warping_rule(row), stencil, alt, &en.cases, &en.per_class, nullptr);
  return en;
}

Enumeration enumerate_whole_cases(const Scheme& s, const RowSpec& row, const WholeRules& rules) {
  Enumeration en;
  enumerate_into(s, row, rules, &en.cases, &en.per_class, nullptr);
  // What each rule changes: the enumeration with that rule flipped (positive: it removes).
  const auto removed = [&](WholeRules other, bool on_now) {
    int64_t n = 0;
    enumerate_into(s, row, other, nullptr, nullptr, &n);
    return on_now ? n - int64_t(en.cases.size()) : int64_t(en.cases.size()) - n;
  };
  WholeRules a = rules, b = rules, d = rules;
  a.extra_octants = !rules.extra_octants;
  b.red_target_neighbours_warp = !rules.red_target_neighbours_warp;
  d.diagonal_octants = !rules.diagonal_octants;
  en.removed_by_rule["extra-octants"] = removed(a, rules.extra_octants);
  en.removed_by_rule["red-target-neighbours-warp"] = removed(b, rules.red_target_neighbours_warp);
  en.removed_by_rule["diagonal-octants"] = removed(d, rules.diagonal_octants);
  return en;
}

}  // namespace certimesh::cases
