#include "verifier/angle_problem.hpp"

#include <algorithm>
#include <cstring>
#include <tuple>
#include <unordered_map>

#include "geometry/fnv1a.hpp"
#include "geometry/tet_measures.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/parallel_for.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier {
namespace {

using Key = std::array<int8_t, 56>;
// The hash of both byte keys (Key and CaseKey below).
struct KeyHash {
  size_t operator()(std::span<const int8_t> k) const { return size_t(Fnv1a().bytes(k).value()); }
};

void put(Key& k, int& at, const cases::Segment& s) {
  const int8_t v[13] = {int8_t(s.P.x), int8_t(s.P.y), int8_t(s.P.z), int8_t(s.D.x), int8_t(s.D.y), int8_t(s.D.z), int8_t(s.color),
                        s.lo.a, s.lo.b, s.hi.a, s.hi.b, int8_t(s.lo_closed), int8_t(s.hi_closed)};
  for (int8_t x : v) k[at++] = x;
}
Key key_of(AngleKind kind, const cases::Segment* s, int n) {
  Key k{};
  int at = 0;
  k[at++] = int8_t(kind);
  for (int i = 0; i < n; ++i) put(k, at, s[i]);
  return k;
}

// The 48 signed axis permutations. With lattice translations they map the BCC lattice to
// itself and preserve every edge length (hence which α a segment end uses), so congruent
// subproblems have the same angle range.
struct SignedPermutation {
  int axis[3];
  int sign[3];
  Vec3i apply(const Vec3i& v) const { return {sign[0] * v[axis[0]], sign[1] * v[axis[1]], sign[2] * v[axis[2]]}; }
};
const std::array<SignedPermutation, 48>& signed_permutations() {
  static const std::array<SignedPermutation, 48> g = [] {
    std::array<SignedPermutation, 48> out{};
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    int n = 0;
    for (const auto& pm : perms)
      for (int sg = 0; sg < 8; ++sg) {
        SignedPermutation t{};
        for (int a = 0; a < 3; ++a) {
          t.axis[a] = pm[a];
          t.sign[a] = (sg >> a & 1) ? -1 : 1;
        }
        out[n++] = t;
      }
    return out;
  }();
  return g;
}

// Canonical key of a subproblem up to congruence: over the group and the problem's own
// symmetry (order variants), the smallest byte string of the segments moved so that the
// first segment's base point is the origin, each direction made lexicographically
// positive, and open/closed ends ignored (the bounds are over the closure). This runs
// ~10^6 times per row.
Key congruence_key(AngleKind kind, const std::array<std::array<cases::Segment, 4>, 2>& variants, int n) {
  // Segment by segment, keep only the (transform, variant) pairs whose bytes so far are
  // the smallest: most of the 96 drop out at the first segment.
  struct Cand {
    int g, v;
  };
  std::array<Cand, 96> cand, next;
  int nc = 0;
  for (int g = 0; g < 48; ++g)
    for (int v = 0; v < 2; ++v) cand[nc++] = {g, v};
  Key best{};
  best[0] = int8_t(kind);
  const auto& group = signed_permutations();
  for (int q = 0; q < n; ++q) {
    std::array<int8_t, 11> lowest{};
    int nn = 0;
    for (int i = 0; i < nc; ++i) {
      const SignedPermutation& g = group[cand[i].g];
      const auto& v = variants[cand[i].v];
      const cases::Segment& sg = v[q];
      const Vec3i P = g.apply(sg.P - v[0].P);
      Vec3i D = g.apply(sg.D);
      int8_t lo_a = sg.lo.a, lo_b = sg.lo.b, hi_a = sg.hi.a, hi_b = sg.hi.b;
      if (D.x < 0 || (D.x == 0 && (D.y < 0 || (D.y == 0 && D.z < 0)))) {
        D = -D;
        lo_a = int8_t(-sg.hi.a), lo_b = int8_t(-sg.hi.b), hi_a = int8_t(-sg.lo.a), hi_b = int8_t(-sg.lo.b);
      }
      const std::array<int8_t, 11> bytes{int8_t(P.x), int8_t(P.y), int8_t(P.z), int8_t(D.x), int8_t(D.y), int8_t(D.z), int8_t(sg.color), lo_a, lo_b, hi_a, hi_b};
      if (nn == 0 || bytes < lowest) {
        lowest = bytes;
        nn = 0;
      } else if (bytes != lowest) {
        continue;
      }
      next[nn++] = cand[i];
    }
    for (int b = 0; b < 11; ++b) best[1 + 11 * q + b] = lowest[b];
    cand = next;
    nc = nn;
  }
  return best;
}

cases::Segment end_point(const cases::Segment& s, int end) {
  cases::Segment p = s;
  p.lo = p.hi = end == 0 ? s.lo : s.hi;
  p.lo_closed = p.hi_closed = end == 0 ? s.lo_closed : s.hi_closed;
  return p;
}

}  // namespace

