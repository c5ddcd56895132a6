// The certificate of `certimesh prove theorem-14` (checker/FORMAT.md, "Theorem14Case"): per
// box of p, the root box of the searches (doubles enclosing the exact box), the star
// tetrahedra (p, a, b, c), every leaf of the three objective searches and of the "≥ 30°"
// search with its test and evidence, each region as exact dyadic bisection indices of the
// root, and the claimed extremes and outcomes. A Theorem14Observer: set it as
// Theorem14Options::observer.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "verifier/certificate/byte_writer.hpp"
#include "verifier/certificate/certificate_file.hpp"
#include "verifier/lattice/theorem14.hpp"

namespace certimesh::verifier::certificate {

class Theorem14Certificate final : public lattice::Theorem14Observer {
 public:
  explicit Theorem14Certificate(const lattice::Theorem14Options& o);
  void objective_closed(int case_id, lattice::Objective objective, const bnb::Leaf<3>& leaf) override;
  void min_angle_30_closed(int case_id, const bnb::Leaf<3, lattice::MinAngle30Evidence>& leaf) override;
  // After prove_theorem14: seals the leaves with the result's claims into `path`; returns
  // its size in bytes.
  size_t write(const std::string& path, const lattice::Theorem14Result& result);

 private:
  struct PerCase {
    std::array<double, 3> lo{}, hi{};  // the root box
    std::array<ByteWriter, 3> objective;
    std::array<int64_t, 3> objective_leaves{};
    ByteWriter min30;
    int64_t min30_leaves = 0;
  };
  PerCase& at(int case_id);
  CertificateFile file_;
  std::map<int, PerCase> cases_;
};

// The bisection path of `region` from `root` in one dimension, splitting at the double
// nearest the midpoint (the engine's rule outside a rounding scope): (depth, index); throws
// std::logic_error if the region is not such a dyadic part of the root.
std::pair<int, uint64_t> bisection_index(double root_lo, double root_hi, double lo, double hi, int depth);

}  // namespace certimesh::verifier::certificate
