// Round trips through every mesh format, plus reading files written by hand (other tools'
// conventions: 0-based TetGen, sparse Gmsh node tags, ASCII VTU, no boundary section).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_topology.hpp"
#include "meshers/io/gmsh_format.hpp"
#include "meshers/io/medit_format.hpp"
#include "meshers/io/mesh_io.hpp"
#include "meshers/io/tetgen_format.hpp"
#include "meshers/io/text_scanner.hpp"
#include "meshers/io/vtu_format.hpp"
#include "support_cube_grid_mesh.hpp"

namespace certimesh {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "certimesh_io_rt_" + name; }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Four BCC tetrahedra around the black edge (0,0,0)-(2,0,0): an octahedron, regions 1/2.
TetMesh bcc_patch() {
  TetMesh m;
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {1, 1, 1}, {1, -1, 1}, {1, -1, -1}, {1, 1, -1}};
  for (int i = 0; i < 4; ++i) {
    std::array<int32_t, 4> t{0, 1, 2 + i, 2 + (i + 1) % 4};
    const auto& v = m.vertices;
    if (orient6(v[size_t(t[0])], v[size_t(t[1])], v[size_t(t[2])], v[size_t(t[3])]) < 0) std::swap(t[2], t[3]);
    m.tets.push_back(t);
  }
  m.boundary = boundary_faces(m);
  m.tet_region = {1, 2, 1, 2};
  return m;
}

// Non-integer coordinates exercise the shortest round-trip formatting.
TetMesh grid_with_regions() {
  TetMesh m = cube_grid_mesh(2, 2, 2, 0.1);
  m.vertices[13].x += 1e-17;  // the middle vertex, off any exact decimal
  m.tet_region.resize(m.tets.size());
  for (size_t t = 0; t < m.tets.size(); ++t) m.tet_region[t] = int8_t(1 + (t % 3 == 0));
  return m;
}

void expect_same(const TetMesh& a, const TetMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i], b.vertices[i]) << "vertex " << i;
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.boundary, b.boundary);
  EXPECT_EQ(a.tet_region, b.tet_region);
}

// Surface formats: same triangles, corner by corner, over compacted vertices.
void expect_same_surface(const TetMesh& a, const TetMesh& b) {
  EXPECT_TRUE(b.tets.empty());
  EXPECT_EQ(b.vertices.size(), compact_boundary(a).vertices.size());
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  for (size_t i = 0; i < a.boundary.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(a.vertices[size_t(a.boundary[i][size_t(k)])], b.vertices[size_t(b.boundary[i][size_t(k)])]) << i;
}

class IoRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(IoRoundTrip, VolumeFormatsKeepEverything) {
  for (const TetMesh& m : {cube_grid_mesh(1, 1, 1), bcc_patch(), grid_with_regions()}) {
    // Per-format stem: .node and .ele both write foo.node/.ele/.face, and ctest -j runs them at once.
    const std::string path = tmp("vol-" + GetParam().substr(1) + GetParam());
    write_mesh(m, path);
    expect_same(m, read_mesh(path));
  }
}

INSTANTIATE_TEST_SUITE_P(IoFormats, IoRoundTrip, ::testing::Values(".vtu", ".mesh", ".msh", ".node", ".ele"),
                         [](const auto& info) { return info.param.substr(1); });

class IoSurfaceRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(IoSurfaceRoundTrip, SurfaceFormatsKeepTheBoundary) {
  TetMesh m = cube_grid_mesh(2, 1, 1, 0.5);
  m.vertices.push_back({9, 9, 9});  // unused vertex: dropped by compaction
  const std::string path = tmp("surf" + GetParam());
  write_mesh(m, path);
  expect_same_surface(m, read_mesh(path));
}

INSTANTIATE_TEST_SUITE_P(IoFormats, IoSurfaceRoundTrip, ::testing::Values(".obj", ".off", ".stl", ".ply"),
                         [](const auto& info) { return info.param.substr(1); });

// The in-memory parsers (what the fuzz targets call) read bytes exactly as the file readers
// read the file, and normalize_read_mesh adds what read_mesh adds.
TEST(IoRoundTripMisc, InMemoryParsersAgreeWithTheFileReaders) {
  const TetMesh m = grid_with_regions();
  const auto same = [&](const std::string& ext, TetMesh (*parse)(std::string_view, const std::string&)) {
    const std::string path = tmp("mem" + ext);
    write_mesh(m, path);
    TetMesh p = parse(read_file_bytes(path), path);
    normalize_read_mesh(p, path);
    expect_same(read_mesh(path), p);
  };
  same(".vtu", parse_vtu);
  same(".msh", parse_gmsh);
  same(".mesh", parse_medit);
  write_mesh(m, tmp("mem.node"));
  const std::string node = read_file_bytes(tmp("mem.node")), ele = read_file_bytes(tmp("mem.ele"));
  TetMesh t = parse_tetgen(node, ele, read_file_bytes(tmp("mem.face")), tmp("mem"));
  normalize_read_mesh(t, tmp("mem.node"));
  expect_same(read_mesh(tmp("mem.node")), t);
  TetMesh no_face = parse_tetgen(node, ele, std::nullopt, tmp("mem"));
  EXPECT_TRUE(no_face.boundary.empty());
  normalize_read_mesh(no_face, tmp("mem.node"));
  EXPECT_EQ(no_face.boundary, boundary_faces(no_face));
  EXPECT_EQ(no_face.boundary.size(), m.boundary.size());
  // Errors name the given path (and, for TetGen, which of the files).
  try {
    parse_tetgen(node, "1 4 0\n1 1 2 3 999\n", std::nullopt, "in-memory");
    ADD_FAILURE() << "accepted a vertex out of range";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("in-memory.ele:2: tetrahedron vertex 999 out of range", 0), 0u) << e.what();
  }
  EXPECT_THROW(parse_gmsh("$MeshFormat\n2.2 0 8\n", "bytes.msh"), InputError);
}

