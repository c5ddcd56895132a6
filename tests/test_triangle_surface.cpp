// The triangle-surface cut function: BVH queries and the fast winding number against brute
// force, exact crossings against bisection, orientation repair, zero-area triangles,
// self-intersecting and holed surfaces meshed end to end, thread-count independence, and the
// sign path (sign(), sign_along(), certified crossings) against the winding number.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <unistd.h>

#include "geometry/errors.hpp"
#include "geometry/exact_orientation.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/domains/triangle_surface.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/stuffing/lattice_state.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "support_models.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;

namespace {

using Tri = std::array<int32_t, 3>;
struct Soup {
  std::vector<Vec3d> v;
  std::vector<Tri> t;
};

// A subdivided icosahedron on the sphere of radius r about c, outward oriented; `bumpy`
// moves every vertex radially by a deterministic pseudo-random amount (a non-convex shape).
Soup icosphere(int levels, double r = 1, Vec3d c = {0, 0, 0}, double bumpy = 0) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  Soup s;
  s.v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  s.t = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
         {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& p : s.v) p = (1 / std::sqrt(dot(p, p))) * p;
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int32_t, int32_t>, int32_t> mid;
    auto m = [&](int32_t a, int32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      Vec3d p = 0.5 * (s.v[a] + s.v[b]);
      p = (1 / std::sqrt(dot(p, p))) * p;
      s.v.push_back(p);
      return mid[key] = int32_t(s.v.size() - 1);
    };
    std::vector<Tri> next;
    for (const auto& t : s.t) {
      const int32_t a = m(t[0], t[1]), b = m(t[1], t[2]), cc = m(t[2], t[0]);
      next.push_back({t[0], a, cc});
      next.push_back({t[1], b, a});
      next.push_back({t[2], cc, b});
      next.push_back({a, b, cc});
    }
    s.t.swap(next);
  }
  for (size_t i = 0; i < s.v.size(); ++i) {
    const double k = bumpy * std::sin(7.0 * s.v[i].x + 3.0 * s.v[i].y) * std::cos(5.0 * s.v[i].z);
    s.v[i] = c + (r * (1 + k)) * s.v[i];
  }
  return s;
}

Soup join(const Soup& a, const Soup& b) {
  Soup s = a;
  const int32_t o = int32_t(a.v.size());
  s.v.insert(s.v.end(), b.v.begin(), b.v.end());
  for (auto t : b.t) s.t.push_back({t[0] + o, t[1] + o, t[2] + o});
  return s;
}

TriangleSurface make(const Soup& s, const std::string& name = "test") { return TriangleSurface(s.v, s.t, name); }

StuffingOptions row3(double h) {
  StuffingOptions o;
  const auto& r = alpha_row(3);
  o.spacing = h;
  o.alpha_long = r.alpha_long;
  o.alpha_short = r.alpha_short;
  o.alpha_row = 3;
  return o;
}

void expect_valid_within_row3(const TetMesh& m) {
  const auto q = measure_quality(m);
  const auto& b = published_bounds(3);
  EXPECT_GT(q.tetrahedra, 0);
  EXPECT_EQ(q.inverted_tetrahedra, 0);
  EXPECT_EQ(q.faces_with_more_than_two_owners, 0);
  EXPECT_EQ(q.boundary_mismatch, 0);
  EXPECT_TRUE(q.boundary_closed_manifold);
  EXPECT_GE(q.dihedral_deg.min, b.min_dihedral);
  EXPECT_LE(q.dihedral_deg.max, b.max_dihedral);
}

std::vector<Vec3d> random_points(int n, double half, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-half, half);
  std::vector<Vec3d> p(static_cast<size_t>(n));
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

// The axis-aligned cube [−½, ½]³ as 12 outward triangles: at spacing ¼ from the origin its
// faces carry lattice points, where the value is exactly zero.
Soup cube() {
  Soup s;
  for (int k = 0; k < 8; ++k) s.v.push_back({k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5});
  s.t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return s;
}

}  // namespace

TEST(TriangleBvh, ClosestPointEqualsBruteForce) {
  const Soup s = icosphere(3, 1, {0.1, -0.2, 0.05}, 0.15);
  const TriangleBvh bvh(s.v, s.t);
  for (const Vec3d& p : random_points(2000, 1.6, 1)) {
    double best = INFINITY;
    for (const auto& t : s.t) {
      const Vec3d q = closest_point_on_triangle(p, s.v[t[0]], s.v[t[1]], s.v[t[2]]);
      best = std::min(best, dot(p - q, p - q));
    }
    ASSERT_EQ(bvh.closest(p).distance_sq, best) << p.x << " " << p.y << " " << p.z;
  }
}

