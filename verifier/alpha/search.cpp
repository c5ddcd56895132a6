#include "verifier/alpha/search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <set>

#include "geometry/errors.hpp"
#include "meshers/stuffing/stencil_table.hpp"
#include "parallel/map_indexed.hpp"
#include "parallel/on_this_process.hpp"
#include "verifier/alpha/box_rules.hpp"
#include "verifier/alpha/column_proof_codec.hpp"
#include "verifier/alpha/column_prover.hpp"
#include "verifier/alpha/row_result_codec.hpp"
#include "verifier/alpha/unsafe_box.hpp"
#include "verifier/alpha/witness.hpp"
#include "verifier/graded_prover.hpp"

namespace certimesh::verifier::alpha {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Screens per batch: fixed (not the thread or rank count), so the search is the same on any
// number of threads and ranks.
constexpr int kBatch = 8;
// Witnesses evaluated per box: the most promising at the box's centre (any subset of W
// gives a valid bound).
constexpr size_t kWitnessesPerBox = 24;
// Open α boxes beyond which a box is screened rather than split by its witnesses alone
// (a split by witnesses adds up to three boxes and no proof: this bounds the heap).
constexpr int64_t kMaxOpenBoxes = 1 << 20;

// The witnesses of one regime and column, deduplicated by (part, subproblem, λ).
struct WitnessSet {
  std::vector<AngleWitness> list;
  std::set<std::tuple<int, int, int, uint32_t, std::array<double, 3>>> seen;
  void add(const AngleWitness& w) {
    uint32_t where = 0;  // the subproblem within its case: its vertices and dihedral ends
    for (int k = 0; k < 4; ++k) where = where << 8 | uint32_t(uint8_t(w.problem.at[k]) << 4 | uint8_t(w.problem.endpoint[k] + 1));
    const auto key = std::make_tuple(w.part, w.problem.case_index, int(w.problem.kind), where, w.lambda);
    if (seen.insert(key).second) list.push_back(w);
  }
};

// The flat witnesses of one regime (dihedral columns), deduplicated by what they name.
struct FlatSet {
  std::vector<FlatWitness> list;
  std::set<std::string> seen;
  void add(const FlatWitness& f) {
    if (seen.insert(f.what).second) list.push_back(f);
  }
};

// Is a dihedral column unbounded at every α of B? A case's four vertices at segment ends
// whose triple product is ≤ 0 over all of B: at each α of B that case may flatten, so the
// proof there gives no dihedral bound (prove_row's degenerate_cases: not proven > 0), and the
// exact extreme is 0° (min) or 180° (max) — the score −0 or −180, below any incumbent.
bool all_flat(const FlatSet& fs, const AlphaBox& box) {
  for (const FlatWitness& f : fs.list)
    if (orient_range(f, box)[1] <= 0) return true;
  return false;
}

// The witness with each parameter at a segment end (0 or 1: a limit at an open end) moved
// inward by t. Still a configuration of the case space at every α of the regime (any λ in
// [0, 1]^k is), so still a bound; it stays non-degenerate where the original degenerates only
// in the closure of the box (a vertex at an end of length → 0 as α → 0), at the price of an
// angle up to O(t) worse.
AngleWitness shifted(const AngleWitness& w, double t) {
  AngleWitness v = w;
  for (double& l : v.lambda) l = l <= 0 ? t : l >= 1 ? 1 - t : l;
  return v;
}

// The score bound U(B) of `column` (sign s) over B from W's best witnesses at B's centre:
// min over them of sup_B s·θ_w. +∞ when none applies. A witness that may be flat somewhere in
// B's closure (typically at α = 0) gives its one-sided range (AngleRange::flat) and is tried
// again shifted inward by a few t (shifted() above); every one of them bounds.
double score_bound(const WitnessSet& ws, Column column, const AlphaBox& box) {
  const double s = score_sign(column);
  const auto c = box.centre();
  std::vector<std::pair<double, size_t>> est;
  est.reserve(ws.list.size());
  for (size_t i = 0; i < ws.list.size(); ++i) {
    if (!witness_bounds(ws.list[i], column)) continue;
    const double e = s * angle_estimate(ws.list[i], c[0], c[1]);
    if (std::isfinite(e)) est.emplace_back(e, i);
  }
  const size_t k = std::min(kWitnessesPerBox, est.size());
  std::partial_sort(est.begin(), est.begin() + ptrdiff_t(k), est.end());
  double u = kInf;
  const double w = std::max(box.width(0), box.width(1));
  for (size_t j = 0; j < k; ++j) {
    const AngleWitness& wj = ws.list[est[j].second];
    const AngleRange r = angle_range(wj, box);
    if (r.ok) u = std::min(u, s > 0 ? r.hi : -r.lo);
    if (r.ok && !r.flat) continue;
    for (double t : {w, 4 * w, 0.02}) {  // each a valid bound: keep the best
      if (!(t > 0 && t < 0.5)) continue;
      const AngleRange rt = angle_range(shifted(wj, t), box);
      if (rt.ok) u = std::min(u, s > 0 ? rt.hi : -rt.lo);
    }
  }
  return u;
}

struct BoxNode {
  AlphaBox box;
  double u = kInf;  // score bound
  int64_t order = 0;
  UnsafeBoxTest::Corners may_invert;  // --safe: the corners that may invert in the box (null: every corner)
  bool operator<(const BoxNode& o) const { return u != o.u ? u < o.u : order > o.order; }  // max-heap on u, FIFO on ties
};

struct Screen {
  ColumnProof objective;
  std::vector<ColumnProof> constraint;
  bool safe = true;
  bool feasible = false;
  double score = -kInf;  // proven (coarse) score at the centre when feasible
};
// A screen travels from the rank that computed it to the others (parallel/codec.hpp).
[[maybe_unused]] void encode(parallel::ByteWriter& w, const Screen& s) {
  using parallel::encode;
  encode(w, s.objective);
  encode(w, s.constraint);
  encode(w, s.safe);
  encode(w, s.feasible);
  encode(w, s.score);
}
[[maybe_unused]] void decode(parallel::ByteReader& r, Screen& s) {
  using parallel::decode;
  decode(r, s.objective);
  decode(r, s.constraint);
  decode(r, s.safe);
  decode(r, s.feasible);
  decode(r, s.score);
}

std::vector<AlphaBox> regime_boxes(const AlphaBox& r) {
  std::vector<AlphaBox> out;
  if (r.lo[1] < 0.5) out.push_back({r.lo, {r.hi[0], std::min(r.hi[1], 0.5)}});
  if (r.hi[1] == 0.5) out.push_back({{r.lo[0], 0.5}, {r.hi[0], 0.5}});
  return out;
}

void validate(const SearchOptions& o) {
  const AlphaBox& r = o.region;
  for (int i = 0; i < 2; ++i) {
    if (!(r.lo[i] <= r.hi[i])) throw InputError("empty α region " + r.str());
    if (!(r.lo[i] >= 0 && r.hi[i] <= 0.5)) throw InputError("α region " + r.str() + " is outside (0, 1/2]^2");
    if (r.hi[i] <= 0) throw InputError("α region " + r.str() + " is outside (0, 1/2]^2 (α must be > 0)");
  }
  for (int c = 0; c < kColumns; ++c) {
    double lo = -kInf, hi = kInf;
    for (const Constraint& k : o.constraints)
      if (int(k.column) == c) (k.at_most ? hi : lo) = k.at_most ? std::min(hi, k.value) : std::max(lo, k.value);
    if (lo > hi) throw InputError(std::string("contradictory constraints on ") + column_name(Column(c)));
  }
  if (!(o.gap_deg > 0) || !(o.tolerance_deg > 0)) throw InputError("the gap and the tolerance must be > 0");
  if (o.cache && !(o.cache->setting == o.setting)) throw InputError("a proof cache of " + o.cache->setting.str() + " given to a search of " + o.setting.str());
}

}  // namespace

