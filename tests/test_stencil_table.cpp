// The stencil table: counts per sign-pattern class, orientation, conformity of diagonals,
// the rules' effect, and volume consistency for random cut positions.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/stencil_table.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

int count_sign(int p, Sign s) {
  int n = 0;
  for (int v = 0; v < 4; ++v) n += pattern_sign(p, v) == s;
  return n;
}

// Positions of refs with cut fractions t[e] (from the lower-numbered vertex).
Vec3d ref_pos(const bcc::TetOrientation& o, uint8_t r, const std::array<double, 6>& t) {
  if (!is_cut_ref(r)) return Vec3d(o.offset[r]);
  const auto [i, j] = bcc::kTetEdgeVertices[r - kCutRef0];
  return lerp(Vec3d(o.offset[i]), Vec3d(o.offset[j]), t[r - kCutRef0]);
}

}  // namespace

TEST(StencilTable, OutputCountsFollowTheSignCounts) {
  const auto& table = StencilTable::standard();
  for (int o = 0; o < 12; ++o)
    for (int p = 0; p < kPatterns; ++p) {
      const auto& e = table.entry(o, p);
      const int plus = count_sign(p, Sign::Plus), zero = count_sign(p, Sign::Zero), minus = count_sign(p, Sign::Minus);
      int expected = 0;
      if (plus == 0) expected = zero == 4 ? 1 : 0;
      else if (minus == 0) expected = 1;
      else if (plus == 3 && minus == 1) expected = 3;
      else if (plus == 2 && minus == 2) expected = 3;
      else if (plus == 2 && minus == 1) expected = 2;
      else expected = 1;
      EXPECT_EQ(e.count, expected) << "orientation " << o << " pattern " << p;
      EXPECT_EQ(e.quadruple_zero, zero == 4);
    }
}

double stencil_volume(const StencilEntry& e, int o, const std::array<double, 6>& t) {
  double vol = 0;
  for (int k = 0; k < e.count; ++k) {
    const auto& r = e.tets[k].ref;
    const auto& O = bcc::kOrientations[o];
    const double v = orient6(ref_pos(O, r[0], t), ref_pos(O, r[1], t), ref_pos(O, r[2], t), ref_pos(O, r[3], t));
    EXPECT_GT(v, 0) << "orientation " << o << " tet " << k;
    vol += v;
  }
  return vol;
}

TEST(StencilTable, InsideAndOutsideStencilsTileTheTetrahedron) {
  // For random cut positions every output tetrahedron is positively oriented, and the
  // stencil of a pattern and that of its sign swap (the exterior, double-sided) fill the
  // BCC tetrahedron exactly: no gap, no overlap, the same cut surface on both sides.
  const auto& table = StencilTable::standard();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.02, 0.98);
  for (int trial = 0; trial < 20; ++trial)
    for (int o = 0; o < 12; ++o)
      for (int p = 0; p < kPatterns; ++p) {
        if (count_sign(p, Sign::Zero) == 4) continue;
        std::array<double, 6> t;
        for (auto& x : t) x = u(rng);
        const auto& off = bcc::kOrientations[o].offset;
        const double whole = orient6(Vec3d(off[0]), Vec3d(off[1]), Vec3d(off[2]), Vec3d(off[3]));
        const double in = stencil_volume(table.entry(o, p), o, t), out = stencil_volume(table.entry(o, swapped_pattern(p)), o, t);
        EXPECT_NEAR(in + out, whole, 1e-12) << "orientation " << o << " pattern " << p;
      }
}

