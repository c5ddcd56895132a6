#include "verifier/alpha/column_prover.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "verifier/interval/mpfr_interval.hpp"

namespace certimesh::verifier::alpha {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FlatWitness flat_case(const cases::TetCase& c, const std::array<int, 4>& ends) {
  FlatWitness f;
  for (int k = 0; k < 4; ++k) {
    cases::Segment s = c.v[k].seg;
    s.lo = s.hi = ends[k] == 0 ? c.v[k].seg.lo : c.v[k].seg.hi;
    f.vertex[k] = s;
  }
  f.what = c.id() + " with its vertices at segment ends (";
  for (int k = 0; k < 4; ++k) f.what += std::string(k ? "," : "") + (ends[k] ? "hi" : "lo");
  f.what += ")";
  return f;
}

AngleWitness make_witness(const CasePart& part, int part_index, const AngleProblem& p, const std::array<double, 3>& lambda,
                          const std::array<double, 2>& at, double angle) {
  AngleWitness w;
  w.problem = p;
  w.lambda = lambda;
  w.part = part_index;
  w.case_id = part.enumeration.cases[p.case_index].id();
  w.found_at = at;
  w.found_angle = angle;
  return w;
}

bool better(double a, double b, bool minimize) { return minimize ? a < b : a > b; }

}  // namespace

ColumnProof prove_column_over(const RegimeModel& model, const AlphaBox& box, Column column, const ColumnProofOptions& o) {
  ColumnProof out;
  out.column = column;
  const bool minimize = is_min_column(column);
  const auto c = box.centre();
  const AlphaValues<double> centre{c[0], c[1]};
  const cases::RowSpec at_centre = spec_at(model.setting, c[0], c[1]);
  // Every part's subproblems sampled at the centre; one seed for all (as prove_row does).
  struct Item {
    int part;
    int index;
    double sample;
    std::array<double, 3> lambda;
  };
  std::vector<Item> items;
  for (int pi = 0; pi < int(model.parts.size()); ++pi) {
    const CasePart& part = model.parts[pi];
    if (is_dihedral_column(column)) {
      const auto degenerate = degenerate_cases(part.enumeration, part.problems.case_representatives, box);
      if (!degenerate.empty()) {
        out.bounded = false;
        out.bound = minimize ? 0.0 : 180.0;
        out.flat = flat_case(part.enumeration.cases[degenerate.front().case_index], degenerate.front().corner);
        return out;
      }
    }
    const auto& probs = column_problems(part, column);
    for (int i = 0; i < int(probs.size()); ++i) {
      Item it{pi, i, 0, {}};
      it.sample = sample_angle(probs[i], centre, minimize, &it.lambda);
      items.push_back(it);
    }
  }
  out.problems = int64_t(items.size());
  if (items.empty()) {
    out.bounded = false;
    return out;
  }
  // Near-limiting subproblems first (sample order, ties by position): the seed and the
  // witnesses a search keeps.
  std::vector<size_t> order(items.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return better(items[a].sample, items[b].sample, minimize); });
  const double seed = items[order[0]].sample;
  BnbSettings st;
  st.tolerance_deg = o.tolerance_deg;
  st.max_boxes = o.max_boxes;
  st.decimal_threshold = o.decimal_threshold;
  double bound = minimize ? kInf : -kInf, best = seed;
  const Item* best_item = &items[order[0]];
  std::array<double, 3> best_lambda = best_item->lambda;
  std::array<double, 2> best_alpha = c;
  for (const Item& it : items) {
    const AngleProblem& p = column_problems(model.parts[it.part], column)[it.index];
    MpfrInterval::PrecisionScope prec(128);
    const BnbResult r = box.is_point() ? solve_angle(p, at_centre, minimize, seed, st, o.backend)
                                       : solve_angle_over_alpha(p, box, minimize, seed, st, o.backend);
    bound = minimize ? std::min(bound, r.bound) : std::max(bound, r.bound);
    out.boxes += r.boxes;
    out.tolerance_met &= r.tolerance_met;
    if (r.degenerate) out.bounded = false;
    if (std::isfinite(r.best) && better(r.best, best, minimize)) {
      best = r.best;
      best_item = &it;
      best_lambda = r.best_lambda;
      best_alpha = r.best_alpha;
    }
  }
  out.bound = bound;
  const CasePart& bp = model.parts[best_item->part];
  const AngleProblem& wp = column_problems(bp, column)[best_item->index];
  out.witness_alpha = best_alpha;
  out.witness_enclosure = angle_at(wp, AlphaValues<double>{best_alpha[0], best_alpha[1]}, best_lambda, 128);
  out.witness = make_witness(bp, best_item->part, wp, best_lambda, best_alpha, 0.5 * (out.witness_enclosure[0] + out.witness_enclosure[1]));
  for (size_t k = 0; k < order.size() && int(out.near.size()) < o.near_witnesses; ++k) {
    const Item& it = items[order[k]];
    out.near.push_back(make_witness(model.parts[it.part], it.part, column_problems(model.parts[it.part], column)[it.index], it.lambda, c, it.sample));
  }
  return out;
}

}  // namespace certimesh::verifier::alpha
