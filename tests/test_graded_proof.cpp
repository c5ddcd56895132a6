// The graded extension of the proof (cases/graded_cases, verifier/graded_prover, Table 3.3):
// its geometric predicates, its rules, that its case model covers what the graded mesher
// really builds and warps, and two configurations, meshed by the real graded mesher, that
// explain where the proven graded bounds differ from the thesis's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "cases/graded_cases.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "meshers/stuffing/graded_background.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "support_stuffing.hpp"
#include "verifier/table33.hpp"

using namespace certimesh;

namespace {

int64_t vol6(const std::array<Vec3i, 4>& t) { return orient6(t[0], t[1], t[2], t[3]); }

const cases::GradedClass& cls(const std::string& tag) {
  for (const auto& g : cases::graded_classes())
    if (g.tag == tag) return g;
  throw std::runtime_error("no class " + tag);
}

// The 48 signed axis permutations.
Vec3i apply(int g, const Vec3i& v) {
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const auto& p = perms[g / 8];
  Vec3i r;
  for (int a = 0; a < 3; ++a) r[a] = ((g >> a) & 1 ? -1 : 1) * v[p[a]];
  return r;
}

// A similarity of the leaf lattice mapping background tetrahedron t (level L) onto class gc:
// x ↦ g((x − t[0])·s) + gc.v[perm[0]], s = 2^(gc.level − L) ≤ 1 for L ≥ gc.level.
struct Match {
  int g = -1;
  std::array<int, 4> perm{};
};
bool match(const std::array<Vec3i, 4>& t, int level, const cases::GradedClass& gc, Match* m) {
  if (level < gc.level || (gc.level == 0 && level != 0)) return false;
  const int64_t shrink = int64_t(1) << (level - gc.level);
  std::array<int, 4> perm{0, 1, 2, 3};
  do {
    for (int g = 0; g < 48; ++g) {
      bool ok = true;
      for (int k = 1; k < 4 && ok; ++k) {
        const Vec3i d = t[size_t(k)] - t[0];
        if (d.x % shrink || d.y % shrink || d.z % shrink) return false;
        const Vec3i e = apply(g, Vec3i{d.x / shrink, d.y / shrink, d.z / shrink});
        ok = e == gc.v[size_t(perm[size_t(k)])] - gc.v[size_t(perm[0])];
      }
      // Level 0: the similarity must be a lattice symmetry (keep parities).
      if (ok && gc.level == 0) ok = bcc::parity(t[0]) == bcc::parity(gc.v[size_t(perm[0])]);
      if (ok) {
        m->g = g;
        m->perm = perm;
        return true;
      }
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return false;
}

cases::GradedKind kind_of(stuffing::BackgroundKind k) {
  switch (k) {
    case stuffing::BackgroundKind::BCC: return cases::GradedKind::BCC;
    case stuffing::BackgroundKind::Bisected: return cases::GradedKind::Bisected;
    case stuffing::BackgroundKind::Quadrisected: return cases::GradedKind::Quadrisected;
    case stuffing::BackgroundKind::HalfPyramid: return cases::GradedKind::HalfPyramid;
  }
  return cases::GradedKind::BCC;
}

using test_support::row_options;

// A lattice configuration at spacing 1: every point of [-R, R]³ positive (value 1) except
// the listed negative ones (value −1), with the listed cuts (t from the first point).
LatticeConfig blob(const std::vector<Vec3i>& negative, const std::vector<std::tuple<Vec3i, Vec3i, double>>& cuts, int64_t R = 12) {
  LatticeConfig c;
  for (int64_t i = -R; i <= R; ++i)
    for (int64_t j = -R; j <= R; ++j)
      for (int64_t k = -R; k <= R; ++k)
        if (bcc::is_lattice_point({i, j, k})) c.values[{i, j, k}] = 1;
  for (const auto& n : negative) c.values[{n.x, n.y, n.z}] = -1;
  for (const auto& [a, b, t] : cuts) c.set_cut(a, b, t);
  return c;
}

Vec3d world(const Vec3i& p, const Vec3i& d = {0, 0, 0}, double t = 0) {
  return {0.5 * (double(p.x) + t * double(d.x)), 0.5 * (double(p.y) + t * double(d.y)), 0.5 * (double(p.z) + t * double(d.z))};
}

// The output tetrahedron with exactly these four vertices (to 1e-9), or −1.
int find_tet(const TetMesh& m, const std::array<Vec3d, 4>& want) {
  for (size_t t = 0; t < m.tets.size(); ++t) {
    int found = 0;
    for (const auto& w : want)
      for (int k = 0; k < 4; ++k) {
        const Vec3d d = m.vertices[size_t(m.tets[t][k])] - w;
        if (dot(d, d) < 1e-18) {
          ++found;
          break;
        }
      }
    if (found == 4) return int(t);
  }
  return -1;
}

std::pair<double, double> dihedral_range(const TetMesh& m, int t) {
  std::array<Vec3d, 4> p;
  for (int k = 0; k < 4; ++k) p[size_t(k)] = m.vertices[size_t(m.tets[size_t(t)][k])];
  double lo = 180, hi = 0;
  for (const auto& e : kTetEdges) {
    const double a = dihedral_deg(p[size_t(e[0])], p[size_t(e[1])], p[size_t(e[2])], p[size_t(e[3])]);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  return {lo, hi};
}

}  // namespace

TEST(GradedCases, LeafFansAreTheBccTetrahedraAroundTheEdge) {
  const auto& o = bcc::kOrientations[0].offset;
  const int64_t bcc6 = std::abs(vol6({o[0], o[1], o[2], o[3]}));
  for (const Vec3i v : {Vec3i{0, 0, 0}, Vec3i{1, 1, 1}})
    for (int d = 0; d < 14; ++d) {
      const auto fan = cases::leaf_fan(v, d);
      ASSERT_EQ(fan.tets.size(), d < 6 ? 4u : 6u) << d;
      for (size_t i = 0; i < fan.tets.size(); ++i) {
        EXPECT_EQ(vol6(fan.tets[i]), bcc6) << "positively oriented BCC tetrahedra";
        const auto has = [&](const Vec3i& p) { return std::find(fan.tets[i].begin(), fan.tets[i].end(), p) != fan.tets[i].end(); };
        EXPECT_TRUE(has(v) && has(v + bcc::kDirections[d]));
        for (size_t j = i + 1; j < fan.tets.size(); ++j) EXPECT_FALSE(cases::tet_interiors_overlap(fan.tets[i], fan.tets[j]));
        for (const auto& c : fan.cubes) EXPECT_EQ(bcc::parity(c), 1);
      }
    }
}

TEST(GradedCases, OverlapPredicatesAreExact) {
  const std::array<Vec3i, 4> t{Vec3i{0, 0, 0}, Vec3i{4, 0, 0}, Vec3i{0, 4, 0}, Vec3i{0, 0, 4}};
  EXPECT_TRUE(cases::tet_interiors_overlap(t, t));
  std::array<Vec3i, 4> shifted = t;
  for (auto& p : shifted) p = p + Vec3i{1, 1, 1};
  EXPECT_TRUE(cases::tet_interiors_overlap(t, shifted));
  std::array<Vec3i, 4> touching{Vec3i{0, 0, 0}, Vec3i{4, 0, 0}, Vec3i{0, 4, 0}, Vec3i{0, 0, -4}};  // shares a face
  EXPECT_FALSE(cases::tet_interiors_overlap(t, touching));
  EXPECT_TRUE(cases::tet_cube_interiors_overlap(t, {1, 1, 1}));
  EXPECT_FALSE(cases::tet_cube_interiors_overlap(t, {-1, 1, 1}));   // beyond the face x = 0
  EXPECT_FALSE(cases::tet_cube_interiors_overlap(t, {3, 3, 3}));    // beyond the slanted face, touching it at a corner
  EXPECT_TRUE(cases::tet_cube_interiors_overlap(t, {1, 1, 3}));     // straddles the slanted face
}

TEST(GradedCases, Table33IsReproduced) {
  const auto ours = verifier::table33();
  ASSERT_EQ(ours.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const auto& pub = stuffing::published_table33()[i];
    EXPECT_EQ(ours[i].kind, pub.kind);
    for (int e = 0; e < 6; ++e) {
      EXPECT_LE(ours[i].dihedral_deg[size_t(e)][0], pub.dihedral_deg[size_t(e)] + 1e-12) << pub.kind;
      EXPECT_GE(ours[i].dihedral_deg[size_t(e)][1], pub.dihedral_deg[size_t(e)] - 1e-12) << pub.kind;
      EXPECT_LT(ours[i].dihedral_deg[size_t(e)][1] - ours[i].dihedral_deg[size_t(e)][0], 1e-9);
    }
    EXPECT_NEAR(ours[i].radius_edge[0], pub.radius_edge, 5e-4) << pub.kind;
  }
}

TEST(GradedCases, HalfPyramidCentreNeverWarpsTowardItsBase) {
  const auto& hp = cls("hp0");
  const int c = int(std::find(hp.v.begin(), hp.v.end(), Vec3i{1, 1, 1}) - hp.v.begin());
  for (int d : hp.warp_directions[size_t(c)]) EXPECT_GE(bcc::kDirections[size_t(d)].z, 0) << "toward the base z = 0: needs the cube across it";
  // No vertex warps along one of the tetrahedron's own edges (all its tets would be BCC).
  for (const auto& g : cases::graded_classes())
    for (int k = 0; k < 4; ++k)
      for (int d : g.warp_directions[size_t(k)])
        for (int u = 0; u < 4; ++u) EXPECT_NE(g.v[size_t(k)] + bcc::kDirections[size_t(d)], g.v[size_t(u)]) << g.tag;
}

TEST(GradedCases, ExtraOctantRuleRemovesExactlyTheFullyWarpedProtectedFace) {
  const auto row = cases::row_spec(3);
  const auto with = cases::enumerate_graded_cases(row, {true});
  const auto without = cases::enumerate_graded_cases(row, {false});
  const auto& hp = cls("hp0");
  ASSERT_GE(hp.protected_face, 0);
  int64_t expected = 1;
  for (int i = 0; i < 3; ++i) expected *= int64_t(hp.warp_directions[size_t(kTetFaces[size_t(hp.protected_face)][i])].size());
  EXPECT_EQ(int64_t(without.cases.size() - with.cases.size()), expected);
  EXPECT_EQ(with.removed_by_rule.at("extra-octants"), expected);
  for (const auto& c : with.cases) {
    if (cases::graded_classes()[size_t(c.graded_class)].tag != "hp0") continue;
    bool all = true;
    for (int i = 0; i < 3; ++i) all &= c.v[size_t(kTetFaces[size_t(hp.protected_face)][i])].kind == cases::PlacementKind::Zero;
    EXPECT_FALSE(all) << c.id();
  }
}

TEST(GradedCases, RedTargetRuleBindsOnlyOrderedHalfRows) {
  for (int row = 1; row <= 13; ++row) {
    const auto en = cases::enumerate_graded_cases(cases::row_spec(row));
    const int64_t removed = en.removed_by_rule.at("red-target-neighbours-warp");
    if (row == 13) EXPECT_GT(removed, 0);
    else EXPECT_EQ(removed, 0) << row;
  }
}

// Every background tetrahedron the graded mesher builds is a leaf BCC tetrahedron or similar
// to one of the proof's classes, at a level the class covers.
TEST(GradedCases, EveryMesherBackgroundTetrahedronIsCovered) {
  std::mt19937 rng(7);
  int64_t checked = 0;
  std::map<std::string, int64_t> seen;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Vec3i> leaves;
    std::uniform_int_distribution<int> u(-6, 6);
    for (int i = 0; i < 25 + 10 * trial; ++i) leaves.push_back({u(rng), u(rng), u(rng)});
    const stuffing::GradedOctree tree(leaves);
    for (const auto& t : stuffing::background_grid(tree)) {
      if (t.kind == stuffing::BackgroundKind::BCC && t.level == 0) continue;  // the uniform proof's
      ASSERT_FALSE(t.level == 0 && t.kind != stuffing::BackgroundKind::HalfPyramid) << "level 0 holds only BCC tetrahedra and half-pyramids";
      bool ok = false;
      for (const auto& g : cases::graded_classes()) {
        Match m;
        if (g.kind == kind_of(t.kind) && match(t.v, t.level, g, &m)) {
          ok = true;
          ++seen[g.tag];
          break;
        }
      }
      ASSERT_TRUE(ok) << stuffing::kind_name(t.kind) << " at level " << int(t.level);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  for (const char* tag : {"hp0", "hp1", "bi1", "qu1", "bcc1"}) EXPECT_GT(seen[tag], 0) << tag;
}

namespace {

struct WarpCheck {
  int64_t whole = 0, warped = 0, four_warped = 0;
};

// Every output tetrahedron of `mesh` (the graded mesh of f with options o) that is a whole
// background tetrahedron of another kind than leaf BCC: similar to a graded class, its
// vertices moved only along the class's admissible directions, by at most α.
WarpCheck check_warps(const CutFunction& f, const stuffing::StuffingOptions& o, const TetMesh& mesh, const std::string& what) {
  WarpCheck n;
  stuffing::Evaluator ev(f);
  stuffing::ProbeValues probes([&](const Vec3i& p) { return f.value(Vec3d{0.5 * o.spacing * double(p.x), 0.5 * o.spacing * double(p.y), 0.5 * o.spacing * double(p.z)}); });
  const auto tree = stuffing::GradedOctree::from_function(f, o, probes, ev);
  std::map<std::array<int64_t, 12>, stuffing::BackgroundTet> by_vertices;
  for (const auto& t : stuffing::background_grid(tree)) {
    if (t.kind == stuffing::BackgroundKind::BCC && t.level == 0) continue;
    std::array<Vec3i, 4> s = t.v;
    std::sort(s.begin(), s.end(), [](const Vec3i& a, const Vec3i& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
    by_vertices[{s[0].x, s[0].y, s[0].z, s[1].x, s[1].y, s[1].z, s[2].x, s[2].y, s[2].z, s[3].x, s[3].y, s[3].z}] = t;
  }
  const double unit = 0.5 * o.spacing;
  for (const auto& tet : mesh.tets) {
    // Each vertex's nearest lattice point (warps are shorter than half an edge here).
    std::array<Vec3i, 4> lat;
    std::array<Vec3d, 4> pos;
    for (int k = 0; k < 4; ++k) {
      pos[size_t(k)] = mesh.vertices[size_t(tet[k])];
      const Vec3d q{pos[size_t(k)].x / unit, pos[size_t(k)].y / unit, pos[size_t(k)].z / unit};
      Vec3i best{};
      double bd = 1e18;
      for (int par = 0; par < 2; ++par) {
        Vec3i c;
        for (int a = 0; a < 3; ++a) c[a] = 2 * int64_t(std::floor((q[a] - par) / 2 + 0.5)) + par;
        const Vec3d d{q.x - double(c.x), q.y - double(c.y), q.z - double(c.z)};
        if (dot(d, d) < bd) bd = dot(d, d), best = c;
      }
      lat[size_t(k)] = best;
    }
    std::array<Vec3i, 4> s = lat;
    std::sort(s.begin(), s.end(), [](const Vec3i& a, const Vec3i& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); });
    const auto it = by_vertices.find({s[0].x, s[0].y, s[0].z, s[1].x, s[1].y, s[1].z, s[2].x, s[2].y, s[2].z, s[3].x, s[3].y, s[3].z});
    if (it == by_vertices.end()) continue;
    const auto& bt = it->second;
    const cases::GradedClass* gc = nullptr;
    Match m;
    for (const auto& g : cases::graded_classes())
      if (g.kind == kind_of(bt.kind) && match(bt.v, bt.level, g, &m)) {
        gc = &g;
        break;
      }
    EXPECT_NE(gc, nullptr) << what << ": a " << stuffing::kind_name(bt.kind) << " is no class";
    if (!gc) continue;
    ++n.whole;
    int moved = 0, moved_class_vertices = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec3i& lp = bt.v[size_t(k)];
      const int at = int(std::find(lat.begin(), lat.end(), lp) - lat.begin());
      const Vec3d p = pos[size_t(at)];
      const Vec3d disp{p.x / unit - double(lp.x), p.y / unit - double(lp.y), p.z / unit - double(lp.z)};
      if (dot(disp, disp) < 1e-20) continue;
      ++n.warped;
      ++moved;
      moved_class_vertices |= 1 << m.perm[size_t(k)];
      // Along which leaf direction, by what fraction t of it?
      bool ok = false;
      for (int d : gc->warp_directions[size_t(m.perm[size_t(k)])]) {
        // The class direction d corresponds to the mesh direction g⁻¹(d).
        for (int dd = 0; dd < 14 && !ok; ++dd) {
          if (apply(m.g, bcc::kDirections[size_t(dd)]) != bcc::kDirections[size_t(d)]) continue;
          const Vec3d D{double(bcc::kDirections[size_t(dd)].x), double(bcc::kDirections[size_t(dd)].y), double(bcc::kDirections[size_t(dd)].z)};
          const double t = dot(disp, D) / dot(D, D);
          const Vec3d off{disp.x - t * D.x, disp.y - t * D.y, disp.z - t * D.z};
          const double alpha = dd < 6 ? o.alpha_long : o.alpha_short;
          ok = dot(off, off) < 1e-16 && t > 0 && t <= alpha + 1e-12;
        }
      }
      EXPECT_TRUE(ok) << what << ": a " << gc->tag << " vertex moved by (" << disp.x << "," << disp.y << "," << disp.z << ")";
    }
    n.four_warped += moved == 4;
    // Rule diagonal-octants: a leaf half-pyramid never has both ends of its diagonal warped.
    if (gc->diagonal_mask && o.graded_extra_octants == stuffing::ExtraOctants::Diagonal) {
      EXPECT_NE(moved_class_vertices & gc->diagonal_mask, gc->diagonal_mask) << what << ": a half-pyramid with both diagonal ends warped";
    }
  }
  return n;
}

}  // namespace

// On real graded meshes: every output tetrahedron that is a whole non-BCC background
// tetrahedron moved its vertices only along the directions the proof admits, by at most α.
TEST(GradedCases, MesherWarpsStayInsideTheCaseModel) {
  int64_t whole = 0, warped = 0;
  for (const char* shape : {"sphere", "torus", "gyroid"})
    for (int row : {1, 3, 5, 9}) {
      const auto f = make_shape(shape);
      auto o = row_options(row, std::string(shape) == "gyroid" ? 0.08 : 0.11);
      const auto r = stuffing::stuff_graded(*f, o);
      const WarpCheck n = check_warps(*f, o, r.mesh, std::string(shape) + " row " + std::to_string(row));
      whole += n.whole;
      warped += n.warped;
      EXPECT_EQ(n.four_warped, 0) << "one-sided, a kept tetrahedron has a positive vertex";
    }
  EXPECT_GT(whole, 1000);
  EXPECT_GT(warped, 50) << "the check must see warped vertices of graded tetrahedra";
}

// The same on double-sided graded meshes, both regions (region 2 is the inside of −f), with
// the tetrahedra whose four vertices warped, which double-sided meshes keep; and every
// background tetrahedron they mesh, near the box too, is a leaf BCC tetrahedron or a class.
TEST(GradedCases, DoubleSidedMeshesStayInsideTheCaseModel) {
  int64_t whole = 0, warped = 0, four = 0, classified = 0;
  for (const char* shape : {"sphere", "torus", "gyroid", "difference(box(0.9,0.8,0.7),sphere(0.6))"})
    for (int row : {6, 7, 8}) {
      const auto f = make_shape(shape);
      auto o = row_options(row, std::string(shape) == "gyroid" ? 0.08 : 0.11);
      o.double_sided = true;
      o.box = std::make_pair(Vec3d{-1.7, -1.45, -1.2}, Vec3d{1.3, 1.5, 1.65});
      const auto r = stuffing::stuff_graded(*f, o);
      const std::string what = std::string(shape) + " double-sided row " + std::to_string(row);
      const WarpCheck n = check_warps(*f, o, r.mesh, what);
      whole += n.whole;
      warped += n.warped;
      four += n.four_warped;
      // Every background tetrahedron with its four vertices in the (snapped) box.
      stuffing::Evaluator ev(*f);
      stuffing::ProbeValues probes([&](const Vec3i& p) { return f->value(Vec3d{0.5 * o.spacing * double(p.x), 0.5 * o.spacing * double(p.y), 0.5 * o.spacing * double(p.z)}); });
      const auto tree = stuffing::GradedOctree::from_function(*f, o, probes, ev);
      const auto [lo, hi] = stuffing::snapped_box(o.box->first, o.box->second, o.origin, o.spacing);
      for (const auto& t : stuffing::background_grid(tree)) {
        bool in_box = true;
        for (const Vec3i& v : t.v)
          for (int a = 0; a < 3; ++a) in_box &= v[a] >= lo[a] && v[a] <= hi[a];
        if (!in_box || (t.kind == stuffing::BackgroundKind::BCC && t.level == 0)) continue;
        bool ok = false;
        for (const auto& g : cases::graded_classes()) {
          Match m;
          ok |= g.kind == kind_of(t.kind) && match(t.v, t.level, g, &m);
        }
        EXPECT_TRUE(ok) << what << ": " << stuffing::kind_name(t.kind) << " at level " << int(t.level);
        ++classified;
      }
    }
  EXPECT_GT(whole, 1000);
  EXPECT_GT(warped, 100);
  EXPECT_GT(classified, 10000);
  std::printf("double-sided: %lld whole graded tetrahedra, %lld warped vertices, %lld with four warped\n", (long long)whole, (long long)warped, (long long)four);
}

// Why the proven graded bounds differ from §3.5.3's: a leaf half-pyramid whose two diagonal
// base corners warp in parallel along red edges, toward the centres of the two leaf cubes
// beside its cube, while its centre stays. The cube across the base need not be a leaf, so
// the half-pyramid exists, and the real graded mesher emits it.
TEST(GradedCases, ParallelRedWarpsFlattenARealHalfPyramid) {
  const Vec3i c{1, 1, 1}, p1{0, 0, 0}, p2{2, 0, 0}, p3{2, 2, 0}, cB{1, -1, 1}, cC{3, 1, 1}, D{1, -1, 1};
  {  // Row 1 (any order): the thesis's asterisked 158.7403° is exceeded.
    const double t = stuffing::alpha_row(1).alpha_short - 1e-6;
    const auto cfg = blob({cB, cC}, {{p1, cB, t}, {p3, cC, t}});
    auto o = row_options(1, 1.0);
    o.search = stuffing::DomainSearch::Scan;
    o.graded_extra_octants = stuffing::ExtraOctants::Thesis;
    const auto fn = make_lattice_config_function(cfg, 1.0);
    const auto r = stuffing::stuff_graded(*fn, o);
    const std::array<Vec3d, 4> hp{world(c), world(p2), world(p1, D, t), world(p3, D, t)};
    const int k = find_tet(r.mesh, hp);
    ASSERT_GE(k, 0) << "the warped half-pyramid is in the mesh";
    const auto [lo, hi] = dihedral_range(r.mesh, k);
    EXPECT_GT(hi, 162.8) << "above the thesis's 158.7403";
    EXPECT_LT(hi, 162.82) << "and below our proven graded bound 162.8200";
    EXPECT_GT(lo, 8.9716);
    // certimesh's diagonal octants put a leaf across the base: the half-pyramid is gone and
    // the mesh keeps Table 3.2's bound.
    o.graded_extra_octants = stuffing::ExtraOctants::Diagonal;
    const auto safe = stuffing::stuff_graded(*fn, o);
    EXPECT_LT(find_tet(safe.mesh, hp), 0);
    EXPECT_GT(safe.stats.graded->extra_octants, r.stats.graded->extra_octants);
    for (int i = 0; i < int(safe.mesh.tets.size()); ++i) EXPECT_LE(dihedral_range(safe.mesh, i).second, 158.7403);
  }
  {  // Row 13 (ordered, α_short = 1/2): the half-pyramid becomes as flat as we like. Every
     // positive red neighbour of the targets warps too (a red cut always violates an end).
    const double t = 0.5 - 1e-7;
    const Vec3i cE{3, -1, -1}, DE{1, -1, -1};
    // p2 is a red neighbour of all three targets; it warps to the nearest, toward cE.
    std::vector<std::tuple<Vec3i, Vec3i, double>> cuts{{p1, cB, t}, {p3, cC, t}, {p2, cE, t}, {p2, cB, t + 9e-8}, {p2, cC, t + 9e-8}};
    // The other red neighbours of the three targets: cut close to them, so that they (not
    // the targets) are violated.
    for (const Vec3i& q : {cB, cC, cE})
      for (int d = 6; d < 14; ++d) {
        const Vec3i u = q + bcc::kDirections[size_t(d)];
        if (u == p1 || u == p3 || u == p2) continue;
        cuts.push_back({u, q, 0.3});
      }
    const auto cfg = blob({cB, cC, cE}, cuts);
    auto o = row_options(13, 1.0);
    o.search = stuffing::DomainSearch::Scan;
    o.graded_extra_octants = stuffing::ExtraOctants::Thesis;
    const auto r = stuffing::stuff_graded(*make_lattice_config_function(cfg, 1.0), o);
    const int k = find_tet(r.mesh, {world(c), world(p2, DE, t), world(p1, D, t), world(p3, D, t)});
    ASSERT_GE(k, 0) << "the warped half-pyramid is in the mesh";
    const auto [lo, hi] = dihedral_range(r.mesh, k);
    EXPECT_LT(lo, 0.01) << "the thesis's 7.4904° does not hold";
    EXPECT_GT(hi, 179.99);
  }
  {  // Row 13 again: the diagonal corners warp apart, and the face's angle at the centre
     // passes the thesis's daggered 147.0470°, up to our proven 153.4747°.
    const double t = 0.5 - 1e-7;
    const Vec3i cD{-1, -1, 1}, D1{-1, -1, 1}, cF{3, 3, 1}, D3{1, 1, 1};
    std::vector<std::tuple<Vec3i, Vec3i, double>> cuts{{p1, cD, t}, {p3, cF, t}};
    for (const Vec3i& q : {cD, cF})
      for (int d = 6; d < 14; ++d) {
        const Vec3i u = q + bcc::kDirections[size_t(d)];
        if (u != p1 && u != p3) cuts.push_back({u, q, 0.3});
      }
    // Nothing here makes the cube around c a leaf: give it a negative corner g away from the
    // half-pyramid, which warps toward c (its nearest cut) before anything else moves.
    const Vec3i g{2, 2, 2};
    for (int d = 0; d < 14; ++d) {
      const Vec3i u = g + bcc::kDirections[size_t(d)];
      if (u != cF) cuts.push_back({g, u, u == c ? 0.3 : 0.4});
    }
    auto o = row_options(13, 1.0);
    o.search = stuffing::DomainSearch::Scan;
    o.graded_extra_octants = stuffing::ExtraOctants::Thesis;
    const auto r = stuffing::stuff_graded(*make_lattice_config_function(blob({cD, cF, g}, cuts), 1.0), o);
    const Vec3d a = world(c), b = world(p1, D1, t), e = world(p3, D3, t);
    ASSERT_GE(find_tet(r.mesh, {a, world(p2), b, e}), 0) << "the warped half-pyramid is in the mesh";
    const double angle = plane_deg(a, b, e);
    EXPECT_GT(angle, 153.47) << "above the thesis's 147.0470";
    EXPECT_LT(angle, 153.4747);
  }
}
