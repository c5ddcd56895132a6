// Malformed input: every reader must throw InputError naming the file (and the line for
// text formats), never crash, never hang, never index out of bounds.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "geometry/errors.hpp"
#include "meshers/io/mesh_io.hpp"
#include "support_cube_grid_mesh.hpp"

namespace certimesh {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "certimesh_io_bad_" + name; }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

// Writes `text` to `name` and expects read_mesh to throw an InputError whose message
// names the file (or `named`, a companion file) and contains `what`.
void expect_rejected(const std::string& name, const std::string& text, const std::string& what = "",
                     const std::string& named = "") {
  const std::string p = tmp(name);
  write_text(p, text);
  const std::string blamed = named.empty() ? p : tmp(named);
  try {
    read_mesh(p);
    ADD_FAILURE() << name << ": accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(blamed), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << "wanted '" << what << "' in: " << msg;
  }
}

const std::string kMeditHead = "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";

TEST(IoMalformed, Medit) {
  expect_rejected("hdr.mesh", "MeshVersion 2\n", "MeshVersionFormatted");
  expect_rejected("trunc.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n", "end of file");
  expect_rejected("short.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n", "more than the rest");
  expect_rejected("badidx.mesh", kMeditHead + "Tetrahedra\n1\n1 2 3 9 1\nEnd\n", ":11: tetrahedron vertex 9 out of range");
  expect_rejected("zeroidx.mesh", kMeditHead + "Triangles\n1\n0 1 2 1\nEnd\n", "out of range");
  expect_rejected("nan.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 nan 0 0\n", ":5: y is not finite");
  expect_rejected("inf.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 inf 0\n", "not finite");
  expect_rejected("huge.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n999999999999\n0 0 0 0\n", "more than");
  expect_rejected("dim2.mesh", "MeshVersionFormatted 2\nDimension 2\n", "Dimension 3");
  expect_rejected("kw.mesh", kMeditHead + "Bogus\n1\n", "unknown Medit keyword");
  expect_rejected("word.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\nfour\n", "integer");
  expect_rejected("region.mesh", kMeditHead + "Tetrahedra\n1\n1 2 3 4 300\nEnd\n", "region");
  expect_rejected("order.mesh", "MeshVersionFormatted 2\nTetrahedra\n1\n1 2 3 4 1\n", "before the Vertices");
  expect_rejected("empty.mesh", "", "MeshVersionFormatted");
}

const std::string kMshNodes =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n";

TEST(IoMalformed, Gmsh) {
  expect_rejected("v22.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", "version 2.2");
  expect_rejected("bin.msh", "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n", "binary");
  expect_rejected("nohdr.msh", "$Nodes\n0 0 0 0\n$EndNodes\n", "$MeshFormat");
  expect_rejected("trunc.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n", "end of file");
  expect_rejected("node.msh", kMshNodes + "$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 99\n$EndElements\n", ":19: element refers to unknown node 99");
  expect_rejected("nan.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n3 1 0 1\n1\nnan 0 0\n$EndNodes\n", "not finite");
  expect_rejected("dup.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n3 1 0 2\n1\n1\n0 0 0\n1 0 0\n$EndNodes\n", "duplicate");
  expect_rejected("more.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 2\n3 1 0 2\n1\n2\n0 0 0\n1 0 0\n$EndNodes\n", "more nodes");
  expect_rejected("type.msh", kMshNodes + "$Elements\n1 1 1 1\n3 1 99 1\n1 1 2 3 4\n$EndElements\n", "element type 99");
  expect_rejected("unterminated.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Comments\nhello\n", "section $Comments");
  expect_rejected("noend.msh", kMshNodes + "$Elements\n0 0 0 0\n", "$EndElements");
}