const char* column_name(Column c) {
  static const char* names[] = {"min_dihedral", "max_dihedral", "min_plane", "max_plane", "min_exposed_plane", "max_exposed_plane"};
  return names[int(c)];
}

std::vector<AngleProblem> dihedral_subproblems(const cases::TetCase& c, int case_index) {
  std::vector<AngleProblem> out;
  for (const auto& e : kTetEdges) {
    const auto& sc = c.v[e[2]].seg;
    const auto& sd = c.v[e[3]].seg;
    for (int ec = 0; ec < (sc.is_point() ? 1 : 2); ++ec)
      for (int ed = 0; ed < (sd.is_point() ? 1 : 2); ++ed) {
        AngleProblem pr;
        pr.kind = AngleKind::Dihedral;
        pr.seg = {c.v[e[0]].seg, c.v[e[1]].seg, end_point(sc, ec), end_point(sd, ed)};
        pr.case_index = case_index;
        for (int k = 0; k < 4; ++k) pr.at[k] = int8_t(e[k]);
        pr.endpoint[2] = int8_t(ec);
        pr.endpoint[3] = int8_t(ed);
        out.push_back(pr);
      }
  }
  return out;
}

std::vector<AngleProblem> plane_subproblems(const cases::TetCase& c, int case_index) {
  std::vector<AngleProblem> out;
  for (int f = 0; f < 4; ++f) {
    const auto& fv = kTetFaces[f];
    for (int corner = 0; corner < 3; ++corner) {
      AngleProblem pr;
      pr.kind = AngleKind::Plane;
      const int ia = fv[corner], ib = fv[(corner + 1) % 3], ic = fv[(corner + 2) % 3];
      pr.seg = {c.v[ia].seg, c.v[ib].seg, c.v[ic].seg, cases::Segment{}};
      pr.at[0] = int8_t(ia), pr.at[1] = int8_t(ib), pr.at[2] = int8_t(ic), pr.at[3] = -1;
      pr.case_index = case_index;
      pr.exposed = (c.surface_faces >> f & 1) != 0;
      out.push_back(pr);
    }
  }
  return out;
}

SubproblemKey subproblem_congruence_key(const AngleProblem& p) {
  if (p.kind == AngleKind::Dihedral) return congruence_key(p.kind, {p.seg, {p.seg[1], p.seg[0], p.seg[3], p.seg[2]}}, 4);
  return congruence_key(p.kind, {p.seg, {p.seg[0], p.seg[2], p.seg[1], p.seg[3]}}, 3);
}

