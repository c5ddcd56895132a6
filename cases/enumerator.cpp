#include "cases/enumerator.hpp"

#include <cstdio>
#include <stdexcept>

#include "cases/graded_cases.hpp"
#include "geometry/fnv1a.hpp"
#include "meshers/stuffing/alpha_table.hpp"

namespace certimesh::cases {
namespace {

using stuffing::Sign;

struct Labels {
  std::array<bool, 4> zero{};  // labelled 0 in the BCC tetrahedron (the others are fixed)
};

bool rule_on(const RowSpec& r, Rule rule) { return (r.rules & rule) != 0; }

// The asterisk placements of BCC vertex k (labelled 0, or a ± vertex when
// signed-vertices-fixed is off) of orientation o: on each of its seven lines the whole line,
// or, along a tetrahedron edge to another 0-labelled vertex, the half away from it and —
// where the rule lets a warp aim at a point that warps — the half toward it.
std::vector<Placement> asterisk(int o, int k, const Labels& lab, const stuffing::WarpingRule& rule) {
  const auto& off = bcc::kOrientations[o].offset;
  const Vec3i P = off[k];
  std::vector<Placement> out;
  for (int line = 0; line < 7; ++line) {
    const int d = bcc::owned_direction(line);
    const Vec3i D = bcc::kDirections[d];
    int plus_vertex = -1, minus_vertex = -1;  // 0-labelled tetrahedron vertex at P + D / P − D
    for (int u = 0; u < 4; ++u) {
      if (u == k || !lab.zero[u]) continue;
      if (off[u] == P + D) plus_vertex = u;
      if (off[u] == P - D) minus_vertex = u;
    }
    const AsteriskLine halves = asterisk_line(rule, P, d);
    const int toward = plus_vertex >= 0 ? plus_vertex : minus_vertex;
    if (toward < 0) {
      out.push_back(halves.whole);
      continue;
    }
    Placement to = plus_vertex >= 0 ? halves.plus : halves.minus;
    Placement away = plus_vertex >= 0 ? halves.minus : halves.plus;
    to.toward_vertex = int8_t(toward);
    away.away_from_vertex = int8_t(toward);
    if (rule.warps_toward_warping_points()) out.push_back(to);  // ordered warping: never toward a 0-labelled vertex
    out.push_back(away);
  }
  return out;
}

Placement fixed_point(int o, int k) {
  Placement p;
  p.kind = PlacementKind::Plus;
  p.seg.P = bcc::kOrientations[o].offset[k];
  return p;
}

// The cut point on tetrahedron edge e; false if no cut survives on it.
bool cut_placement(int o, int e, const RowSpec& row, const stuffing::WarpingRule& rule, Placement* out) {
  const auto& off = bcc::kOrientations[o].offset;
  const auto [i, j] = bcc::kTetEdgeVertices[e];
  Placement p;
  p.kind = PlacementKind::Cut;
  p.seg.P = off[i];
  p.seg.D = off[j] - off[i];
  p.seg.color = bcc::tet_edge_color(e);
  if (rule_on(row, kCutCentralPart)) {
    const auto central = rule.surviving_cuts(p.seg.color, bcc::parity(p.seg.P) == 1);
    if (!central) return false;
    p.seg.lo = {central->lo.one, central->lo.alpha};
    p.seg.hi = {central->hi.one, central->hi.alpha};
    p.seg.lo_closed = central->lo.closed;
    p.seg.hi_closed = central->hi.closed;
  } else {
    p.seg.lo = {0, 0};
    p.seg.hi = {1, 0};
    p.seg.lo_closed = p.seg.hi_closed = false;
  }
  *out = p;
  return true;
}

// Enumerates the product of the vertices' placement lists, skipping mutual warps.
void product(const std::array<std::vector<Placement>, 4>& lists, const std::array<int, 4>& bcc_vertex, const RowSpec& row,
             const TetCase& proto, std::vector<TetCase>& out, int64_t* count_only = nullptr) {
  std::array<size_t, 4> idx{};
  for (const auto& l : lists)
    if (l.empty()) return;
  for (;;) {
    TetCase c = proto;
    for (int k = 0; k < 4; ++k) c.v[k] = lists[k][idx[k]];
    bool ok = true;
    if (rule_on(row, kNoMutualWarp))
      for (int a = 0; a < 4 && ok; ++a)
        for (int b = a + 1; b < 4 && ok; ++b)
          ok = !(c.v[a].toward_vertex >= 0 && c.v[b].toward_vertex >= 0 && c.v[a].toward_vertex == bcc_vertex[b] &&
                 c.v[b].toward_vertex == bcc_vertex[a]);
    if (ok) {
      if (count_only) ++*count_only;
      else out.push_back(c);
    }
    int k = 0;
    while (k < 4 && ++idx[k] == lists[k].size()) idx[k++] = 0;
    if (k == 4) break;
  }
}

std::string class_name(int pattern) {
  int plus = 0, zero = 0, minus = 0;
  for (int v = 0; v < 4; ++v) {
    const Sign s = stuffing::pattern_sign(pattern, v);
    (s == Sign::Plus ? plus : s == Sign::Zero ? zero : minus)++;
  }
  return std::to_string(plus) + "+" + std::to_string(zero) + "z" + std::to_string(minus) + "-";
}

// Where no cut survives on a red edge (α_short = 1/2 with the midpoint convention), a BCC
// tetrahedron whose red edge keeps a + and a − end cannot occur.
bool red_cut_impossible(int pattern, const stuffing::WarpingRule& rule) {
  if (rule.cuts_survive(bcc::EdgeColor::Red)) return false;
  for (int e = 0; e < 6; ++e) {
    if (bcc::tet_edge_color(e) != bcc::EdgeColor::Red) continue;
    const auto [i, j] = bcc::kTetEdgeVertices[e];
    const Sign a = stuffing::pattern_sign(pattern, i), b = stuffing::pattern_sign(pattern, j);
    if ((a == Sign::Plus && b == Sign::Minus) || (a == Sign::Minus && b == Sign::Plus)) return true;
  }
  return false;
}

// no-cut-beside-warped (§3.3: a warped vertex removes the cuts on its incident edges): a
// BCC vertex of the stencil tetrahedron that shares a BCC edge with one of its cut points is
// not warped, so it sits at its lattice point. The stencil table's labels imply this when
// signed-vertices-fixed holds (a cut edge has a + and a − end, and those are fixed), so then
// it removes nothing; with signed-vertices-fixed off it removes the warps of ± vertices
// beside a cut.
void keep_unwarped_beside_cuts(int o, const stuffing::StencilTet& tet, const std::array<int, 4>& bcc_vertex,
                               std::array<std::vector<Placement>, 4>& lists) {
  for (int k = 0; k < 4; ++k) {
    if (bcc_vertex[k] < 0) continue;
    bool beside_cut = false;
    for (int u = 0; u < 4; ++u) {
      if (!stuffing::is_cut_ref(tet.ref[u])) continue;
      const auto [i, j] = bcc::kTetEdgeVertices[tet.ref[u] - stuffing::kCutRef0];
      beside_cut |= i == bcc_vertex[k] || j == bcc_vertex[k];
    }
    if (beside_cut) lists[k] = {fixed_point(o, bcc_vertex[k])};
  }
}

void enumerate_into(const stuffing::StencilTable& table, const RowSpec& row, std::vector<TetCase>& out, std::map<std::string, int64_t>* per_class,
                    int64_t* count_only = nullptr) {
  const bool keep_qz = row.double_sided || !rule_on(row, kQuadrupleZeroExcluded);
  const stuffing::WarpingRule rule = warping_rule(row);
  for (int o = 0; o < 12; ++o)
    for (int p = 0; p < stuffing::kPatterns; ++p) {
      const auto& e = table.entry(o, p);
      if (e.count == 0 || (e.quadruple_zero && !keep_qz)) continue;
      Labels lab;
      for (int v = 0; v < 4; ++v) lab.zero[v] = stuffing::pattern_sign(p, v) == Sign::Zero;
      if (red_cut_impossible(p, rule)) continue;
      const size_t before = out.size();
      for (int t = 0; t < e.count; ++t) {
        std::array<std::vector<Placement>, 4> lists;
        std::array<int, 4> bcc_vertex{-1, -1, -1, -1};
        for (int k = 0; k < 4; ++k) {
          const uint8_t r = e.tets[t].ref[k];
          if (stuffing::is_cut_ref(r)) {
            Placement c;
            if (cut_placement(o, r - stuffing::kCutRef0, row, rule, &c)) lists[k].push_back(c);
          } else {
            bcc_vertex[k] = r;
            if (lab.zero[r] || !rule_on(row, kSignedVerticesFixed)) lists[k] = asterisk(o, r, lab, rule);
            else lists[k].push_back(fixed_point(o, r));
          }
        }
        if (rule_on(row, kNoCutBesideWarped)) keep_unwarped_beside_cuts(o, e.tets[t], bcc_vertex, lists);
        TetCase proto;
        proto.orientation = o;
        proto.pattern = p;
        proto.tet = e.quadruple_zero ? -1 : t;
        proto.surface_faces = e.tets[t].surface_faces;
        product(lists, bcc_vertex, row, proto, out, count_only);
      }
      if (per_class) (*per_class)[class_name(p)] += int64_t(out.size() - before);
    }
}

}  // namespace

stuffing::WarpingRule warping_rule(const RowSpec& row) {
  stuffing::WarpingConventions c = row.warping;
  if (!rule_on(row, kMidpointConvention)) c.midpoint = stuffing::MidpointEnd::Neither;
  if (!rule_on(row, kOrderedWarping)) c.ordered_targets_unviolated = false;
  return stuffing::WarpingRule(row.alpha_long, row.alpha_short, row.ordered_warping, c);
}

AsteriskLine asterisk_line(const stuffing::WarpingRule& rule, const Vec3i& P, int d) {
  AsteriskLine line;
  Placement base;
  base.kind = PlacementKind::Zero;
  base.seg.P = P;
  base.seg.D = bcc::kDirections[d];
  base.seg.color = bcc::direction_color(d);
  // Along +D and −D alike (one colour, P's parity) P lands where the rule says; s = 0 is P
  // itself (an exact zero). The halves are [0, far end] and its mirror, so the landing
  // fractions must start at P.
  const stuffing::FractionRange land = rule.landing(base.seg.color, bcc::parity(P) == 1);
  if (land.lo.one != 0 || land.lo.alpha != 0)
    throw std::logic_error("the warping rule's landing fractions do not start at the lattice point, as asterisk halves do");
  line.plus = line.minus = line.whole = base;
  line.plus.seg.lo = {0, 0};
  line.plus.seg.hi = {land.hi.one, land.hi.alpha};
  line.plus.seg.hi_closed = land.hi.closed;
  line.minus.seg.lo = {int8_t(-land.hi.one), int8_t(-land.hi.alpha)};
  line.minus.seg.lo_closed = land.hi.closed;
  line.minus.seg.hi = {0, 0};
  line.whole.seg.lo = line.minus.seg.lo;
  line.whole.seg.lo_closed = line.minus.seg.lo_closed;
  line.whole.seg.hi = line.plus.seg.hi;
  line.whole.seg.hi_closed = line.plus.seg.hi_closed;
  return line;
}

RowSpec row_spec(int row) {
  const auto& r = stuffing::alpha_row(row);
  RowSpec s;
  s.alpha_long = r.alpha_long;
  s.alpha_short = r.alpha_short;
  s.ordered_warping = r.ordered_warping;
  s.double_sided = r.double_sided;
  return s;
}

const char* rule_name(Rule r) {
  switch (r) {
    case kSignedVerticesFixed: return "signed-vertices-fixed";
    case kCutCentralPart: return "cut-central-part";
    case kNoCutBesideWarped: return "no-cut-beside-warped";
    case kNoMutualWarp: return "no-mutual-warp";
    case kOrderedWarping: return "ordered-warping";
    case kQuadrupleZeroExcluded: return "quadruple-zero-excluded";
    case kMidpointConvention: return "midpoint-convention";
    default: return "?";
  }
}

std::vector<Rule> all_rules() {
  return {kSignedVerticesFixed, kCutCentralPart, kNoCutBesideWarped, kNoMutualWarp, kOrderedWarping, kQuadrupleZeroExcluded, kMidpointConvention};
}

std::string TetCase::id() const {
  if (graded_class >= 0 || !class_tag.empty()) {
    std::string s = graded_class >= 0 ? graded_classes()[size_t(graded_class)].tag : class_tag;
    if (graded_class < 0 && orientation >= 0)  // a cut case of a scheme class (cases/scheme.hpp)
      s += ".p" + std::to_string(pattern) + ".a" + std::to_string(orientation) + ".t" + std::to_string(tet);
    s += ":";
    for (int k = 0; k < 4; ++k) s += (k ? "," : "") + v[k].label();
    return s;
  }
  std::string s = "o" + std::to_string(orientation) + ".p" + std::to_string(pattern) + (tet < 0 ? ".qz" : ".t" + std::to_string(tet)) + ":";
  for (int k = 0; k < 4; ++k) {
    s += (k ? "," : "") + v[k].label();
    if (v[k].kind == PlacementKind::Cut) {
      // The edge, as the two tetrahedron-vertex offsets' direction: unique with P.
      s += "(" + std::to_string(v[k].seg.P.x) + std::to_string(v[k].seg.P.y) + std::to_string(v[k].seg.P.z) + "+" +
           std::to_string(v[k].seg.D.x) + std::to_string(v[k].seg.D.y) + std::to_string(v[k].seg.D.z) + ")";
    }
  }
  return s;
}

std::string Enumeration::fingerprint() const {
  Fnv1a h;
  for (const auto& [k, n] : per_class) h.bytes(k + "=" + std::to_string(n) + ";");
  for (const auto& c : cases) h.bytes(c.id() + ";");
  return h.hex();
}

Enumeration enumerate_cases(const stuffing::StencilTable& table, const RowSpec& row, bool count_rules) {
  Enumeration en;
  enumerate_into(table, row, en.cases, &en.per_class);
  if (count_rules)
    for (Rule r : all_rules()) {
      RowSpec without = row;
      without.rules &= ~uint32_t(r);
      std::vector<TetCase> unused;
      int64_t n = 0;
      enumerate_into(table, without, unused, nullptr, &n);
      en.removed_by_rule[rule_name(r)] = n - int64_t(en.cases.size());
    }
  return en;
}

std::vector<std::array<Placement, 4>> warped_bcc_placements(int o, const RowSpec& row) {
  std::vector<std::array<Placement, 4>> out;
  const stuffing::WarpingRule rule = warping_rule(row);
  // Every split of the four vertices into labelled 0 (on an asterisk, the centre meaning
  // an exact zero) and labelled ± (fixed): the union covers every BCC tetrahedron with
  // any signs and any of its vertices warped.
  for (int zmask = 0; zmask < 16; ++zmask) {
    Labels lab;
    for (int v = 0; v < 4; ++v) lab.zero[v] = (zmask >> v & 1) != 0;
    std::array<std::vector<Placement>, 4> lists;
    for (int v = 0; v < 4; ++v) lists[v] = lab.zero[v] ? asterisk(o, v, lab, rule) : std::vector<Placement>{fixed_point(o, v)};
    std::vector<TetCase> cases;
    product(lists, {0, 1, 2, 3}, row, TetCase{}, cases);
    for (const auto& c : cases) out.push_back(c.v);
  }
  return out;
}

}  // namespace certimesh::cases