TEST(IoRoundTripMisc, ExtensionIsCaseInsensitive) {
  const TetMesh m = bcc_patch();
  write_mesh(m, tmp("upper.VTU"));
  expect_same(m, read_mesh(tmp("upper.VTU")));
}

TEST(IoRoundTripMisc, TetgenWritesAllThreeFiles) {
  write_mesh(bcc_patch(), tmp("tg.ele"));
  for (const char* e : {".node", ".ele", ".face"}) EXPECT_TRUE(std::filesystem::exists(tmp(std::string("tg") + e))) << e;
}

TEST(IoRoundTripMisc, EmptyMesh) {
  for (const char* e : {".vtu", ".mesh", ".msh", ".node"}) {
    write_mesh(TetMesh{}, tmp(std::string("empty") + e));
    const TetMesh r = read_mesh(tmp(std::string("empty") + e));
    EXPECT_TRUE(r.vertices.empty() && r.tets.empty() && r.boundary.empty()) << e;
  }
}

TEST(IoRoundTripMisc, UnknownExtensionAndUnwritablePath) {
  try {
    write_mesh(bcc_patch(), tmp("x.xyz"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.xyz"), std::string::npos);
  }
  const std::string bad = "/nonexistent-dir/certimesh/out.vtu";
  try {
    write_mesh(bcc_patch(), bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos);
  }
  EXPECT_THROW(read_mesh("/nonexistent-dir/in.mesh"), InputError);
}

TEST(IoRoundTripMisc, MeditWithoutTrianglesGetsComputedBoundary) {
  const std::string p = tmp("noboundary.mesh");
  write_text(p,
             "# a regular-ish tet\nMeshVersionFormatted 1\nDimension\n3\nVertices\n4\n"
             "0 0 0 7\n1 0 0 7\n0 1 0 7\n0 0 1 7\nCorners 1 1\nTetrahedra\n1\n1 2 3 4 0\nEnd\n");
  const TetMesh m = read_mesh(p);
  ASSERT_EQ(m.tets.size(), 1u);
  EXPECT_EQ(m.boundary.size(), 4u);
  EXPECT_EQ(m.tet_region, std::vector<int8_t>{0});  // reference 0 is kept: not all 1
  EXPECT_EQ(face_census(m).boundary_mismatch, 0);
}

TEST(IoRoundTripMisc, TetgenZeroBasedWithAttributesAndNoFace) {
  write_text(tmp("zb.node"), "4 3 1 1\n0 0 0 0 5.5 1\n1 1 0 0 5.5 1\n2 0 1 0 5.5 1\n3 0 0 1 5.5 0\n");
  write_text(tmp("zb.ele"), "# tets\n1 4 1\n0 0 1 2 3 2\n");
  std::filesystem::remove(tmp("zb.face"));
  const TetMesh m = read_mesh(tmp("zb.node"));
  EXPECT_EQ(m.tets, (std::vector<std::array<int32_t, 4>>{{0, 1, 2, 3}}));
  EXPECT_EQ(m.tet_region, std::vector<int8_t>{2});
  EXPECT_EQ(m.boundary.size(), 4u);
}

TEST(IoRoundTripMisc, GmshSparseTagsAndExtraSections) {
  const std::string p = tmp("sparse.msh");
  write_text(p,
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 7 \"solid\"\n$EndPhysicalNames\n"
             "$Entities\n0 0 0 1\n5 0 0 0 1 1 1 1 7 0\n$EndEntities\n"
             "$Nodes\n2 4 10 100000\n3 5 0 2\n10\n20\n0 0 0\n1 0 0\n3 5 0 2\n500\n100000\n0 1 0\n0 0 1\n$EndNodes\n"
             "$Elements\n2 2 3 9\n3 5 4 1\n9 10 20 500 100000\n1 5 1 1\n3 10 20\n$EndElements\n");
  const TetMesh m = read_mesh(p);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.tets, (std::vector<std::array<int32_t, 4>>{{0, 1, 2, 3}}));
  EXPECT_EQ(m.tet_region, std::vector<int8_t>{7});  // from the physical tag
  EXPECT_EQ(m.boundary.size(), 4u);                  // no triangles in the file: computed
}

TEST(IoRoundTripMisc, AsciiVtu) {
  const std::string p = tmp("ascii.vtu");
  write_text(p,
             "<?xml version=\"1.0\"?>\n<!-- hand written -->\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             " <UnstructuredGrid>\n  <Piece NumberOfPoints=\"4\" NumberOfCells=\"2\">\n"
             "   <Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n"
             "    0 0 0  1 0 0  0 1 0  0 0 1\n   </DataArray></Points>\n"
             "   <Cells>\n    <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 0 2 1</DataArray>\n"
             "    <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4 7</DataArray>\n"
             "    <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10 5</DataArray>\n   </Cells>\n"
             "   <CellData><DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">2 0</DataArray></CellData>\n"
             "  </Piece>\n </UnstructuredGrid>\n</VTKFile>\n");
  const TetMesh m = read_mesh(p);
  EXPECT_EQ(m.tets, (std::vector<std::array<int32_t, 4>>{{0, 1, 2, 3}}));
  EXPECT_EQ(m.boundary, (std::vector<std::array<int32_t, 3>>{{0, 2, 1}}));
  EXPECT_EQ(m.tet_region, std::vector<int8_t>{2});
}

TEST(IoRoundTripMisc, ObjPolygonsAndRelativeIndices) {
  const std::string p = tmp("quad.obj");
  write_text(p, "o square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf -4//1 -3//1 -2//1 -1//1\n");
  const TetMesh m = read_mesh(p);
  EXPECT_EQ(m.boundary, (std::vector<std::array<int32_t, 3>>{{0, 1, 2}, {0, 2, 3}}));
}

TEST(IoRoundTripMisc, OffHeaderVariants) {
  const std::vector<std::array<int32_t, 3>> quad{{0, 1, 2}, {0, 2, 3}};
  for (const std::string text : {
           "OFF 4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
           "# no keyword\n4 1\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n",
           "COFF\n# colours\n4 1 4\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n1 1 0 1 0 0 1\n0 1 0 1 0 0 1\n4 0 1 2 3 255 0 0\n",
           "STNOFF\r\n4 1 0\r\n0 0 0 0 0 1 0 0\r\n1 0 0 0 0 1 1 0\r\n1 1 0 0 0 1 1 1\r\n0 1 0 0 0 1 0 1\r\n4 0 1 2 3\r\n",
       }) {
    const std::string p = tmp("variant.off");
    write_text(p, text);
    const TetMesh m = read_mesh(p);
    EXPECT_EQ(m.vertices.size(), 4u) << text;
    EXPECT_EQ(m.vertices[2], (Vec3d{1, 1, 0})) << text;
    EXPECT_EQ(m.boundary, quad) << text;
  }
}

TEST(IoRoundTripMisc, ObjCornerFormsCommentsAndContinuations) {
  const std::string p = tmp("forms.obj");
  write_text(p, "# c\r\nv 0 0 0 1\r\nv 1 0 0 # trailing\r\nv 1 1 0\r\nvt 0 0\r\nvn 0 0 1\r\nv 0 1 0 0.5 0.5 0.5\r\n"
                "f 1/1 2/1/1 \\\r\n  3//1 4\r\nf -3 -2 -1\r\nl 1 2\r\n");
  const TetMesh m = read_mesh(p);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.boundary, (std::vector<std::array<int32_t, 3>>{{0, 1, 2}, {0, 2, 3}, {1, 2, 3}}));
}

TEST(IoRoundTripMisc, AsciiStlMergesCorners) {
  const std::string p = tmp("two.stl");
  write_text(p,
             "solid two\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
             "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid two\n");
  const TetMesh m = read_mesh(p);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.boundary.size(), 2u);
}

}  // namespace
}  // namespace certimesh