// Canonical key of a case up to congruence: its four placements (kind and segment) in some
// vertex order, moved by a signed permutation so the first vertex's base point is the
// origin, plus which faces can be exposed. Congruent cases have congruent angle sets.
CaseKey case_congruence_key(const cases::TetCase& c) {
  static const std::array<std::array<int, 4>, 24> perms = [] {
    std::array<std::array<int, 4>, 24> out{};
    std::array<int, 4> p{0, 1, 2, 3};
    int n = 0;
    do out[n++] = p;
    while (std::next_permutation(p.begin(), p.end()));
    return out;
  }();
  struct Cand {
    uint8_t g, perm;
  };
  std::vector<Cand> cand, next;
  cand.reserve(48 * 24);
  for (int g = 0; g < 48; ++g)
    for (int pm = 0; pm < 24; ++pm) cand.push_back({uint8_t(g), uint8_t(pm)});
  CaseKey best{};
  const auto& group = signed_permutations();
  for (int q = 0; q < 4; ++q) {
    std::array<int8_t, 12> lowest{};
    next.clear();
    for (const Cand& cd : cand) {
      const SignedPermutation& g = group[cd.g];
      const auto& pm = perms[cd.perm];
      const cases::Placement& pl = c.v[pm[q]];
      const cases::Segment& sg = pl.seg;
      const Vec3i P = g.apply(sg.P - c.v[pm[0]].seg.P);
      Vec3i D = g.apply(sg.D);
      int8_t lo_a = sg.lo.a, lo_b = sg.lo.b, hi_a = sg.hi.a, hi_b = sg.hi.b;
      if (D.x < 0 || (D.x == 0 && (D.y < 0 || (D.y == 0 && D.z < 0)))) {
        D = -D;
        lo_a = int8_t(-sg.hi.a), lo_b = int8_t(-sg.hi.b), hi_a = int8_t(-sg.lo.a), hi_b = int8_t(-sg.lo.b);
      }
      // Face opposite vertex pm[q] exposed? (kTetFaces[f] is opposite vertex kTetFaces[f][3].)
      int8_t exposed = 0;
      for (int f = 0; f < 4; ++f)
        if (kTetFaces[f][3] == pm[q]) exposed = int8_t(c.surface_faces >> f & 1);
      const std::array<int8_t, 12> bytes{int8_t(pl.kind), int8_t(P.x), int8_t(P.y), int8_t(P.z), int8_t(D.x), int8_t(D.y), int8_t(D.z),
                                         int8_t(sg.color), lo_a, lo_b, int8_t(hi_a * 8 + hi_b), exposed};
      if (next.empty() || bytes < lowest) {
        lowest = bytes;
        next.clear();
      } else if (bytes != lowest) {
        continue;
      }
      next.push_back(cd);
    }
    for (int b = 0; b < 12; ++b) best[12 * q + b] = lowest[b];
    cand.swap(next);
  }
  return best;
}

namespace {

// Subproblems of cases [begin, end), exact duplicates removed (first occurrence kept).
struct Chunk {
  std::vector<AngleProblem> dihedral, plane;
  std::vector<DegenerateCase> degenerate;
  int64_t dihedral_raw = 0, plane_raw = 0;
};

// Can the case's four vertices become coplanar for some α of `alpha`? The triple product
// is multilinear in the four parameters: check the 16 combinations of segment ends, each
// enclosed in outward-rounded arithmetic (inside a RoundingScope). *bad: a combination
// where it is not proven positive.
bool may_flatten(const cases::TetCase& c, const AlphaValues<IntervalFast>& alpha, std::array<int, 4>* bad) {
  std::array<std::array<Vec3<IntervalFast>, 2>, 4> ends_at;
  for (int k = 0; k < 4; ++k)
    for (int e = 0; e < 2; ++e) ends_at[k][e] = segment_end<IntervalFast>(c.v[k].seg, e, alpha);
  for (int code = 0; code < 16; ++code) {
    std::array<int, 4> ends;
    bool skip = false;
    for (int k = 0; k < 4; ++k) {
      ends[k] = code >> k & 1;
      skip |= ends[k] == 1 && c.v[k].seg.is_point();
    }
    if (skip) continue;
    const IntervalFast t = orient6(ends_at[0][ends[0]], ends_at[1][ends[1]], ends_at[2][ends[2]], ends_at[3][ends[3]]);
    if (!(t.lower() > 0)) {
      *bad = ends;
      return true;
    }
  }
  return false;
}

AlphaValues<IntervalFast> alpha_interval(const alpha::AlphaBox& box) {
  return {IntervalFast(box.lo[0], box.hi[0]), IntervalFast(box.lo[1], box.hi[1])};
}

void build_chunk(const cases::Enumeration& en, const alpha::AlphaBox& box, bool check_degenerate, const std::vector<int>& reps, int begin,
                 int end, Chunk& out) {
  std::unordered_map<Key, int, KeyHash> seen_d, seen_p;
  RoundingScope up;
  const AlphaValues<IntervalFast> alpha = alpha_interval(box);
  for (int ri = begin; ri < end; ++ri) {
    const int ci = reps[ri];
    const cases::TetCase& c = en.cases[ci];
    // Never coplanar? (Not asked when the caller decides degeneracy per α itself.)
    std::array<int, 4> bad{};
    const bool degenerate = check_degenerate && may_flatten(c, alpha, &bad);
    if (degenerate) {
      out.degenerate.push_back({ci, bad});
    } else {
      for (const AngleProblem& pr : dihedral_subproblems(c, ci)) {
        ++out.dihedral_raw;
        if (seen_d.emplace(key_of(pr.kind, pr.seg.data(), 4), int(out.dihedral.size())).second) out.dihedral.push_back(pr);
      }
    }
    for (const AngleProblem& pr : plane_subproblems(c, ci)) {
      ++out.plane_raw;
      Key k = key_of(pr.kind, pr.seg.data(), 3);
      k[55] = int8_t(pr.exposed);  // exposed and interior uses are kept apart
      if (seen_p.emplace(k, int(out.plane.size())).second) out.plane.push_back(pr);
    }
  }
}

}  // namespace

