// Reports of the graded Table 3.2 proof (thesis §3.5.3): JSON (the reference CI compares)
// and Markdown, with the graded background classes and their admissible warps.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/table32_report.hpp"
#include "verifier/graded_prover.hpp"

namespace certimesh::reports {

nlohmann::json graded_table32_json(const std::vector<verifier::GradedRowResult>& rows, const Table32Meta& meta);
std::string graded_table32_markdown(const std::vector<verifier::GradedRowResult>& rows, const Table32Meta& meta);
// The five graded background classes: vertices, edge colours, admissible warp directions.
nlohmann::json graded_classes_json();
// Table 3.3: each kind's dihedral angles and radius-edge ratio, enclosed, beside the thesis's.
nlohmann::json table33_json();

}  // namespace certimesh::reports
