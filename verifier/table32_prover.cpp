#include "verifier/table32_prover.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/tet_measures.hpp"
#include "verifier/certificate/angle_proof_recorder.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/parallel_for.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string describe(const AngleProblem& p) {
  const auto& a = p.at;
  if (p.kind == AngleKind::Dihedral) {
    std::string s = "dihedral angle at edge (" + std::to_string(a[0]) + "," + std::to_string(a[1]) + ") with vertex " +
                    std::to_string(a[2]) + " at its segment's " + (p.endpoint[2] == 1 ? "high" : "low") + " end and vertex " +
                    std::to_string(a[3]) + " at its " + (p.endpoint[3] == 1 ? "high" : "low") + " end";
    return s;
  }
  return "plane angle at vertex " + std::to_string(a[0]) + " of triangle (" + std::to_string(a[0]) + "," + std::to_string(a[1]) + "," +
         std::to_string(a[2]) + ")" + (p.exposed ? ", exposed" : "");
}

ColumnResult prove_column(const std::vector<const AngleProblem*>& probs, const cases::Enumeration& en, const cases::RowSpec& spec,
                          Column column, const ProveOptions& o, const std::string& label) {
  const bool minimize = int(column) % 2 == 0;
  ColumnResult col;
  col.problems = int64_t(probs.size());
  const int64_t n = int64_t(probs.size());
  if (n == 0) {
    col.bounded = false;
    return col;
  }
  // Phase 1: sample every subproblem at its segment ends and centre (deterministic).
  std::vector<double> sample(static_cast<size_t>(n));
  std::vector<std::array<double, 3>> sample_lam(static_cast<size_t>(n));
  parallel_for(n, o.threads, [&](int64_t i) { sample[i] = sample_angle(*probs[i], spec, minimize, &sample_lam[i]); });
  int64_t seed_i = 0;
  for (int64_t i = 1; i < n; ++i)
    if (minimize ? sample[i] < sample[seed_i] : sample[i] > sample[seed_i]) seed_i = i;
  const double seed = sample[seed_i];
  // Phase 2: branch and bound on every subproblem against the seed's threshold.
  BnbSettings st;
  st.tolerance_deg = o.tolerance_deg;
  st.max_boxes = o.max_boxes_per_subproblem;
  std::vector<BnbResult> res(static_cast<size_t>(n));
  const bool tty = o.progress;
  parallel_for(
      n, o.threads,
      [&](int64_t i) {
        MpfrInterval::PrecisionScope prec(o.mpfr_precision);
        res[i] = solve_angle(*probs[i], spec, minimize, seed, st, o.backend, o.recorder ? o.recorder->leaf_observer(column, i) : nullptr);
      },
      tty ? std::function<void(int64_t)>([&](int64_t done) { std::fprintf(stderr, "\r  %-28s %9lld / %lld subproblems", label.c_str(), (long long)done, (long long)n); })
          : std::function<void(int64_t)>());
  if (tty) std::fprintf(stderr, "\r%80s\r", "");
  double bound = minimize ? kInf : -kInf;
  int64_t best_i = -1;
  for (int64_t i = 0; i < n; ++i) {
    bound = minimize ? std::min(bound, res[i].bound) : std::max(bound, res[i].bound);
    col.boxes += res[i].boxes;
    col.tolerance_met &= res[i].tolerance_met;
    if (std::isfinite(res[i].best) && (best_i < 0 || (minimize ? res[i].best < res[best_i].best : res[i].best > res[best_i].best))) best_i = i;
  }
  std::array<double, 3> lam = sample_lam[seed_i];
  int64_t wi = seed_i;
  if (best_i >= 0 && (minimize ? res[best_i].best < seed : res[best_i].best > seed)) {
    wi = best_i;
    lam = res[best_i].best_lambda;
  }
  bool degenerate = false;
  for (const auto& r : res) degenerate |= r.degenerate;
  col.bounded = !degenerate;
  col.bound = bound;
  col.problem = int(wi);
  col.lambda = lam;
  col.case_id = en.cases[probs[wi]->case_index].id();
  col.witness_problem = *probs[wi];
  col.witness_case = en.cases[probs[wi]->case_index];
  col.angle = describe(*probs[wi]);
  col.witness_enclosure = angle_at(*probs[wi], spec, lam, std::max(128, o.mpfr_precision));
  col.witness = 0.5 * (col.witness_enclosure[0] + col.witness_enclosure[1]);
  return col;
}

}  // namespace

