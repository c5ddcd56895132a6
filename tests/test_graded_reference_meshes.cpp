// The graded mesher's output is pinned: digests of meshes made by the graded mesher as it
// was before its data structures were reworked for speed (issue 14, commit 7091392), for
// several shapes, rows, both warping orders, every extra-octant rule and a zero-rich box,
// at one and two threads. A speed change must reproduce them exactly.
//
// Two digests per mesh (FNV-1a over 64-bit words):
//   exact      the vertex coordinates' bits in output order, the tetrahedra and boundary
//              triangles as index lists in output order: the output file itself;
//   canonical  the tetrahedra in world coordinates, each as its sorted four vertices plus
//              the parity of the sort (its orientation), sorted: the same tetrahedra in any
//              order and numbering.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/domains/image_domain.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/io/volume_image.hpp"
#include "meshers/stuffing/graded_stuffer.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_stuffing.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

struct Fnv {
  uint64_t h = 0xcbf29ce484222325ull;
  void word(uint64_t w) {
    for (int k = 0; k < 8; ++k) {
      h ^= (w >> (8 * k)) & 0xff;
      h *= 0x100000001b3ull;
    }
  }
  void real(double v) {
    uint64_t w;
    std::memcpy(&w, &v, sizeof w);
    word(w);
  }
};

uint64_t exact_digest(const TetMesh& m) {
  Fnv f;
  f.word(m.vertices.size());
  for (const Vec3d& v : m.vertices) f.real(v.x), f.real(v.y), f.real(v.z);
  f.word(m.tets.size());
  for (const auto& t : m.tets)
    for (int32_t v : t) f.word(uint64_t(uint32_t(v)));
  f.word(m.boundary.size());
  for (const auto& t : m.boundary)
    for (int32_t v : t) f.word(uint64_t(uint32_t(v)));
  f.word(m.tet_region.size());
  for (int8_t r : m.tet_region) f.word(uint64_t(uint8_t(r)));
  return f.h;
}

uint64_t canonical_digest(const TetMesh& m) {
  using P = std::array<double, 3>;
  struct T {
    std::array<P, 4> v;
    int parity;
    int region;
    bool operator<(const T& o) const { return v != o.v ? v < o.v : (parity != o.parity ? parity < o.parity : region < o.region); }
  };
  std::vector<T> ts;
  ts.reserve(m.tets.size());
  for (size_t i = 0; i < m.tets.size(); ++i) {
    T t{};
    for (int k = 0; k < 4; ++k) {
      const Vec3d& p = m.vertices[size_t(m.tets[i][size_t(k)])];
      t.v[size_t(k)] = {p.x, p.y, p.z};
    }
    // Insertion sort, counting transpositions.
    for (int a = 1; a < 4; ++a)
      for (int b = a; b > 0 && t.v[size_t(b)] < t.v[size_t(b) - 1]; --b) {
        std::swap(t.v[size_t(b)], t.v[size_t(b) - 1]);
        t.parity ^= 1;
      }
    t.region = m.tet_region.empty() ? 1 : m.tet_region[i];
    ts.push_back(t);
  }
  std::sort(ts.begin(), ts.end());
  Fnv f;
  f.word(ts.size());
  for (const T& t : ts) {
    for (const P& p : t.v)
      for (double c : p) f.real(c);
    f.word(uint64_t(t.parity));
    f.word(uint64_t(t.region));
  }
  return f.h;
}

struct Reference {
  const char* name;
  const char* shape;
  double spacing;
  int row;
  bool ordered;
  ExtraOctants extra;
  QuadrupleZero qz;
  Vec3d origin;
  // Today's output (see the top of the file).
  size_t tets;
  uint64_t exact, canonical;
};

