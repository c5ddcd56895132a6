// Built-in cut functions: each is negative outside its declared bounds, its seeds are
// inside, its declared Lipschitz constant bounds every sampled slope, and the torture
// function is a function of the point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/errors.hpp"
#include "meshers/domains/shapes.hpp"

using namespace certimesh;

namespace {

const char* kShapes[] = {"sphere", "torus", "box(1, 0.5, 0.7)", "gyroid", "union(sphere, translate(1.2, 0, 0, sphere(0.5)))",
                         "intersection(torus, box(1.5, 1.5, 0.2))", "difference(sphere, scale(0.5, sphere))", "scale(2, torus)"};

Vec3d random_point(std::mt19937_64& rng, const Box3& b, double pad) {
  Vec3d p;
  for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(b.lo[a] - pad, b.hi[a] + pad)(rng);
  return p;
}

}  // namespace

TEST(Shapes, NegativeOutsideBoundsAndSeedsInside) {
  std::mt19937_64 rng(1);
  for (const char* s : kShapes) {
    const auto f = make_shape(s);
    const Box3 b = f->bounds();
    int outside = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec3d p = random_point(rng, b, 1.0);
      bool out = false;
      for (int a = 0; a < 3; ++a) out |= p[a] < b.lo[a] || p[a] > b.hi[a];
      if (!out) continue;
      ++outside;
      EXPECT_LT(f->value(p), 0) << s;
    }
    EXPECT_GT(outside, 1000) << s;
    for (const Vec3d& seed : f->seeds()) EXPECT_GT(f->value(seed), 0) << s;
  }
}

TEST(Shapes, DeclaredLipschitzConstantBoundsEverySlope) {
  std::mt19937_64 rng(2);
  for (const char* s : kShapes) {
    const auto f = make_shape(s);
    const double L = f->lipschitz();
    ASSERT_TRUE(std::isfinite(L)) << s;
    double worst = 0;
    for (int i = 0; i < 100000; ++i) {
      const Vec3d p = random_point(rng, f->bounds(), 0.3);
      Vec3d q = p;
      for (int a = 0; a < 3; ++a) q[a] += std::uniform_real_distribution<double>(-1e-3, 1e-3)(rng);
      const Vec3d d = q - p;
      const double len = std::sqrt(dot(d, d));
      if (len == 0) continue;
      worst = std::max(worst, std::fabs(f->value(q) - f->value(p)) / len);
    }
    EXPECT_LE(worst, L * (1 + 1e-9)) << s;
    EXPECT_GT(worst, 0.4 * L) << s << ": the constant is not needlessly loose";
  }
  EXPECT_TRUE(std::isinf(make_shape("torture")->lipschitz()));  // no bound: never drop by it
}

TEST(Shapes, TortureIsAFunctionOfThePoint) {
  const auto a = make_shape("torture(7, 1)"), b = make_shape("torture(7, 1)"), c = make_shape("torture(8, 1)");
  std::mt19937_64 rng(3);
  int differ = 0, positive_near = 0, positive_far = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3d p = random_point(rng, a->bounds(), 0.2);
    EXPECT_EQ(a->value(p), b->value(p));
    differ += a->value(p) != c->value(p);
    const double r = std::sqrt(dot(p, p));
    if (r < 0.3) positive_near += a->value(p) > 0;
    if (r > 0.9) positive_far += a->value(p) > 0;
    if (r >= 1) { EXPECT_LT(a->value(p), 0); }
  }
  EXPECT_GT(differ, 19000);
  EXPECT_GT(positive_near, 10 * std::max(1, positive_far) / 10);
}

TEST(Shapes, ParserErrorsNameThePlace) {
  for (const char* bad : {"cube", "sphere(", "sphere(1,2)", "torus(0.4, 1)", "union(sphere)", "translate(1,2,sphere)", "sphere(nan)", "box(-1)"}) {
    try {
      make_shape(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("character"), std::string::npos) << e.what();
    }
  }
}

TEST(Shapes, RangeEnclosesEveryValueInTheBox) {
  // The interval enclosure over random boxes contains f at random points of the box, and is
  // reasonably tight on small boxes.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (const char* s : kShapes) {
    const auto f = make_shape(s);
    if (std::string(s) == "gyroid") {
      EXPECT_FALSE(f->range(f->bounds()).has_value());  // bounded through its Lipschitz constant only
      continue;
    }
    int checked = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3d c = random_point(rng, f->bounds(), 0.3);
      const double w = std::pow(2.0, -double(rng() % 12));
      const Box3 box{{c.x - w, c.y - w, c.z - w}, {c.x + w, c.y + w, c.z + w}};
      const auto r = f->range(box);
      ASSERT_TRUE(r.has_value()) << s;
      EXPECT_LE(r->lo, r->hi);
      for (int k = 0; k < 20; ++k) {
        const Vec3d p{box.lo.x + u(rng) * 2 * w, box.lo.y + u(rng) * 2 * w, box.lo.z + u(rng) * 2 * w};
        const double v = f->value(p);
        EXPECT_LE(r->lo, v) << s;
        EXPECT_GE(r->hi, v) << s;
        ++checked;
      }
      // Corners are in the box too (the extremes of these functions often sit there).
      EXPECT_LE(r->lo, f->value(box.lo));
      EXPECT_GE(r->hi, f->value(box.hi));
      EXPECT_LT(r->hi - r->lo, 12 * w * f->lipschitz() + 1e-12) << s;
    }
    EXPECT_EQ(checked, 60000);
  }
}
