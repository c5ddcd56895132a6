// Surface-graded background patches and their uncut schemes (cases/surface_patches.*): the
// patches are conforming tetrahedralizations (every inner face shared by exactly two
// tetrahedra), red children are half-size BCC tetrahedra, the uncut schemes round-trip
// through JSON and equal the committed ones in cases/schemes/.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cases/surface_patches.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/stencil_table.hpp"

using namespace certimesh;

namespace {

using Face = std::array<std::array<int64_t, 3>, 3>;

// Faces with every vertex strictly inside the box [lo + margin, hi − margin] must be shared
// by exactly two tetrahedra, and no face by more than two; returns the number checked.
int check_conforming(const cases::Patch& p, int64_t margin) {
  std::map<Face, int> count;
  for (const auto& t : p.tets) {
    EXPECT_NE(orient6(t.v[0], t.v[1], t.v[2], t.v[3]), 0) << "flat tetrahedron";
    for (const auto& f : kTetFaces) {
      Face k;
      for (int i = 0; i < 3; ++i) k[size_t(i)] = {t.v[f[i]].x, t.v[f[i]].y, t.v[f[i]].z};
      std::sort(k.begin(), k.end());
      ++count[k];
    }
  }
  int inner = 0;
  for (const auto& [f, n] : count) {
    EXPECT_LE(n, 2);
    bool in = true;
    for (const auto& v : f)
      for (int a = 0; a < 3; ++a) in &= v[size_t(a)] > p.core_lo[a] - margin && v[size_t(a)] < p.core_hi[a] + margin;
    if (in) {
      ++inner;
      EXPECT_EQ(n, 2) << "a hanging face at (" << f[0][0] << "," << f[0][1] << "," << f[0][2] << ")";
    }
  }
  return inner;
}

std::array<int64_t, 6> sorted_edge_lengths2(const std::array<Vec3i, 4>& t) {
  std::array<int64_t, 6> l{};
  for (int e = 0; e < 6; ++e) {
    const Vec3i d = t[kTetEdges[e][1]] - t[kTetEdges[e][0]];
    l[size_t(e)] = d.x * d.x + d.y * d.y + d.z * d.z;
  }
  std::sort(l.begin(), l.end());
  return l;
}

std::string committed(const std::string& name) {
  std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(SurfacePatches, OctreeTransitionIsConformingAndHasTheTransitionClasses) {
  const auto p = cases::octree_transition_patch();
  EXPECT_GT(check_conforming(p, 2), 100);
  std::set<std::string> kinds;
  for (const auto& t : p.tets) kinds.insert(t.kind);
  for (const char* k : {"BCC L0", "half-pyramid L0", "quadrisected L1", "bisected L1", "BCC L1"}) EXPECT_TRUE(kinds.count(k)) << k;
}

TEST(SurfacePatches, RedGreenIsConformingWithHalfSizeBccChildren) {
  const auto p = cases::red_green_patch();
  EXPECT_GT(check_conforming(p, 2), 100);
  const std::array<int64_t, 6> leaf_bcc{3, 3, 3, 3, 4, 4}, coarse_bcc{12, 12, 12, 12, 16, 16};
  int red = 0, green = 0;
  for (const auto& t : p.tets) {
    if (t.kind == "red BCC L0") {
      ++red;
      EXPECT_EQ(sorted_edge_lengths2(t.v), leaf_bcc);
    } else if (t.kind == "BCC L1") {
      EXPECT_EQ(sorted_edge_lengths2(t.v), coarse_bcc);
    } else {
      ++green;
    }
  }
  EXPECT_GT(red, 0);
  EXPECT_GT(green, 0);
}

TEST(SurfacePatches, UncutSchemesRoundTripAndEqualTheCommittedOnes) {
  struct Committed {
    cases::Patch patch;
    cases::WarpLimit limit;
    const char* file;
  };
  for (const auto& [patch, limit, file] : {Committed{cases::octree_transition_patch(), cases::WarpLimit::Full, "octree-transition-uncut.json"},
                                           Committed{cases::red_green_patch(), cases::WarpLimit::Full, "red-green-uncut.json"},
                                           Committed{cases::red_green_patch(), cases::WarpLimit::LocalSize, "red-green-local-size-uncut.json"}}) {
    SCOPED_TRACE(file);
    const auto s = cases::uncut_scheme(patch, "x", limit);
    EXPECT_FALSE(s.has_stuffed);
    EXPECT_FALSE(s.whole.empty());
    const auto back = cases::parse_scheme(cases::scheme_json(s).dump(), "round trip");
    ASSERT_EQ(back.whole.size(), s.whole.size());
    for (size_t i = 0; i < s.whole.size(); ++i) {
      EXPECT_EQ(back.whole[i].v, s.whole[i].v);
      EXPECT_EQ(back.whole[i].warps, s.whole[i].warps);
    }
    const auto c = cases::parse_scheme(committed(file), file);
    ASSERT_EQ(c.whole.size(), s.whole.size()) << "regenerate with certimesh prove scheme --derive ... --write-scheme";
    for (size_t i = 0; i < s.whole.size(); ++i) {
      EXPECT_EQ(c.whole[i].tag, s.whole[i].tag);
      EXPECT_EQ(c.whole[i].v, s.whole[i].v);
      EXPECT_EQ(c.whole[i].warps, s.whole[i].warps);
    }
  }
}

// Every warp of the uncut scheme is a grid edge at the vertex that leaves its tetrahedron.
TEST(SurfacePatches, UncutWarpsAreGridEdgesLeavingTheTetrahedron) {
  const auto p = cases::octree_transition_patch();
  std::set<std::pair<std::array<int64_t, 3>, std::array<int64_t, 3>>> edges;
  for (const auto& t : p.tets)
    for (const auto& e : kTetEdges) {
      const Vec3i a = t.v[e[0]], b = t.v[e[1]];
      edges.insert({{a.x, a.y, a.z}, {b.x, b.y, b.z}});
      edges.insert({{b.x, b.y, b.z}, {a.x, a.y, a.z}});
    }
  const auto s = cases::uncut_scheme(p, "x");
  bool long_warp = false;
  for (const auto& w : s.whole)
    for (int k = 0; k < 4; ++k)
      for (const auto& wp : w.warps[k]) {
        const Vec3i u = w.v[k] + wp.D;
        EXPECT_TRUE(edges.count({{w.v[k].x, w.v[k].y, w.v[k].z}, {u.x, u.y, u.z}})) << w.tag;
        for (int j = 0; j < 4; ++j) EXPECT_NE(u, w.v[j]) << w.tag;
        long_warp |= wp.leaf_direction < 0;
      }
  EXPECT_TRUE(long_warp) << "a transition patch has vertices on larger neighbours' edges";
}

// Our own design (cases::kuhn_bisection_patch): conforming, every tetrahedron in the
// Sommerville cycle K → C → B, both sides of the transition present.
TEST(SurfacePatches, KuhnBisectionIsConformingAndStaysInTheSommervilleCycle) {
  for (int start = 0; start <= 2; ++start) {
    SCOPED_TRACE(start);
    const auto p = cases::kuhn_bisection_patch(3, start);
    EXPECT_GT(check_conforming(p, 8), 1000);
    int64_t volume = 0;
    std::set<char> classes;
    std::set<int64_t> sizes;
    for (const auto& t : p.tets) {
      volume += orient6(t.v[0], t.v[1], t.v[2], t.v[3]);
      classes.insert(t.kind[0]);
      sizes.insert(sorted_edge_lengths2(t.v)[0]);
    }
    // 3 × 3 tiles of 8 × 8 × 48, six times the volume in orient6 units.
    EXPECT_EQ(volume, int64_t(9) * 8 * 8 * 48 * 6);
    EXPECT_EQ(classes, (std::set<char>{'B', 'C', 'K'}));
    EXPECT_GE(sizes.size(), 3u);  // coarse, fine and the generations between
  }
}

// The warp limits (cases::WarpLimit): level-scaled and local-size give long edges an
// alpha_scale < 1 and keep the leaf BCC edges whole; forbid drops the long warps; none changes
// the classes' tetrahedra, and the schemes round-trip through format 2.
TEST(SurfacePatches, WarpLimitsScaleOrDropLongWarpsOnly) {
  const auto p = cases::red_green_patch();
  const auto full = cases::uncut_scheme(p, "x");
  for (auto limit : {cases::WarpLimit::LevelScaled, cases::WarpLimit::LocalSize, cases::WarpLimit::Forbid}) {
    const auto s = cases::uncut_scheme(p, "x", limit);
    size_t warps = 0, full_warps = 0;
    bool scaled = false;
    for (const auto& w : s.whole)
      for (int k = 0; k < 4; ++k) {
        warps += w.warps[k].size();
        for (const auto& wp : w.warps[k]) {
          EXPECT_LE(wp.scale_num, wp.scale_den);
          scaled |= wp.scaled();
          // A leaf BCC black edge is never shortened (the local size is the black length).
          if (wp.D.x * wp.D.x + wp.D.y * wp.D.y + wp.D.z * wp.D.z <= 4) {
            EXPECT_FALSE(wp.scaled()) << w.tag;
          }
        }
      }
    for (const auto& w : full.whole)
      for (int k = 0; k < 4; ++k) full_warps += w.warps[k].size();
    EXPECT_EQ(s.whole.size(), full.whole.size());
    if (limit == cases::WarpLimit::Forbid) {
      EXPECT_LT(warps, full_warps);
      EXPECT_FALSE(scaled);
    } else {
      EXPECT_TRUE(scaled);
      const auto j = cases::scheme_json(s);
      EXPECT_EQ(j["format"], "certimesh-scheme/2");
      const auto back = cases::parse_scheme(j.dump(), "round trip");
      ASSERT_EQ(back.whole.size(), s.whole.size());
      for (size_t i = 0; i < s.whole.size(); ++i) {
        EXPECT_EQ(back.whole[i].v, s.whole[i].v);
        EXPECT_EQ(back.whole[i].warps, s.whole[i].warps);
      }
    }
  }
}

// The cut schemes of the three grid families (cases::cut_scheme): a stuffed part (the BCC
// Parity-Rule table) exactly where the grid's uniform region is BCC — not on the Kuhn grid,
// whose uniform classes are in the patch — and every class cut, every cut pattern with at
// least one triangulation (longer-cut-edge rule).
TEST(SurfacePatches, EveryGridFamilyHasACutPart) {
  for (const auto& p : {cases::octree_transition_patch(), cases::red_green_patch(), cases::kuhn_bisection_patch(3, 0)}) {
    SCOPED_TRACE(p.name);
    const auto s = cases::cut_scheme(p, "x", cases::WarpLimit::LocalSize, cases::DiagonalRule::LongerCutEdge, true);
    EXPECT_EQ(s.has_stuffed, p.name != "kuhn-bisection-g3-s0");
    EXPECT_EQ(s.whole.size(), cases::uncut_scheme(p, "x", cases::WarpLimit::LocalSize).whole.size());
    for (const auto& w : s.whole) {
      ASSERT_TRUE(w.cut) << w.tag;
      ASSERT_EQ(w.stencils.size(), cases::cut_patterns().size()) << w.tag;
      for (const auto& st : w.stencils) EXPECT_FALSE(st.triangulations.empty()) << w.tag << " pattern " << st.pattern;
      for (const auto& e : w.edges) EXPECT_TRUE(e.clamp) << w.tag;
    }
    const auto back = cases::parse_scheme(cases::scheme_json(s).dump(), "round trip");
    EXPECT_EQ(back.has_stuffed, s.has_stuffed);
    EXPECT_EQ(back.whole.size(), s.whole.size());
  }
}

// Each committed full scheme is its family's derived local-size scheme with clamped edges
// whose stencils the search thinned: same classes, thresholds and warps; every kept
// triangulation one the longer-cut-edge rule allows; every diagonal group kept; and for every
// pattern each tie-break of the tie faces by a vertex order (the mesher's) has a triangulation.
TEST(SurfacePatches, CommittedCutSchemesAreTheDerivedOnesWithSearchedStencils) {
  struct Committed {
    cases::Patch patch;
    const char* file;
  };
  for (const auto& [patch, file] :
       {Committed{cases::red_green_patch(), "red-green-local-size-cut.json"}, Committed{cases::octree_transition_patch(), "octree-transition-cut.json"},
        Committed{cases::kuhn_bisection_patch(3, 0), "kuhn-bisection-cut.json"}, Committed{cases::kuhn_bisection_patch(3, 3), "surface-graded.json"}}) {
    SCOPED_TRACE(file);
    const auto d = cases::cut_scheme(patch, "x", cases::WarpLimit::LocalSize, cases::DiagonalRule::LongerCutEdge, true);
    const auto c = cases::parse_scheme(committed(file), file);
    EXPECT_EQ(c.format, 3);
    EXPECT_EQ(c.has_stuffed, patch.uniform_bcc);
    ASSERT_EQ(c.whole.size(), d.whole.size());
    const auto canon = [](const cases::StencilTets& t) {  // the set of each tetrahedron's refs
      std::multiset<int> m;
      for (const auto& x : t) m.insert(1 << x[0] | 1 << x[1] | 1 << x[2] | 1 << x[3]);
      return m;
    };
    for (size_t i = 0; i < d.whole.size(); ++i) {
      const auto &cw = c.whole[i], &dw = d.whole[i];
      SCOPED_TRACE(dw.tag);
      EXPECT_EQ(cw.tag, dw.tag);
      EXPECT_EQ(cw.v, dw.v);
      EXPECT_EQ(cw.warps, dw.warps);
      EXPECT_EQ(cw.edges, dw.edges);
      ASSERT_TRUE(cw.cut);
      ASSERT_EQ(cw.stencils.size(), dw.stencils.size());
      for (size_t k = 0; k < dw.stencils.size(); ++k) {
        EXPECT_EQ(cw.stencils[k].pattern, dw.stencils[k].pattern);
        const auto group = [](int pattern, const cases::StencilTets& t) {
          const auto d = cases::face_diagonals(pattern, t);
          return std::string(d.begin(), d.end());
        };
        std::set<std::string> groups_derived, groups_kept;
        for (const auto& t : dw.stencils[k].triangulations) groups_derived.insert(group(dw.stencils[k].pattern, t));
        for (const auto& t : cw.stencils[k].triangulations) {
          groups_kept.insert(group(cw.stencils[k].pattern, t));
          bool allowed = false;
          for (const auto& u : dw.stencils[k].triangulations) allowed |= canon(u) == canon(t);
          EXPECT_TRUE(allowed) << "pattern " << cw.stencils[k].pattern;
        }
        EXPECT_EQ(groups_kept, groups_derived) << "pattern " << cw.stencils[k].pattern;
        // Tie faces: (+, +, −) faces whose two cut edges are equally long; the mesher breaks
        // those ties by a global vertex order (the lexicographic order of lattice points), so
        // for every order of the class's vertices some kept triangulation takes, on each tie
        // face, the diagonal from the face's earlier + vertex. (Not every combination: a prism
        // +++− with three tie faces has two cyclic ones, which no triangulation without a
        // Steiner point takes and no vertex order gives.)
        const int pattern = dw.stencils[k].pattern;
        const auto quads = cases::quadrilateral_faces(pattern);
        std::vector<bool> tie;
        for (const auto& q : quads) {
          const Vec3i a = dw.v[size_t(q[0])] - dw.v[size_t(q[2])], b = dw.v[size_t(q[1])] - dw.v[size_t(q[2])];
          tie.push_back(a.x * a.x + a.y * a.y + a.z * a.z == b.x * b.x + b.y * b.y + b.z * b.z);
        }
        std::array<int, 4> order{0, 1, 2, 3};
        do {
          std::array<int, 4> rank{};
          for (int r = 0; r < 4; ++r) rank[size_t(order[size_t(r)])] = r;
          bool found = false;
          for (const auto& t : cw.stencils[k].triangulations) {
            const auto diag = cases::face_diagonals(pattern, t);
            bool agrees = true;
            for (size_t f = 0; f < quads.size(); ++f)
              if (tie[f]) agrees &= diag[f] == (rank[size_t(quads[f][0])] < rank[size_t(quads[f][1])] ? quads[f][0] : quads[f][1]);
            found |= agrees;
          }
          EXPECT_TRUE(found) << "pattern " << pattern << ", vertex order " << order[0] << order[1] << order[2] << order[3];
        } while (std::next_permutation(order.begin(), order.end()));
      }
    }
  }
}