const Reference kReferences[] = {
    {"sphere_row2", "sphere", 0.1, 2, false, ExtraOctants::Diagonal, QuadrupleZero::Discard, {0, 0, 0}, 20184, 0x523f3e4eee621ef2ull, 0x80998d05d0527cfbull},
    {"sphere_row2_n40", "sphere", 0.05, 2, false, ExtraOctants::Diagonal, QuadrupleZero::Discard, {0, 0, 0}, 91368, 0xdf5924ef96d1e3c8ull, 0xbfd3fd80f1642ba4ull},
    {"sphere_row3_ordered", "sphere", 0.13, 3, true, ExtraOctants::Diagonal, QuadrupleZero::Discard, {0, 0, 0}, 11784, 0x3fc72f6014ac2053ull, 0x61486e986c73478full},
    {"torus_row1", "torus", 0.1, 1, false, ExtraOctants::Diagonal, QuadrupleZero::Discard, {0, 0, 0}, 23928, 0x00bfbeb6055fe415ull, 0x007732ed03277182ull},
    {"torus_row5_ordered_thesis", "torus", 0.067, 5, true, ExtraOctants::Thesis, QuadrupleZero::Discard, {0, 0, 0}, 56088, 0x754bbc1095903aeeull, 0x9ff160d42a3eb9acull},
    {"gyroid_row3_diagonal", "gyroid", 0.08, 3, false, ExtraOctants::Diagonal, QuadrupleZero::Discard, {0, 0, 0}, 38253, 0xad055d28b869f233ull, 0x3e093ef270140813ull},
    {"gyroid_row3_thesis", "gyroid", 0.08, 3, false, ExtraOctants::Thesis, QuadrupleZero::Discard, {0, 0, 0}, 38235, 0xf68af1635392a737ull, 0x32286c7535827aa9ull},
    {"gyroid_row3_none", "gyroid", 0.08, 3, false, ExtraOctants::None, QuadrupleZero::Discard, {0, 0, 0}, 38139, 0xf4e6b0d8a7278485ull, 0xbc37ccaab46ac576ull},
    {"gyroid_row13_ordered", "gyroid", 0.11, 13, true, ExtraOctants::Diagonal, QuadrupleZero::Discard, {0, 0, 0}, 15438, 0x7474e3b5b5847b20ull, 0x21668a10bce6ca0cull},
    {"csg_difference_row11", "difference(box(0.8,0.6,0.7),sphere(0.5))", 0.07, 11, false, ExtraOctants::Diagonal, QuadrupleZero::Discard,
     {0, 0, 0}, 49712, 0x13925dcef09fb52cull, 0x1e1aba855bf4e6b4ull},
    {"csg_union_row12_ordered_origin", "union(sphere(0.6),translate(0.5,0.2,-0.1,torus(0.5,0.2)))", 0.06, 12, true,
     ExtraOctants::Diagonal, QuadrupleZero::Discard, {0.013, -0.021, 0.007}, 31177, 0xf9ed50a06dbc1ba8ull, 0x78706a2fa248795aull},
    {"gyroid_row2_quadruple_zero_keep", "gyroid", 0.1, 2, false, ExtraOctants::Diagonal, QuadrupleZero::Keep, {0, 0, 0}, 19933, 0x8ac687a9b0bce351ull, 0x9e721b699617d4f5ull},
    {"box_zero_face_row9_thesis", "box(0.47,0.43,0.5)", 0.1, 9, false, ExtraOctants::Thesis, QuadrupleZero::Discard, {0, 0, 0}, 7024, 0x4e6f51bd7df6ce5eull, 0x2c03c2829cea38e4ull},
};

// The mesh's digests, checked at one and two threads.
void expect_digests(const CutFunction& f, const StuffingOptions& o, const char* name, size_t tets, uint64_t want_exact, uint64_t want_canonical) {
  for (int threads : {1, 2}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    set_evaluation_threads(threads);
    const auto m = stuff_graded(f, o);
    const uint64_t exact = exact_digest(m.mesh), canonical = canonical_digest(m.mesh);
    char got[160];
    std::snprintf(got, sizeof got, "%s: %zu, 0x%016" PRIx64 "ull, 0x%016" PRIx64 "ull", name, m.mesh.tets.size(), exact, canonical);
    EXPECT_EQ(m.mesh.tets.size(), tets) << got;
    EXPECT_EQ(exact, want_exact) << got;
    EXPECT_EQ(canonical, want_canonical) << got;
  }
  set_evaluation_threads(1);
}

class GradedReference : public ::testing::TestWithParam<Reference> {};

TEST_P(GradedReference, TodaysMeshIsReproducedAtEveryThreadCount) {
  const Reference& r = GetParam();
  const auto f = make_shape(r.shape);
  StuffingOptions o = test_support::row_options(r.row, r.spacing, r.ordered);
  o.graded_extra_octants = r.extra;
  o.quadruple_zero = r.qz;
  o.origin = r.origin;
  expect_digests(*f, o, r.name, r.tets, r.exact, r.canonical);
}

INSTANTIATE_TEST_SUITE_P(Shapes, GradedReference, ::testing::ValuesIn(kReferences),
                         [](const ::testing::TestParamInfo<Reference>& i) { return std::string(i.param.name); });

// A triangle surface (exact segment crossings): the uniform mesh's boundary of a torus.
TEST(GradedReferenceInputs, TriangleSurface) {
  const auto torus = make_shape("torus");
  const TetMesh u = stuff_uniform(*torus, test_support::row_options(3, 0.11)).mesh;
  const TriangleSurface surface(u.vertices, u.boundary, "torus boundary");
  StuffingOptions o = test_support::row_options(3, 0.07);
  o.origin = {0.0031, 0.0017, -0.0023};
  expect_digests(surface, o, "surface", 51615, 0x94a476b2106fb6fbull, 0x5f4dc69495122cefull);
}

// A label image (trilinear interpolation, many exact zeros of the label function).
TEST(GradedReferenceInputs, LabelImage) {
  const double voxel = 0.05;
  VolumeImage im = VolumeImage::zeros({41, 37, 33}, ScalarType::UInt8, {voxel, voxel, voxel}, {-1.0, -0.9, -0.8});
  for (int64_t k = 0; k < 33; ++k)
    for (int64_t j = 0; j < 37; ++j)
      for (int64_t i = 0; i < 41; ++i) {
        const Vec3d p = im.centre(i, j, k) - Vec3d{0.013, -0.007, 0.011};
        if (dot(p, p) < 0.6 * 0.6) im.set(im.index(i, j, k), 1);
      }
  const auto f = make_image_cut_function(im, std::nullopt, int64_t(1));
  StuffingOptions o = test_support::row_options(2, 0.06);
  o.origin = {0.0071, 0.0053, 0.0029};
  expect_digests(*f, o, "label image", 20780, 0x4c0764278fe10fb1ull, 0x8032b9c55e3f9749ull);
}

}  // namespace
