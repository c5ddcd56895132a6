// The graded background grid (thesis Fig. 3.23) on random weakly balanced octrees: an exact
// conforming tiling of the roots' region, every tetrahedron once, of the four kinds of
// Table 3.3; a full octree gives BCC tetrahedra away from the boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "geometry/bcc_lattice.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/graded_background.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

int64_t floor_div(int64_t v, int64_t w) { return v >= 0 ? v / w : -((-v + w - 1) / w); }

// Table 3.3's dihedral angles, sorted.
std::array<double, 6> table33(BackgroundKind k) {
  switch (k) {
    case BackgroundKind::BCC: return {60, 60, 60, 60, 90, 90};
    case BackgroundKind::Bisected: return {45, 60, 60, 90, 90, 90};
    case BackgroundKind::Quadrisected: return {45, 45, 60, 90, 90, 90};
    case BackgroundKind::HalfPyramid: return {45, 45, 60, 60, 90, 120};
  }
  return {};
}

Vec3d dbl(const Vec3i& p) { return {double(p.x), double(p.y), double(p.z)}; }

// Is the point 6·q (integer, in sixths of doubled units) inside a root octant?
bool in_roots(const GradedOctree& t, const Vec3i& six_q) {
  const int64_t W6 = 6 * GradedOctree::width(t.top_level());
  return t.has(t.top_level(), {floor_div(six_q.x, W6), floor_div(six_q.y, W6), floor_div(six_q.z, W6)});
}

struct TilingReport {
  int64_t tets = 0;
  std::array<int64_t, 4> kinds{};
};

// All the properties of a background grid that the tests demand.
TilingReport check_tiling(const GradedOctree& t, const std::vector<BackgroundTet>& bg) {
  TilingReport r;
  r.tets = int64_t(bg.size());
  // Exact volume: Σ orient6 = 6 · (#roots) · W³.
  const int64_t W = GradedOctree::width(t.top_level());
  int64_t vol6 = 0;
  std::map<std::array<Vec3i, 3>, int, bool (*)(const std::array<Vec3i, 3>&, const std::array<Vec3i, 3>&)> faces(
      [](const std::array<Vec3i, 3>& a, const std::array<Vec3i, 3>& b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), zyx_less);
      });
  std::vector<std::array<Vec3i, 4>> keys;
  for (const auto& tet : bg) {
    const int64_t o = orient6(tet.v[0], tet.v[1], tet.v[2], tet.v[3]);
    EXPECT_GT(o, 0) << "not positively oriented";
    vol6 += o;
    ++r.kinds[size_t(tet.kind)];
    // Table 3.3 dihedral angles.
    std::array<double, 6> ang;
    std::array<Vec3d, 4> p{dbl(tet.v[0]), dbl(tet.v[1]), dbl(tet.v[2]), dbl(tet.v[3])};
    for (int e = 0; e < 6; ++e) ang[size_t(e)] = dihedral_deg(p[kTetEdges[e][0]], p[kTetEdges[e][1]], p[kTetEdges[e][2]], p[kTetEdges[e][3]]);
    std::sort(ang.begin(), ang.end());
    const auto want = table33(tet.kind);
    for (int e = 0; e < 6; ++e) EXPECT_NEAR(ang[size_t(e)], want[size_t(e)], 1e-9) << kind_name(tet.kind);
    // Edge lengths scale with the creating octant's level: the longest edge is at most the
    // octant's width (BCC: the black edge) and at least half of it.
    double longest = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) longest = std::max(longest, std::sqrt(dot(p[j] - p[i], p[j] - p[i])));
    const double w = double(GradedOctree::width(tet.level));
    EXPECT_LE(longest, w * 1.5 + 1e-9);
    EXPECT_GE(longest, 0.5 * w - 1e-9);
    std::array<Vec3i, 4> k = tet.v;
    std::sort(k.begin(), k.end(), zyx_less);
    keys.push_back(k);
    for (int f = 0; f < 4; ++f) {
      std::array<Vec3i, 3> fk;
      int n = 0;
      for (int i = 0; i < 4; ++i)
        if (i != f) fk[size_t(n++)] = k[size_t(i)];
      ++faces[fk];
    }
  }
  EXPECT_EQ(vol6, 6 * int64_t(t.level(t.top_level()).size()) * W * W * W) << "the tetrahedra do not fill the roots exactly";
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), zyx_less); });
  EXPECT_TRUE(std::adjacent_find(keys.begin(), keys.end()) == keys.end()) << "a tetrahedron created twice";
  // Conforming: every face has exactly two tetrahedra, or one and lies on the boundary of
  // the roots' region (just outside its centroid is outside every root).
  for (const auto& [fk, n] : faces) {
    EXPECT_LE(n, 2);
    if (n != 1) continue;
    const Vec3i s = fk[0] + fk[1] + fk[2];  // 3 × centroid
    bool on_boundary = false;
    for (int a = 0; a < 3; ++a) {
      if (fk[0][a] != fk[1][a] || fk[1][a] != fk[2][a]) continue;
      Vec3i lo = 2 * s, hi = 2 * s;  // 6 × centroid, nudged by 1/6 along the normal
      lo[a] -= 1;
      hi[a] += 1;
      on_boundary = in_roots(t, lo) != in_roots(t, hi);
    }
    EXPECT_TRUE(on_boundary) << "a face with one tetrahedron inside the region (hanging vertex) at 3×centroid " << s.x << "," << s.y << "," << s.z;
  }
  return r;
}

