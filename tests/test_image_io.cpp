// NRRD and MetaImage: round trips of every voxel type, raw and compressed, attached and
// detached; hand-written headers of other tools' conventions; malformed input is a clean
// InputError naming the file and the line or byte offset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "geometry/errors.hpp"
#include "meshers/io/metaimage_format.hpp"
#include "meshers/io/nrrd_format.hpp"
#include "meshers/io/volume_image.hpp"
#include "meshers/io/zlib_codec.hpp"

namespace certimesh {
namespace {

std::string tmp(const std::string& name) { return ::testing::TempDir() + "certimesh_image_" + name; }

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

VolumeImage ramp(ScalarType t) {
  VolumeImage im = VolumeImage::zeros({3, 4, 5}, t, {0.5, -0.25, 2}, {1, -2, 0.125});
  const bool is_signed = t == ScalarType::Int8 || t == ScalarType::Int16 || t == ScalarType::Int32 || t == ScalarType::Int64 ||
                         !scalar_is_integer(t);
  for (size_t n = 0; n < im.voxel_count(); ++n) im.set(n, (is_signed ? double(n) - 30 : double(n)) * (scalar_is_integer(t) ? 1 : 0.375));
  return im;
}

void expect_same(const VolumeImage& a, const VolumeImage& b) {
  EXPECT_EQ(a.dims, b.dims);
  EXPECT_EQ(a.spacing, b.spacing);
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.data, b.data);
}

TEST(ImageIo, RoundTripEveryTypeAndContainer) {
  for (int t = 0; t <= int(ScalarType::Float64); ++t) {
    const VolumeImage im = ramp(ScalarType(t));
    for (const char* ext : {".nrrd", ".nhdr", ".mha", ".mhd"})
      for (const bool compress : {false, true}) {
        const std::string p = tmp(std::string("rt") + ext);
        write_volume_image(im, p, compress);
        SCOPED_TRACE(std::string(scalar_name(ScalarType(t))) + ext + (compress ? " compressed" : ""));
        expect_same(im, read_volume_image(p));
      }
  }
  // 64-bit labels beyond 2^53 stay exact.
  VolumeImage big = VolumeImage::zeros({2, 1, 1}, ScalarType::Int64);
  const int64_t v = (int64_t(1) << 60) + 1;
  std::memcpy(big.data.data() + 8, &v, 8);
  write_volume_image(big, tmp("big.nrrd"));
  const VolumeImage r = read_volume_image(tmp("big.nrrd"));
  EXPECT_TRUE(r.equals(1, v));
  EXPECT_FALSE(r.equals(1, v - 1));
}

TEST(ImageIo, NrrdAsciiBigEndianSpacingsAndLineSkip) {
  const std::string a =
      "NRRD0001\n# comment\ntype: unsigned short\ndimension: 3\nsizes: 2 1 2\nspacings: 0.5 0.5 2\ncontent: x\nkey:=value\n"
      "encoding: text\n\n1 2\n3 65535\n";
  write_bytes(tmp("a.nrrd"), a);
  const VolumeImage im = read_volume_image(tmp("a.nrrd"));
  EXPECT_EQ(im.type, ScalarType::UInt16);
  EXPECT_EQ(im.spacing, (Vec3d{0.5, 0.5, 2}));
  EXPECT_EQ(im.value(3), 65535);
  // Detached big-endian data with a line skip and a byte skip.
  write_bytes(tmp("b.raw"), std::string("header line\nXY") + std::string("\x01\x02\x00\x03", 4));
  write_bytes(tmp("b.nhdr"), "NRRD0004\r\ntype: int16\r\ndimension: 3\r\nsizes: 1 2 1\r\nendian: big\r\nencoding: raw\r\n"
                             "line skip: 1\r\nbyte skip: 2\r\nspace origin: (1,2,3)\r\ndata file: " +
                                 std::filesystem::path(tmp("b.raw")).filename().string() + "\r\n");
  const VolumeImage b = read_volume_image(tmp("b.nhdr"));
  EXPECT_EQ(b.value(0), 258);
  EXPECT_EQ(b.value(1), 3);
  EXPECT_EQ(b.origin, (Vec3d{1, 2, 3}));
}

TEST(ImageIo, MetaImageHandWritten) {
  const std::string h =
      "ObjectType = Image\nNDims = 3\nDimSize = 2 1 1\nElementSize = 3 4 5\nOrigin = 1 1 1\nOrientation = 1 0 0 0 -1 0 0 0 1\n"
      "AnatomicalOrientation = RAI\nElementByteOrderMSB = True\nElementType = MET_SHORT\nElementDataFile = LOCAL\n";
  write_bytes(tmp("h.mha"), h + std::string("\xff\xfe\x00\x05", 4));
  const VolumeImage im = read_volume_image(tmp("h.mha"));
  EXPECT_EQ(im.spacing, (Vec3d{3, -4, 5}));
  EXPECT_EQ(im.value(0), -2);
  EXPECT_EQ(im.value(1), 5);
  write_bytes(tmp("h.raw"), std::string(7, 'x') + std::string("\x07\x09", 2));
  write_bytes(tmp("h.mhd"), "NDims = 3\nDimSize = 1 1 2\nElementType = MET_UCHAR\nHeaderSize = -1\nElementDataFile = " +
                                std::filesystem::path(tmp("h.raw")).filename().string() + "\n");
  const VolumeImage d = read_volume_image(tmp("h.mhd"));
  EXPECT_EQ(d.value(1), 9);
}

void expect_rejected(const std::string& name, const std::string& bytes, const std::string& what) {
  const std::string p = tmp(name);
  write_bytes(p, bytes);
  try {
    read_volume_image(p);
    ADD_FAILURE() << name << ": accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << "wanted '" << what << "' in: " << msg;
  }
}

const std::string kNrrd = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nendian: little\n";

TEST(ImageIo, MalformedNrrd) {
  expect_rejected("m1.nrrd", "NRRD9\n", ":1: not a NRRD file");
  expect_rejected("m2.nrrd", kNrrd + "encoding: raw\n\n1234567", "m2.nrrd: byte offset 84: data ends after 7 of the 8 bytes");
  expect_rejected("m3.nrrd", kNrrd + "encoding: bzip2\n\n", "m3.nrrd:6: unsupported encoding 'bzip2'");
  expect_rejected("m4.nrrd", "NRRD0004\ntype: uint8\ndimension: 2\n", "m4.nrrd:3: dimension 2");
  expect_rejected("m5.nrrd", "NRRD0004\ntype: quaternion\n", "m5.nrrd:2: unknown type");
  expect_rejected("m6.nrrd", kNrrd + "space directions: (1,0,0) (0,0,1) (0,1,0)\nencoding: raw\n\n12345678", "not axis-aligned");
  expect_rejected("m7.nrrd", kNrrd + "space directions: (1,0,0) (0,1,0\n", "m7.nrrd:6: expected ')'");
  expect_rejected("m8.nrrd", kNrrd + "spacings: 1 nan 1\n", "m8.nrrd:6: spacing is not finite");
  expect_rejected("m9.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n1234", "no 'endian' field");
  expect_rejected("m10.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 0 1 1\nencoding: raw\n\n", "size 0 along axis 0");
  expect_rejected("m11.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 100000 100000 100000\nencoding: raw\n\n", "larger than");
  expect_rejected("m12.nrrd", kNrrd + "encoding: raw\n", "no data");
  expect_rejected("m13.nrrd", kNrrd + "encoding: raw\ndata file: LIST\n", "only a single data file");
  expect_rejected("m14.nrrd", kNrrd + "encoding: raw\ndata file: /dev/zero\n", "is not a regular file");
  expect_rejected("m15.nrrd", kNrrd + "encoding: raw\ndata file: nowhere.raw\n", "does not exist");
  expect_rejected("m16.nrrd", kNrrd + "encoding: gzip\n\nnot gzip at all", "m16.nrrd: byte offset 80: bad compressed data");
  const std::string gz = deflate_bytes(std::string(8, '\1'), true);
  expect_rejected("m17.nrrd", kNrrd + "encoding: gzip\n\n" + gz.substr(0, gz.size() / 2), "compressed data ends early");
  expect_rejected("m18.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 1\nencoding: gzip\n\n" + gz, "gives more than the 4 bytes");
  expect_rejected("m19.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4 4\nencoding: gzip\n\n" + gz, "gives 8 bytes, the header declares 64");
  // A gzip "bomb" header: far more voxels than the stream could hold, rejected before allocating.
  expect_rejected("m20.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2000 2000 2000\nencoding: gzip\n\n" + gz, "cannot hold");
  expect_rejected("m21.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 1 1\nencoding: ascii\n\n1 nan\n", "m21.nrrd:7: voxel value is not finite");
  expect_rejected("m22.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 1 1\nencoding: ascii\n\n1 256\n", "m22.nrrd:7: voxel value 256 out of range");
  expect_rejected("m23.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 1\nendian: little\nencoding: raw\n\n" + std::string("\x00\x00\xc0\x7f", 4),
                  "voxel (0,0,0) is NaN");
  expect_rejected("m24.nrrd", kNrrd + "spacings: 1 0 1\nencoding: raw\n\n12345678", "spacing 0 along axis 1");
  expect_rejected("m25.nrrd", kNrrd + "no colon here\n", "m25.nrrd:6: expected 'field: value'");
}

const std::string kMha = "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n";

TEST(ImageIo, MalformedMetaImage) {
  expect_rejected("k1.mha", kMha + "ElementDataFile = LOCAL\n1234567", "k1.mha: byte offset 100: data ends after 7 of the 8 bytes");
  expect_rejected("k2.mha", "ObjectType = Image\nNDims = 2\n", "k2.mha:2: NDims 2");
  expect_rejected("k3.mha", kMha + "TransformMatrix = 0 1 0 1 0 0 0 0 1\nElementDataFile = LOCAL\n12345678", "not axis-aligned");
  expect_rejected("k4.mha", kMha + "ElementType = MET_COMPLEX\n", "k4.mha:5: unknown ElementType");
  expect_rejected("k5.mha", kMha, "no ElementDataFile");
  expect_rejected("k6.mha", kMha + "ElementNumberOfChannels = 3\n", "3 channels");
  expect_rejected("k7.mha", kMha + "CompressedData = True\nElementDataFile = LOCAL\nxx", "bad compressed data");
  expect_rejected("k8.mha", kMha + "BinaryData = maybe\n", "k8.mha:5: BinaryData must be True or False");
  expect_rejected("k9.mha", kMha + "ElementDataFile = /dev/zero\n", "is not a regular file");
  expect_rejected("k10.mha", kMha + "ElementDataFile = img%03d.raw 1 10 1\n", "no LIST or file pattern");
  expect_rejected("k11.mha", "NDims = 3\nDimSize = 2 2\n", "k11.mha:2: unexpected end of line, expected DimSize");
  expect_rejected("k12.mha", kMha + "ElementSpacing = 1 1 inf\n", "k12.mha:5: ElementSpacing is not finite");
  expect_rejected("k13.mha", "what is this\n", "k13.mha:1: expected 'Key = Value'");
  expect_rejected("k14.mha", "NDims = 3\nDimSize = 9999999 9999999 9999999\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n", "larger than");
}

}  // namespace
}  // namespace certimesh