namespace {

// Asserts bvh.segment_hits(p0, p1) certain and equal to a brute force over every triangle
// (signed volumes of both endpoints and the three edge tests); whether it found a hit.
bool hits_equal_brute_force(const Soup& s, const TriangleBvh& bvh, const Vec3d& p0, const Vec3d& p1) {
  std::vector<TriangleBvh::Hit> hits;
  EXPECT_TRUE(bvh.segment_hits(p0, p1, hits));
  std::vector<std::pair<double, int32_t>> ref;
  for (int32_t i = 0; i < int32_t(s.t.size()); ++i) {
    const Vec3d a = s.v[s.t[i][0]], b = s.v[s.t[i][1]], c = s.v[s.t[i][2]];
    const Vec3d n = cross(b - a, c - a), d = p1 - p0;
    const double va = dot(n, p0 - a), vb = dot(n, p1 - a);
    if ((va > 0) == (vb > 0)) continue;
    const double w0 = triple(d, a - p0, b - p0), w1 = triple(d, b - p0, c - p0), w2 = triple(d, c - p0, a - p0);
    if ((w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0)) ref.push_back({va / (va - vb), i});
  }
  std::sort(ref.begin(), ref.end());
  EXPECT_EQ(hits.size(), ref.size());
  for (size_t h = 0; h < std::min(ref.size(), hits.size()); ++h) {
    EXPECT_EQ(hits[h].triangle, ref[h].second);
    EXPECT_NEAR(hits[h].t, ref[h].first, 1e-12 * std::max(1.0, std::fabs(ref[h].first)));
  }
  return !hits.empty();
}

}  // namespace

TEST(TriangleBvh, SegmentHitsEqualBruteForce) {
  const Soup s = icosphere(2, 1, {0, 0, 0}, 0.2);
  const TriangleBvh bvh(s.v, s.t);
  const auto pts = random_points(1000, 1.5, 2);
  int with_hits = 0, short_with_hits = 0;
  // Long random segments, and short ones along an axis (a lattice edge: a box thin in two
  // axes, which most triangles' boxes near it miss).
  std::vector<std::pair<Vec3d, Vec3d>> segments;
  for (size_t k = 0; k + 1 < pts.size(); k += 2) {
    segments.push_back({pts[k], pts[k + 1]});
    const Vec3d step = 0.05 * Vec3d{double(k % 3 == 0), double(k % 3 == 1), double(k % 3 == 2)};
    segments.push_back({pts[k], pts[k] + step});
    segments.push_back({0.8 * pts[k + 1], 0.8 * pts[k + 1] - step});
  }
  for (size_t q = 0; q < segments.size(); ++q) {
    const bool hit = hits_equal_brute_force(s, bvh, segments[q].first, segments[q].second);
    with_hits += hit;
    short_with_hits += q % 3 != 0 && hit;
  }
  EXPECT_GT(with_hits, 100);
  EXPECT_GT(short_with_hits, 10);
}

// The walk's boxes are quantized to 16 bits of the root box per axis: a flat surface (one
// axis of zero extent) and a small one far from the origin (quanta of a few ulps) still give
// every crossing, short segments through the plane and along it.
TEST(TriangleBvh, SegmentHitsEqualBruteForceOnFlatAndFarSurfaces) {
  Soup flat;
  constexpr int kCells = 40;
  for (int j = 0; j <= kCells; ++j)
    for (int i = 0; i <= kCells; ++i) flat.v.push_back({i / double(kCells), j / double(kCells), 0.25});
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      const int32_t v = j * (kCells + 1) + i;
      flat.t.push_back({v, v + 1, v + kCells + 2});
      flat.t.push_back({v, v + kCells + 2, v + kCells + 1});
    }
  const Vec3d far_centre{3e7, -2e7, 1e7};
  const Soup far = icosphere(3, 1e-3, far_centre, 0.1);
  const auto pts = random_points(600, 0.5, 7);
  for (const Soup* s : {static_cast<const Soup*>(&flat), &far}) {
    const TriangleBvh bvh(s->v, s->t);
    int with_hits = 0;
    for (size_t k = 0; k + 1 < pts.size(); k += 2) {
      // Points about the surface: the flat grid's square, the far sphere's box.
      const auto place = [&](const Vec3d& p) { return s == &flat ? Vec3d{p.x + 0.5, p.y + 0.5, 0.25 + 0.02 * p.z} : far_centre + 2.4e-3 * p; };
      const Vec3d a = place(pts[k]), b = place(pts[k + 1]);
      with_hits += hits_equal_brute_force(*s, bvh, a, lerp(a, b, 0.05));
      with_hits += hits_equal_brute_force(*s, bvh, a, b);
    }
    EXPECT_GT(with_hits, 50);
  }
}

