#include "verifier/certificate/table32_certificate.hpp"

#include <cstdio>

#include "verifier/certificate/byte_writer.hpp"

namespace certimesh::verifier::certificate {
namespace {

std::string exact(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

}  // namespace

Table32Certificate::Table32Certificate(bool graded, const std::vector<int>& rows, const ProveOptions& o)
    : file_(graded ? Kind::Table32Graded : Kind::Table32, graded ? "certimesh prove table-3.2-graded" : "certimesh prove table-3.2") {
  std::string list;
  for (int r : rows) {
    if (!list.empty()) list.push_back(',');
    list.append(std::to_string(r));
  }
  file_.meta("rows", list);
  file_.meta("tolerance_deg", exact(o.tolerance_deg));
  file_.meta("backend", o.backend == Backend::Double ? "double (Boost.Interval, outward rounding)" : "mpfr");
  file_.meta("mpfr_precision_bits", std::to_string(o.mpfr_precision));
  file_.meta("max_boxes_per_subproblem", std::to_string(o.max_boxes_per_subproblem));
  file_.stencil(stuffing::StencilTable::standard());
}

void Table32Certificate::flush_proofs() {
  for (auto& s : angles_.take_sections()) file_.section(Tag::AngleProof, std::move(s));
}

void Table32Certificate::add_row(const RowResult& r) {
  flush_proofs();
  file_.section(Tag::Safety, safety_section(r.row, r.safety));
}

void Table32Certificate::add_graded_row(const GradedRowResult& g) {
  flush_proofs();
  file_.section(Tag::Safety, safety_section(g.row, g.uniform.safety));
  for (const auto& v : g.variants) {
    ByteWriter w;
    w.u8(unsigned(g.row));
    w.str(v.name);
    for (int c = 0; c < kColumns; ++c) {
      w.u8(v.combined[c].bounded ? 0 : 1);
      w.f64(v.combined[c].bounded ? v.combined[c].bound : 0.0);
    }
    file_.section(Tag::GradedCombined, w.take());
  }
}

size_t Table32Certificate::write(const std::string& path) {
  flush_proofs();
  return file_.write(path);
}

}  // namespace certimesh::verifier::certificate