std::string Constraint::str() const { return std::string(column_name(column)) + (at_most ? "<=" : ">=") + shortest(value); }

RowResult prove_point(const Setting& s, double alpha_long, double alpha_short, double tolerance_deg, int threads) {
  ProveOptions po;
  po.tolerance_deg = tolerance_deg;
  po.threads = threads;
  po.count_rules = false;
  const cases::RowSpec spec = spec_at(s, alpha_long, alpha_short);
  const auto& table = stuffing::StencilTable::standard();
  if (!s.graded) return prove_row(0, spec, table, po);
  const GradedRowResult g = prove_graded_row(0, spec, table, po);
  RowResult r = g.uniform;
  r.column = g.variant("diagonal").combined;
  return r;
}

SearchResult search_alpha(const SearchOptions& o) {
  validate(o);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const double sign = score_sign(o.objective);
  const double screen_tol = o.screen_tolerance();
  SearchResult out;

  // Per regime: the case model, the witness sets (objective, then each constraint), and the
  // safety test of its boxes.
  struct RegimeState {
    std::shared_ptr<const RegimeModel> model;
    std::vector<WitnessSet> witnesses;  // [0] objective, [1 + k] constraint k
    FlatSet flats;                      // where the objective (a dihedral column) may flatten
    std::optional<UnsafeBoxTest> unsafe;  // --safe
    std::priority_queue<BoxNode> open;
  };
  std::vector<RegimeState> regimes;
  int64_t order = 0;
  for (const AlphaBox& b : regime_boxes(o.region)) {
    RegimeState st;
    if (o.cache && o.cache->models.contains(b.regime())) {
      st.model = o.cache->models.at(b.regime());
    } else {
      st.model = std::make_shared<const RegimeModel>(build_regime_model(o.setting, b.regime(), o.threads));
      if (o.cache) o.cache->models.emplace(b.regime(), st.model);
    }
    st.witnesses.resize(1 + o.constraints.size());
    // The regime's box is never discarded itself (a search over an all-unsafe region still
    // screens it), but the corners that may invert in it are all its children need test.
    UnsafeBoxTest::Corners may_invert;
    if (o.setting.safe) {
      st.unsafe.emplace(st.model->reference);
      may_invert = st.unsafe->test_shared(b, o.threads).may_invert;  // null when unsafe: every corner
    }
    st.open.push({b, kInf, order++, may_invert});
    regimes.push_back(std::move(st));
  }

  ColumnProofOptions co;
  co.tolerance_deg = screen_tol;
  co.near_witnesses = 6;
  // A screen is a bracket whatever its box budget (boxes left are bounded as they are): keep
  // it cheap at the poor α of a large region, where subproblems are slow to close.
  co.max_boxes = 20'000;
  double incumbent = -kInf;  // best screened feasible score
  std::vector<std::pair<double, std::array<double, 2>>> candidates;  // (screened score, α), feasible centres
  double closed_max = -kInf;  // max U over closed boxes
  double stuck_max = -kInf;  // max U over boxes left open at the resolution limit
  std::vector<std::pair<AlphaBox, double>> stuck_boxes;
  bool stopped = false;

  const auto budget_left = [&] {
    if (o.max_proofs > 0 && out.screens + out.point_proofs >= o.max_proofs) return false;
    if (!(o.max_seconds > 0)) return true;
    // Each rank has its own clock: one of them reads it and every rank goes on (or stops)
    // with its answer, so that they keep running the same rounds.
    parallel::RoundOptions once;
    once.label = "α search: time budget";
    return parallel::map_indexed<uint8_t>(1, [&](int64_t) { return uint8_t(elapsed() < o.max_seconds); }, once)[0] != 0;
  };
  const auto report = [&] {
    if (!o.progress) return;
    SearchProgress p;
    p.screens = out.screens;
    p.point_proofs = out.point_proofs;
    double x = std::max({incumbent, closed_max, stuck_max});
    for (const auto& st : regimes) {
      p.open_boxes += int64_t(st.open.size());
      p.witnesses += int64_t(st.witnesses[0].list.size());
      if (!st.open.empty()) x = std::max(x, st.open.top().u);
    }
    p.found = incumbent > -kInf;
    p.best = sign * incumbent;
    p.bound = sign * x;
    p.seconds = elapsed();
    o.progress(p);
  };

  // Screens of points (regime, α), by index: each is the objective's and every constraint's
  // column proof at the point (coarse tolerance) and, with --safe, its safety. Those the
  // cache holds in full are read from it; the rest are one round over the threads and, under
  // mpirun, the ranks (parallel/map_indexed.hpp), results by index on every rank, then
  // cached. Each screen runs on one thread (a work item must not start a round:
  // decide_safety_on_this_thread); during the round the cache is only read.
  const auto column_key = [&](const std::array<double, 2>& c, Column col) { return std::make_tuple(c[0], c[1], int(col), screen_tol); };
  const auto cached = [&](const std::array<double, 2>& c) {
    if (!o.cache) return false;
    if (!o.cache->screens.contains(column_key(c, o.objective))) return false;
    for (const Constraint& k : o.constraints)
      if (!o.cache->screens.contains(column_key(c, k.column))) return false;
    return !o.setting.safe || o.cache->safe.contains(c);
  };
  const auto screen_at = [&](int r, const std::array<double, 2>& c) {
    const RegimeModel& m = *regimes[r].model;
    const AlphaBox at = AlphaBox::point(c[0], c[1]);
    const auto column = [&](Column col) {
      if (o.cache)
        if (auto it = o.cache->screens.find(column_key(c, col)); it != o.cache->screens.end()) return it->second;
      return prove_column_over(m, at, col, co);
    };
    Screen sc;
    sc.objective = column(o.objective);
    for (const Constraint& k : o.constraints) sc.constraint.push_back(column(k.column));
    if (o.setting.safe) {
      const bool known = o.cache && o.cache->safe.contains(c);
      sc.safe = known ? o.cache->safe.at(c) : decide_safety_on_this_thread(spec_at(o.setting, c[0], c[1])).safe;
    }
    sc.feasible = sc.safe && sc.objective.bounded && c[0] > 0 && c[1] > 0;
    for (size_t k = 0; k < o.constraints.size(); ++k)
      sc.feasible &= sc.constraint[k].bounded && o.constraints[k].holds(sc.constraint[k].bound);
    if (sc.feasible) sc.score = sign * sc.objective.bound;
    return sc;
  };
  const auto screen_all = [&](const std::vector<std::pair<int, std::array<double, 2>>>& at) {
    std::vector<Screen> out_screens(at.size());
    std::vector<size_t> run;  // the points not (fully) in the cache
    for (size_t i = 0; i < at.size(); ++i) {
      if (cached(at[i].second)) out_screens[i] = screen_at(at[i].first, at[i].second);
      else run.push_back(i);
    }
    parallel::RoundOptions round;
    round.threads = o.threads;
    round.label = "α search: screens";
    const std::vector<Screen> fresh = parallel::map_indexed<Screen>(
        int64_t(run.size()), [&](int64_t j) { return screen_at(at[run[size_t(j)]].first, at[run[size_t(j)]].second); }, round);
    for (size_t j = 0; j < run.size(); ++j) {
      const auto& c = at[run[j]].second;
      out_screens[run[j]] = fresh[j];
      if (!o.cache) continue;
      o.cache->screens.emplace(column_key(c, o.objective), fresh[j].objective);
      for (size_t k = 0; k < o.constraints.size(); ++k) o.cache->screens.emplace(column_key(c, o.constraints[k].column), fresh[j].constraint[k]);
      if (o.setting.safe) o.cache->safe.emplace(c, fresh[j].safe);
    }
    out.screens += int64_t(run.size());
    out.reused_screens += int64_t(at.size() - run.size());
    return out_screens;
  };
  // A screen's witnesses join W; a feasible point is a candidate and may raise the incumbent.
  const auto absorb = [&](int r, const Screen& sc, const std::array<double, 2>& c) {
    RegimeState& st = regimes[r];
    const auto add = [&](WitnessSet& ws, const ColumnProof& p) {
      if (!p.bounded) return;
      ws.add(p.witness);
      for (const auto& w : p.near) ws.add(w);
    };
    add(st.witnesses[0], sc.objective);
    if (!sc.objective.bounded && sc.objective.flat) st.flats.add(*sc.objective.flat);
    for (size_t k = 0; k < o.constraints.size(); ++k) add(st.witnesses[1 + k], sc.constraint[k]);
    if (sc.feasible) {
      candidates.push_back({sc.score, c});
      incumbent = std::max(incumbent, sc.score);
    }
  };

  // The seeds first, each with the model of its regime.
  {
    std::vector<std::pair<int, std::array<double, 2>>> at;
    for (const auto& a : o.seeds) {
      if (!o.region.contains(a[0], a[1]) || !(a[0] > 0 && a[1] > 0)) continue;
      for (int r = 0; r < int(regimes.size()); ++r)
        if (regimes[r].model->regime == regime_of(a[1])) at.emplace_back(r, a);
    }
    if (!at.empty()) {
      const std::vector<Screen> screens = screen_all(at);
      for (size_t i = 0; i < at.size(); ++i) absorb(at[i].first, screens[i], at[i].second);
    }
  }

  // The children of a box: split in four (two on the midpoint line), each with the verdict
  // whether every α of it is unsafe (--safe). The verdicts depend on the box alone, not on the
  // witnesses, so a box's are made once: before a witness split is tried, kept for the split
  // after its screen. Empty: the box is at the resolution limit.
  struct Kid {
    AlphaBox box;
    UnsafeBoxTest::Verdict safety;
  };
  const auto classify = [&](const RegimeState& st, const BoxNode& n) {
    std::vector<Kid> out_kids;
    std::array<bool, 2> cut{};
    for (int d = 0; d < 2; ++d) cut[d] = n.box.width(d) > o.min_width;
    if (!cut[0] && !cut[1]) return out_kids;
    std::vector<AlphaBox> kids{n.box};
    for (int d = 0; d < 2; ++d) {
      if (!cut[d]) continue;
      std::vector<AlphaBox> next;
      for (const AlphaBox& b : kids) {
        const double mid = 0.5 * (b.lo[d] + b.hi[d]);
        AlphaBox lo = b, hi = b;
        lo.hi[d] = mid;
        hi.lo[d] = mid;
        next.push_back(lo);
        next.push_back(hi);
      }
      kids = next;
    }
    for (const AlphaBox& kb : kids) out_kids.push_back({kb, st.unsafe ? st.unsafe->test(kb, n.may_invert) : UnsafeBoxTest::Verdict{}});
    return out_kids;
  };
  // The fates of the children: each discarded when proven unsafe, infeasible or flat at every
  // α of it, else bounded by the witnesses (U of a child ≤ U of its parent: the same
  // witnesses over a smaller box).
  struct Child {
    AlphaBox box;
    double u = kInf;
    enum { Kept, Unsafe, Infeasible, Flat } fate = Kept;
    UnsafeBoxTest::Corners may_invert;
  };
  const auto children = [&](const RegimeState& st, const BoxNode& n, const std::vector<Kid>& kids) {
    std::vector<Child> out_kids;
    for (const Kid& kid : kids) {
      const AlphaBox& kb = kid.box;
      Child ch{kb, kInf, Child::Kept, kid.safety.may_invert};
      if (kid.safety.unsafe) {
        ch.fate = Child::Unsafe;
      } else {
        bool infeasible = false;
        for (size_t k = 0; k < o.constraints.size() && !infeasible; ++k) {
          const Constraint& c = o.constraints[k];
          if (is_min_column(c.column) == c.at_most) continue;  // only F ≥ X (min) and G ≤ X (max) can be refuted by witnesses
          const double u = score_bound(st.witnesses[1 + k], c.column, kb);  // sup s·F over kb
          infeasible = score_sign(c.column) > 0 ? u < c.value : -u > c.value;
        }
        if (infeasible) ch.fate = Child::Infeasible;
        else if (is_dihedral_column(o.objective) && all_flat(st.flats, kb)) ch.fate = Child::Flat;  // no α of it has a dihedral bound
        else ch.u = std::min(n.u, score_bound(st.witnesses[0], o.objective, kb));
      }
      out_kids.push_back(ch);
    }
    return out_kids;
  };
  // May box n be split by its witnesses alone (the conditions that need no children)? The
  // open boxes below kMaxOpenBoxes, and worth_a_witness_split's own preconditions.
  const auto witness_split_possible = [&](const BoxNode& n) {
    int64_t open_now = 0;
    for (const auto& s2 : regimes) open_now += int64_t(s2.open.size());
    return open_now + 4 <= kMaxOpenBoxes && witness_split_possible_at(n.u, incumbent);
  };
  // Splits box n of regime r into its children `kids` (classify) and files them (discarded,
  // closed or open). Unless `always`, only when the witnesses alone tighten the bound enough
  // to be worth it: every kept child's excess U − incumbent at most 3/4 of the parent's, and
  // the open boxes below kMaxOpenBoxes. Such a split costs no proof (screens are seconds,
  // witness enclosures microseconds): where a box's U is loose because the box is wide (the
  // mean-value form's slack, proportional to the width), splitting tightens it; where it
  // is loose because no witness yet limits near it, only a screen helps. Returns false
  // when nothing was filed (resolution limit, or not worth it).
  const auto split = [&](int r, const BoxNode& n, const std::vector<Kid>& kids, bool always) {
    RegimeState& st = regimes[r];
    if (kids.empty()) return false;
    const std::vector<Child> fates = children(st, n, kids);
    if (!always) {
      if (!witness_split_possible(n)) return false;
      std::vector<double> kept_u;
      for (const Child& ch : fates)
        if (ch.fate == Child::Kept) kept_u.push_back(ch.u);
      if (!worth_a_witness_split(n.u, incumbent, kept_u)) return false;
    }
    for (const Child& ch : fates) {
      switch (ch.fate) {
        case Child::Unsafe: ++out.unsafe_boxes; break;
        case Child::Infeasible: ++out.infeasible_boxes; break;
        case Child::Flat: ++out.flat_boxes; break;
        case Child::Kept:
          if (ch.u <= incumbent + o.gap_deg / 2) {
            closed_max = std::max(closed_max, ch.u);
            ++out.closed_boxes;
          } else {
            st.open.push({ch.box, ch.u, order++, ch.may_invert});
          }
      }
    }
    return true;
  };

  while (true) {
    // The batch: the best open boxes of all regimes (by U, then age), each with its children
    // when a witness split was tried (classified once).
    struct Picked {
      int r;
      BoxNode n;
      std::optional<std::vector<Kid>> kids;
    };
    std::vector<Picked> batch;
    while (int(batch.size()) < kBatch) {
      int pick = -1;
      for (int r = 0; r < int(regimes.size()); ++r)
        if (!regimes[r].open.empty() && (pick < 0 || regimes[pick].open.top() < regimes[r].open.top())) pick = r;
      if (pick < 0) break;
      BoxNode n = regimes[pick].open.top();
      regimes[pick].open.pop();
      // Re-bound with the witnesses found since it was queued; close if it cannot beat.
      n.u = std::min(n.u, score_bound(regimes[pick].witnesses[0], o.objective, n.box));
      if (n.u <= incumbent + o.gap_deg / 2) {
        closed_max = std::max(closed_max, n.u);
        ++out.closed_boxes;
        continue;
      }
      std::optional<std::vector<Kid>> kids;
      if (witness_split_possible(n)) {  // else no need to classify its children yet
        kids = classify(regimes[pick], n);
        if (split(pick, n, *kids, false)) {  // the witnesses alone tighten it: no proof needed yet
          ++out.witness_splits;
          continue;
        }
      }
      batch.push_back({pick, n, std::move(kids)});
    }
    if (batch.empty()) break;
    if (!budget_left()) {
      for (auto& p : batch) regimes[p.r].open.push(p.n);
      stopped = true;
      break;
    }
    // Screen each box at its screening point (the centre; under --safe a box reaching across
    // α_long = 1/4 on that line), then split it.
    std::vector<std::pair<int, std::array<double, 2>>> at;
    for (const auto& p : batch) at.emplace_back(p.r, screen_point(p.n.box, o.setting));
    const std::vector<Screen> screens = screen_all(at);
    for (size_t i = 0; i < batch.size(); ++i) {
      auto& [r, n, kids] = batch[i];
      absorb(r, screens[i], at[i].second);
      if (!kids) kids = classify(regimes[r], n);
      if (!split(r, n, *kids, true)) {
        stuck_max = std::max(stuck_max, n.u);  // at the resolution limit: it stays open
        stuck_boxes.emplace_back(n.box, n.u);
        ++out.open_boxes;
      }
    }
    report();
  }

  double x = std::max(closed_max, stuck_max);
  const bool stuck = out.open_boxes > 0;
  for (auto& st : regimes) {
    out.open_boxes += int64_t(st.open.size());
    for (; !st.open.empty(); st.open.pop()) {
      x = std::max(x, st.open.top().u);
      out.worst_open.emplace_back(st.open.top().box, st.open.top().u);
    }
    out.witnesses += int64_t(st.witnesses[0].list.size());
  }
  for (const auto& [b, u] : stuck_boxes) out.worst_open.emplace_back(b, u);
  std::stable_sort(out.worst_open.begin(), out.worst_open.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (out.worst_open.size() > 12) out.worst_open.resize(12);
  out.complete = !stopped && !stuck && out.open_boxes == 0;

  // The best screened centres, proven as prove table-3.2 proves a row. One process: one
  // after the other, each shared over the threads. Several ranks: each point whole on one
  // rank and thread (its rounds on that process alone), the points one round, results by
  // index on every rank: a point's enumeration and the building of its subproblems are then
  // done once, not on every rank (they are not shared by prove_row's round, and with the
  // screens' rounds they made 2 ranks spend about 50% more CPU than 1). The proof of a point
  // is the same bytes either way (prove_row's results do not depend on the thread count).
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::array<double, 2>> finals;
  {
    std::set<std::array<double, 2>> tried;  // a seed may also be a box's centre: prove it once
    for (size_t i = 0; i < candidates.size() && int(finals.size()) < o.final_candidates; ++i)
      if (tried.insert(candidates[i].second).second) finals.push_back(candidates[i].second);
  }
  const auto point_key = [&](const std::array<double, 2>& a) { return std::make_tuple(a[0], a[1], o.tolerance_deg); };
  std::vector<size_t> to_prove;  // the finals the cache does not hold
  for (size_t i = 0; i < finals.size(); ++i)
    if (!(o.cache && o.cache->points.contains(point_key(finals[i])))) to_prove.push_back(i);
  std::vector<RowResult> fresh;
  if (parallel::distributed() && to_prove.size() > 1) {
    parallel::RoundOptions round;
    round.threads = o.threads;
    round.label = "α search: final points";
    fresh = parallel::map_indexed<RowResult>(
        int64_t(to_prove.size()),
        [&](int64_t j) {
          const parallel::OnThisProcess here;
          const auto& a = finals[to_prove[size_t(j)]];
          return prove_point(o.setting, a[0], a[1], o.tolerance_deg, 1);
        },
        round);
  } else {
    for (size_t i : to_prove) fresh.push_back(prove_point(o.setting, finals[i][0], finals[i][1], o.tolerance_deg, o.threads));
  }
  for (size_t i = 0, j = 0; i < finals.size(); ++i) {
    PointProof p;
    p.alpha = finals[i];
    if (j < to_prove.size() && to_prove[j] == i) {
      p.result = std::move(fresh[j++]);
      ++out.point_proofs;
      if (o.cache) o.cache->points.emplace(point_key(p.alpha), p.result);
    } else {
      p.result = o.cache->points.at(point_key(p.alpha));
      ++out.reused_point_proofs;
    }
    const ColumnResult& obj = p.result.column[int(o.objective)];
    p.feasible = obj.bounded && (!o.setting.safe || p.result.safety.safe);
    for (const Constraint& k : o.constraints) p.feasible &= p.result.column[int(k.column)].bounded && k.holds(p.result.column[int(k.column)].bound);
    if (p.feasible && (!out.found || sign * obj.bound > sign * out.best_value)) {
      out.found = true;
      out.best = p;
      out.best_value = obj.bound;
    }
    out.proven.push_back(std::move(p));
  }
  if (out.found) x = std::max(x, sign * out.best_value);
  out.no_alpha_beats = sign * x;
  out.gap = out.found ? std::fabs(out.no_alpha_beats - out.best_value) : kInf;
  out.seconds = elapsed();
  return out;
}

}  // namespace certimesh::verifier::alpha
