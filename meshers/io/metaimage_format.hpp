// MetaImage images (ITK's MetaIO): attached .mha (ElementDataFile = LOCAL) and detached
// .mhd with a separate data file.
//
// Read: ObjectType Image, NDims 3, DimSize, ElementSpacing (or ElementSize), Offset (or
// Origin, Position), TransformMatrix (or Rotation, Orientation; axis-aligned only: a
// diagonal of ±1, anything else is rejected), ElementType MET_CHAR .. MET_DOUBLE (MET_LONG
// and MET_ULONG are 32-bit, as in MetaIO's size table), ElementNumberOfChannels 1,
// BinaryData (False: ASCII values), BinaryDataByteOrderMSB (or ElementByteOrderMSB),
// CompressedData (zlib), HeaderSize (−1: the data ends the file), ElementDataFile (LOCAL or
// one file relative to the header; LIST and file patterns are rejected). Keys are matched
// case-insensitively; other keys are ignored.
#pragma once
#include <string>
#include <string_view>

#include "meshers/io/volume_image.hpp"

namespace certimesh {

VolumeImage read_metaimage(const std::string& path);
// The same over header bytes in memory; `path` names them in errors and locates a
// detached data file, which `load` provides.
VolumeImage parse_metaimage(std::string_view bytes, const std::string& path, const DataFileLoader& load = load_data_file);
// .mha: attached; .mhd: detached data in <stem>.raw (or <stem>.zraw when compressed).
void write_metaimage(const VolumeImage& image, const std::string& path, bool compress = false);

}  // namespace certimesh
