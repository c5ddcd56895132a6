#include "verifier/table32_prover.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <variant>

#include "geometry/tet_measures.hpp"
#include "parallel/map_indexed.hpp"
#include "verifier/bnb/leaf_tape.hpp"
#include "verifier/certificate/angle_proof_recorder.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier {

// A safety decision travels between ranks (parallel/codec.hpp) field by field.
static void encode(parallel::ByteWriter& w, const SafetyResult& r) {
  parallel::encode(w, r.safe);
  parallel::encode(w, r.approaches_degenerate);
  parallel::encode(w, r.witness);
  parallel::encode(w, r.checked);
}
static void decode(parallel::ByteReader& rd, SafetyResult& r) {
  parallel::decode(rd, r.safe);
  parallel::decode(rd, r.approaches_degenerate);
  parallel::decode(rd, r.witness);
  parallel::decode(rd, r.checked);
}

// A subproblem's branch and bound as it travels between ranks: its result and, when a
// certificate is recorded, its leaves in the order they closed (verifier/bnb/leaf_tape.hpp).
struct SolvedSubproblem {
  BnbResult result;
  std::vector<bnb::StoredLeaf<3>> leaves;
};
static void encode(parallel::ByteWriter& w, const SolvedSubproblem& s) {
  parallel::encode(w, s.result);
  parallel::encode(w, s.leaves);
}
static void decode(parallel::ByteReader& rd, SolvedSubproblem& s) {
  parallel::decode(rd, s.result);
  parallel::decode(rd, s.leaves);
}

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

// A column's subproblems, sampled at their segment ends and centres (deterministic) for
// the seed of their branch and bound.
struct ColumnPlan {
  std::vector<const AngleProblem*> probs;
  bool minimize = true;
  std::vector<std::array<double, 3>> sample_lam;
  int64_t seed_i = 0;
  double seed = 0;
};

ColumnPlan plan_column(std::vector<const AngleProblem*> probs, const cases::RowSpec& spec, bool minimize, const ProveOptions& o) {
  ColumnPlan plan;
  plan.probs = std::move(probs);
  plan.minimize = minimize;
  const int64_t n = int64_t(plan.probs.size());
  if (n == 0) return plan;
  // Cheap: every rank does it on its own threads.
  std::vector<double> sample(static_cast<size_t>(n));
  plan.sample_lam.resize(static_cast<size_t>(n));
  parallel::for_each_index(n, o.threads, [&](int64_t i) { sample[i] = sample_angle(*plan.probs[i], spec, minimize, &plan.sample_lam[i]); });
  for (int64_t i = 1; i < n; ++i)
    if (minimize ? sample[i] < sample[plan.seed_i] : sample[i] > sample[plan.seed_i]) plan.seed_i = i;
  plan.seed = sample[plan.seed_i];
  return plan;
}