TEST(StencilTable, NeighbouringTetrahedraSplitSharedFacesAlike) {
  // Every BCC face is shared by two tetrahedra (of different orientations or anchors).
  // For every sign assignment of the face's three vertices, the triangles each side puts
  // on that face must be the same: that is what makes the mesh conforming.
  const auto& table = StencilTable::standard();
  int checked = 0;
  // Anchor A at origin, neighbour anchors at ±2 on each axis: every face of the origin's
  // 12 tetrahedra is also a face of one of those anchors' tetrahedra.
  std::vector<Vec3i> anchors{{0, 0, 0}};
  for (int a = 0; a < 3; ++a)
    for (int s : {-2, 2}) {
      Vec3i v{0, 0, 0};
      v[a] = s;
      anchors.push_back(v);
    }
  for (int x = -2; x <= 2; x += 2)
    for (int y = -2; y <= 2; y += 2)
      for (int z = -2; z <= 2; z += 2) anchors.push_back({x, y, z});
  // Collect per face (sorted vertex triple) the tetrahedra (anchor, orientation) that own it.
  struct Owner {
    Vec3i anchor;
    int o;
  };
  const auto less = [](const Vec3i& a, const Vec3i& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
  std::map<std::vector<int64_t>, std::vector<Owner>> faces;
  for (const auto& A : anchors)
    for (int o = 0; o < 12; ++o)
      for (const auto& f : kTetFaces) {
        std::array<Vec3i, 3> v{A + bcc::kOrientations[o].offset[f[0]], A + bcc::kOrientations[o].offset[f[1]], A + bcc::kOrientations[o].offset[f[2]]};
        std::sort(v.begin(), v.end(), less);
        std::vector<int64_t> k;
        for (const auto& p : v) k.insert(k.end(), {p.x, p.y, p.z});
        auto& list = faces[k];
        bool dup = false;
        for (const auto& ow : list) dup |= ow.anchor == A && ow.o == o;
        if (!dup) list.push_back({A, o});
      }
  for (const auto& [k, list] : faces) {
    if (list.size() != 2) continue;
    const Vec3i F[3] = {{k[0], k[1], k[2]}, {k[3], k[4], k[5]}, {k[6], k[7], k[8]}};
    for (int signs = 0; signs < 27; ++signs) {
      std::vector<std::vector<std::array<int64_t, 6>>> per_side;
      for (const auto& ow : list) {
        // Signs on the owner's 4 vertices: face vertices as given, the 4th vertex −.
        Sign s[4];
        int idx[3];
        for (int vtx = 0; vtx < 4; ++vtx) {
          const Vec3i P = ow.anchor + bcc::kOrientations[ow.o].offset[vtx];
          s[vtx] = Sign::Minus;
          for (int q = 0; q < 3; ++q)
            if (P == F[q]) {
              int c = signs;
              for (int r = 0; r < q; ++r) c /= 3;
              s[vtx] = Sign(c % 3 - 1);
              idx[q] = vtx;
            }
        }
        (void)idx;
        const auto& e = table.entry(ow.o, pattern_of(s[0], s[1], s[2], s[3]));
        if (e.quadruple_zero) continue;
        // Triangles of output tets lying in the face plane: all 3 refs on the face.
        std::vector<std::array<int64_t, 6>> tris;
        for (int t = 0; t < e.count; ++t)
          for (const auto& fv : kTetFaces) {
            std::array<int64_t, 6> tri{};
            bool on_face = true;
            std::vector<std::pair<int64_t, int64_t>> codes;
            for (int q = 0; q < 3; ++q) {
              const uint8_t r = e.tets[t].ref[fv[q]];
              Vec3i a2, b2;  // ref as the doubled midpoint code (2·vertex, or sum of edge ends)
              if (!is_cut_ref(r)) {
                a2 = ow.anchor + bcc::kOrientations[ow.o].offset[r];
                b2 = a2;
              } else {
                const auto [i, j] = bcc::kTetEdgeVertices[r - kCutRef0];
                a2 = ow.anchor + bcc::kOrientations[ow.o].offset[i];
                b2 = ow.anchor + bcc::kOrientations[ow.o].offset[j];
              }
              bool a_on = false, b_on = false;
              for (const auto& P : F) a_on |= P == a2, b_on |= P == b2;
              on_face &= a_on && b_on;
              const Vec3i m = a2 + b2;
              codes.push_back({(m.x * 1000 + m.y) * 1000 + m.z, 0});
            }
            if (!on_face) continue;
            std::sort(codes.begin(), codes.end());
            for (int q = 0; q < 3; ++q) tri[q] = codes[q].first;
            tris.push_back(tri);
          }
        std::sort(tris.begin(), tris.end());
        per_side.push_back(tris);
      }
      if (per_side.size() == 2) {
        EXPECT_EQ(per_side[0], per_side[1]) << "face signs code " << signs;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(StencilTable, RulesChangeTheTableAndTheFingerprint) {
  const auto& std_table = StencilTable::standard();
  const StencilTable flipped_parity({true, false}), flipped_truncated({false, true});
  EXPECT_NE(std_table.fingerprint(), flipped_parity.fingerprint());
  EXPECT_NE(std_table.fingerprint(), flipped_truncated.fingerprint());
  EXPECT_EQ(std_table.fingerprint(), StencilTable().fingerprint());  // deterministic
  // The flips change exactly the patterns with quadrilaterals: ++−, ++−− and +++−.
  int changed = 0;
  for (int o = 0; o < 12; ++o)
    for (int p = 0; p < kPatterns; ++p) {
      const auto& a = std_table.entry(o, p);
      const auto& b = flipped_parity.entry(o, p);
      bool same = a.count == b.count;
      for (int t = 0; same && t < a.count; ++t) same = a.tets[t].ref == b.tets[t].ref;
      changed += !same;
      if (count_sign(p, Sign::Plus) < 2 || count_sign(p, Sign::Minus) == 0) {
        EXPECT_TRUE(same) << o << " " << p;
      }
    }
  EXPECT_GT(changed, 0);
}

TEST(StencilTable, SwappedPatternIsAnInvolution) {
  for (int p = 0; p < kPatterns; ++p) {
    EXPECT_EQ(swapped_pattern(swapped_pattern(p)), p);
    for (int v = 0; v < 4; ++v) EXPECT_EQ(int(pattern_sign(swapped_pattern(p), v)), -int(pattern_sign(p, v)));
  }
}