ProblemSet build_problems(const cases::Enumeration& en, const cases::RowSpec& row) {
  return build_problems(en, alpha::AlphaBox::point(row.alpha_long, row.alpha_short), true);
}

std::vector<DegenerateCase> degenerate_cases(const cases::Enumeration& en, const std::vector<int>& reps, const alpha::AlphaBox& box) {
  std::vector<DegenerateCase> out;
  RoundingScope up;
  const AlphaValues<IntervalFast> alpha = alpha_interval(box);
  for (int ci : reps) {
    std::array<int, 4> bad{};
    if (may_flatten(en.cases[ci], alpha, &bad)) out.push_back({ci, bad});
  }
  return out;
}

ProblemSet build_problems(const cases::Enumeration& en, const alpha::AlphaBox& box, bool check_degenerate) {
  ProblemSet out;
  // Merge congruent cases first (each class keeps its first case in enumeration order).
  std::vector<CaseKey> ckeys(en.cases.size());
  parallel_for(int64_t(en.cases.size()), 0, [&](int64_t i) { ckeys[i] = case_congruence_key(en.cases[i]); });
  std::vector<int> reps;
  {
    std::unordered_map<CaseKey, int, KeyHash> seen;
    for (int i = 0; i < int(en.cases.size()); ++i)
      if (seen.emplace(ckeys[i], i).second) reps.push_back(i);
  }
  out.case_classes = int64_t(reps.size());
  out.case_representatives = reps;
  const int n = int(reps.size());
  const int chunks = std::max(1, std::min(64, n / 200));
  std::vector<Chunk> parts(static_cast<size_t>(chunks));
  parallel_for(chunks, 0, [&](int64_t c) { build_chunk(en, box, check_degenerate, reps, int(int64_t(n) * c / chunks), int(int64_t(n) * (c + 1) / chunks), parts[c]); });
  for (auto& c : parts) {
    out.dihedral.insert(out.dihedral.end(), c.dihedral.begin(), c.dihedral.end());
    out.plane.insert(out.plane.end(), c.plane.begin(), c.plane.end());
    out.degenerate.insert(out.degenerate.end(), c.degenerate.begin(), c.degenerate.end());
    out.dihedral_before_merge += c.dihedral_raw;
    out.plane_before_merge += c.plane_raw;
  }
  // Merge congruent subproblems (each class keeps its first member, in enumeration order).
  const auto merge = [](std::vector<AngleProblem>& list, bool split_exposed, std::vector<AngleProblem>* exposed_out) {
    std::vector<Key> keys(list.size());
    parallel_for(int64_t(list.size()), 0, [&](int64_t i) { keys[i] = subproblem_congruence_key(list[i]); });
    std::unordered_map<Key, int, KeyHash> cls, cls_exposed;
    std::vector<AngleProblem> kept;
    for (size_t i = 0; i < list.size(); ++i) {
      if (cls.emplace(keys[i], int(kept.size())).second) kept.push_back(list[i]);
      if (split_exposed && list[i].exposed && cls_exposed.emplace(keys[i], int(exposed_out->size())).second) exposed_out->push_back(list[i]);
    }
    list.swap(kept);
  };
  merge(out.dihedral, false, nullptr);
  merge(out.plane, true, &out.exposed);
  return out;
}

}  // namespace certimesh::verifier