// The column's bound from the branch and bound of each of its subproblems (res[i] for
// plan.probs[i]), and its witness.
ColumnResult finish_column(const ColumnPlan& plan, const std::vector<BnbResult>& res, const cases::Enumeration& en, const cases::RowSpec& spec,
                           const ProveOptions& o) {
  ColumnResult col;
  const auto& probs = plan.probs;
  const bool minimize = plan.minimize;
  col.problems = int64_t(probs.size());
  const int64_t n = int64_t(probs.size());
  if (n == 0) {
    col.bounded = false;
    return col;
  }
  double bound = minimize ? kInf : -kInf;
  int64_t best_i = -1;
  for (int64_t i = 0; i < n; ++i) {
    bound = minimize ? std::min(bound, res[i].bound) : std::max(bound, res[i].bound);
    col.boxes += res[i].boxes;
    col.tolerance_met &= res[i].tolerance_met;
    if (std::isfinite(res[i].best) && (best_i < 0 || (minimize ? res[i].best < res[best_i].best : res[i].best > res[best_i].best))) best_i = i;
  }
  std::array<double, 3> lam = plan.sample_lam[plan.seed_i];
  int64_t wi = plan.seed_i;
  if (best_i >= 0 && (minimize ? res[best_i].best < plan.seed : res[best_i].best > plan.seed)) {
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

// The safety decision over the placements of one of the 12 BCC tetrahedron orientations
// (the witness: its first invertible placement and corner, in placement order).
SafetyResult orientation_safety(int o, const cases::RowSpec& spec) {
  SafetyResult out;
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
  return out;
}

// The 12 orientations' decisions combined in order: the witness is the first one of the
// first orientation that has one.
SafetyResult combine_safety(const std::vector<SafetyResult>& parts) {
  SafetyResult out;
  for (const SafetyResult& p : parts) {
    out.checked += p.checked;
    out.approaches_degenerate |= p.approaches_degenerate;
    if (out.safe && !p.safe) {
      out.safe = false;
      out.witness = p.witness;
    }
  }
  return out;
}

constexpr int kOrientations = 12;

// The columns of one enumeration and, if `safety`, the safety decision of its row: every
// subproblem's branch and bound and every orientation's decision are the items of one
// round shared over the threads and ranks (their costs differ by orders of magnitude; one
// round rather than seven, so that the ranks meet twice per row, not eight times).
// With a recorder (certificate), every rank records each subproblem's leaves on a tape that
// travels with its result; the recorder then sees them replayed in index order, on every
// rank, the same calls for every rank and thread count.
RowResult prove_columns(int row_number, const cases::RowSpec& spec, const cases::Enumeration& en, const ProveOptions& o, bool safety,
                        const cases::GradedSpec* graded) {
  RowResult r;
  r.row = row_number;
  r.spec = spec;
  r.cases = int64_t(en.cases.size());
  r.case_fingerprint = en.fingerprint();
  r.per_class = en.per_class;
  r.removed_by_rule = en.removed_by_rule;
  const ProblemSet ps = build_problems(en, spec, o.threads);
  r.dihedral_problems = int64_t(ps.dihedral.size());
  r.plane_problems = int64_t(ps.plane.size());
  r.degenerate_cases = int64_t(ps.degenerate.size());
  if (o.recorder) o.recorder->begin(row_number, spec, en, ps, graded, o.tolerance_deg);
  std::vector<const AngleProblem*> dih, pla, exp;
  for (const auto& p : ps.dihedral) dih.push_back(&p);
  for (const auto& p : ps.plane) pla.push_back(&p);
  for (const auto& p : ps.exposed) exp.push_back(&p);
  std::array<ColumnPlan, kColumns> plan;
  if (ps.degenerate.empty()) {
    plan[0] = plan_column(dih, spec, true, o);
    plan[1] = plan_column(dih, spec, false, o);
  }
  plan[2] = plan_column(pla, spec, true, o);
  plan[3] = plan_column(pla, spec, false, o);
  plan[4] = plan_column(exp, spec, true, o);
  plan[5] = plan_column(exp, spec, false, o);

  // Items: column 0's subproblems, column 1's, ..., column 5's, then the orientations.
  std::array<int64_t, kColumns + 1> first{};
  for (int c = 0; c < kColumns; ++c) first[c + 1] = first[c] + int64_t(plan[c].probs.size());
  const int64_t items = first[kColumns] + (safety ? kOrientations : 0);
  BnbSettings st;
  st.tolerance_deg = o.tolerance_deg;
  st.max_boxes = o.max_boxes_per_subproblem;
  const std::string label = "row " + std::to_string(row_number);
  parallel::RoundOptions round;
  round.threads = o.threads;
  round.label = label + (safety ? " columns and safety" : " columns");
  if (o.progress)
    round.progress = [&](int64_t done) { std::fprintf(stderr, "\r  %-8s %9lld / %lld subproblems", label.c_str(), (long long)done, (long long)items); };
  const bool record = o.recorder != nullptr;
  using Item = std::variant<SolvedSubproblem, SafetyResult>;
  std::vector<Item> done = parallel::map_indexed<Item>(
      items,
      [&](int64_t k) -> Item {
        if (k >= first[kColumns]) return orientation_safety(int(k - first[kColumns]), spec);
        const int c = int(std::upper_bound(first.begin(), first.end(), k) - first.begin()) - 1;
        MpfrInterval::PrecisionScope prec(o.mpfr_precision);
        bnb::LeafTape<3> tape;
        SolvedSubproblem s;
        s.result = solve_angle(*plan[c].probs[k - first[c]], spec, plan[c].minimize, plan[c].seed, st, o.backend, record ? &tape : nullptr);
        s.leaves = std::move(tape.leaves);
        return s;
      },
      round);
  if (o.progress) std::fprintf(stderr, "\r%80s\r", "");

  for (int c = 0; c < kColumns; ++c) {
    std::vector<BnbResult> res;
    res.reserve(plan[c].probs.size());
    for (int64_t k = first[c]; k < first[c + 1]; ++k) {
      SolvedSubproblem& s = std::get<SolvedSubproblem>(done[k]);
      res.push_back(s.result);
      if (!record) continue;
      bnb::LeafTape<3> tape;
      tape.leaves = std::move(s.leaves);
      tape.replay(*o.recorder->leaf_observer(Column(c), k - first[c]));
    }
    r.column[c] = finish_column(plan[c], res, en, spec, o);
  }
  if (!ps.degenerate.empty()) {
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
  if (safety) {
    std::vector<SafetyResult> parts;
    for (int64_t k = first[kColumns]; k < items; ++k) parts.push_back(std::get<SafetyResult>(done[k]));
    r.safety = combine_safety(parts);
  }
  if (o.recorder) o.recorder->end(r);
  return r;
}

}  // namespace

SafetyResult decide_safety(const cases::RowSpec& spec, int threads) {
  parallel::RoundOptions round;
  round.threads = threads;
  round.label = "safety";
  return combine_safety(parallel::map_indexed<SafetyResult>(kOrientations, [&](int64_t o) { return orientation_safety(int(o), spec); }, round));
}

SafetyResult decide_safety_on_this_thread(const cases::RowSpec& spec) {
  std::vector<SafetyResult> parts;
  for (int o = 0; o < kOrientations; ++o) parts.push_back(orientation_safety(o, spec));
  return combine_safety(parts);
}

RowResult prove_enumeration(int row_number, const cases::RowSpec& spec, const cases::Enumeration& en, const ProveOptions& o,
                            const cases::GradedSpec* graded) {
  const auto t0 = std::chrono::steady_clock::now();
  RowResult r = prove_columns(row_number, spec, en, o, false, graded);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

RowResult prove_row(int row_number, const cases::RowSpec& spec, const stuffing::StencilTable& table, const ProveOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  RowResult r = prove_columns(row_number, spec, cases::enumerate_cases(table, spec, o.count_rules), o, true, nullptr);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace certimesh::verifier
