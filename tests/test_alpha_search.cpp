// The α search's certificate (verifier/alpha/search.hpp): on a narrow region around row 4
// (safe, min dihedral) it closes every box, its best point is proven as prove table-3.2
// proves a row, and no point proof inside the region beats its certificate X.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "geometry/errors.hpp"
#include "verifier/alpha/box_rules.hpp"
#include "verifier/alpha/search.hpp"
#include "support_sanitized_scale.hpp"

using namespace certimesh;
using namespace certimesh::verifier;
using namespace certimesh::verifier::alpha;

namespace {

SearchOptions row4_region() {
  SearchOptions o;
  o.setting.safe = true;
  o.objective = Column::MinDihedral;
  o.region = {{0.2485, 0.4105}, {0.2500, 0.4135}};
  o.gap_deg = 0.01;
  o.final_candidates = 2;
  return o;
}

}  // namespace

TEST(AlphaSearch, BadInputIsAnInputError) {
  SearchOptions o;
  o.region = {{0.3, 0.2}, {0.2, 0.3}};
  EXPECT_THROW(search_alpha(o), InputError);
  o.region = {{0.1, 0.1}, {0.6, 0.3}};
  EXPECT_THROW(search_alpha(o), InputError);
  o.region = {{0.1, 0.1}, {0.3, 0.3}};
  o.constraints = {{Column::MaxDihedral, true, 160}, {Column::MaxDihedral, false, 161}};
  EXPECT_THROW(search_alpha(o), InputError);
}

// Sanitized scale: the reported points proven at 1e-4° (prove table-3.2's default) instead
// of 1e-5°, one final candidate of two, one random point proof of three; the same region and
// gap, every check on what the search found.
TEST(AlphaSearch, ACertificateAroundRow4) {
  SearchOptions o = row4_region();
  if (certimesh::test_support::kSanitizedScale) {
    o.tolerance_deg = 1e-4;
    o.final_candidates = 1;
  }
  const SearchResult r = search_alpha(o);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.complete);
  EXPECT_TRUE(o.region.contains(r.best.alpha[0], r.best.alpha[1]));
  EXPECT_TRUE(r.best.result.safety.safe);
  // The reported point is exactly prove table-3.2's proof at that α.
  const RowResult again = prove_point(o.setting, r.best.alpha[0], r.best.alpha[1], o.tolerance_deg, 0);
  EXPECT_EQ(again.column[0].bound, r.best_value);
  EXPECT_EQ(again.column[0].case_id, r.best.result.column[0].case_id);
  // X is at least the best proven bound and within the target gap of it.
  EXPECT_GE(r.no_alpha_beats, r.best_value);
  EXPECT_LE(r.no_alpha_beats - r.best_value, o.gap_deg);
  // Row 4 itself (α = (0.24999, 0.41189)) lies in the region: its bound cannot beat X.
  EXPECT_LE(prove_point(o.setting, 0.24999, 0.41189, o.tolerance_deg, 0).column[0].bound, r.no_alpha_beats);
  // Nor can any other point proof inside the region (safe or not: X covers the unsafe part
  // only where a box was not proven all-unsafe, so test the safe part, α_long < 1/4).
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < certimesh::test_support::full_or_sanitized(3, 1); ++k) {
    const double al = o.region.lo[0] + u(rng) * (0.25 - o.region.lo[0]), as = o.region.lo[1] + u(rng) * o.region.width(1);
    const RowResult p = prove_point(o.setting, al, as, 1e-3, 0);
    if (p.safety.safe) {
      EXPECT_LE(p.column[0].bound, r.no_alpha_beats) << al << ", " << as;
    }
  }
}

// The screen point (verifier/alpha/box_rules.hpp): the centre, except that under --safe a
// box reaching across α_long = 1/4 is screened on that line.
TEST(AlphaSearch, SafeBoxesAcrossAQuarterAreScreenedOnIt) {
  Setting safe, unsafe;
  safe.safe = true;
  const AlphaBox across{{0.2495, 0.41}, {0.252, 0.414}};  // centre α_long 0.25075 > 1/4
  EXPECT_EQ(screen_point(across, safe), (std::array<double, 2>{0.25, 0.412}));
  EXPECT_EQ(screen_point(across, unsafe), across.centre());
  const AlphaBox below{{0.247, 0.41}, {0.2495, 0.414}};  // entirely below 1/4: its centre
  EXPECT_EQ(screen_point(below, safe), below.centre());
  const AlphaBox centred_below{{0.24, 0.41}, {0.255, 0.414}};  // reaches across, centre 0.2475 < 1/4
  EXPECT_EQ(screen_point(centred_below, safe), centred_below.centre());
  const AlphaBox above{{0.2501, 0.41}, {0.252, 0.414}};  // every α unsafe (discarded before any screen)
  EXPECT_EQ(screen_point(above, safe), above.centre());
}