// The Weak Balance Condition, checked geometrically: no octant meets the open interior of
// an octree edge shorter than half its width without having every child that meets it.
void check_weak_balance(const GradedOctree& t) {
  for (int l = 0; l <= t.top_level(); ++l)
    for (const Vec3i& q : t.level(l)) {
      const Vec3i P = GradedOctree::min_corner(l, q);
      const int64_t w = GradedOctree::width(l);
      for (int a = 0; a < 3; ++a)
        for (int s = 0; s < 4; ++s) {
          Vec3i e0 = P;
          e0[(a + 1) % 3] += (s & 1) * w;
          e0[(a + 2) % 3] += (s >> 1) * w;
          // Open segment e0 + (0, w) e_a meets closed box [lo, hi]?
          const auto meets = [&](const Vec3i& lo, const Vec3i& hi) {
            for (int b = 0; b < 3; ++b) {
              if (b == a) {
                if (!(e0[b] < hi[b] && e0[b] + w > lo[b])) return false;
              } else if (e0[b] < lo[b] || e0[b] > hi[b]) {
                return false;
              }
            }
            return true;
          };
          for (int L = l + 2; L <= t.top_level(); ++L)
            for (const Vec3i& o : t.level(L)) {
              const int64_t W = GradedOctree::width(L);
              const Vec3i lo = GradedOctree::min_corner(L, o);
              if (!meets(lo, lo + Vec3i{W, W, W})) continue;
              for (int c = 0; c < 8; ++c) {
                const Vec3i child = 2 * o + Vec3i{c & 1, (c >> 1) & 1, c >> 2};
                const Vec3i clo = GradedOctree::min_corner(L - 1, child);
                if (meets(clo, clo + Vec3i{W / 2, W / 2, W / 2})) {
                  EXPECT_TRUE(t.has(L - 1, child)) << "level " << L - 1;
                }
              }
            }
        }
    }
}

}  // namespace

TEST(GradedBackground, RandomOctreesTileTheirRootsConformingly) {
  std::mt19937_64 rng(2007);
  std::array<int64_t, 4> seen{};
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + int(rng() % 12);
    const int span = trial < 30 ? 8 : 16;
    std::vector<Vec3i> leaves;
    for (int i = 0; i < n; ++i) leaves.push_back({int64_t(rng() % span) - span / 2, int64_t(rng() % span), int64_t(rng() % span) - 3});
    const GradedOctree t(leaves);
    SCOPED_TRACE("trial " + std::to_string(trial));
    check_weak_balance(t);
    const auto bg = background_grid(t);
    const auto r = check_tiling(t, bg);
    for (int k = 0; k < 4; ++k) seen[size_t(k)] += r.kinds[size_t(k)];
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(seen[size_t(k)], 0) << "kind " << kind_name(BackgroundKind(k)) << " never occurred";
}

TEST(GradedBackground, MaxLevelOctreesTileTheirRootsConformingly) {
  std::mt19937_64 rng(2014);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Vec3i> leaves;
    for (int i = 0; i < 1 + int(rng() % 6); ++i) leaves.push_back({int64_t(rng() % 24), int64_t(rng() % 24) - 12, int64_t(rng() % 24)});
    OctreeOptions o;
    o.max_level = 1 + int(rng() % 3);
    const GradedOctree t(leaves, o);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", max level " + std::to_string(o.max_level));
    check_weak_balance(t);
    const auto bg = background_grid(t);
    check_tiling(t, bg);
    for (const auto& tet : bg) EXPECT_LE(tet.level, o.max_level);
  }
}

TEST(GradedBackground, GradedOctreesKeepWeakBalanceAndTileTheirRootsConformingly) {
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Vec3i> leaves;
    for (int i = 0; i < 1 + int(rng() % 6); ++i) leaves.push_back({int64_t(rng() % 28), int64_t(rng() % 28) - 14, int64_t(rng() % 28)});
    OctreeOptions o;
    o.grading_layers = 1 + int(rng() % 3);
    if (trial % 3 == 0) o.max_level = 3;
    const GradedOctree t(leaves, o);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", layers " + std::to_string(o.grading_layers));
    check_weak_balance(t);
    check_tiling(t, background_grid(t));
  }
}

