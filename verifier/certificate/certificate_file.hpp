// A certificate file being assembled (checker/FORMAT.md): the Meta section (generator,
// toolchain, flags, library versions, options), the Stencil section (the table every
// enumeration reads, with its fingerprint), then the proof's sections in order; write()
// seals them (container.hpp).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "meshers/stuffing/stencil_table.hpp"
#include "verifier/certificate/format.hpp"

namespace certimesh::verifier::certificate {

class CertificateFile {
 public:
  // generator: the command that proved (e.g. "certimesh prove table-3.2").
  CertificateFile(Kind kind, const std::string& generator);
  void meta(const std::string& key, const std::string& value) { meta_.emplace_back(key, value); }
  void stencil(const stuffing::StencilTable& table);
  void section(Tag tag, std::string body) { sections_.emplace_back(tag, std::move(body)); }
  // The payload (uncompressed) and the sealed file bytes.
  std::string payload() const;
  std::string sealed(Codec codec = Codec::Zstd) const;
  // Seals and writes `path`; returns the number of bytes written.
  size_t write(const std::string& path, Codec codec = Codec::Zstd) const;

 private:
  Kind kind_;
  std::vector<std::pair<std::string, std::string>> meta_;
  std::vector<std::pair<Tag, std::string>> sections_;
};

// The toolchain the prover was built with: compiler, flags, library versions.
std::vector<std::pair<std::string, std::string>> toolchain();

}  // namespace certimesh::verifier::certificate
