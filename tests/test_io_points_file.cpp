// The points file of `certimesh refine --points` (meshers/io/points_file): comments, blank
// lines and trailing comments are skipped; a missing file, a non-finite coordinate or a line
// without three coordinates is an InputError.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "geometry/errors.hpp"
#include "meshers/io/points_file.hpp"

using namespace certimesh;

namespace {

TEST(IoPointsFile, CommentsBlankLinesAndBadLines) {
  const std::string path = ::testing::TempDir() + "points-file.txt";
  {
    FILE* fp = std::fopen(path.c_str(), "w");
    std::fputs("# comment\n0.1 0.2 0.3\n\n  -1e-3 2 3   # trailing\n", fp);
    std::fclose(fp);
  }
  const auto pts = read_points_file(path);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1].x, -1e-3);
  EXPECT_THROW(read_points_file(path + ".missing"), InputError);
  {
    FILE* fp = std::fopen(path.c_str(), "w");
    std::fputs("0 0 nan\n", fp);
    std::fclose(fp);
  }
  EXPECT_THROW(read_points_file(path), InputError);
  {
    FILE* fp = std::fopen(path.c_str(), "w");
    std::fputs("0 0\n", fp);
    std::fclose(fp);
  }
  EXPECT_THROW(read_points_file(path), InputError);
}

}  // namespace