TEST(GradedBackground, WithoutWeakBalanceTheTilingBreaks) {
  // The condition is needed: leaves 0 and (8,0,0) without balance leave a level-3 octant
  // beside a leaf, and the grid has hanging vertices (faces with one tetrahedron inside).
  OctreeOptions raw;
  raw.weak_balance = false;
  const GradedOctree t(std::vector<Vec3i>{{0, 0, 0}, {8, 0, 0}}, raw);
  const auto bg = background_grid(t);
  std::map<std::array<int64_t, 9>, int> faces;
  for (const auto& tet : bg)
    for (int f = 0; f < 4; ++f) {
      std::array<Vec3i, 3> k;
      int n = 0;
      for (int i = 0; i < 4; ++i)
        if (i != f) k[size_t(n++)] = tet.v[size_t(i)];
      std::sort(k.begin(), k.end(), zyx_less);
      ++faces[{k[0].x, k[0].y, k[0].z, k[1].x, k[1].y, k[1].z, k[2].x, k[2].y, k[2].z}];
    }
  // Faces on the plane x = 16 between the two roots: with balance they pair up; without, some do not.
  int unmatched_inside = 0;
  for (const auto& [k, n] : faces)
    if (n == 1 && k[0] == 16 && k[3] == 16 && k[6] == 16) ++unmatched_inside;
  EXPECT_GT(unmatched_inside, 0);
}

TEST(GradedBackground, AFullOctreeIsBCCAwayFromTheBoundary) {
  std::vector<Vec3i> leaves;
  for (int k = 0; k < 64; ++k) leaves.push_back({k & 3, (k >> 2) & 3, k >> 4});
  const GradedOctree t(leaves);
  const auto bg = background_grid(t);
  const auto r = check_tiling(t, bg);
  // 4 BCC tetrahedra per interior leaf face (3·4·4·3 faces), 2 half-pyramids per boundary
  // leaf face (6·16), nothing else.
  EXPECT_EQ(r.kinds[size_t(BackgroundKind::BCC)], 4 * 3 * 4 * 4 * 3);
  EXPECT_EQ(r.kinds[size_t(BackgroundKind::HalfPyramid)], 2 * 6 * 16);
  EXPECT_EQ(r.kinds[size_t(BackgroundKind::Bisected)] + r.kinds[size_t(BackgroundKind::Quadrisected)], 0);
  for (const auto& tet : bg) {
    if (tet.kind == BackgroundKind::BCC) {
      EXPECT_EQ(tet.level, 0);
      continue;
    }
    bool touches = false;
    for (const Vec3i& v : tet.v)
      for (int a = 0; a < 3; ++a) touches |= v[a] == 0 || v[a] == 8;
    EXPECT_TRUE(touches);
  }
}

TEST(GradedBackground, KindNames) {
  EXPECT_EQ(kind_name(BackgroundKind::BCC), "BCC");
  EXPECT_EQ(kind_name(BackgroundKind::Bisected), "bisected");
  EXPECT_EQ(kind_name(BackgroundKind::Quadrisected), "quadrisected");
  EXPECT_EQ(kind_name(BackgroundKind::HalfPyramid), "half-pyramid");
}

TEST(GradedBackground, EveryBccTetrahedronHasTheRoleItsCodeSays) {
  // The stencil pass reads a BCC tetrahedron's orientation and vertex order off its role
  // code (bcc_role): in that order its vertices must be an octant corner (the anchor) plus
  // the orientation's offsets scaled to the octant, and every other kind has no code.
  std::mt19937_64 rng(2027);
  int64_t checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec3i> leaves;
    for (int i = 0; i < 1 + int(rng() % 10); ++i) leaves.push_back({int64_t(rng() % 16) - 8, int64_t(rng() % 16), int64_t(rng() % 16) - 3});
    const GradedOctree t(leaves);
    const BackgroundGrid g = graded_background(t);
    ASSERT_EQ(g.bcc_roles.size(), g.tets.size());
    for (size_t k = 0; k < g.tets.size(); ++k) {
      if (g.kinds[k] != BackgroundKind::BCC) {
        EXPECT_EQ(g.bcc_roles[k], kNotBcc);
        continue;
      }
      const BccRole& r = bcc_role(g.bcc_roles[k]);
      std::array<Vec3i, 4> v;
      for (int i = 0; i < 4; ++i) v[size_t(i)] = g.vertices[size_t(g.tets[k][size_t(r.order[size_t(i)])])];
      const int64_t s = GradedOctree::width(g.levels[k]) / 2;
      const auto& off = bcc::kOrientations[size_t(r.orientation)].offset;
      for (int i = 0; i < 4; ++i) EXPECT_EQ(v[size_t(i)] - v[0], s * off[size_t(i)]) << "tetrahedron " << k << ", vertex " << i;
      for (int a = 0; a < 3; ++a) EXPECT_EQ(((v[0][a] % (2 * s)) + 2 * s) % (2 * s), 0) << "the anchor is not an octant corner";
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}
