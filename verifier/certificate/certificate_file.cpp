#include "verifier/certificate/certificate_file.hpp"

#include <boost/version.hpp>
#include <gmp.h>
#include <mpfr.h>
#include <nettle/version.h>
#include <zlib.h>
#include <zstd.h>

#include "verifier/certificate/byte_writer.hpp"
#include "verifier/certificate/container.hpp"

#ifndef CERTIMESH_BUILD_FLAGS
#define CERTIMESH_BUILD_FLAGS "unknown"
#endif

namespace certimesh::verifier::certificate {

CertificateFile::CertificateFile(Kind kind, const std::string& generator) : kind_(kind) {
  meta("generator", generator);
  for (const auto& [k, v] : toolchain()) meta(k, v);
}

void CertificateFile::stencil(const stuffing::StencilTable& table) {
  ByteWriter w;
  w.u64(table.fingerprint());
  for (const auto& o : bcc::kOrientations)
    for (const auto& v : o.offset)
      for (int i = 0; i < 3; ++i) w.i8(int(v[i]));
  for (int o = 0; o < 12; ++o)
    for (int p = 0; p < stuffing::kPatterns; ++p) {
      const auto& e = table.entry(o, p);
      w.u8(e.count);
      w.u8(e.quadruple_zero ? 1 : 0);
      for (int t = 0; t < e.count; ++t) {
        for (uint8_t r : e.tets[t].ref) w.u8(r);
        w.u8(e.tets[t].surface_faces);
      }
    }
  section(Tag::Stencil, w.take());
}

std::string CertificateFile::payload() const {
  ByteWriter w;
  ByteWriter m;
  m.varint(meta_.size());
  for (const auto& [k, v] : meta_) m.str(k), m.str(v);
  w.section(unsigned(Tag::Meta), m.data());
  for (const auto& [tag, body] : sections_) w.section(unsigned(tag), body);
  return w.take();
}

std::string CertificateFile::sealed(Codec codec) const { return seal(kind_, payload(), codec); }

size_t CertificateFile::write(const std::string& path, Codec codec) const {
  const std::string bytes = sealed(codec);
  write_file(path, bytes);
  return bytes.size();
}

std::vector<std::pair<std::string, std::string>> toolchain() {
  std::vector<std::pair<std::string, std::string>> t;
#if defined(__clang__)
  t.emplace_back("compiler", std::string("clang ") + __clang_version__);
#elif defined(__GNUC__)
  t.emplace_back("compiler", "g++ " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." + std::to_string(__GNUC_PATCHLEVEL__));
#endif
  t.emplace_back("flags", CERTIMESH_BUILD_FLAGS);
  t.emplace_back("boost", std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." +
                              std::to_string(BOOST_VERSION % 100));
  t.emplace_back("mpfr", mpfr_get_version());
  t.emplace_back("gmp", gmp_version);
  t.emplace_back("zstd", ZSTD_versionString());
  t.emplace_back("zlib", zlibVersion());
  t.emplace_back("nettle", std::to_string(nettle_version_major()) + "." + std::to_string(nettle_version_minor()));
  return t;
}

}  // namespace certimesh::verifier::certificate