TEST(FastWindingNumber, MatchesTheExactSumAndDecidesTheSideCorrectly) {
  // A closed bumpy sphere and the same with a hole (w then takes every value in [0, 1]).
  Soup closed = icosphere(4, 1, {0, 0, 0}, 0.2), holed = closed;
  holed.t.erase(holed.t.begin(), holed.t.begin() + 300);
  for (const Soup* s : {&closed, &holed}) {
    const TriangleBvh bvh(s->v, s->t);
    const FastWindingNumber wn(bvh);
    double worst = 0, worst8 = 0;
    int decided = 0;
    for (const Vec3d& p : random_points(1500, 1.5, 3)) {
      const double e = wn.exact(p);
      worst = std::max(worst, std::fabs(wn.approximate(p, 2.0) - e));
      worst8 = std::max(worst8, std::fabs(wn.approximate(p, 8.0) - e));
      if (std::fabs(e - 0.5) > 1e-9) {
        EXPECT_EQ(wn.evaluate(p) >= 0.5, e >= 0.5) << p.x << " " << p.y << " " << p.z << " exact " << e;
        ++decided;
      }
    }
    EXPECT_LT(worst, 0.1);  // evaluate() trusts beta 2 only 0.25 away from ½
    EXPECT_LT(worst8, 4e-3);  // ... and beta 8 only 0.02 away
    EXPECT_LT(worst8, worst / 4);  // a larger beta is more accurate
    std::printf("fast winding number, max error: %.2e at beta 2, %.2e at beta 8\n", worst, worst8);
    EXPECT_GT(decided, 1400);
  }
  // Closed: 1 inside, 0 outside, far from the surface.
  const TriangleBvh bvh(closed.v, closed.t);
  const FastWindingNumber wn(bvh);
  EXPECT_NEAR(wn.exact({0, 0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(wn.exact({3, 1, 0}), 0.0, 1e-12);
  EXPECT_NEAR(wn.evaluate({0, 0, 0}), 1.0, 0.1);
  EXPECT_NEAR(wn.evaluate({3, 1, 0}), 0.0, 0.1);
}

TEST(TriangleSurface, ValueIsTheSignedDistance) {
  const auto f = make(icosphere(4));
  const double inscribed = 0.99;  // a level-4 icosphere lies within 0.3% of the unit sphere
  EXPECT_GT(f.value({0, 0, 0}), inscribed);
  EXPECT_LE(f.value({0, 0, 0}), 1.0);
  EXPECT_NEAR(f.value({2, 0, 0}), -1.0, 1e-12);  // (1, 0, 0) is a vertex
  EXPECT_GT(f.value({0.5, 0.1, 0}), 0);
  EXPECT_LT(f.value({0.3, 0.9, 0.6}), 0);
  EXPECT_TRUE(f.report().closed);
  EXPECT_EQ(f.report().components, 1);
  ASSERT_EQ(f.seeds().size(), 1u);
  EXPECT_GT(f.value(f.seeds()[0]), 0.5);
  const Box3 b = f.bounds();
  EXPECT_LT(b.lo.x, -1);
  EXPECT_GT(b.hi.z, 1);
}

TEST(TriangleSurface, CrossingAgreesWithBisection) {
  for (const bool holed : {false, true}) {
    Soup s = icosphere(3, 1, {0, 0, 0}, 0.2);
    if (holed) s.t.erase(s.t.begin() + 100, s.t.begin() + 110);
    const auto f = make(s);
    EXPECT_EQ(f.report().closed, !holed);
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    int exact = 0, tested = 0;
    while (tested < 400) {
      const Vec3d a{u(rng), u(rng), u(rng)}, b{u(rng) * 0.3, u(rng) * 0.3, u(rng) * 0.3};
      const double fa = f.value(a), fb = f.value(b);
      if ((fa > 0) == (fb > 0) || fa == 0 || fb == 0) continue;
      ++tested;
      const auto t = f.crossing(a, b);
      if (!t) continue;
      ++exact;
      double lo = 0, hi = 1;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        ((f.value(lerp(a, b, mid)) > 0) == (fa > 0) ? lo : hi) = mid;
      }
      // A sign change of f lies at *t (up to the bisection's width).
      const double len = std::sqrt(dot(b - a, b - a));
      const bool near_lo = (f.value(lerp(a, b, *t - 1e-9 / len)) > 0) == (fa > 0);
      const bool near_hi = (f.value(lerp(a, b, *t + 1e-9 / len)) > 0) == (fb > 0);
      EXPECT_TRUE(near_lo && near_hi) << "t " << *t << " bisection " << lo;
      if (!holed) {
        EXPECT_NEAR(*t, lo, 1e-9);  // closed: the only sign change per side run
      }
    }
    EXPECT_GT(exact, holed ? 300 : 395);
  }
}

TEST(TriangleSurface, RepairsInconsistentAndInvertedOrientation) {
  const Soup good = icosphere(3);
  Soup bad = good;
  std::mt19937_64 rng(5);
  int flipped = 0;
  for (auto& t : bad.t)
    if (rng() % 4 == 0) std::swap(t[1], t[2]), ++flipped;
  const auto f = make(bad);
  EXPECT_EQ(f.report().reoriented, flipped);  // the minority is flipped back
  EXPECT_TRUE(f.report().closed);
  EXPECT_FALSE(f.report().inverted);
  EXPECT_GT(f.value({0, 0, 0}), 0.9);
  EXPECT_NE(f.describe().find("reoriented"), std::string::npos);
  // All inverted: flipped whole.
  Soup inv = good;
  for (auto& t : inv.t) std::swap(t[1], t[2]);
  const auto g = make(inv);
  EXPECT_TRUE(g.report().inverted);
  EXPECT_EQ(g.report().reoriented, 0);
  EXPECT_GT(g.value({0, 0, 0}), 0.9);
  EXPECT_NEAR(g.winding().exact({0, 0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(g.report().volume, 4.0 / 3.0 * M_PI, 0.05);
  EXPECT_NE(g.describe().find("inverted"), std::string::npos);
  // Both at once, and the mesh is the same as for the good surface.
  Soup both = bad;
  for (auto& t : both.t) std::swap(t[1], t[2]);
  const auto h = make(both);
  EXPECT_TRUE(h.report().inverted);
  const auto m1 = stuff_uniform(make(good), row3(0.2)).mesh, m2 = stuff_uniform(h, row3(0.2)).mesh;
  EXPECT_EQ(m1.tets, m2.tets);
}

TEST(TriangleSurface, ZeroAreaTrianglesAreDroppedAndNeverCrash) {
  Soup s = icosphere(2);
  const int32_t n = int32_t(s.v.size());
  s.v.push_back(s.v[0]);                          // a duplicate of vertex 0
  s.v.push_back(0.5 * (s.v[0] + s.v[1]));         // on the segment 0–1 (collinear)
  s.t.push_back({0, 0, 1});                       // repeated corner
  s.t.push_back({0, n, 1});                       // repeated after merging
  s.t.push_back({0, 1, n + 1});                   // collinear, exactly zero area? maybe not
  const auto f = make(s);
  EXPECT_GE(f.report().degenerate_dropped, 2);
  EXPECT_EQ(f.report().merged_vertices, 1);
  for (const Vec3d& p : random_points(200, 1.3, 6)) {
    EXPECT_FALSE(std::isnan(f.value(p)));
  }
  expect_valid_within_row3(stuff_uniform(f, row3(0.15)).mesh);
  // Nothing but zero-area triangles: a clear error.
  EXPECT_THROW(TriangleSurface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}, {0, 0, 1}}, "flat.off"), InputError);
  try {
    TriangleSurface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}}, "flat.off");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flat.off"), std::string::npos);
  }
  EXPECT_THROW(TriangleSurface({{0, 0, NAN}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, "nan.off"), InputError);
}