// The same rule inside a search: with --safe, a region reaching across 1/4 has screens on the
// line α_long = 1/4 itself and none beyond it; without --safe, the screens are box centres
// and reach beyond. (Every screened α is a key of the proof cache.)
TEST(AlphaSearch, TheSafeSearchScreensTheQuarterLine) {
  for (const bool is_safe : {true, false}) {
    SearchOptions o;
    o.setting.safe = is_safe;
    o.objective = Column::MinDihedral;
    o.region = {{0.247, 0.410}, {0.252, 0.414}};  // centre α_long 0.2495; its right children reach across 1/4
    o.max_proofs = 5;  // the region's screen, then its four children's
    o.final_candidates = 0;
    ProofCache cache;
    cache.setting = o.setting;
    o.cache = &cache;
    const SearchResult r = search_alpha(o);
    EXPECT_GE(r.screens, 5);
    int on_quarter = 0, beyond = 0;
    for (const auto& [key, proof] : cache.screens) {
      on_quarter += std::get<0>(key) == 0.25;
      beyond += std::get<0>(key) > 0.25;
    }
    if (is_safe) {
      EXPECT_GE(on_quarter, 1);
      EXPECT_EQ(beyond, 0);
    } else {
      EXPECT_EQ(on_quarter, 0);
      EXPECT_GE(beyond, 1);
    }
  }
}

// Witness-only splits (box_rules.hpp): only with an incumbent and a finite bound, and only
// when every kept child's excess over the incumbent is at most 3/4 of the parent's.
TEST(AlphaSearch, AWitnessSplitNeedsEveryChildToShrinkToThreeQuarters) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(worth_a_witness_split(14.0, 10.0, {13.0, 12.0, 11.0, 10.5}));  // excesses 3, 2, 1, 0.5 ≤ 3
  EXPECT_FALSE(worth_a_witness_split(14.0, 10.0, {13.0, 13.01, 11.0}));      // one child keeps 3.01 > 3
  EXPECT_FALSE(worth_a_witness_split(14.0, 10.0, {14.0}));                   // nothing tightened
  EXPECT_TRUE(worth_a_witness_split(14.0, 10.0, {}));                        // every child discarded
  EXPECT_FALSE(worth_a_witness_split(14.0, -inf, {10.0}));                   // no feasible α known yet
  EXPECT_FALSE(worth_a_witness_split(inf, 10.0, {11.0}));                    // no witness bounds the box
  // The preconditions the search asks before it classifies any child.
  EXPECT_TRUE(witness_split_possible_at(14.0, 10.0));
  EXPECT_FALSE(witness_split_possible_at(14.0, -inf));
  EXPECT_FALSE(witness_split_possible_at(inf, 10.0));
}

// And inside a search: around row 4 (safe, min dihedral), once an incumbent is known, wide
// boxes are split by their witnesses alone, with no screen, and the certificate still
// covers every point proven in the region. Sanitized scale: the final point proven at 1e-4°
// (of 1e-5°); the same boxes, screens and splits.
TEST(AlphaSearch, WideBoxesAreSplitByTheirWitnessesAlone) {
  SearchOptions o = row4_region();
  o.region = {{0.2485, 0.4105}, {0.2500, 0.4135}};
  o.max_proofs = 14;
  o.final_candidates = 1;
  o.tolerance_deg = certimesh::test_support::full_or_sanitized(o.tolerance_deg, 1e-4);
  const SearchResult r = search_alpha(o);
  EXPECT_GT(r.witness_splits, 0);
  ASSERT_TRUE(r.found);
  EXPECT_GE(r.no_alpha_beats, r.best_value);
  EXPECT_GE(r.screens + r.point_proofs, o.max_proofs);  // the budget is checked before each batch
}
