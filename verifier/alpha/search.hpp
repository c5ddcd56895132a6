// The α search with a certificate of optimality (issue 13's global mode).
//
// Notation. A setting (setting.hpp) and an objective column c. Write F(α) for the column's
// exact extreme over the case space at α (inf of the angle for a min column, sup for a max
// column) and s = +1 when the objective is maximized (min columns), −1 when minimized (max
// columns); the score of a value v is s·v, higher is better. A proven bound b(α) of the
// column satisfies s·b(α) ≤ s·F(α) (min column: b ≤ F; max column: b ≥ F).
//
// Upper bound of the score over an α box B, without a proof over B. A witness w (a
// subproblem of a case with its parameters λ fixed, witness.hpp) lies in the case space of
// every α of its regime (the enumeration is one list per regime, alpha_box.hpp), so
//   min column: F(α) = inf ≤ θ_w(α),   max column: F(α) = sup ≥ θ_w(α),   for every α in B,
// whether θ_w(α) is attained or — λ at an open segment end — a limit of attained angles (a
// valid bound of an infimum or supremum either way). Hence with any finite witness set W,
//   U(B) = min over w ∈ W of sup over α ∈ B of s·θ_w(α)
// bounds s·F(α), and so the score of every bound any proof can give, for every α in B. The
// sup is enclosed rigorously (angle_range: interval and mean-value forms over B); any subset
// of W still gives a valid U(B), so only the witnesses most promising at B's centre are
// evaluated. A witness with a parameter at a segment end may degenerate in the closure of a
// box (α → 0 shrinks the segment's end part to a point); the same witness with its end
// parameters moved inward by t (any λ ∈ [0, 1]^k is a configuration) then still bounds. U(B) tightens as B is split (a child's enclosure is narrower) and as W grows.
//
// Branch and bound over α boxes: the region is split into its regimes (α_short < ½ as closed
// boxes, and the line α_short = ½ with the midpoint convention, when the region reaches it);
// best-first by U, each box's centre (with --safe, its point on α_long = ¼ when it reaches
// across: every α_long > ¼ is unsafe) is screened with a cheap proof (column_prover.hpp at a
// coarse tolerance: a valid bracket, proven bound ≤ F ≤ witness), its limiting and near-
// limiting witnesses join W (every witness that ever limited is kept), and the box is split
// in four. A box is closed when U(B) ≤ incumbent + gap/2 (the incumbent: the best score
// proven at a feasible screened centre); discarded when proven infeasible for every α in it:
//   --safe:        a BCC tetrahedron's placement with its vertices at segment ends whose
//                  triple product is < 0 for every α in B (it inverts: every α is unsafe;
//                  unsafe_box.hpp: tested on the corners that may still invert in B's
//                  parent, once per box);
//   COLUMN >= X:   (min column) a witness with sup θ_w < X over B: F < X for every α;
//   COLUMN <= X:   (max column) a witness with inf θ_w > X over B: F > X for every α.
//   dihedral objective: a case's vertices at segment ends with triple product ≤ 0 over all of
//                  B (the FlatWitness of a screen whose column was unbounded): at every α of
//                  B the case may flatten and the proof gives no dihedral bound.
// Refinement by witnesses alone. Before a box is screened it is split without a proof when its
// witnesses already tighten its children: every kept child's U − incumbent at most 3/4 of
// the box's (a wide box's U is loose by the mean-value form's slack, proportional to its
// width; a proof at its centre would not tighten that). Its children are bounded, closed or
// discarded exactly as a screened box's are; only boxes whose witnesses no longer tighten by
// splitting are screened. Never while no feasible α is known, and never beyond 2^20 open
// boxes (the heap's bound; past it every box is screened, which adds at most 3 per proof).
// (Other constraint forms never discard a box; points are still checked.) Discarded boxes
// contain no feasible α, so they bound nothing. At the end
//   X = max(best proven score, max over the closed and open boxes of U(B))
// and "no α of the region gives a bound better than X": every feasible α lies in a closed or
// open box B, and its F — hence any bound proven at it — has score ≤ U(B) ≤ X.
//
// The best point. The few best feasible screened centres are proven again by
// verifier::prove_row (or prove_graded_row) at the final tolerance (1e-5°), exactly as
// `prove table-3.2` does, and the best feasible one is reported with its witness; with
// --safe, its safety is prove_row's exact decision. The reported gap is X − score(best).
//
// The safe optimum sits on the boundary of the safe region. At α_long = ¼ a lone BCC
// tetrahedron's triple product reaches 0 only in the limit at an open segment end
// (decide_safety: safe, approaches_degenerate); for α_long > ¼ it inverts. So ¼ is still safe
// and the supremum is attained there (Table 3.1's safe rows use 0.24999, a margin of 1e-5).
// Boxes straddling ¼ are never proven all-unsafe (the product is 0, not < 0, at ¼), so their
// U covers the unsafe side's limit at ¼ and shrinks to it only as they are split; the best
// proven point is a screened centre, inside, within a box width of the boundary.
//
// Parallel execution (parallel/map_indexed.hpp). Each batch of box centres (a fixed number,
// best U first) is one round shared over the threads and, under mpirun, the ranks, with
// dynamic load balancing; so are building the regimes' models (their case classes) and
// testing every corner over each regime's box (unsafe_box.hpp: after it, a box's children
// are tested on the few corners left, microseconds, on every rank). The final
// candidates' proofs: one process shares each point's subproblems over its threads
// (prove_row); several ranks prove each point whole on one rank, the points one round (a
// point's enumeration and subproblem building then run once, not on every rank). Every rank receives every
// result by index and runs the same search on them, so the result — and the JSON made of
// it — is the same bytes for every rank and thread count, with or without a budget in
// proofs (max_proofs). A budget in seconds (max_seconds) stops the search at the first
// batch that starts after the time is up, read on one rank and followed by all: the result
// is still proven, and the same on every rank of the run, but how far the search got
// depends on the machine, its load and the rank and thread count.
#pragma once
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "verifier/alpha/alpha_box.hpp"
#include "verifier/alpha/column_prover.hpp"
#include "verifier/alpha/setting.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::verifier::alpha {

