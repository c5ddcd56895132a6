#include "checker/enumerate.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

#include "checker/parallel.hpp"
#include "checker/reader.hpp"

namespace certimesh::check {
namespace {

using P3 = std::array<int64_t, 3>;
P3 add(const P3& a, const P3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// Products of the placement lists without mutual warps; calls f(codes) for each.
template <class F>
void product(const std::array<std::vector<Placed>, 4>& lists, const std::array<int, 4>& bcc, F&& f) {
  for (const auto& l : lists)
    if (l.empty()) return;
  std::array<size_t, 4> idx{};
  for (;;) {
    bool ok = true;
    for (int a = 0; a < 4 && ok; ++a)
      for (int b = a + 1; b < 4 && ok; ++b) {
        const Placed &pa = lists[a][idx[a]], &pb = lists[b][idx[b]];
        ok = !(pa.toward >= 0 && pb.toward >= 0 && pa.toward == bcc[b] && pb.toward == bcc[a]);
      }
    if (ok) {
      std::array<uint8_t, 4> codes;
      for (int k = 0; k < 4; ++k) codes[k] = lists[k][idx[k]].code;
      f(codes);
    }
    int k = 0;
    while (k < 4 && ++idx[k] == lists[k].size()) idx[k++] = 0;
    if (k == 4) return;
  }
}

}  // namespace

std::vector<Placed> asterisk(const Stencil& st, int o, int k, const std::array<bool, 4>& zero, const RowRules& r) {
  const auto& off = st.offset[o];
  std::vector<Placed> out;
  for (int s = 0; s < 7; ++s) {
    const P3& D = kOwnedDirections[s];
    int toward = -1;
    bool plus = false;
    for (int u = 0; u < 4; ++u) {
      if (u == k || !zero[u]) continue;
      if (off[u] == add(off[k], D)) toward = u, plus = true;
      if (off[u] == sub(off[k], D)) toward = u, plus = false;
    }
    const uint8_t base = uint8_t(2 + 3 * s);
    if (toward < 0) {
      out.push_back({base, -1});
      continue;
    }
    if (!r.ordered) out.push_back({uint8_t(base + (plus ? 1 : 2)), int8_t(toward)});  // the half toward it
    out.push_back({uint8_t(base + (plus ? 2 : 1)), -1});                                // the half away from it
  }
  return out;
}

std::vector<uint64_t> enumerate_uniform(const Stencil& st, const RowRules& r) {
  std::vector<uint64_t> keys;
  const bool red_cuts = r.cut_survives(false, false) || r.cut_survives(false, true);
  for (int o = 0; o < 12; ++o)
    for (int p = 0; p < 81; ++p) {
      const StencilEntry& e = st.at(o, p);
      if (e.count == 0 || (e.quadruple_zero && !r.double_sided)) continue;
      std::array<int, 4> sign;
      std::array<bool, 4> zero;
      for (int v = 0; v < 4; ++v) sign[v] = pattern_sign(p, v), zero[v] = sign[v] == 0;
      if (!red_cuts) {  // a red edge labelled + and − needs a surviving red cut
        bool impossible = false;
        for (const auto& [i, j] : kEdgeVertices)
          impossible |= !is_black(sub(st.offset[o][j], st.offset[o][i])) && sign[i] * sign[j] == -1;
        if (impossible) continue;
      }
      for (int t = 0; t < e.count; ++t) {
        std::array<std::vector<Placed>, 4> lists;
        std::array<int, 4> bcc{-1, -1, -1, -1};
        for (int k = 0; k < 4; ++k) {
          const uint8_t ref = e.tet[t].ref[k];
          if (ref >= 4) {
            const auto [i, j] = kEdgeVertices[ref - 4];
            if (sign[i] * sign[j] != -1)
              throw Rejection("stencil table", "a cut point on an edge not labelled + and − (orientation " + std::to_string(o) + ", pattern " + std::to_string(p) + ")");
            const P3 D = sub(st.offset[o][j], st.offset[o][i]);
            if (r.cut_survives(is_black(D), parity(st.offset[o][i]) == 1)) lists[k].push_back({1, -1});
          } else {
            bcc[k] = ref;
            if (sign[ref] == 0) lists[k] = asterisk(st, o, ref, zero, r);
            else if (sign[ref] == 1) lists[k].push_back({0, -1});
            else throw Rejection("stencil table", "a stencil tetrahedron with a vertex labelled −");
          }
        }
        const int tet = e.quadruple_zero ? 255 : t;
        product(lists, bcc, [&](const std::array<uint8_t, 4>& codes) { keys.push_back(uniform_key(o, p, tet, codes)); });
      }
    }
  std::sort(keys.begin(), keys.end());
  return keys;
}

PlacementSet placement_at(const Scale& sc, const RowRules& r, const P3& P, uint8_t code) {
  PlacementSet s;
  if (code == 0) {
    s.seg.e0 = s.seg.e1 = sc.lattice(P);
    s.point = true;
    return s;
  }
  const int line = (code - 2) / 3, part = (code - 2) % 3;
  const P3& D = kOwnedDirections[size_t(line)];
  const bool black = line < 3;
  const I128 a = sc.affine(0, 1, black);
  // Landing is closed at α where a cut exactly there violates this point; at −α along −D the
  // same (one colour, one parity).
  const bool closed = r.takes_alpha(black, parity(P) == 1);
  const I128 lo = part == 1 ? 0 : -a, hi = part == 2 ? 0 : a;
  s.seg = {sc.point(P, D, lo), sc.point(P, D, hi)};
  s.e0_closed = part == 1 ? true : closed;
  s.e1_closed = part == 2 ? true : closed;
  return s;
}

PlacementSet placement_set(const Stencil& st, const Scale& sc, const RowRules& r, int o, uint8_t ref, uint8_t code) {
  const auto& off = st.offset[o];
  if (code != 1) return placement_at(sc, r, off[ref], code);
  const auto [i, j] = kEdgeVertices[ref - 4];
  const P3 D = sub(off[j], off[i]);
  const bool black = is_black(D);
  PlacementSet s;
  s.seg = {sc.point(off[i], D, sc.affine(0, 1, black)), sc.point(off[i], D, sc.affine(1, -1, black))};
  s.e0_closed = !r.takes_alpha(black, parity(off[i]) == 1);
  s.e1_closed = !r.takes_alpha(black, parity(off[j]) == 1);
  return s;
}

Safety decide_safety(const Stencil& st, const RowRules& r, int threads) {
  const Scale sc(r.alpha_long, r.alpha_short);
  // Every split of the four vertices into labelled 0 (on an asterisk; its centre is an
  // exact zero) and labelled ± (fixed): all BCC tetrahedra with any signs and warps. One
  // task per (orientation, split).
  std::vector<Safety> part(12 * 16);
  parallel_for(12 * 16, threads, [&](int64_t task) {
    const int o = int(task / 16), zmask = int(task % 16);
    Safety& out = part[size_t(task)];
    std::array<bool, 4> zero;
    for (int v = 0; v < 4; ++v) zero[v] = (zmask >> v & 1) != 0;
    std::array<std::vector<Placed>, 4> lists;
    for (int v = 0; v < 4; ++v) lists[v] = zero[v] ? asterisk(st, o, v, zero, r) : std::vector<Placed>{{0, -1}};
    product(lists, {0, 1, 2, 3}, [&](const std::array<uint8_t, 4>& codes) {
      std::array<PlacementSet, 4> ps;
      for (int v = 0; v < 4; ++v) ps[v] = placement_at(sc, r, st.offset[o][v], codes[v]);
      for (int code = 0; code < 16; ++code) {
        bool skip = false;
        for (int k = 0; k < 4; ++k) skip |= (code >> k & 1) && ps[k].point;
        if (skip) continue;
        ++out.checked;
        std::array<XPt, 4> p;
        bool closed = true;
        for (int k = 0; k < 4; ++k) {
          const bool hi = code >> k & 1;
          p[k] = hi ? ps[k].seg.e1 : ps[k].seg.e0;
          if (!ps[k].point) closed &= hi ? ps[k].e1_closed : ps[k].e0_closed;
        }
        const int s = orientation_sign(p[0], p[1], p[2], p[3]);
        if (s > 0) continue;
        if (s < 0 || closed) out.safe = false;  // attained (a zero only with every end attained)
        else out.approaches_degenerate = true;
      }
    });
  });
  Safety total;
  for (const auto& s : part) {
    total.safe &= s.safe;
    total.approaches_degenerate |= s.approaches_degenerate;
    total.checked += s.checked;
  }
  return total;
}

}  // namespace certimesh::check
