// The image cut function: values at voxel centres, trilinear in between, negative outside
// the image; range() encloses every sampled value; lipschitz() bounds sampled slopes;
// one seed per connected component; a bad selection is a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/errors.hpp"
#include "meshers/domains/image_domain.hpp"

namespace certimesh {
namespace {

VolumeImage random_image(std::mt19937& rng, ScalarType t, std::array<int64_t, 3> n, Vec3d spacing) {
  VolumeImage im = VolumeImage::zeros(n, t, spacing, {0.3, -0.7, 1.1});
  std::uniform_int_distribution<int> d(0, 3);
  for (size_t v = 0; v < im.voxel_count(); ++v) im.set(v, d(rng));
  return im;
}

TEST(ImageDomain, VoxelCentresTrilinearAndOutside) {
  VolumeImage im = VolumeImage::zeros({3, 3, 3}, ScalarType::Float32, {0.5, 1, 2}, {1, 2, 3});
  for (size_t v = 0; v < im.voxel_count(); ++v) im.set(v, double(v % 3) + 0.25 * double(v / 9));  // linear in i and k
  const auto f = make_image_cut_function(im, 1.0, std::nullopt);
  EXPECT_DOUBLE_EQ(f->value(im.centre(1, 1, 1)), 0.25);
  EXPECT_DOUBLE_EQ(f->value(im.centre(2, 0, 2)), 1.5);
  // Linear data is reproduced exactly between centres.
  EXPECT_DOUBLE_EQ(f->value({1.25, 2.3, 4.0}), 0.5 + 0.125 - 1);
  // Outside: negative everywhere, and the domain lies inside bounds().
  const Box3 b = f->bounds();
  for (const Vec3d& p : {Vec3d{-5, 2, 3}, Vec3d{1.2, 100, 3}, Vec3d{b.hi.x, b.hi.y, b.hi.z}, Vec3d{b.lo.x, 2.5, 5}})
    EXPECT_LT(f->value(p), 0) << p.x << " " << p.y << " " << p.z;
  const auto inverted = make_image_cut_function(im, 1.0, std::nullopt, true);
  EXPECT_DOUBLE_EQ(inverted->value(im.centre(1, 1, 1)), -0.25);
  EXPECT_DOUBLE_EQ(inverted->value(im.centre(0, 0, 0)), 1);
}

TEST(ImageDomain, LabelSurfaceLiesHalfwayBetweenVoxels) {
  VolumeImage im = VolumeImage::zeros({4, 1, 1}, ScalarType::UInt16, {1, 1, 1}, {0, 0, 0});
  im.set(1, 7);
  im.set(2, 7);
  const auto f = make_image_cut_function(im, std::nullopt, int64_t(7));
  EXPECT_DOUBLE_EQ(f->value({1, 0, 0}), 0.5);
  EXPECT_DOUBLE_EQ(f->value({0.5, 0, 0}), 0);
  EXPECT_DOUBLE_EQ(f->value({2.5, 0, 0}), 0);
  EXPECT_LT(f->value({0.25, 0, 0}), 0);
  // Across the padding the surface is halfway too (the image border is y = 0 here).
  EXPECT_DOUBLE_EQ(f->value({1, 0.5, 0}), 0);
  EXPECT_DOUBLE_EQ(f->value({1, -0.5, 0}), 0);
  EXPECT_LT(f->value({1, 0.75, 0}), 0);
  EXPECT_EQ(f->seeds().size(), 1u);
  EXPECT_DOUBLE_EQ(f->lipschitz(), std::sqrt(3.0) * (1 + 1e-9));
}

TEST(ImageDomain, RangeEnclosesAndLipschitzBoundsRandomSamples) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 6; ++trial) {
    const VolumeImage im = random_image(rng, trial % 2 ? ScalarType::UInt8 : ScalarType::Float64, {7, 5, 6},
                                        trial < 3 ? Vec3d{0.3, 0.5, 0.2} : Vec3d{-0.4, 0.25, 0.6});
    const auto f = trial % 2 ? make_image_cut_function(im, std::nullopt, int64_t(2)) : make_image_cut_function(im, 1.5, std::nullopt);
    const Box3 b = f->bounds();
    std::uniform_real_distribution<double> u(-0.2, 1.2);
    double worst = 0;
    for (int s = 0; s < 400; ++s) {
      Box3 box;
      for (int a = 0; a < 3; ++a) {
        const double x = b.lo[a] + u(rng) * (b.hi[a] - b.lo[a]), w = 0.3 * std::abs(u(rng)) * (b.hi[a] - b.lo[a]);
        box.lo[a] = x;
        box.hi[a] = x + (s % 5 == 0 ? 0 : w);
      }
      const auto r = f->range(box);
      ASSERT_TRUE(r);
      Vec3d p, q;
      for (int a = 0; a < 3; ++a) {
        p[a] = box.lo[a] + (u(rng) + 0.2) / 1.4 * (box.hi[a] - box.lo[a]);
        q[a] = p[a] + 0.01 * (u(rng) - 0.5);
      }
      const double fp = f->value(p);
      EXPECT_LE(r->lo, fp);
      EXPECT_GE(r->hi, fp);
      EXPECT_LE(r->lo, f->value(box.lo));
      EXPECT_GE(r->hi, f->value(box.hi));
      const Vec3d d = p - q;
      const double len = std::sqrt(dot(d, d));
      if (len > 0) worst = std::max(worst, std::abs(fp - f->value(q)) / len);
    }
    EXPECT_LE(worst, f->lipschitz());
    EXPECT_GT(worst, 0.1 * f->lipschitz()) << "the bound should not be grossly loose on random data";
    // Everything outside bounds() is negative.
    for (int s = 0; s < 50; ++s) {
      Vec3d p{b.hi.x + std::abs(u(rng)), b.lo.y - std::abs(u(rng)), b.lo.z + u(rng)};
      EXPECT_LT(f->value(p), 0);
    }
  }
}