TEST(IoMalformed, Tetgen) {
  write_text(tmp("tg1.node"), "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  expect_rejected("tg1.ele", "1 4 0\n1 1 2 3 5\n", "tg1.ele:2: tetrahedron vertex 5 out of range");
  expect_rejected("tg2.node", "2 3 0 0\n1 0 0 0\n2 nan 0 0\n", "tg2.node:3: x is not finite");
  expect_rejected("tg3.node", "2 3 0 0\n1 0 0 0\n5 0 0 0\n", "out of sequence");
  expect_rejected("tg4.node", "2 2 0 0\n", "3-dimensional");
  // A missing .ele is named in the message.
  write_text(tmp("tg5.node"), "1 3 0 0\n1 0 0 0\n");
  EXPECT_THROW(
      {
        try {
          read_mesh(tmp("tg5.node"));
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find(tmp("tg5.ele") + ": cannot open"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  // A bad .face is reported with its own name and line.
  write_text(tmp("tg6.node"), "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  write_text(tmp("tg6.face"), "1 0\n1 1 2 7\n");
  expect_rejected("tg6.ele", "1 4 0\n1 1 2 3 4\n", "tg6.face:2: face vertex 7", "tg6.face");
  write_text(tmp("tg6.face"), "1 0\n1 1 2 3\n");
  EXPECT_NO_THROW(read_mesh(tmp("tg6.ele")));
}

TEST(IoMalformed, Vtu) {
  expect_rejected("notxml.vtu", "hello world", "VTKFile");
  expect_rejected("type.vtu", "<VTKFile type=\"PolyData\"></VTKFile>", "not UnstructuredGrid");
  expect_rejected("zlib.vtu", "<VTKFile type=\"UnstructuredGrid\" compressor=\"vtkZLibDataCompressor\">", "compressed");
  const std::string head =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n";
  const auto cells = [](const std::string& conn, const std::string& offs, const std::string& types) {
    return "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" + conn +
           "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" + offs +
           "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
           "</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>\n";
  };
  expect_rejected("conn.vtu", head + cells("0 1 2 7", "4", "10"), "connectivity entry 3 value 7");
  expect_rejected("offs.vtu", head + cells("0 1 2 3", "9", "10"), "cell offset");
  expect_rejected("ctype.vtu", head + cells("0 1 2 3", "4", "12"), "VTK type 12");
  // A type beyond every integer (the fuzzer's regress-395129fa5a34): rejected, never cast.
  expect_rejected("hugetype.vtu", head + cells("0 1 2 3", "4", "1e300"), "VTK type 1e+300");
  expect_rejected("count.vtu", head + cells("0 1 2 3", "4", "10 10"), "more than 1 values");
  expect_rejected("missing.vtu", head + "</Piece></UnstructuredGrid></VTKFile>", "missing DataArray Cells/types");
  const std::string nan_pts =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"1\" NumberOfCells=\"0\">\n"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n0 0\nnan\n</DataArray></Points>\n";
  expect_rejected("nan.vtu", nan_pts + cells("", "", ""), "nan.vtu:4:");

  // Appended binary: truncate a real file at many places; every cut must be rejected.
  write_mesh(cube_grid_mesh(1, 1, 2), tmp("good.vtu"));
  const std::string good = slurp(tmp("good.vtu"));
  for (size_t cut = 0; cut + 30 < good.size(); cut += 97)
    expect_rejected("cut.vtu", good.substr(0, cut));
  // A lying block header (a huge byte count) must not allocate or read past the end.
  std::string lie = good;
  const size_t us = lie.find('_', lie.find("<AppendedData"));
  for (int i = 1; i <= 8; ++i) lie[us + size_t(i)] = '\x7f';
  expect_rejected("lie.vtu", lie, "runs past the end");
}

TEST(IoMalformed, SurfaceFormats) {
  expect_rejected("hdr.off", "OFFX\n", "expected 'OFF'");
  expect_rejected("idx.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "idx.off:6: face vertex 3 out of range");
  expect_rejected("trunc.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "end of file");
  expect_rejected("poly.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "polygon size");
  expect_rejected("idx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "idx.obj:4: face vertex 4 out of range");
  expect_rejected("zero.obj", "v 0 0 0\nf 0 1 1\n", "bad face vertex");
  expect_rejected("neg.obj", "v 0 0 0\nf -1 -2 -3\n", "out of range");
  expect_rejected("nan.obj", "v 0 0 nan\n", "nan.obj:1: z is not finite");
  expect_rejected("garbage.stl", "this is not an stl", "no 'solid' header");
  expect_rejected("trunc.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "end of file");
  std::string bin(84 + 50, '\0');
  bin[80] = 1;
  bin[84 + 12 + 3] = '\x7f';  // first corner x = float with all exponent bits: NaN
  bin[84 + 12 + 2] = '\xc0';
  expect_rejected("nan.stl", bin, "non-finite");
  // OBJ: corners, continuation lines, line numbers.
  expect_rejected("corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/x 2 3\n", "corner.obj:4: bad face vertex '1/x'");
  expect_rejected("slashes.obj", "v 0 0 0\nf 1/1/1/1 1 1\n", "bad face vertex");
  expect_rejected("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "two.obj:3: face with 2 vertices");
  expect_rejected("shortv.obj", "v 0 0\nv 1 0 0\n", "shortv.obj:1: unexpected end of line, expected z");
  expect_rejected("cont.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n 2 \\\n 9\n# after\nv 1 1 1 x\n", "cont.obj:4: face vertex 9 out of range");
  expect_rejected("huge.obj", "v 0 0 0\nf 1 1 99999999999999999999\n", "bad face vertex");
  expect_rejected("crlf.obj", "v 0 0 0\r\nv 0 0 0\r\nv 0 0 x\r\n", "crlf.obj:3: expected z (a number), got 'x'");
  // OFF: header variants.
  expect_rejected("four.off", "4OFF\n1 0 0\n0 0 0 0\n", "only 3-D OFF");
  expect_rejected("binary.off", "OFF BINARY\n", "binary OFF is not supported");
  expect_rejected("nan.off", "COFF\n1 0 0\n0 nan 0 1 1 1 1\n", "nan.off:3: y is not finite");
  expect_rejected("huge.off", "OFF\n99999999999 1 0\n", "more than the rest of the file");
  expect_rejected("word.off", "OFF\nthree 1 0\n", "word.off:2: expected vertex count");
  // PLY through read_mesh.
  expect_rejected("idx.ply",
                  "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0 1\n",
                  "idx.ply:11: face vertex 1 out of range");
  expect_rejected("trunc.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                  "property float z\nend_header\n\0\0\0\0", "byte offset");
}

// Fuzz-ish: truncations and byte flips of valid files of every text format either read
// cleanly or throw InputError; nothing else escapes.
TEST(IoMalformed, TruncationsAndFlipsNeverCrash) {
  const TetMesh m = cube_grid_mesh(1, 1, 2);
  std::mt19937 rng(12345);
  for (const char* ext : {".mesh", ".msh", ".vtu", ".obj", ".off", ".stl", ".ply", ".node"}) {
    const std::string p = tmp(std::string("fz") + ext);
    write_mesh(m, p);
    const std::string good = slurp(p);
    for (int trial = 0; trial < 80; ++trial) {
      std::string bad = good;
      if (trial % 2) {
        bad.resize(rng() % good.size());
      } else {
        for (int k = 0; k < 3; ++k) bad[rng() % bad.size()] = "0123456789-.e \n$<>\"_x\xff"[rng() % 21];
      }
      write_text(p, bad);
      try {
        read_mesh(p);
      } catch (const InputError&) {
      }
    }
  }
}

}  // namespace
}  // namespace certimesh
