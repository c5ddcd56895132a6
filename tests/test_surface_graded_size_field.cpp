// Sizing fields of the surface-graded mesher (meshers/stuffing/size_field.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "geometry/errors.hpp"
#include "meshers/domains/shapes.hpp"
#include "meshers/stuffing/size_field.hpp"
#include "support_cli.hpp"

namespace certimesh::stuffing {
namespace {

TEST(SurfaceGradedSizeField, Expressions) {
  EXPECT_DOUBLE_EQ(parse_size_field("const:0.5")->at({3, 4, 5}), 0.5);
  EXPECT_DOUBLE_EQ(parse_size_field("point:1,0,0:0.1:2")->at({1, 3, 4}), 0.1 + 2 * 5);
  EXPECT_DOUBLE_EQ(parse_size_field("plane:0,0,2,2:0.1:1")->at({7, 7, 3}), 0.1 + 2);
  EXPECT_DOUBLE_EQ(parse_size_field("shell:0,0,0,1:0.1:1")->at({0, 3, 0}), 0.1 + 2);
  EXPECT_DOUBLE_EQ(parse_size_field("shell:0,0,0,1:0.1:1")->at({0, 0, 0.5}), 0.1 + 0.5);
}

TEST(SurfaceGradedSizeField, FromAFile) {
  const std::string path = test_support::temp_path("size-field.txt");
  std::ofstream(path) << "point:0,0,0:0.2:1\n";
  EXPECT_DOUBLE_EQ(parse_size_field(path)->at({0, 0, 1}), 1.2);
  std::remove(path.c_str());
}

TEST(SurfaceGradedSizeField, BadInputIsOneClearError) {
  for (const char* bad : {"const:0", "const:-1", "const:x", "point:0,0:0.1:1", "point:0,0,0:0.1:-1", "plane:0,0,0,1:0.1:1", "blob:1", "shell:0,0,0,-1:0.1:1",
                          "/no/such/file"})
    EXPECT_THROW(parse_size_field(bad), InputError) << bad;
}

TEST(SurfaceGradedSizeField, CurvatureOfASphereIsItsMeanCurvature) {
  // f = 1 − |p|: div(∇f/|∇f|) = −2/|p| on the level set through p, so h = c·|p|/2.
  const auto f = make_shape("sphere");
  const auto h = curvature_size_field(*f, 1.0, 0.01, 10, 1e-3);
  EXPECT_NEAR(h->at({1, 0, 0}), 0.5, 1e-3);
  EXPECT_NEAR(h->at({0, 0.4, 0.3}), 0.25, 1e-3);
  // Clamped to [h_min, h_max].
  EXPECT_NEAR(curvature_size_field(*f, 1.0, 0.7, 10, 1e-3)->at({1, 0, 0}), 0.7, 1e-12);
  EXPECT_NEAR(curvature_size_field(*f, 1.0, 0.01, 0.3, 1e-3)->at({1, 0, 0}), 0.3, 1e-12);
}

}  // namespace
}  // namespace certimesh::stuffing
