// certimesh prove lemma-11 | lemma-12 | table-4.1 | theorem-14 (lattice statements, thesis ch. 4).
// Exit 1 when a statement is found false (with the counterexample on stderr and in the
// reports) or, for Theorem 14, undecided (with the box).
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "app/prove_common.hpp"
#include "geometry/errors.hpp"
#include "reports/lattice_report.hpp"
#include "reports/theorem14_report.hpp"
#include "verifier/certificate/theorem14_certificate.hpp"
#include "verifier/lattice/theorem14.hpp"

namespace certimesh::app {
namespace {

namespace vl = certimesh::verifier::lattice;

struct Outputs {
  std::string json, markdown;
};

void add_outputs(CLI::App* c, Outputs& o) {
  c->add_option("--json", o.json, "Write the result as JSON ('-' for stdout)");
  c->add_option("--markdown", o.markdown, "Write the report as Markdown ('-' for stdout)");
}

// The one-line summary goes to stdout unless stdout carries a document.
void summary(const Outputs& o, const std::string& line) {
  if (o.json != "-" && o.markdown != "-") std::printf("%s\n", line.c_str());
}

// A lemma's failures: one line per counterexample (Lemma 11 and 12 results alike).
template <class LemmaResult>
ProofFailures counterexample_lines(const std::string& lemma, const LemmaResult& r) {
  ProofFailures f;
  for (const auto& x : r.counterexamples)
    f.push_back(lemma + " counterexample: " + reports::tet_str(x.tet, r.unit) + ": " + x.reason + " (" + x.angle.str() + "°)");
  return f;
}

}  // namespace

void add_lattice_prove_commands(CLI::App& prove, Context& ctx) {
  auto t41 = std::make_shared<Outputs>();
  CLI::App* c = prove.add_subcommand("table-4.1", "Enumerate Table 4.1 (lattice tetrahedra with no coarser-lattice point inside the circumsphere)");
  add_outputs(c, *t41);
  c->callback([t41, &ctx]() {
    const vl::Table41 t = vl::table41();
    if (!t41->json.empty()) write_json_file(t41->json, reports::table41_json(t).dump(2));
    if (!t41->markdown.empty()) write_text_file(t41->markdown, reports::table41_markdown(t));
    summary(*t41, "Table 4.1: " + std::to_string(t.parts[0].rows.size()) + " SC_k rows, " + std::to_string(t.parts[1].rows.size()) + " BCC_k rows");
    (void)ctx;
  });

  auto l11 = std::make_shared<Outputs>();
  c = prove.add_subcommand("lemma-11", "Lemma 11: SC_0 tetrahedra with circumradius <= √5/2 have dihedral angles in [30°, 135°]");
  add_outputs(c, *l11);
  c->callback([l11, &ctx]() {
    const auto r = vl::prove_lemma11();
    if (!l11->json.empty()) write_json_file(l11->json, reports::lemma11_json(r).dump(2));
    if (!l11->markdown.empty()) write_text_file(l11->markdown, reports::lemma11_markdown(r));
    summary(*l11, std::string("Lemma 11: ") + (r.holds() ? "proven" : "FALSE") + " (" + std::to_string(r.stats.tetrahedra) +
                      " tetrahedra examined, " + std::to_string(r.attaining.size()) + " congruence classes attain a bound)");
    finish_proof(ctx, counterexample_lines("Lemma 11", r));  // holds() == no counterexample
  });

  auto l12 = std::make_shared<Outputs>();
  c = prove.add_subcommand("lemma-12", "Lemma 12: bad-angle BCC_0 tetrahedra with circumradius <= √3/2 have an SC_0 point inside");
  add_outputs(c, *l12);
  c->callback([l12, &ctx]() {
    const auto r = vl::prove_lemma12();
    if (!l12->json.empty()) write_json_file(l12->json, reports::lemma12_json(r).dump(2));
    if (!l12->markdown.empty()) write_text_file(l12->markdown, reports::lemma12_markdown(r));
    summary(*l12, std::string("Lemma 12: ") + (r.holds() ? "proven" : "FALSE") + " (" + std::to_string(r.stats.tetrahedra) +
                      " tetrahedra examined, " + std::to_string(r.bad_angle) + " with an angle outside the range)");
    finish_proof(ctx, counterexample_lines("Lemma 12", r));  // holds() == no counterexample
  });

  struct T14Args : Outputs {
    int max_depth = vl::Theorem14Options{}.max_depth;
    std::string certificate;
  };
  auto t14 = std::make_shared<T14Args>();
  c = prove.add_subcommand("theorem-14", "Theorem 14 / Table 4.2: interval branch and bound over the input vertex p");
  add_outputs(c, *t14);
  c->add_option("--max-depth", t14->max_depth, "Maximum halvings of each coordinate of a box before a leaf is reported undecided")->capture_default_str();
  c->add_option("--certificate", t14->certificate, "Write a proof certificate for certimesh-check to this file");
  c->callback([t14, &ctx]() {
    if (t14->max_depth < 0 || t14->max_depth > 40) throw InputError("--max-depth must be in [0, 40]");
    if (!interval_self_test_passes(ctx)) return;  // its branch and bound is interval arithmetic
    vl::Theorem14Options o;
    o.max_depth = t14->max_depth;
    o.progress = isatty(STDERR_FILENO) != 0;
    std::optional<verifier::certificate::Theorem14Certificate> cert;
    if (!t14->certificate.empty()) o.observer = &cert.emplace(o);
    const auto r = vl::prove_theorem14(o);
    if (cert) certificate_written(t14->certificate, cert->write(t14->certificate, r), t14->json == "-" || t14->markdown == "-");
    if (!t14->json.empty()) write_json_file(t14->json, reports::theorem14_json(r).dump(2));
    if (!t14->markdown.empty()) write_text_file(t14->markdown, reports::theorem14_markdown(r));
    summary(*t14, "Theorem 14: " + vl::outcome_name(r.outcome()));
    ProofFailures failures;
    if (r.outcome() != vl::Outcome::Proven) {
      failures.push_back("Theorem 14: " + vl::outcome_name(r.outcome()));  // also when no case says why
      for (const auto& line : r.failure_lines()) failures.push_back("Theorem 14: " + line);
    }
    finish_proof(ctx, failures);
  });
}

}  // namespace certimesh::app
