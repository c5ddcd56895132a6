// JSON and Markdown for Theorem 14 / Table 4.2 and the grading constants of Theorem 13
// and §4.5.2. Deterministic (no timings).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "verifier/lattice/theorem14.hpp"

namespace certimesh::reports {

nlohmann::json theorem14_json(const verifier::lattice::Theorem14Result& r);
std::string theorem14_markdown(const verifier::lattice::Theorem14Result& r);

}  // namespace certimesh::reports