// COLUMN <= value (at_most) or COLUMN >= value, on the proven bound of the column.
struct Constraint {
  Column column{};
  bool at_most = false;
  double value = 0;
  std::string str() const;
  bool holds(double bound) const { return at_most ? bound <= value : bound >= value; }
};

struct SearchProgress {
  int64_t screens = 0, point_proofs = 0, open_boxes = 0, witnesses = 0;
  double best = 0, bound = 0;  // the best proven value so far (screened) and the certificate X
  bool found = false;
  double seconds = 0;
};

// Proofs shared by several searches of one setting, so that none runs twice (pareto.cpp: the
// ε-constraint steps build the same regime models and screen and prove many of the same α).
// Each entry is the result of the proof that ran for exactly these inputs: a regime's model;
// a screen's column proof at a point α (column, screening tolerance; the screen's other
// options are fixed); a point's safety decision; a point's row proof (final tolerance). A
// result read from it is the same proof as a fresh one, so the search goes the same way on
// it; every rank holds the same cache (every rank receives every result). Proofs read from
// it do not count against a budget in proofs (max_proofs counts the proofs run).
struct ProofCache {
  Setting setting;  // the setting every entry is of; search_alpha throws InputError on another
  std::map<Regime, std::shared_ptr<const RegimeModel>> models;
  std::map<std::tuple<double, double, int, double>, ColumnProof> screens;  // (α_long, α_short, column, tolerance)
  std::map<std::array<double, 2>, bool> safe;                              // α → decide_safety's verdict
  std::map<std::tuple<double, double, double>, RowResult> points;          // (α_long, α_short, tolerance)
};

struct SearchOptions {
  Setting setting;
  Column objective = Column::MinDihedral;
  std::vector<Constraint> constraints;
  AlphaBox region{{0, 0}, {0.5, 0.5}};  // closed; α = 0 lies outside the mesher's domain and is only a closure
  double tolerance_deg = 1e-5;          // the reported points' proofs (prove table-3.2's)
  double gap_deg = 0.01;                // target gap X − best
  double screen_tolerance_deg = 0;      // 0: gap/4
  int64_t max_proofs = 0;               // budget in proofs (screens and point proofs); 0: none
  double max_seconds = 0;               // budget in seconds; 0: none (the result then depends on the machine: see above)
  double min_width = 1e-6;              // an α box narrower than this in every dimension stays open
  int final_candidates = 3;             // best screened centres re-proven at tolerance_deg
  int threads = 0;                      // per rank (parallel/session.hpp); 0: its share of the cores
  // α screened before any box (known good α, e.g. Table 3.1's rows): a feasible one sets the
  // incumbent, so boxes that cannot beat it close sooner, and is a candidate for the final
  // proofs like a screened centre. Seeds outside the region are ignored (the certificate is
  // over the region). They count against the budget as screens.
  std::vector<std::array<double, 2>> seeds;
  ProofCache* cache = nullptr;          // shared proofs (see ProofCache); null: none
  std::function<void(const SearchProgress&)> progress;  // called after each batch of screens
  double screen_tolerance() const { return screen_tolerance_deg > 0 ? screen_tolerance_deg : gap_deg / 4; }
};

// A point of α proven as `prove table-3.2` proves a row.
struct PointProof {
  std::array<double, 2> alpha{};
  RowResult result;
  bool feasible = false;  // bounded objective, constraints met, and safe if asked
};

struct SearchResult {
  bool found = false;  // a feasible α was proven
  PointProof best;
  double best_value = 0;  // best.result.column[objective].bound
  double no_alpha_beats = 0;  // X (degrees): no α of the region gives a better bound
  double gap = 0;             // |X − best_value|
  bool complete = false;      // every box closed or discarded (no budget stop, no box at min_width)
  int64_t screens = 0, point_proofs = 0, witnesses = 0;  // proofs run (not read from the cache)
  int64_t reused_screens = 0, reused_point_proofs = 0;   // read from the cache
  int64_t closed_boxes = 0, open_boxes = 0, unsafe_boxes = 0, infeasible_boxes = 0;
  int64_t flat_boxes = 0;  // discarded: a case may flatten at every α of them (no dihedral bound)
  int64_t witness_splits = 0;  // boxes split by their witnesses alone, with no screen (search.hpp: Refinement)
  double seconds = 0;
  std::vector<PointProof> proven;  // every point proven at tolerance_deg, in proof order
  // What keeps the certificate from closing: the open boxes with the largest U (score
  // bound, degrees as a score: s·value), at most 12, largest first; U = +∞: no witness bounds it.
  std::vector<std::pair<AlphaBox, double>> worst_open;
};

// Throws InputError on an empty region, one outside [0, ½]², contradictory constraints, or
// a cache of another setting.
SearchResult search_alpha(const SearchOptions& o);

// Proves one α under a setting exactly as `prove table-3.2` does (graded: the diagonal
// variant's combined bounds, as `prove table-3.2-graded`), with `threads` threads.
RowResult prove_point(const Setting& s, double alpha_long, double alpha_short, double tolerance_deg, int threads);

// Score helpers: maximize min columns, minimize max columns.
inline double score_sign(Column c) { return is_min_column(c) ? 1.0 : -1.0; }

}  // namespace certimesh::verifier::alpha
