// PLY: ASCII and both binary byte orders, any numeric vertex type, any integer list types,
// vertex_indices or vertex_index, unknown elements and properties skipped; clean errors.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "geometry/errors.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/io/ply_format.hpp"

namespace certimesh {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "certimesh_io_ply_" + name; }

template <class T>
void put(std::string& s, T v, bool big) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  if (big) std::reverse(b, b + sizeof v);
  s.append(b, sizeof v);
}

const std::vector<std::array<int32_t, 3>> kQuadTris{{0, 1, 2}, {0, 2, 3}};

TEST(IoPly, AsciiWithExtrasAndAQuad) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment hand made\r\nobj_info x\r\nelement vertex 4\r\nproperty float x\r\nproperty float y\r\n"
      "property float z\r\nproperty uchar red\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\nproperty float q\r\n"
      "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\nend_header\r\n"
      "0 0 0 255\r\n1 0 0 255\r\n1 1 0.5 nan\r\n0 1 0 0\r\n4 0 1 2 3 0.5\r\n0 1\r\n";
  const TetMesh m = parse_ply(text, "a.ply");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[2], (Vec3d{1, 1, 0.5}));
  EXPECT_EQ(m.boundary, kQuadTris);
}

TEST(IoPly, BinaryBothByteOrdersAndEveryType) {
  for (const bool big : {false, true}) {
    std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 4\nproperty short x\nproperty double y\nproperty char skip\nproperty uint8 z\n"
                    "element face 1\nproperty uchar flags\nproperty list uint16 uint64 vertex_index\nend_header\n";
    const double ys[4] = {0, 0, 1, 1};
    for (int i = 0; i < 4; ++i) {
      put<int16_t>(s, int16_t(i == 1 || i == 2 ? -3 : 0), big);
      put<double>(s, ys[i], big);
      put<int8_t>(s, -1, big);
      put<uint8_t>(s, uint8_t(200), big);
    }
    put<uint8_t>(s, 9, big);
    put<uint16_t>(s, 4, big);
    for (uint64_t v : {0, 1, 2, 3}) put<uint64_t>(s, v, big);
    const TetMesh m = parse_ply(s, "b.ply");
    ASSERT_EQ(m.vertices.size(), 4u) << big;
    EXPECT_EQ(m.vertices[1], (Vec3d{-3, 0, 200})) << big;
    EXPECT_EQ(m.boundary, kQuadTris) << big;
  }
}

TEST(IoPly, RoundTripThroughReadMesh) {
  TetMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1.0 / 3}};
  m.boundary = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  write_mesh(m, tmp("rt.ply"));
  const TetMesh r = read_mesh(tmp("rt.ply"));
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.boundary, m.boundary);
}

void expect_error(const std::string& data, const std::string& what) {
  try {
    parse_ply(data, "bad.ply");
    ADD_FAILURE() << "accepted: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

const std::string kHead = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";

TEST(IoPly, MalformedInputIsACleanError) {
  expect_error("", "bad.ply:1: no 'end_header'");
  expect_error("plyx\nend_header\n", "bad.ply:1: not a PLY file");
  expect_error("ply\nformat binary 1.0\nend_header\n", "bad.ply:2: unknown PLY format");
  expect_error("ply\nelement vertex 1\nend_header\n", "no 'format' line");
  expect_error("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "bad.ply:3: property before any element");
  expect_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", "bad.ply:3: element vertex has no property z");
  expect_error(kHead + "property complex w\nend_header\n", "bad.ply:7: unknown PLY type 'complex'");
  expect_error(kHead + "element face 1\nproperty list float int vertex_indices\nend_header\n", "not an integer type");
  expect_error(kHead + "element face 1\nproperty list uchar float vertex_indices\nend_header\n", "non-integer type");
  expect_error(kHead + "element face 1\nproperty int vertex_indices\nend_header\n", "is not a list");
  expect_error(kHead + "end_header\n0 0 0\n1 0 0\n", "bad.ply:10: unexpected end of file, expected x");
  expect_error(kHead + "end_header\n0 0 0\n1 0 0\n0 inf 0\n", "bad.ply:10: y is not finite");
  expect_error(kHead + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
               "bad.ply:13: face vertex 3 out of range (have 3 vertices)");
  expect_error(kHead + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
               "bad.ply:13: face with 2 vertices");
  expect_error(kHead + "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n300 0 1\n",
               "list count 300 out of range for uint8");
  expect_error(kHead + "end_header\n0 0 0\n1 0 0\n0 1 0\n9\n", "bad.ply:11: data after the last element");
  expect_error("ply\nformat ascii 1.0\nend_header\n0 0 0\n", "bad.ply:4: data after the last element");  // fuzz: no elements at all
  // A lying count must not allocate; binary errors give the byte offset.
  expect_error("ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
               "bad.ply:3: too many vertices (4000000000)");
  expect_error("ply\nformat binary_little_endian 1.0\nelement edge 40000000\nproperty int a\nend_header\n",
               "bad.ply:3: element edge count 40000000 is more than the rest of the file can hold");
  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  const size_t body = bin.size();
  for (float f : {0.f, 0.f, 0.f}) put<float>(bin, f, false);
  std::string lie = bin;
  put<uint32_t>(lie, 0xfffffff0u, false);
  expect_error(lie, "bad.ply: byte offset " + std::to_string(body + 12) + ": list of 4294967280 entries runs past the end");
  std::string neg = bin;
  put<uint32_t>(neg, 3, false);
  for (int32_t v : {0, 0, -1}) put<int32_t>(neg, v, false);
  expect_error(neg, "bad.ply: byte offset " + std::to_string(body + 16) + ": face vertex -1 out of range");
  std::string cut = bin;
  put<uint32_t>(cut, 3, false);
  put<int32_t>(cut, 0, false);
  expect_error(cut, "bad.ply: byte offset " + std::to_string(body + 12) + ": list of 3 entries runs past the end");
  std::string cut2 = bin.substr(0, body);
  put<float>(cut2, 0.f, false);
  expect_error(cut2, "bad.ply: byte offset " + std::to_string(body + 4) + ": file ends inside a property");
  std::string nan = bin.substr(0, body);
  put<float>(nan, 0.f, false);
  put<float>(nan, std::numeric_limits<float>::quiet_NaN(), false);
  expect_error(nan, "bad.ply: byte offset " + std::to_string(body + 4) + ": vertex 0 has a non-finite y");
}

}  // namespace
}  // namespace certimesh
