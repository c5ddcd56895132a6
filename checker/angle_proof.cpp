#include "checker/angle_proof.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "checker/angle_leaf.hpp"
#include "checker/enumerate.hpp"
#include "checker/exact.hpp"
#include "checker/graded.hpp"
#include "checker/parallel.hpp"
#include "checker/reader.hpp"
#include "checker/rules.hpp"
#include "checker/tiling.hpp"

namespace certimesh::check {
namespace {

// The dihedral subproblems' edges (i, j) with the other two vertices (k, l), and the faces'
// vertex cycles (face f is opposite vertex f): FORMAT.md, "Representatives".
constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};
constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
constexpr int kDihedralSwap[4] = {1, 0, 3, 2};
constexpr int kPlaneSwap[3] = {0, 2, 1};

std::string fmt(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

struct CaseGeom {
  std::array<PlacementSet, 4> v;
  uint8_t surface = 0;
};

// The dihedral subproblems of one edge of a representative: its end combinations and the
// (solved subproblem, isometry) entries the certificate lists for them.
struct DihedralGroup {
  int64_t rep = 0;
  int n = 0;
  std::array<std::array<XSeg, 4>, 4> combo{};
  std::array<uint32_t, 4> target{};
  std::array<uint8_t, 4> transform{};
};

// A plane subproblem of a representative (apex, then the face's other two vertices) and
// the (solved subproblem, isometry) entry listed for it.
struct Entry {
  uint32_t target;
  uint8_t transform;
  std::array<XSeg, 3> seg;
  int n;
  int list;  // 1 plane, 2 exposed
  int64_t rep;
};

const std::array<std::array<int, 4>, 24>& vertex_perms() {
  static const std::array<std::array<int, 4>, 24> p = [] {
    std::array<std::array<int, 4>, 24> out{};
    std::array<int, 4> q{0, 1, 2, 3};
    int n = 0;
    do out[n++] = q;
    while (std::next_permutation(q.begin(), q.end()));
    return out;
  }();
  return p;
}

SolvedSegment read_segment(ByteReader& r) {
  SolvedSegment s;
  for (auto& x : s.P) x = r.i8();
  for (auto& x : s.D) x = r.i8();
  const uint8_t color = r.u8();
  if (color > 1) r.fail("segment colour beyond 1");
  s.black = color == 0;
  s.lo_a = r.i8(), s.lo_b = r.i8(), s.hi_a = r.i8(), s.hi_b = r.i8();
  // The colour must be the direction's (the α an end uses is the edge's).
  const int64_t dd = s.D[0] * s.D[0] + s.D[1] * s.D[1] + s.D[2] * s.D[2];
  if (!s.point() && dd != (s.black ? 4 : 3)) r.fail("a segment whose colour is not its direction's");
  return s;
}
XSeg xseg(const Scale& sc, const SolvedSegment& s) {
  return {sc.point(s.P, s.D, sc.affine(s.lo_a, s.lo_b, s.black)), sc.point(s.P, s.D, sc.affine(s.hi_a, s.hi_b, s.black))};
}

}  // namespace

const char* column_name(int c) {
  static const char* n[6] = {"min dihedral", "max dihedral", "min plane", "max plane", "min exposed plane", "max exposed plane"};
  return n[c];
}

AngleProofReport check_angle_proof(std::string_view body, const Stencil& st, int threads, Failures& fail, ProofLocator* loc) {
  ByteReader r(body, "angle proof section");
  AngleProofReport rep;
  const uint8_t scheme = r.u8();
  if (scheme > 1) r.fail("unknown scheme");
  rep.graded = scheme == 1;
  rep.row = r.u8();
  if (loc) loc->alpha_long = r.offset();
  rep.alpha_long = r.f64();
  rep.alpha_short = r.f64();
  const uint8_t flags = r.u8();
  rep.graded_rules = r.u8();
  rep.tolerance = r.f64();
  const std::string where = "row " + std::to_string(rep.row) + (rep.graded ? " (graded extension)" : "");
  // 1. Table 3.1.
  if (rep.row < 1 || rep.row > kTable31Rows) throw Rejection("alpha", where + ": not a row of Table 3.1");
  const Table31Row& t31 = table31(rep.row);
  RowRules rules{rep.alpha_long, rep.alpha_short, (flags & 1) != 0, (flags & 2) != 0};
  if (rep.alpha_long != t31.alpha_long || rep.alpha_short != t31.alpha_short || rules.ordered != t31.ordered || rules.double_sided != t31.double_sided)
    throw Rejection("alpha", where + ": α_long " + fmt(rep.alpha_long) + ", α_short " + fmt(rep.alpha_short) + (rules.ordered ? ", ordered" : "") +
                                 (rules.double_sided ? ", double-sided" : "") + " are not Table 3.1's (" + fmt(t31.alpha_long) + ", " + fmt(t31.alpha_short) + ")");
  if (!(rep.tolerance > 0 && rep.tolerance <= 1)) r.fail("tolerance outside (0, 1]");
  const Scale sc(rep.alpha_long, rep.alpha_short);
  std::vector<GradedClass> classes;
  if (rep.graded) {
    classes = read_graded_classes(r);
    check_graded_classes(classes, st);
  }

  // 2. The cases, against the checker's own enumeration.
  if (loc) loc->case_count = r.offset();
  const uint64_t ncases = r.count(r.left() / 5, "cases");
  if (loc) loc->case_count_len = r.offset() - loc->case_count;
  rep.cases = int64_t(ncases);
  std::vector<uint64_t> keys(ncases);
  std::vector<CaseGeom> geom(ncases);
  for (uint64_t i = 0; i < ncases; ++i) {
    if (loc) loc->last_case = r.offset();
    std::array<uint8_t, 4> code;
    if (rep.graded) {
      const uint8_t cls = r.u8();
      for (auto& c : code) c = r.u8();
      keys[i] = graded_key(cls, code);
    } else {
      const uint8_t o = r.u8(), p = r.u8(), t = r.u8();
      for (auto& c : code) c = r.u8();
      keys[i] = uniform_key(o, p, t, code);
    }
    if (loc) loc->case_record = r.offset() - loc->last_case;
  }
  {
    std::vector<uint64_t> mine = rep.graded ? enumerate_graded(classes, rules, rep.graded_rules) : enumerate_uniform(st, rules);
    std::vector<uint64_t> theirs = keys;
    std::sort(theirs.begin(), theirs.end());
    if (std::adjacent_find(theirs.begin(), theirs.end()) != theirs.end()) throw Rejection("case list", where + ": a case is listed twice");
    std::vector<uint64_t> missing, extra;
    std::set_difference(mine.begin(), mine.end(), theirs.begin(), theirs.end(), std::back_inserter(missing));
    std::set_difference(theirs.begin(), theirs.end(), mine.begin(), mine.end(), std::back_inserter(extra));
    const auto name = [&](uint64_t k) {
      char b[80];
      if (rep.graded) std::snprintf(b, sizeof b, "class %d codes %d,%d,%d,%d", int(k >> 32), int(k >> 24 & 255), int(k >> 16 & 255), int(k >> 8 & 255), int(k & 255));
      else std::snprintf(b, sizeof b, "o%d.p%d.t%d codes %d,%d,%d,%d", int(k >> 56), int(k >> 48 & 255), int(k >> 40 & 255), int(k >> 24 & 255), int(k >> 16 & 255), int(k >> 8 & 255), int(k & 255));
      return std::string(b);
    };
    if (!missing.empty())
      throw Rejection("case list", where + ": " + std::to_string(missing.size()) + " case(s) of the placement rules are missing, e.g. " + name(missing[0]));
    if (!extra.empty()) throw Rejection("case list", where + ": " + std::to_string(extra.size()) + " case(s) the placement rules do not produce, e.g. " + name(extra[0]));
  }
  for (uint64_t i = 0; i < ncases; ++i) {
    const uint64_t k = keys[i];
    std::array<uint8_t, 4> code{uint8_t(k >> 24), uint8_t(k >> 16), uint8_t(k >> 8), uint8_t(k)};
    CaseGeom& g = geom[i];
    if (rep.graded) {
      const GradedClass& c = classes[size_t(k >> 32)];
      for (int v = 0; v < 4; ++v) g.v[v] = placement_at(sc, rules, c.v[v], code[v]);
      for (int f = 0; f < 4; ++f) {
        bool all = true;
        for (int j : kFaces[f]) all &= code[j] != 0;
        g.surface |= uint8_t(all ? 1u << f : 0u);
      }
    } else {
      const int o = int(k >> 56), p = int(k >> 48 & 255), t = int(k >> 40 & 255);
      const StencilEntry& e = st.at(o, p);
      const StencilTet& tet = e.tet[t == 255 ? 0 : t];
      for (int v = 0; v < 4; ++v) g.v[v] = placement_set(st, sc, rules, o, tet.ref[v], code[v]);
      g.surface = tet.surface;
    }
  }
  const auto case_name = [&](uint64_t i) {
    const uint64_t k = keys[i];
    char b[48];
    if (rep.graded) std::snprintf(b, sizeof b, "%s", classes[size_t(k >> 32)].tag.c_str());
    else std::snprintf(b, sizeof b, "o%d.p%d.%s%d", int(k >> 56), int(k >> 48 & 255), (k >> 40 & 255) == 255 ? "qz" : "t", int(k >> 40 & 255) == 255 ? 0 : int(k >> 40 & 255));
    return where + " case " + std::to_string(i) + " (" + b + ")";
  };

  // 3. Representatives and the isometries onto them.
  std::vector<int64_t> rep_of(ncases);
  for (uint64_t i = 0; i < ncases; ++i) {
    if (loc) loc->last_map = r.offset();
    const uint64_t delta = r.varint();
    if (delta > i) r.fail("a representative after its case");
    rep_of[i] = int64_t(i - delta);
    if (delta == 0) {
      ++rep.representatives;
      if (loc) loc->last_map_len = r.offset() - loc->last_map;
      continue;
    }
    const uint8_t g = r.u8(), pi = r.u8();
    if (loc) loc->last_map_len = r.offset() - loc->last_map;
    if (g >= 48 || pi >= 24) r.fail("isometry index out of range");
    const int64_t R = rep_of[i];
    if (rep_of[size_t(R)] != R) throw Rejection("case congruence", case_name(i) + ": its representative " + std::to_string(R) + " is not one");
    const auto& p = vertex_perms()[pi];
    std::array<XSeg, 4> from, to;
    bool faces = true;
    for (int k = 0; k < 4; ++k) {
      from[k] = geom[i].v[p[k]].seg;
      to[k] = geom[size_t(R)].v[k].seg;
      faces &= (geom[i].surface >> p[k] & 1) == (geom[size_t(R)].surface >> k & 1);
    }
    if (!faces || !congruent(g, from.data(), to.data(), 4))
      throw Rejection("case congruence", case_name(i) + ": the recorded isometry does not map it onto its representative " + std::to_string(R));
  }

  // 4-5. Each representative: never flat (or flat where claimed), and its subproblems.
  const bool dihedral_bounded = r.u8() != 0;
  std::vector<Entry> entries;
  std::vector<DihedralGroup> groups;
  for (uint64_t i = 0; i < ncases; ++i) {
    if (rep_of[i] != int64_t(i)) continue;
    const CaseGeom& g = geom[i];
    const uint8_t degenerate = r.u8();
    if (degenerate > 1) r.fail("degenerate flag beyond 1");
    if (degenerate) {
      const uint8_t corner = r.u8();
      std::array<XPt, 4> p;
      for (int k = 0; k < 4; ++k) p[k] = (corner >> k & 1) ? g.v[k].seg.e1 : g.v[k].seg.e0;
      if (orientation_sign(p[0], p[1], p[2], p[3]) > 0)
        throw Rejection("coplanarity", case_name(i) + ": claimed to become flat, but its triple product at the recorded corner is positive");
      ++rep.degenerate;
    } else if (dihedral_bounded) {
      for (int code = 0; code < 16; ++code) {
        bool skip = false;
        std::array<XPt, 4> p;
        for (int k = 0; k < 4; ++k) {
          skip |= (code >> k & 1) && g.v[k].point;
          p[k] = (code >> k & 1) ? g.v[k].seg.e1 : g.v[k].seg.e0;
        }
        if (!skip && orientation_sign(p[0], p[1], p[2], p[3]) <= 0)
          throw Rejection("coplanarity", case_name(i) + ": can become flat (triple product ≤ 0 at a corner), so its dihedral angles are not extreme at segment ends");
      }
      // Per edge, one entry per end combination of c and d; which entry covers which
      // combination is found below (the ends' order is the prover's parametrisation).
      for (const auto& e : kEdges) {
        const PlacementSet &c = g.v[e[2]], &d = g.v[e[3]];
        DihedralGroup grp;
        grp.rep = int64_t(i);
        for (int ec = 0; ec < (c.point ? 1 : 2); ++ec)
          for (int ed = 0; ed < (d.point ? 1 : 2); ++ed) {
            const XPt cp = ec ? c.seg.e1 : c.seg.e0, dp = ed ? d.seg.e1 : d.seg.e0;
            grp.combo[size_t(grp.n)] = {g.v[e[0]].seg, g.v[e[1]].seg, XSeg{cp, cp}, XSeg{dp, dp}};
            grp.target[size_t(grp.n)] = uint32_t(r.varint());
            grp.transform[size_t(grp.n)] = r.u8();
            ++grp.n;
          }
        groups.push_back(grp);
      }
    }
    for (int f = 0; f < 4; ++f)
      for (int corner = 0; corner < 3; ++corner) {
        Entry en{};
        en.n = 3;
        en.rep = int64_t(i);
        en.seg = {g.v[kFaces[f][corner]].seg, g.v[kFaces[f][(corner + 1) % 3]].seg, g.v[kFaces[f][(corner + 2) % 3]].seg};
        en.target = uint32_t(r.varint());
        en.transform = r.u8();
        en.list = 1;
        entries.push_back(en);
        if (g.surface >> f & 1) {
          en.target = uint32_t(r.varint());
          en.transform = r.u8();
          en.list = 2;
          entries.push_back(en);
        }
      }
  }
  if (!dihedral_bounded && rep.degenerate == 0) throw Rejection("coplanarity", where + ": the dihedral columns claim no bound, but no case is shown to become flat");
  if (dihedral_bounded && rep.degenerate > 0) throw Rejection("coplanarity", where + ": a case becomes flat, yet the dihedral columns are bounded");

  // The solved subproblems.
  std::array<std::vector<Solved>, 3> solved;
  std::array<std::vector<std::array<XSeg, 4>>, 3> solved_x;
  for (int l = 0; l < 3; ++l) {
    const int n = l == 0 ? 4 : 3;
    const uint64_t count = r.count(r.left() / (11 * uint64_t(n)), "solved subproblems");
    for (uint64_t q = 0; q < count; ++q) {
      std::array<SolvedSegment, 4> s{};
      std::array<XSeg, 4> x{};
      for (int j = 0; j < n; ++j) s[j] = read_segment(r), x[j] = xseg(sc, s[j]);
      if (l == 0 && (!s[2].point() || !s[3].point())) r.fail("a dihedral subproblem whose c, d are not points");
      solved[l].push_back(make_solved(l == 0, s, rep.alpha_long, rep.alpha_short));
      solved_x[l].push_back(x);
    }
    rep.solved[l] = int64_t(count);
  }
  // 5. The isometries onto solved subproblems (plane entries in FORMAT.md's order).
  for (const Entry& e : entries) {
    if (e.target >= solved[e.list].size()) throw Rejection("subproblem congruence", case_name(uint64_t(e.rep)) + ": a subproblem maps to no solved subproblem");
    const int g = e.transform & 63, v = e.transform >> 6 & 1;
    if (g >= 48 || (e.transform & 0x80)) r.fail("subproblem isometry out of range");
    std::array<XSeg, 4> from;
    for (int j = 0; j < e.n; ++j) from[j] = e.seg[size_t(v == 0 ? j : kPlaneSwap[j])];
    if (!congruent(g, from.data(), solved_x[e.list][e.target].data(), e.n)) {
      throw Rejection("subproblem congruence", case_name(uint64_t(e.rep)) + ": the recorded isometry does not map a subproblem onto solved " +
                                                   std::to_string(e.target) + " of its list");
    }
    ++rep.subproblem_maps;
  }
  for (const DihedralGroup& grp : groups) {
    std::array<bool, 4> covered{};
    for (int k = 0; k < grp.n; ++k) {
      const uint32_t t = grp.target[size_t(k)];
      const int g = grp.transform[size_t(k)] & 63, v = grp.transform[size_t(k)] >> 6 & 1;
      if (t >= solved[0].size()) throw Rejection("subproblem congruence", case_name(uint64_t(grp.rep)) + ": a dihedral subproblem maps to no solved subproblem");
      if (g >= 48 || (grp.transform[size_t(k)] & 0x80)) r.fail("subproblem isometry out of range");
      for (int m = 0; m < grp.n; ++m) {
        std::array<XSeg, 4> from;
        for (int j = 0; j < 4; ++j) from[j] = grp.combo[size_t(m)][size_t(v == 0 ? j : kDihedralSwap[j])];
        if (congruent(g, from.data(), solved_x[0][t].data(), 4)) covered[size_t(m)] = true;
      }
    }
    for (int m = 0; m < grp.n; ++m)
      if (!covered[size_t(m)])
        throw Rejection("subproblem congruence", case_name(uint64_t(grp.rep)) + ": a dihedral subproblem (an edge with c, d at segment ends) is covered by no solved subproblem");
    rep.subproblem_maps += grp.n;
  }
  // 6. Solved dihedral subproblems: positively oriented over their boxes.
  for (size_t q = 0; q < solved[0].size(); ++q) {
    const auto& x = solved_x[0][q];
    for (int code = 0; code < 4; ++code) {
      if (((code & 1) && solved[0][q].seg[0].point()) || ((code & 2) && solved[0][q].seg[1].point())) continue;
      const XPt a = (code & 1) ? x[0].e1 : x[0].e0, b = (code & 2) ? x[1].e1 : x[1].e0;
      if (orientation_sign(a, b, x[2].e0, x[3].e0) <= 0)
        throw Rejection("coplanarity", where + ": solved dihedral subproblem " + std::to_string(q) + " is not positively oriented over its box");
    }
  }

  // 7-8. The columns.
  for (int c = 0; c < 6; ++c) {
    ColumnCheck& col = rep.column[c];
    const bool minimize = c % 2 == 0;
    if (r.u8() != c) r.fail("columns out of order");
    col.status = r.u8();
    if (loc) loc->column_bound[size_t(c)] = r.offset(), loc->column_status[size_t(c)] = col.status;
    col.bound = r.f64();
    const int l = c / 2;
    const std::string cname = where + " " + column_name(c);
    if (col.status == 1) {
      if (c >= 2 || dihedral_bounded) throw Rejection("column claims", cname + ": unbounded, but no case becomes flat");
      continue;
    }
    if (c < 2 && !dihedral_bounded) throw Rejection("column claims", cname + ": a case becomes flat, the column cannot be bounded");
    if (col.status == 2) {
      if (!solved[l].empty()) throw Rejection("column claims", cname + ": claims no subproblem, but there are " + std::to_string(solved[l].size()));
      continue;
    }
    if (col.status == 3) continue;  // no bound claimed
    if (col.status != 0) r.fail("unknown column status");
    if (solved[l].empty()) throw Rejection("column claims", cname + ": bounded without a subproblem");
    const uint64_t wp = r.varint();
    std::array<double, 3> lam{r.f64(), r.f64(), r.f64()};
    r.f64(), r.f64();  // the prover's enclosure of the witness (re-evaluated below)
    // The leaf blocks.
    std::vector<std::vector<AngleLeaf>> blocks(solved[l].size());
    for (size_t q = 0; q < solved[l].size(); ++q) {
      const int n = solved[l][q].dims;
      const size_t count_at = r.offset();
      const uint64_t count = r.count(r.left() / 2, "leaves");
      const bool locate = loc && loc->block_column < 0 && count >= 3 && n > 0;
      if (locate) loc->block_column = c, loc->block_count = count_at, loc->block_count_len = r.offset() - count_at, loc->block_dims = n;
      auto& b = blocks[q];
      b.resize(count);
      double last = 0;
      for (uint64_t i = 0; i < count; ++i) {
        AngleLeaf& lf = b[i];
        const size_t leaf_at = r.offset();
        const uint8_t head = r.u8();
        lf.test = head & 15;
        lf.pins = head >> 5 & 3;
        if ((head & 0x10) && i == 0) r.fail("the first leaf repeats a bound");
        if (lf.pins > n) r.fail("more pins than free dimensions");
        for (int j = 0; j < n; ++j) {
          const uint64_t d = r.varint();
          if (d > 62) r.fail("leaf depth beyond 62");
          lf.depth[j] = uint8_t(d);
          lf.index[j] = r.varint();
        }
        for (int j = 0; j < lf.pins; ++j) lf.pin[j] = r.u8();
        lf.bound = (head & 0x10) ? last : r.f64();
        last = lf.bound;
        if (locate) {
          loc->block_leaves.emplace_back(leaf_at, r.offset() - leaf_at);
          loc->block_leaf_data.push_back(lf);
          loc->block_heads.push_back(head);
        }
      }
    }
    if (loc && loc->structure_only) continue;  // nothing below is evaluated
    // Tiling and every leaf's test (in parallel, by subproblem; reported in order).
    std::vector<Failures> bf(blocks.size());
    std::vector<std::array<int64_t, 5>> tally(blocks.size());
    std::vector<double> weakest(blocks.size());
    parallel_for(int64_t(blocks.size()), threads, [&](int64_t q) {
      const auto& b = blocks[size_t(q)];
      const Solved& s = solved[l][size_t(q)];
      const std::string sub = cname + ", solved subproblem " + std::to_string(q);
      std::vector<DyadicBox> boxes(b.size());
      for (size_t i = 0; i < b.size(); ++i) boxes[i] = {b[i].depth, b[i].index};
      if (s.dims == 0) {
        if (b.size() != 1) bf[q].add("tiling", sub + ": a point subproblem needs exactly one leaf");
      } else if (const auto d = tiling_defect(boxes, s.dims)) {
        bf[q].add("tiling", sub + ": " + *d);
      }
      double w = minimize ? INFINITY : -INFINITY;
      for (size_t i = 0; i < b.size(); ++i) {
        ++tally[q][b[i].test & 3];
        tally[q][4] += b[i].pins;
        if (const auto why = check_angle_leaf(s, minimize, b[i]))
          bf[q].add("leaf test", sub + ", leaf " + std::to_string(i) + " (" + angle_test_name(b[i].test) + "): " + *why);
        w = minimize ? std::min(w, b[i].bound) : std::max(w, b[i].bound);
      }
      weakest[q] = w;
    });
    double w = minimize ? INFINITY : -INFINITY;
    size_t wq = 0, beyond = 0;
    for (size_t q = 0; q < blocks.size(); ++q) {
      fail.merge(bf[q]);
      for (int t = 0; t < 4; ++t) rep.leaves[t] += tally[q][t];
      rep.pins += tally[q][4];
      if (minimize ? weakest[q] < w : weakest[q] > w) w = weakest[q], wq = q;
      beyond += minimize ? col.bound > weakest[q] : col.bound < weakest[q];
    }
    col.leaf_bound = w;
    if (beyond)
      fail.add("bound", cname + ": the claimed " + fmt(col.bound) + " is " + (minimize ? "above" : "below") + " the leaf bound " + fmt(w) + " of solved subproblem " +
                            std::to_string(wq) + " (and " + std::to_string(beyond - 1) + " more): the leaves prove only " + fmt(w));
    // The witness: an attained angle within the tolerance of the bound.
    if (wp >= solved[l].size()) throw Rejection("witness", cname + ": the witness is in no solved subproblem");
    for (int j = solved[l][wp].dims; j < 3; ++j) lam[j] = 0;
    for (int j = 0; j < solved[l][wp].dims; ++j)
      if (!(lam[j] >= 0 && lam[j] <= 1)) throw Rejection("witness", cname + ": the witness parameters leave the box");
    const Ball th = angle_at(solved[l][wp], lam);
    col.witness_lo = th.lower(), col.witness_hi = th.upper();
    const double slack = rep.tolerance * (1 + 1e-6);
    if (minimize ? !le(th, col.bound + slack) : !ge(th, col.bound - slack))
      fail.add("witness", cname + ": its angle [" + fmt(col.witness_lo) + ", " + fmt(col.witness_hi) + "]° is not within the tolerance of the bound " + fmt(col.bound));
    if (minimize ? th.upper() < col.bound : th.lower() > col.bound)
      fail.add("witness", cname + ": an attained angle " + fmt(minimize ? col.witness_hi : col.witness_lo) + "° lies beyond the claimed bound " + fmt(col.bound));
  }
  if (!r.done()) r.fail("trailing bytes");
  return rep;
}

}  // namespace certimesh::check
