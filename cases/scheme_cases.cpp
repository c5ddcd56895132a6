// The case enumeration of a scheme's whole classes (cases/scheme.hpp).
#include <bit>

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
  }
}

}  // namespace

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
