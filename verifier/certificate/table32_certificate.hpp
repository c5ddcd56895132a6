// The certificate of `certimesh prove table-3.2` or `table-3.2-graded` (checker/FORMAT.md):
// a CertificateFile with the Meta and Stencil sections, one AngleProof section per proof
// the recorder observed (per row; graded: the row's uniform proof, then each graded
// extension), the rows' Safety claims and, for the graded table, each row's combined bounds
// per extra-octant variant.
#pragma once
#include <string>
#include <vector>

#include "verifier/certificate/angle_certificate.hpp"
#include "verifier/certificate/certificate_file.hpp"
#include "verifier/graded_prover.hpp"

namespace certimesh::verifier::certificate {

class Table32Certificate {
 public:
  // rows: the proven rows (Meta "rows"); o: the proof's options (recorded in Meta).
  Table32Certificate(bool graded, const std::vector<int>& rows, const ProveOptions& o);
  // Set as ProveOptions::recorder for the proof.
  AngleProofRecorder* recorder() { return &angles_; }
  // After each row's proof (uniform, resp. graded).
  void add_row(const RowResult& r);
  void add_graded_row(const GradedRowResult& g);
  // Seals and writes the certificate; returns its size in bytes.
  size_t write(const std::string& path);

 private:
  void flush_proofs();
  CertificateFile file_;
  AngleCertificate angles_;
};

}  // namespace certimesh::verifier::certificate
