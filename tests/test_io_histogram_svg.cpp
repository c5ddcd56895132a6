// The dihedral histogram SVG: self-contained, red 1/20 bars for the clipped peaks, extremes
// in the caption, unwritable path rejected.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>

#include "geometry/errors.hpp"
#include "meshers/io/histogram_svg.hpp"
#include "support_cube_grid_mesh.hpp"

namespace certimesh {
namespace {

TEST(IoHistogramSvg, PeaksAreRedAndExtremesPrinted) {
  MeshQuality q = measure_quality(cube_grid_mesh(3, 3, 3));
  q.dihedral_histogram_2deg[10] += 3;  // a few small angles beside the big 45/60/90 peaks
  q.dihedral_histogram_2deg[11] += 2;
  q.dihedral_histogram_2deg[12] += 1;
  q.dihedral_histogram_2deg[70] += 2;
  const std::string svg = dihedral_histogram_svg(q, "grid <3x3x3> & co");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("grid &lt;3x3x3&gt; &amp; co"), std::string::npos);
  EXPECT_NE(svg.find("multiply the heights of the red bars by 20"), std::string::npos);
  EXPECT_NE(svg.find("45.00° and 90.00°"), std::string::npos);
  // Three peaks (45°, 60°, 90° bins), each clipped and drawn in red.
  const size_t red = svg.find("<g fill=\"#d62728\">");
  ASSERT_NE(red, std::string::npos);
  const std::string reds = svg.substr(red, svg.find("</g>", red) - red);
  size_t n = 0;
  for (size_t p = reds.find("<rect"); p != std::string::npos; p = reds.find("<rect", p + 1)) ++n;
  EXPECT_GE(n, 3u);
  for (int d = 0; d <= 180; d += 30) EXPECT_NE(svg.find(fmt::format(">{}°<", d)), std::string::npos) << d;
  // Self-contained: no scripts, no external references beyond the SVG namespace.
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("href"), std::string::npos);
  EXPECT_EQ(svg.find("@import"), std::string::npos);
}

TEST(IoHistogramSvg, WritesAndRejectsUnwritable) {
  const MeshQuality q = measure_quality(cube_grid_mesh(1, 1, 1));
  const std::string p = ::testing::TempDir() + "certimesh_hist.svg";
  write_dihedral_histogram_svg(q, p, "cube");
  std::ifstream f(p);
  const std::string s{std::istreambuf_iterator<char>(f), {}};
  EXPECT_NE(s.find("<svg"), std::string::npos);
  EXPECT_THROW(write_dihedral_histogram_svg(q, "/nonexistent-dir/h.svg", "x"), InputError);
  try {
    write_dihedral_histogram_svg(q, "/nonexistent-dir/h.svg", "x");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/h.svg"), std::string::npos);
  }
}

TEST(IoHistogramSvg, EmptyMeshStillRenders) {
  const std::string svg = dihedral_histogram_svg(measure_quality(TetMesh{}), "empty");
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("extreme"), std::string::npos);
}

}  // namespace
}  // namespace certimesh
