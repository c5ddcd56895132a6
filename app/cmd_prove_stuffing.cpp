// certimesh prove table-3.2: the computer-assisted proof of the stuffing angle bounds.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.hpp"
#include "app/prove_common.hpp"
#include "geometry/errors.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "reports/table32_report.hpp"
#include "verifier/certificate/table32_certificate.hpp"
#include "verifier/realizer.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::app {
namespace {

struct ProveArgs : ProveCommonArgs {
  std::string witnesses, compare_mesh, certificate;
};

// What --check-against compares: the stencil fingerprint, and per row the case fingerprint,
// the safety decision and the six bounds.
std::vector<std::string> compare_with_reference(const nlohmann::json& now, const nlohmann::json& ref) {
  using P = nlohmann::json::json_pointer;
  return reference_differences(now, ref, {{"stencil fingerprint", P("/stencil_fingerprint")}}, [](const nlohmann::json&) {
    std::vector<ReportField> f = {{"case fingerprint", P("/case_fingerprint/hash")}, {"safety", P("/safe")}};
    for (int c = 0; c < verifier::kColumns; ++c) {
      const std::string name = verifier::column_name(verifier::Column(c));
      f.push_back({name + " bound", P("/" + name + "/bound")});
    }
    return f;
  });
}

void run(const ProveArgs& a, Context& ctx) {
  if (!interval_self_test_passes(ctx)) return;
  verifier::ProveOptions o = prove_options(a.tolerance, a.arith, a.precision, a.threads);
  const auto rows = parse_rows(a.rows);
  std::optional<verifier::certificate::Table32Certificate> cert;
  if (!a.certificate.empty()) o.recorder = cert.emplace(false, rows, o).recorder();
  if (!a.witnesses.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.witnesses, ec);
    if (ec) throw InputError(a.witnesses + ": cannot create directory: " + ec.message());
  }
  const auto& table = stuffing::StencilTable::standard();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<verifier::RowResult> results;
  for (int row : rows) {
    results.push_back(verifier::prove_row(row, cases::row_spec(row), table, o));
    if (cert) cert->add_row(results.back());
  }
  if (cert) certificate_written(a.certificate, cert->write(a.certificate), a.json == "-" || a.markdown == "-");
  const reports::Table32Meta meta = table32_meta(a, o, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  nlohmann::json j = reports::table32_json(results, meta);

  // Witnesses as lattice configurations, replayed through the mesher.
  int replay_failures = 0;
  if (!a.witnesses.empty())
    for (size_t ri = 0; ri < results.size(); ++ri)
      for (int c = 0; c < verifier::kColumns; ++c) {
        const auto& r = results[ri];
        const auto& col = r.column[c];
        if (!col.bounded) continue;
        const auto s = verifier::witness_parameters(col.witness_problem, col.witness_case, col.lambda, r.spec);
        const auto real = verifier::realize(col.witness_case, s, r.spec);
        const auto rep = verifier::replay(real, col.witness_problem, r.spec, col.witness_case.tet < 0);
        const bool ok = rep.found && std::fabs(rep.angle_deg - col.witness) <= std::max(a.tolerance, 1e-4);
        replay_failures += !ok;
        nlohmann::json w = nlohmann::json::parse(real.config.to_json());
        const std::string name = "row" + std::to_string(r.row) + "-" + verifier::column_name(verifier::Column(c));
        w["witness"] = {{"row", r.row}, {"column", verifier::column_name(verifier::Column(c))}, {"case", col.case_id}, {"angle", col.angle},
                        {"angle_deg", col.witness}, {"replayed_angle_deg", rep.found ? nlohmann::json(rep.angle_deg) : nlohmann::json(nullptr)},
                        {"replay", "certimesh stuff --lattice-config " + name + ".json --spacing 1 --alpha-row " + std::to_string(r.row) +
                                       (r.spec.ordered_warping ? " --ordered-warping" : "") + (col.witness_case.tet < 0 ? " --quadruple-zero keep" : "")}};
        write_json_file(a.witnesses + "/" + name + ".json", w.dump(1));
        j["rows"][ri][verifier::column_name(verifier::Column(c))]["replayed_angle"] = rep.found ? nlohmann::json(rep.angle_deg) : nlohmann::json(nullptr);
      }

  if (!a.json.empty()) write_json_file(a.json, j.dump(1));
  if (!a.markdown.empty()) write_text_file(a.markdown, reports::table32_markdown(results, meta));
  // Terminal summary.
  if (a.json != "-" && a.markdown != "-") {
    std::printf("Table 3.2 (%s backend, tolerance %g°): %.1f s\n", a.arith.c_str(), a.tolerance, meta.seconds);
    std::printf("%4s %6s %11s %11s %11s %11s %11s %11s\n", "row", "safe", "min dih", "max dih", "min plane", "max plane", "min exp", "max exp");
    for (const auto& r : results) {
      std::printf("%4d %6s", r.row, r.safety.safe ? "yes" : "no");
      for (int c = 0; c < verifier::kColumns; ++c)
        std::printf(" %11s", r.column[c].bounded ? reports::outward4(r.column[c].bound, c % 2 == 0).c_str() : "n/a");
      std::printf("\n");
    }
  }
  int mismatches = 0, gaps = 0;
  std::vector<std::string> loose;
  for (const auto& r : j["rows"])
    for (int c = 0; c < verifier::kColumns; ++c) {
      const char* name = verifier::column_name(verifier::Column(c));
      const auto& col = r[name];
      mismatches += !col["matches_published"].get<bool>();
      gaps += witness_gap(col, a.tolerance);
      note_loose(col, "row " + r["row"].dump() + " " + name, loose);
    }
  const auto diff = a.check_against.empty() ? std::vector<std::string>{}
                                            : compare_with_reference(j, nlohmann::json::parse(read_file(a.check_against)));
  ProofFailures failures = table32_failures(a, gaps, mismatches, "the thesis's Table 3.2", diff, loose);
  if (replay_failures) failures.push_back(std::to_string(replay_failures) + " witnesses did not replay through the mesher");
  finish_proof(ctx, failures);
  if (!a.compare_mesh.empty()) {
    const auto m = nlohmann::json::parse(read_file(a.compare_mesh));
    std::printf("\nproven bounds beside the angles measured on %s:\n", a.compare_mesh.c_str());
    const char* keys[3][2] = {{"dihedral_deg", "dihedral"}, {"plane_deg", "plane"}, {"exposed_plane_deg", "exposed plane"}};
    for (const auto& r : results)
      for (int k = 0; k < 3; ++k) {
        const auto& lo = r.column[2 * k];
        const auto& hi = r.column[2 * k + 1];
        std::printf("  %-14s proven [%s, %s]   mesh [%.4f, %.4f]\n", keys[k][1], lo.bounded ? reports::outward4(lo.bound, true).c_str() : "n/a",
                    hi.bounded ? reports::outward4(hi.bound, false).c_str() : "n/a", m[keys[k][0]]["min"].get<double>(), m[keys[k][0]]["max"].get<double>());
      }
  }
}

}  // namespace

void add_stuffing_prove_commands(CLI::App& prove, Context& ctx) {
  auto a = std::make_shared<ProveArgs>();
  CLI::App* c = prove.add_subcommand("table-3.2", "Prove Table 3.2 (isosurface stuffing angle bounds) by enumeration and interval branch and bound");
  add_prove_common_options(c, *a, "the thesis's printed table");
  c->add_option("--witnesses", a->witnesses, "Write every witness as a lattice configuration into this directory");
  c->add_option("--compare-mesh", a->compare_mesh, "A `stuff --json` file: print its measured angles beside the bounds");
  c->add_option("--certificate", a->certificate, "Write a proof certificate for certimesh-check to this file");
  c->callback([a, &ctx]() { run(*a, ctx); });
}

}  // namespace certimesh::app
