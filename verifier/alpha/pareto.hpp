// A proven two-objective front of α (issue 13's --pareto), by the ε-constraint method over
// search_alpha (search.hpp): the first column is optimized under a sweep of constraints on
// the second.
//
// What "proven front" means here, exactly:
//   * Points. Every point of the front is an α proven as `prove table-3.2` proves a row
//     (search.hpp's final proofs: verifier::prove_row at the tolerance, 1e-5° by default), so
//     its pair of bounds (b1, b2) is proven for that α with the witnesses of the proof; the
//     front is the set of those points no other proven point dominates (better or equal in
//     both scores, better in one; score: min columns maximized, max columns minimized).
//   * Certificate (the dominated region). Step k runs search_alpha with the constraint
//     "second within t_k" (COLUMN<=t_k for a max column, >=t_k for a min column) and proves
//     no_alpha_beats X_k: for every α of the region (safe when the setting asks it) whose
//     true extreme of the second column meets t_k — in particular every α whose proven bound
//     meets it — the first column's bound cannot beat X_k. Boxes are discarded as violating
//     the constraint only when a witness shows it for every α of the box (search.hpp), so
//     the staircase {(t_k, X_k)} bounds every achievable pair: no α gives a pair beyond it.
//     The two ends are the single-objective searches (the second column alone; the first
//     alone, whose X bounds every α whatever its second column).
//   The gap between the front and the staircase is what the budget left open; it is reported
//   per step, not hidden.
//   * Seeds (known α, e.g. Table 3.1's rows of the setting): each is proven at the tolerance
//     like any point and joins the front's candidates, and every search screens it first
//     (SearchOptions::seeds: it sets the incumbent, so boxes close sooner). A seed whose
//     proven second-column bound b lies strictly between the ends adds the step with t =
//     b ± the screening tolerance (the seed's screen meets it: screened and final bounds are
//     within that tolerance of the true extreme), so the staircase has a step at each seed.
//     Seeds change what is searched first, never what a point or a step proves.
//   * Reuse. The steps share one ProofCache (search.hpp): a regime model, a screen or a point
//     proof needed again by a later step is read from it, not run again.
#pragma once
#include <vector>

#include "verifier/alpha/search.hpp"

namespace certimesh::verifier::alpha {

struct ParetoOptions {
  SearchOptions base;  // setting, region, tolerances, gap; its budget applies to each search
  Column first = Column::MinDihedral, second = Column::MaxDihedral;
  int steps = 5;       // constraint thresholds strictly between the two single-objective ends
  std::vector<std::array<double, 2>> seeds;  // known α (see above); base.seeds is ignored
};

struct FrontStep {
  bool constrained = false;  // false: an end (one column alone)
  Column optimized{};
  Constraint constraint;     // when constrained: second within t_k
  SearchResult search;
};

struct ParetoResult {
  std::vector<FrontStep> steps;   // second alone, the constrained steps by t_k, first alone
  std::vector<PointProof> front;  // nondominated proven points, by the second column's score
  std::vector<PointProof> seeds;  // the seeds in the region, proven, in the order given
  int64_t point_proofs = 0;       // proofs run at the tolerance (the cache's reuses aside)
  int64_t screens = 0, reused_screens = 0, reused_point_proofs = 0;
  double seconds = 0;
};

// Throws InputError on two equal columns, steps outside 0..50 or a seed outside (0, ½]² (and
// what search_alpha throws).
ParetoResult pareto_front(const ParetoOptions& o);

// The nondominated points among `points` (feasible and bounded in both columns), sorted by
// the second column's score, best first; exact ties keep the first proven.
std::vector<PointProof> nondominated(const std::vector<PointProof>& points, Column first, Column second);

}  // namespace certimesh::verifier::alpha