TEST(ImageDomain, OneSeedPerComponentInsideIt) {
  VolumeImage im = VolumeImage::zeros({9, 5, 5}, ScalarType::UInt8, {1, 1, 1}, {0, 0, 0});
  for (int64_t i : {1, 2, 3}) im.set(im.index(i, 2, 2), 1);   // a bar
  im.set(im.index(6, 1, 1), 1);                               // diagonal neighbours: two components of f > 0
  im.set(im.index(7, 2, 2), 1);
  const auto f = make_image_cut_function(im, std::nullopt, int64_t(1));
  const auto seeds = f->seeds();
  EXPECT_EQ(seeds.size(), 3u);
  for (const Vec3d& s : seeds) EXPECT_GT(f->value(s), 0);
  // Between the diagonal neighbours f is not positive: they are different components.
  EXPECT_LE(f->value({6.5, 1.5, 1.5}), 0);
}

TEST(ImageDomain, BadSelectionIsAClearError) {
  VolumeImage im = VolumeImage::zeros({2, 2, 2}, ScalarType::UInt8);
  im.set(0, 3);
  EXPECT_THROW(make_image_cut_function(im, std::nullopt, std::nullopt), InputError);
  EXPECT_THROW(make_image_cut_function(im, 1.0, int64_t(3)), InputError);
  EXPECT_THROW(make_image_cut_function(im, std::nan(""), std::nullopt), InputError);
  EXPECT_THROW(make_image_cut_function(im, 3.0, std::nullopt), InputError);  // nothing above 3
  EXPECT_THROW(make_image_cut_function(im, std::nullopt, int64_t(4)), InputError);
  EXPECT_NO_THROW(make_image_cut_function(im, 2.5, std::nullopt));
  EXPECT_NO_THROW(make_image_cut_function(im, std::nullopt, int64_t(0)));
}

}  // namespace
}  // namespace certimesh
