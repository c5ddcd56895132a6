#include "verifier/alpha/pareto.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <tuple>

#include "geometry/errors.hpp"

namespace certimesh::verifier::alpha {
namespace {

// A proven point counts for the front when both columns are bounded and, with --safe, its
// proof decided it safe (a step's own constraint does not matter: its pair is proven anyway).
bool usable(const PointProof& p, const Setting& s, Column first, Column second) {
  return p.result.column[int(first)].bounded && p.result.column[int(second)].bounded && (!s.safe || p.result.safety.safe);
}

double score(const PointProof& p, Column c) { return score_sign(c) * p.result.column[int(c)].bound; }

}  // namespace

std::vector<PointProof> nondominated(const std::vector<PointProof>& points, Column first, Column second) {
  std::vector<PointProof> out;
  for (size_t i = 0; i < points.size(); ++i) {
    const PointProof& p = points[i];
    bool dominated = false;
    for (size_t j = 0; j < points.size() && !dominated; ++j) {
      if (i == j) continue;
      const PointProof& q = points[j];
      const double d1 = score(q, first) - score(p, first), d2 = score(q, second) - score(p, second);
      // q dominates p: at least as good in both, better in one; an exact tie keeps the first proven.
      dominated = d1 >= 0 && d2 >= 0 && (d1 > 0 || d2 > 0 || j < i);
    }
    if (!dominated) out.push_back(p);
  }
  std::stable_sort(out.begin(), out.end(), [&](const PointProof& a, const PointProof& b) { return score(a, second) > score(b, second); });
  return out;
}

ParetoResult pareto_front(const ParetoOptions& o) {
  if (o.first == o.second) throw InputError("--pareto needs two different columns");
  if (o.steps < 0 || o.steps > 50) throw InputError("--pareto-steps must be in 0..50");
  for (const auto& a : o.seeds)
    if (!(a[0] > 0 && a[0] <= 0.5 && a[1] > 0 && a[1] <= 0.5)) throw InputError("seed α (" + shortest(a[0]) + ", " + shortest(a[1]) + ") is outside (0, 1/2]^2");
  const auto t0 = std::chrono::steady_clock::now();
  ParetoResult out;
  ProofCache cache;
  cache.setting = o.base.setting;
  std::vector<std::array<double, 2>> seeds;
  for (const auto& a : o.seeds)
    if (o.base.region.contains(a[0], a[1]) && std::find(seeds.begin(), seeds.end(), a) == seeds.end()) seeds.push_back(a);
  std::vector<PointProof> all;
  const auto run = [&](Column optimized, std::optional<Constraint> k) {
    SearchOptions so = o.base;
    so.seeds = seeds;
    so.cache = &cache;
    so.objective = optimized;
    if (k) so.constraints.push_back(*k);
    FrontStep step;
    step.constrained = k.has_value();
    step.optimized = optimized;
    if (k) step.constraint = *k;
    step.search = search_alpha(so);
    out.point_proofs += step.search.point_proofs;
    out.screens += step.search.screens;
    out.reused_screens += step.search.reused_screens;
    out.reused_point_proofs += step.search.reused_point_proofs;
    for (const PointProof& p : step.search.proven)
      if (usable(p, o.base.setting, o.first, o.second)) all.push_back(p);
    return step;
  };
  // The ends: the second column alone (its best b*), the first alone (its best, with its
  // second-column bound b_A).
  // The seeds, proven as every point is (in the cache: the searches' final proofs reuse them).
  for (const auto& a : seeds) {
    PointProof p;
    p.alpha = a;
    const auto key = std::make_tuple(a[0], a[1], o.base.tolerance_deg);
    p.result = prove_point(o.base.setting, a[0], a[1], o.base.tolerance_deg, o.base.threads);
    ++out.point_proofs;
    cache.points.emplace(key, p.result);
    p.feasible = usable(p, o.base.setting, o.first, o.second);
    if (p.feasible) all.push_back(p);
    out.seeds.push_back(std::move(p));
  }
  FrontStep second_alone = run(o.second, std::nullopt);
  FrontStep first_alone = run(o.first, std::nullopt);
  std::vector<FrontStep> middle;
  if (second_alone.search.found && first_alone.search.found) {
    const double s2 = score_sign(o.second);
    const double b_star = second_alone.search.best_value;
    const double b_a = first_alone.search.best.result.column[int(o.second)].bounded ? first_alone.search.best.result.column[int(o.second)].bound : b_star;
    std::vector<double> ts;  // thresholds on the second column, strictly between the ends' scores
    for (int k = 1; k <= o.steps; ++k) ts.push_back(b_star + (b_a - b_star) * double(k) / double(o.steps + 1));
    for (const PointProof& p : out.seeds) {
      if (!p.feasible) continue;
      const double t = p.result.column[int(o.second)].bound - s2 * o.base.screen_tolerance();
      if (s2 * t < s2 * b_star && s2 * t > s2 * b_a) ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end(), [&](double x, double y) { return s2 * x > s2 * y; });  // from the second's best end
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    for (double t : ts) {
      Constraint c;
      c.column = o.second;
      c.at_most = !is_min_column(o.second);  // max column: <= t; min column: >= t
      c.value = t;
      middle.push_back(run(o.first, c));
    }
  }
  out.steps.push_back(std::move(second_alone));
  for (auto& s : middle) out.steps.push_back(std::move(s));
  out.steps.push_back(std::move(first_alone));
  out.front = nondominated(all, o.first, o.second);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace certimesh::verifier::alpha
