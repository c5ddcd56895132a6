// Binary STL detection by size (84 + 50·n), even when the header says "solid"; truncated
// binaries are reported with the byte offset; ASCII with several solids.
#include <gtest/gtest.h>

#include <cstring>

#include "geometry/errors.hpp"
#include "meshers/io/stl_format.hpp"

namespace certimesh {
namespace {

std::string binary_stl(const std::string& header, const std::vector<std::array<float, 9>>& tris) {
  std::string s = header;
  s.resize(80, '\0');
  const uint32_t n = uint32_t(tris.size());
  s.append(reinterpret_cast<const char*>(&n), 4);  // the test host is little-endian (checked below)
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 1};
    s.append(reinterpret_cast<const char*>(normal), 12);
    s.append(reinterpret_cast<const char*>(t.data()), 36);
    s.append(2, '\0');
  }
  return s;
}

const std::vector<std::array<float, 9>> kTwo{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};

TEST(IoStlBinary, SolidHeaderButBinarySize) {
  ASSERT_EQ(uint16_t(1), *reinterpret_cast<const uint16_t*>("\1\0"));
  const TetMesh m = parse_stl(binary_stl("solid exported by some CAD tool", kTwo), "s.stl");
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.boundary, (std::vector<std::array<int32_t, 3>>{{0, 1, 2}, {1, 3, 2}}));
  EXPECT_EQ(m.vertices[3], (Vec3d{1, 1, 0}));
}

void expect_error(const std::string& data, const std::string& what) {
  try {
    parse_stl(data, "x.stl");
    ADD_FAILURE() << "accepted: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(IoStlBinary, TruncatedOrPaddedBinaryIsReportedAtTheCount) {
  const std::string good = binary_stl("binary", kTwo);
  expect_error(good.substr(0, good.size() - 1), "x.stl: byte offset 80: binary STL of 2 triangles must be 84 + 50·2 = 184 bytes long, the file has 183");
  expect_error(good + "x", "the file has 185");
  // Starts with "solid" but holds NUL bytes: a binary file of the wrong size, not ASCII.
  const std::string solid = binary_stl("solid", kTwo);
  expect_error(solid.substr(0, solid.size() - 10), "byte offset 80: binary STL of 2 triangles");
  expect_error("solid", "x.stl:1: unexpected end of file, expected 'facet' or 'endsolid'");
  expect_error("sol", "x.stl: byte offset 0: not an STL file");
  std::string inf = good;
  const float big = std::numeric_limits<float>::infinity();
  std::memcpy(inf.data() + 84 + 50 + 12 + 12 + 4, &big, 4);
  expect_error(inf, "x.stl: byte offset 158: triangle 1 has a non-finite coordinate");
}

TEST(IoStlBinary, AsciiSeveralSolidsAndNanNormals) {
  const std::string a =
      "solid a\n facet normal nan nan nan\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\n"
      "endsolid a\nsolid b\n FACET NORMAL 0 0 1\n  OUTER LOOP\n   VERTEX 1 0 0\n   VERTEX 1 1 0\n   VERTEX 0 1 0\n  ENDLOOP\n ENDFACET\nENDSOLID b\n";
  const TetMesh m = parse_stl(a, "a.stl");
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.boundary.size(), 2u);
  expect_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 nan\n", "x.stl:5: z is not finite");
  expect_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n", "x.stl:5: expected 'vertex', got 'endloop'");
  expect_error("solid a\nendsolid a\ngarbage\n", "x.stl:3: expected 'solid', got 'garbage'");
}

}  // namespace
}  // namespace certimesh
