// The certificate of a Table 3.2 proof (uniform rows and graded extensions): an
// AngleProofRecorder that turns each proof it observes into one AngleProof section
// (checker/FORMAT.md, "AngleProof"): the cases, each case's representative and the
// isometry onto it, each representative's subproblems with the solved subproblem and
// isometry that covers them, the solved subproblems' segments, every leaf of every branch
// and bound in exact dyadic form with the test that closed it, and the columns' claims.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "verifier/certificate/angle_proof_recorder.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::verifier::certificate {

class AngleCertificate final : public AngleProofRecorder {
 public:
  AngleCertificate();
  ~AngleCertificate() override;
  void begin(int row, const cases::RowSpec& spec, const cases::Enumeration& en, const ProblemSet& ps, const cases::GradedSpec* graded,
             double tolerance_deg) override;
  AngleLeafObserver* leaf_observer(Column column, int64_t problem) override;
  void end(const RowResult& result) override;

  // The finished AngleProof section bodies, in proof order (moved out).
  std::vector<std::string> take_sections();

  struct Pending;

 private:
  std::unique_ptr<Pending> pending_;
  std::vector<std::string> done_;
};

// The safety claim of a row (Safety section body).
std::string safety_section(int row, const SafetyResult& s);

}  // namespace certimesh::verifier::certificate
