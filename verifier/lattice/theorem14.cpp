#include "verifier/lattice/theorem14.hpp"

namespace certimesh::verifier::lattice {

std::string outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Proven: return "proven";
    case Outcome::Counterexample: return "counterexample";
    case Outcome::Undecided: return "undecided";
  }
  return "?";
}

Outcome Theorem14Result::outcome() const {
  Outcome o = Outcome::Proven;
  for (const auto& c : cases)
    for (Outcome x : {c.connectivity, c.angles}) {
      if (x == Outcome::Counterexample) return Outcome::Counterexample;
      if (x == Outcome::Undecided) o = Outcome::Undecided;
    }
  return cases.empty() ? Outcome::Undecided : o;
}

std::vector<std::string> Theorem14Result::failure_lines() const {
  std::vector<std::string> out;
  for (const auto& c : cases)
    for (const auto& n : c.notes) out.push_back("case " + std::to_string(c.id) + ": " + n);
  for (const auto& n : notes) out.push_back(n);
  return out;
}

Theorem14Result prove_theorem14(const Theorem14Options&) {
  Theorem14Result r;
  r.notes.push_back("not implemented yet");
  return r;
}

}  // namespace certimesh::verifier::lattice