SafetyResult decide_safety(const cases::RowSpec& spec) {
  SafetyResult out;
  for (int o = 0; o < 12; ++o) {
    const auto placements = cases::warped_bcc_placements(o, spec);
    for (const auto& pl : placements)
      for (int code = 0; code < 16; ++code) {
        std::array<int, 4> ends;
        bool skip = false;
        for (int k = 0; k < 4; ++k) {
          ends[k] = code >> k & 1;
          skip |= ends[k] == 1 && pl[k].seg.is_point();
        }
        if (skip) continue;
        ++out.checked;
        std::array<Vec3<IntervalFast>, 4> p;
        bool positive;
        {
          RoundingScope up;
          for (int k = 0; k < 4; ++k) p[k] = segment_end<IntervalFast>(pl[k].seg, ends[k], spec);
          positive = orient6(p[0], p[1], p[2], p[3]).lower() > 0;
        }
        if (positive) continue;
        // Not proven positive in double intervals: evaluate exactly (320 bits hold every
        // product of these ≤ 60-bit coordinates without rounding).
        MpfrInterval::PrecisionScope prec(320);
        std::array<Vec3<MpfrInterval>, 4> q;
        for (int k = 0; k < 4; ++k) q[k] = segment_end<MpfrInterval>(pl[k].seg, ends[k], spec);
        const MpfrInterval v = orient6(q[0], q[1], q[2], q[3]);
        if (v.lower() > 0) continue;
        bool attained = v.upper() < 0;
        if (!attained) {  // exactly zero: attained only if every end involved is closed
          attained = true;
          for (int k = 0; k < 4; ++k)
            if (!pl[k].seg.is_point()) attained &= ends[k] == 0 ? pl[k].seg.lo_closed : pl[k].seg.hi_closed;
        }
        if (!attained) {
          out.approaches_degenerate = true;
          continue;
        }
        if (out.safe) {
          out.safe = false;
          std::string w = "orientation " + std::to_string(o) + ":";
          for (int k = 0; k < 4; ++k) w += " " + pl[k].label() + (pl[k].seg.is_point() ? "" : (ends[k] ? "@hi" : "@lo"));
          char buf[64];
          std::snprintf(buf, sizeof buf, " (6·volume %.3g)", v.lower());
          out.witness = w + buf;
        }
      }
  }
  return out;
}

RowResult prove_enumeration(int row_number, const cases::RowSpec& spec, const cases::Enumeration& en, const ProveOptions& o,
                            const cases::GradedSpec* graded) {
  const auto t0 = std::chrono::steady_clock::now();
  RowResult r;
  r.row = row_number;
  r.spec = spec;
  r.cases = int64_t(en.cases.size());
  r.case_fingerprint = en.fingerprint();
  r.per_class = en.per_class;
  r.removed_by_rule = en.removed_by_rule;
  const ProblemSet ps = build_problems(en, spec);
  r.dihedral_problems = int64_t(ps.dihedral.size());
  r.plane_problems = int64_t(ps.plane.size());
  r.degenerate_cases = int64_t(ps.degenerate.size());
  if (o.recorder) o.recorder->begin(row_number, spec, en, ps, graded, o.tolerance_deg);
  std::vector<const AngleProblem*> dih, pla, exp;
  for (const auto& p : ps.dihedral) dih.push_back(&p);
  for (const auto& p : ps.plane) pla.push_back(&p);
  for (const auto& p : ps.exposed) exp.push_back(&p);
  const std::string prefix = "row " + std::to_string(row_number) + " ";
  if (ps.degenerate.empty()) {
    r.column[0] = prove_column(dih, en, spec, Column::MinDihedral, o, prefix + "min dihedral");
    r.column[1] = prove_column(dih, en, spec, Column::MaxDihedral, o, prefix + "max dihedral");
  } else {
    const auto& d = ps.degenerate.front();
    std::string w = en.cases[d.case_index].id() + " at segment ends (";
    for (int k = 0; k < 4; ++k) w += (k ? "," : "") + std::string(d.corner[k] ? "hi" : "lo");
    w += "): the four vertices can become coplanar";
    r.degenerate_example = w;
    for (int c = 0; c < 2; ++c) {
      r.column[c].bounded = false;
      r.column[c].case_id = en.cases[d.case_index].id();
      r.column[c].angle = w;
      r.column[c].problems = int64_t(ps.degenerate.size());
    }
  }
  r.column[2] = prove_column(pla, en, spec, Column::MinPlane, o, prefix + "min plane");
  r.column[3] = prove_column(pla, en, spec, Column::MaxPlane, o, prefix + "max plane");
  r.column[4] = prove_column(exp, en, spec, Column::MinExposedPlane, o, prefix + "min exposed plane");
  r.column[5] = prove_column(exp, en, spec, Column::MaxExposedPlane, o, prefix + "max exposed plane");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.recorder) o.recorder->end(r);
  return r;
}

RowResult prove_row(int row_number, const cases::RowSpec& spec, const stuffing::StencilTable& table, const ProveOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  RowResult r = prove_enumeration(row_number, spec, cases::enumerate_cases(table, spec, o.count_rules), o);
  r.safety = decide_safety(spec);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace certimesh::verifier