TEST(TriangleSurface, SelfIntersectingSurfaceMeshesItsUnion) {
  // Two overlapping spheres in one soup: w = 2 in the lens, the domain is the union.
  const Soup s = join(icosphere(3, 1, {0, 0, 0}, 0.1), icosphere(3, 0.8, {0.9, 0.3, 0}, 0.1));
  const auto f = make(s);
  EXPECT_EQ(f.report().components, 2);
  EXPECT_NEAR(f.winding().exact({0.5, 0.15, 0}), 2.0, 1e-12);
  EXPECT_GT(f.value({0.5, 0.15, 0}), 0);
  const auto r = stuff_uniform(f, row3(0.08));
  expect_valid_within_row3(r.mesh);
  EXPECT_EQ(r.stats.domain_search, "continuation");
  // The union's volume is below the sum of the two and above the larger.
  const double v = measure_quality(r.mesh).volume;
  EXPECT_GT(v, 4.0 / 3.0 * M_PI * 0.95);
  EXPECT_LT(v, 4.0 / 3.0 * M_PI * (1 + 0.512));
}

TEST(TriangleSurface, HoledSurfaceMeshesWithoutError) {
  Soup s = icosphere(3, 1, {0, 0, 0}, 0.15);
  s.t.erase(s.t.begin() + 40, s.t.begin() + 52);  // a hole of a few triangles
  const auto f = make(s);
  EXPECT_FALSE(f.report().closed);
  EXPECT_GT(f.report().boundary_edges, 0);
  const auto r = stuff_uniform(f, row3(0.1));
  expect_valid_within_row3(r.mesh);
  // The hole is spanned: the mesh's volume is close to the closed surface's.
  const auto closed = stuff_uniform(make(icosphere(3, 1, {0, 0, 0}, 0.15)), row3(0.1));
  const double vh = measure_quality(r.mesh).volume, vc = measure_quality(closed.mesh).volume;
  EXPECT_NEAR(vh, vc, 0.02 * vc);
}

