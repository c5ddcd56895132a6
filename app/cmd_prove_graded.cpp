// certimesh prove table-3.2-graded: the angle bounds of graded isosurface stuffing (§3.5.3).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands.hpp"
#include "app/prove_common.hpp"
#include "geometry/errors.hpp"
#include "parallel/session.hpp"
#include "reports/table32_graded_report.hpp"
#include "verifier/certificate/table32_certificate.hpp"
#include "verifier/graded_prover.hpp"

namespace certimesh::app {
namespace {

struct GradedArgs : ProveCommonArgs {
  std::string certificate;
};

// What --check-against compares: the stencil fingerprint, and per row each variant's case
// fingerprint and each column's bound in every variant (thesis, none, diagonal, double-sided).
std::vector<std::string> compare(const nlohmann::json& now, const nlohmann::json& ref) {
  using P = nlohmann::json::json_pointer;
  return reference_differences(now, ref, {{"stencil fingerprint", P("/stencil_fingerprint")}}, [](const nlohmann::json& row) {
    std::vector<ReportField> f;
    for (const auto& [variant, fp] : row["case_fingerprint"].items()) f.push_back({"case fingerprint (" + variant + ")", P("/case_fingerprint/" + variant + "/hash")});
    for (int c = 0; c < verifier::kColumns; ++c) {
      const std::string name = verifier::column_name(verifier::Column(c));
      for (const std::string v : {"thesis", "none", "diagonal", "double-sided"}) f.push_back({name + " (" + v + ") bound", P("/" + name + "/" + v + "/bound")});
    }
    return f;
  });
}

void run(const GradedArgs& a, Context& ctx) {
  if (!interval_self_test_passes(ctx)) return;
  verifier::ProveOptions o = prove_options(a.tolerance, a.arith, a.precision, a.threads);
  const auto rows = parse_rows(a.rows, stuffing::kThesisAlphaRows);  // the graded table restates the thesis's rows only
  std::optional<verifier::certificate::Table32Certificate> cert;
  if (!a.certificate.empty()) o.recorder = cert.emplace(true, rows, o).recorder();
  const auto& table = stuffing::StencilTable::standard();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<verifier::GradedRowResult> results;
  for (int row : rows) {
    results.push_back(verifier::prove_graded_row(row, cases::row_spec(row), table, o));
    if (cert) cert->add_graded_row(results.back());
  }
  // Every rank holds the same results and certificate; the root alone writes them
  // (parallel/session.hpp).
  if (!parallel::is_root()) return;
  if (cert) certificate_written(a.certificate, cert->write(a.certificate), a.json == "-" || a.markdown == "-");
  const reports::Table32Meta meta = table32_meta(a, o, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const nlohmann::json j = reports::graded_table32_json(results, meta);
  if (!a.json.empty()) write_json_file(a.json, j.dump(1));
  if (!a.markdown.empty()) write_text_file(a.markdown, reports::graded_table32_markdown(results, meta));
  if (a.json != "-" && a.markdown != "-") {
    std::printf("Table 3.2, graded meshes (%s backend, tolerance %g°): %.1f s\n", a.arith.c_str(), a.tolerance, meta.seconds);
    for (const char* v : {"thesis", "diagonal", "none", "double-sided"}) {
      std::printf("\n%s%s\n%4s %13s %13s %13s %13s %13s %13s\n", std::string(v) == "double-sided" ? "" : "extra leaf octants: ", v, "row", "min dih", "max dih",
                  "min plane", "max plane", "min exp", "max exp");
      for (const auto& r : results) {
        bool has = false;
        for (const auto& x : r.variants) has |= x.name == v;
        if (!has) continue;
        std::printf("%4d", r.row);
        const auto& var = r.variant(v);
        for (int c = 0; c < verifier::kColumns; ++c) {
          const auto& col = var.combined[c];
          std::string s = col.bounded ? reports::outward4(col.bound, c % 2 == 0) : "n/a";
          if (var.from_extension[c]) s += "g";
          std::printf(" %13s", s.c_str());
        }
        std::printf("\n");
      }
    }
    std::printf("(g: attained by a graded background class, not by a leaf BCC tetrahedron)\n");
  }
  int mismatches = 0, gaps = 0;
  std::vector<std::string> loose;
  for (const auto& r : j["rows"])
    for (int c = 0; c < verifier::kColumns; ++c) {
      for (const char* v : {"thesis", "none", "diagonal", "double-sided"}) {
        const char* name = verifier::column_name(verifier::Column(c));
        if (!r[name].contains(v)) continue;
        const auto& col = r[name][v];
        if (std::string(v) == "thesis") mismatches += !col["matches_published"].get<bool>();
        gaps += witness_gap(col, a.tolerance);
        note_loose(col, "row " + r["row"].dump() + " " + name + " (" + v + ")", loose);
      }
    }
  const auto diff = a.check_against.empty() ? std::vector<std::string>{} : compare(j, nlohmann::json::parse(read_file(a.check_against)));
  finish_proof(ctx, table32_failures(a, gaps, mismatches, "the thesis's graded bounds", diff, loose));
}

}  // namespace

void add_graded_prove_command(CLI::App& prove, Context& ctx) {
  auto a = std::make_shared<GradedArgs>();
  CLI::App* c = prove.add_subcommand("table-3.2-graded", "Prove Table 3.2 for graded meshes (§3.5.3): leaf BCC stencils plus the graded background classes");
  add_prove_common_options(c, *a, "the thesis's graded bounds (§3.5.3)");
  c->add_option("--certificate", a->certificate, "Write a proof certificate for certimesh-check to this file");
  c->callback([a, &ctx]() { run(*a, ctx); });
}

}  // namespace certimesh::app
