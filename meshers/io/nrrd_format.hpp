// NRRD images (teem.sourceforge.net/nrrd/format.html): attached .nrrd and detached .nhdr.
//
// Read: NRRD0001..NRRD0005; dimension 3; every type int8..uint64, float, double (all the
// spellings of the format); encodings raw, gzip (gz) and ascii (text, txt); endian little or
// big; spacings or space directions (axis-aligned only: a non-diagonal direction matrix is
// rejected), space origin; data file (one file, relative to the header), line skip, byte
// skip (−1 for raw: the data ends the file). Other fields are ignored. Unsupported
// encodings (hex, bzip2) and data file lists are clear errors.
#pragma once
#include <string>
#include <string_view>

#include "meshers/io/volume_image.hpp"

namespace certimesh {

VolumeImage read_nrrd(const std::string& path);
// The same over header bytes in memory; `path` names them in errors and locates a
// detached data file, which `load` provides.
VolumeImage parse_nrrd(std::string_view bytes, const std::string& path, const DataFileLoader& load = load_data_file);
// .nrrd: attached; .nhdr: detached data in <stem>.raw (or <stem>.raw.gz with gzip).
void write_nrrd(const VolumeImage& image, const std::string& path, bool gzip = false);

}  // namespace certimesh