TEST(TriangleSurface, MeshIsTheSameWhateverTheThreadCount) {
  const auto f = make(icosphere(4, 1, {0, 0, 0}, 0.2));
  const auto torus = make_shape("torus");
  for (const CutFunction* fn : {static_cast<const CutFunction*>(&f), static_cast<const CutFunction*>(torus.get())}) {
    for (const bool scan : {false, true}) {
      auto o = row3(0.08);
      if (scan) o.search = DomainSearch::Scan;
      set_evaluation_threads(1);
      const auto a = stuff_uniform(*fn, o);
      set_evaluation_threads(2);
      const int64_t before = batch_evaluations();
      const auto b = stuff_uniform(*fn, o);
      const int64_t batched = batch_evaluations() - before;
      set_evaluation_threads(1);
      EXPECT_GT(batched, 0);  // the parallel path really ran
      ASSERT_EQ(a.mesh.tets, b.mesh.tets);
      ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
      for (size_t i = 0; i < a.mesh.vertices.size(); ++i) ASSERT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
      EXPECT_EQ(a.mesh.boundary, b.mesh.boundary);
      EXPECT_EQ(a.stats.cut_function_evaluations, b.stats.cut_function_evaluations) << "parallel evaluations are counted too";
    }
  }
}

TEST(TriangleSurface, StructuresAreTheSameWhateverTheThreadCount) {
  // The BVH (split on two threads above 8192 triangles), the winding-number expansions and
  // the seeds are built on the evaluation threads: the same numbers for every count.
  const Soup s = join(icosphere(5, 1, {0, 0, 0}, 0.1), icosphere(3, 0.5, {2, 0, 0}, 0.1));
  set_evaluation_threads(1);
  const auto a = make(s);
  set_evaluation_threads(3);
  const auto b = make(s);
  set_evaluation_threads(1);
  ASSERT_EQ(a.bvh().nodes().size(), b.bvh().nodes().size());
  for (size_t i = 0; i < a.bvh().nodes().size(); ++i) {
    const auto &x = a.bvh().nodes()[i], &y = b.bvh().nodes()[i];
    ASSERT_TRUE(x.lo == y.lo && x.hi == y.hi && x.first == y.first && x.count == y.count) << "node " << i;
  }
  EXPECT_EQ(a.bvh().order(), b.bvh().order());
  EXPECT_EQ(a.seeds(), b.seeds());
  EXPECT_EQ(a.seeds().size(), 2u);
  for (const Vec3d& p : random_points(300, 1.5, 8)) ASSERT_EQ(a.winding().approximate(p, 2.0), b.winding().approximate(p, 2.0));
}

