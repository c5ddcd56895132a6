// JSON and Markdown for the lattice statements (Table 4.1, Lemmas 11 and 12, Proposition 2).
// Deterministic: no timings, no host data, so CI can compare the committed references
// byte for byte (reports/table-4.1.json etc.). Timings live in bench/bench_lattice.cpp.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "verifier/lattice/lemma12.hpp"
#include "verifier/lattice/proposition2.hpp"
#include "verifier/lattice/table41.hpp"

namespace certimesh::reports {

nlohmann::json tet_json(const verifier::lattice::Tet& t);
std::string tet_str(const verifier::lattice::Tet& t, int unit);

nlohmann::json proposition2_json();
std::string proposition2_markdown();

nlohmann::json table41_json(const verifier::lattice::Table41& t);
std::string table41_markdown(const verifier::lattice::Table41& t);

nlohmann::json lemma11_json(const verifier::lattice::Lemma11Result& r);
std::string lemma11_markdown(const verifier::lattice::Lemma11Result& r);
nlohmann::json lemma12_json(const verifier::lattice::Lemma12Result& r);
std::string lemma12_markdown(const verifier::lattice::Lemma12Result& r);

}  // namespace certimesh::reports