TEST(TriangleSurface, LoadingReportsBadFilesByName) {
  const auto dir = std::filesystem::temp_directory_path() / ("certimesh-ts-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string missing = (dir / "missing.off").string();
  try {
    load_triangle_surface(missing);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.off"), std::string::npos) << e.what();
  }
  const std::string flat = (dir / "flat.off").string();
  std::ofstream(flat) << "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n";
  try {
    load_triangle_surface(flat);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flat.off"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(TriangleSurface, TriangleSoupsAreWeldedIntoAClosedSurface) {
  // A soup that repeats every corner per triangle (as STL does) is merged into a closed
  // surface; through read_mesh too.
  const Soup s = icosphere(2, 1, {0, 0, 0}, 0.1);
  Soup soup;
  for (const auto& t : s.t) {
    const int32_t o = int32_t(soup.v.size());
    for (int k = 0; k < 3; ++k) soup.v.push_back(s.v[t[k]]);
    soup.t.push_back({o, o + 1, o + 2});
  }
  const auto direct = make(soup);
  EXPECT_TRUE(direct.report().closed);
  EXPECT_EQ(direct.report().merged_vertices, int64_t(soup.v.size() - s.v.size()));
  TetMesh m;
  m.vertices = soup.v;
  m.boundary = soup.t;
  const std::string path = (std::filesystem::temp_directory_path() / ("certimesh-ts-" + std::to_string(::getpid()) + ".stl")).string();
  write_mesh(m, path);
  const auto f = load_triangle_surface(path);
  std::filesystem::remove(path);
  const auto& ts = dynamic_cast<const TriangleSurface&>(*f);
  EXPECT_TRUE(ts.report().closed);
  EXPECT_EQ(ts.triangles().size(), s.t.size());
  EXPECT_NEAR(ts.report().volume, direct.report().volume, 1e-5 * direct.report().volume);  // STL stores floats
}

namespace {

// A BCC grid of spacing h over f.bounds(), with the mesher's margins, every point unknown.
LatticeState state_over(const CutFunction& f, double h) {
  const Box3 b = f.bounds();
  Vec3i lo, n;
  for (int a = 0; a < 3; ++a) {
    lo[a] = 2 * int64_t(std::floor(b.lo[a] / h)) - 2 * (LatticeGrid::kMargin + 1);
    n[a] = int64_t(std::ceil((b.hi[a] - b.lo[a]) / h)) + 2 * (LatticeGrid::kMargin + 2);
  }
  LatticeState s;
  s.grid = LatticeGrid(lo, n, {0, 0, 0}, h);
  s.region_lo = {lo.x + 2 * LatticeGrid::kMargin, lo.y + 2 * LatticeGrid::kMargin, lo.z + 2 * LatticeGrid::kMargin};
  s.region_hi = {lo.x + 2 * (n.x - 1 - LatticeGrid::kMargin), lo.y + 2 * (n.y - 1 - LatticeGrid::kMargin), lo.z + 2 * (n.z - 1 - LatticeGrid::kMargin)};
  const size_t N = size_t(s.grid.size());
  s.value.assign(N, std::nan(""));
  s.digit.assign(N, kNotInP);
  s.edge_cut.assign(N * bcc::kOwnedDirections, -1);
  return s;
}

struct SignCheck {
  int64_t points = 0, zeros = 0, edges = 0, continued = 0;
};

// On every lattice point of a grid of spacing h over f: sign() has value()'s sign (zero
// exactly where the value is) and the winding number's side; on a small surface, where it
// is nonzero on a closed one, it is the exact winding number minus ½. Along every lattice
// edge from a point, sign_along() (where it answers) is sign() at the other end.
SignCheck check_signs_on_lattice(const TriangleSurface& f, double h, bool exact_too) {
  const LatticeState s = state_over(f, h);
  const LatticeGrid& g = s.grid;
  std::vector<double> sg(size_t(g.size()), std::nan(""));
  SignCheck c;
  for (int64_t i = 0; i < g.size(); ++i) {
    if (!g.contains(g.coords(i))) continue;
    const Vec3d p = g.world(i);
    const double v = f.value(p);
    sg[i] = f.sign(p);
    ++c.points;
    EXPECT_EQ(digit_of(sg[i]), digit_of(v)) << p.x << " " << p.y << " " << p.z << ": sign " << sg[i] << ", value " << v;
    if (sg[i] == 0) {
      ++c.zeros;
      continue;
    }
    EXPECT_EQ(sg[i] > 0, f.winding_number(p) >= 0.5) << p.x << " " << p.y << " " << p.z;
    if (exact_too && f.report().closed) {
      EXPECT_EQ(sg[i], std::round(f.winding().exact(p)) - 0.5) << p.x << " " << p.y << " " << p.z;
    }
  }
  for (int64_t i = 0; i < g.size(); ++i) {
    if (!g.interior(g.coords(i))) continue;
    for (int d = 0; d < 14; ++d) {
      const int64_t j = g.neighbor(i, d);
      ++c.edges;
      const std::optional<double> v = f.sign_along(g.world(i), sg[i], g.world(j));
      if (!v) continue;
      ++c.continued;
      EXPECT_EQ(*v, sg[j]) << "from " << g.world(i).x << " " << g.world(i).y << " " << g.world(i).z << " to " << g.world(j).x << " "
                           << g.world(j).y << " " << g.world(j).z;
    }
  }
  return c;
}

}  // namespace

TEST(TriangleBvh, CertifiedCrossingsCountTheWindingNumberChange) {
  // Closed surfaces, one of them self-intersecting: the certified signed count of crossings
  // is exactly the change of the (integer) winding number, short segments and long.
  for (const Soup& s : {icosphere(3, 1, {0, 0, 0}, 0.2), join(icosphere(3, 1, {0, 0, 0}, 0.1), icosphere(3, 0.8, {0.9, 0.3, 0}, 0.1))}) {
    const TriangleBvh bvh(s.v, s.t);
    const FastWindingNumber wn(bvh);
    const auto pts = random_points(1200, 1.6, 5);
    int certified = 0, nonzero = 0, tried = 0;
    for (size_t k = 0; k + 1 < pts.size(); k += 2) {
      for (const double len : {1.0, 0.05}) {
        const Vec3d a = pts[k], b = lerp(a, pts[k + 1], len);
        ++tried;
        const std::optional<int> n = bvh.certified_crossings(a, b);
        if (!n) continue;
        ++certified;
        nonzero += *n != 0;
        ASSERT_EQ(*n, std::lround(wn.exact(b)) - std::lround(wn.exact(a))) << a.x << " " << a.y << " " << a.z << " to " << b.x << " " << b.y << " " << b.z;
      }
    }
    EXPECT_EQ(certified, tried);  // random segments do not graze edges
    EXPECT_GT(nonzero, 100);
  }
  // Touching is never certified (exact coordinates): a segment through a vertex, along an
  // edge, ending on a face; nor is an endpoint within rounding of a triangle.
  const Soup k = cube();
  const TriangleBvh bvh(k.v, k.t);
  EXPECT_FALSE(bvh.certified_crossings({0, 0, 0}, {1, 1, 1}));
  EXPECT_FALSE(bvh.certified_crossings({-1, 0.5, 0.5}, {1, 0.5, 0.5}));
  EXPECT_FALSE(bvh.certified_crossings({0, 0.1, 0.2}, {0.5, 0.1, 0.2}));
  EXPECT_FALSE(bvh.certified_crossings({0, 0.1, 0.2}, {std::nextafter(0.5, 1.0), 0.1, 0.2}));
  EXPECT_EQ(bvh.certified_crossings({0, 0.1, 0.2}, {1, 0.1, 0.2}), std::optional<int>(-1));  // leaves through the front
  EXPECT_EQ(bvh.certified_crossings({1, 0.1, 0.2}, {0, 0.1, 0.2}), std::optional<int>(1));
  EXPECT_EQ(bvh.certified_crossings({1, 0.1, 0.2}, {-1, 0.1, 0.2}), std::optional<int>(0));
  // An endpoint within its clearance (about 5e-11 here) of a face that the segment's own box
  // misses, the face just beyond that endpoint: not certified either, at either end.
  EXPECT_FALSE(bvh.certified_crossings({0.1, 0.2, 0.5 + 3e-11}, {0.1, 0.2, 0.9}));
  EXPECT_FALSE(bvh.certified_crossings({0.1, 0.2, -0.9}, {0.1, 0.2, -0.5 - 3e-11}));
  EXPECT_EQ(bvh.certified_crossings({0.1, 0.2, 0.5 + 1e-6}, {0.1, 0.2, 0.9}), std::optional<int>(0));
  EXPECT_EQ(bvh.certified_crossings({0.1, 0.2, -0.9}, {0.1, 0.2, -0.5 - 1e-6}), std::optional<int>(0));
  const Soup s = icosphere(2);
  const TriangleBvh sphere(s.v, s.t);
  const Vec3d centre = (1.0 / 3.0) * (s.v[s.t[0][0]] + s.v[s.t[0][1]] + s.v[s.t[0][2]]);
  EXPECT_FALSE(sphere.certified_crossings(centre, 2.0 * centre));
  EXPECT_FALSE(sphere.certified_crossings({0, 0, 0}, centre));
}

TEST(TriangleBvh, SideOfPlaneIsTheExactOrientation) {
  // Points on, a few ulps off and far off each slot's plane (corners, edge and interior
  // points, scaled to tiny and huge coordinates): the stored-normal filter agrees with
  // orient3d_sign everywhere, the zeros included.
  for (const double scale : {1.0, 0x1p-300, 0x1p300}) {
    Soup s = icosphere(2, 1, {0.1, -0.2, 0.05}, 0.15);
    for (Vec3d& v : s.v) v = scale * v;
    const TriangleBvh bvh(s.v, s.t);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> uni(-0.5, 1.5);
    int zeros = 0, signs = 0;
    for (int32_t k = 0; k < int32_t(s.t.size()); ++k) {
      const auto& c = bvh.corners(k);
      for (int q = 0; q < 12; ++q) {
        Vec3d p = q < 3 ? c[size_t(q)] : lerp(c[0], lerp(c[1], c[2], uni(rng)), uni(rng));
        if (q >= 8) p = lerp(p, c[0] + cross(c[1] - c[0], c[2] - c[0]), (q - 8) * 1e-3);
        for (int steps = 0; steps < 3; ++steps) {
          const int want = orient3d_sign(c[0], c[1], c[2], p);
          ASSERT_EQ(bvh.side_of_plane(k, p), want) << "slot " << k << " scale " << scale;
          zeros += want == 0;
          signs += want != 0;
          p.z = std::nextafter(p.z, INFINITY);
        }
      }
    }
    EXPECT_GT(zeros, 100);
    EXPECT_GT(signs, 1000);
  }
}

TEST(TriangleSurface, SignIsZeroExactlyWhereTheValueIs) {
  // Points on the triangles (corners, edge points, interior points) and a few ulps off them
  // along the normal: sign() and value() agree on positive, negative and zero.
  const auto f = make(icosphere(3, 1, {0.01, 0.02, 0.03}, 0.2));
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0, 1);
  int zeros = 0, nonzero_near = 0;
  for (const auto& t : f.triangles()) {
    const Vec3d a = f.vertices()[t[0]], b = f.vertices()[t[1]], c = f.vertices()[t[2]];
    const double r = u(rng), q = u(rng) * (1 - r);
    const Vec3d n = cross(b - a, c - a);
    for (const Vec3d& on : {a, lerp(a, b, u(rng)), a + r * (b - a) + q * (c - a)}) {
      for (const int ulps : {0, 1, -1, 3, -3, 40}) {
        Vec3d p = on;
        for (int k = 0; k < std::abs(ulps); ++k)
          for (int x = 0; x < 3; ++x) p[x] = std::nextafter(p[x], (ulps > 0) == (n[x] > 0) ? INFINITY : -INFINITY);
        const double v = f.value(p), sg = f.sign(p);
        ASSERT_EQ(digit_of(sg), digit_of(v)) << p.x << " " << p.y << " " << p.z << " value " << v << " sign " << sg;
        zeros += v == 0;
        nonzero_near += v != 0 && ulps != 0;
      }
    }
  }
  EXPECT_GT(zeros, int(f.triangles().size()));  // the corners at least
  EXPECT_GT(nonzero_near, int(f.triangles().size()));
}

TEST(TriangleSurface, SignsAlongLatticeEdgesEqualTheWindingNumberSigns) {
  // Closed (bumpy sphere), self-intersecting (two overlapping spheres, w = 2 in the lens),
  // lattice-aligned (a cube whose faces carry lattice points: zeros), and open (a sphere
  // with a hole: no continuation, w is not constant off it).
  struct Case {
    const char* name;
    Soup soup;
    double h;
    double continued;  // the share of lattice edges continued, at least (closed surfaces)
  };
  Soup holed = icosphere(3, 1, {0, 0, 0}, 0.15);
  holed.t.erase(holed.t.begin() + 40, holed.t.begin() + 52);
  // The cube's face points are zeros, from which nothing is continued.
  const std::vector<Case> cases = {{"bumpy sphere", icosphere(3, 1, {0.013, -0.021, 0.007}, 0.2), 0.15, 0.95},
                                   {"two spheres", join(icosphere(3, 1, {0, 0, 0}, 0.1), icosphere(3, 0.8, {0.9, 0.3, 0}, 0.1)), 0.15, 0.95},
                                   {"cube", cube(), 0.25, 0.75},
                                   {"holed sphere", holed, 0.15, 0}};
  for (const Case& k : cases) {
    const auto f = make(k.soup, k.name);
    const SignCheck c = check_signs_on_lattice(f, k.h, true);
    std::printf("%s: %lld points (%lld zero), %lld of %lld edges continued\n", k.name, (long long)c.points, (long long)c.zeros,
                (long long)c.continued, (long long)c.edges);
    EXPECT_GT(c.points, 1000) << k.name;
    if (f.report().closed) {
      EXPECT_GT(double(c.continued), k.continued * double(c.edges)) << k.name;
    } else {
      EXPECT_EQ(c.continued, 0) << k.name;
    }
    if (std::string(k.name) == "cube") {
      EXPECT_GT(c.zeros, 50);
    }
  }
}

TEST(TriangleSurface, Bunny00SignsAlongLatticeEdgesEqualTheWindingNumberSigns) {
  const std::string path = test_support::cgal_model("bunny00.off");
  ASSERT_FALSE(path.empty()) << "test model missing: run scripts/install-deps.sh (libcgal-demo)";
  const auto f = load_triangle_surface(path);
  const auto& ts = dynamic_cast<const TriangleSurface&>(*f);
  const Vec3d d = ts.box().hi - ts.box().lo;
  const SignCheck c = check_signs_on_lattice(ts, std::sqrt(dot(d, d)) / 30, false);
  std::printf("bunny00: %lld points, %lld of %lld edges continued\n", (long long)c.points, (long long)c.continued, (long long)c.edges);
  EXPECT_GT(c.continued, c.edges * 9 / 10);
}

TEST(TriangleSurface, DomainSearchBySignsFindsTheSameDomainAndCuts) {
  // The mesher's domain search and cut points with signs only (continued along lattice
  // edges) and with values: the same P, the same digits, the same cuts, the same count.
  Soup holed = icosphere(3, 1, {0, 0, 0}, 0.15);
  holed.t.erase(holed.t.begin() + 40, holed.t.begin() + 52);
  for (const Soup& s : {holed, join(icosphere(4, 1, {0, 0, 0}, 0.1), icosphere(3, 0.8, {0.9, 0.3, 0}, 0.1))}) {
    const auto f = make(s);
    for (const bool scan : {false, true}) {
      LatticeState by_value = state_over(f, 0.08), by_sign = by_value;
      Evaluator ev(f), es(f);
      EXPECT_EQ(find_domain(by_value, ev, scan, false), find_domain(by_sign, es, scan, true));
      EXPECT_EQ(ev.count(), es.count());
      ASSERT_EQ(by_value.digit, by_sign.digit);
      compute_cut_points(by_value, ev, false, 1e-12);
      compute_cut_points(by_sign, es, false, 1e-12);
      EXPECT_EQ(ev.count(), es.count());
      ASSERT_EQ(by_value.cuts.size(), by_sign.cuts.size());
      for (size_t k = 0; k < by_value.cuts.size(); ++k) {
        ASSERT_EQ(by_value.cuts[k].edge, by_sign.cuts[k].edge);
        ASSERT_EQ(by_value.cuts[k].t, by_sign.cuts[k].t);
      }
    }
  }
}
