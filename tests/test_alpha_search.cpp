// The α search's certificate (verifier/alpha/search.hpp): on a narrow region around row 4
// (safe, min dihedral) it closes every box, its best point is proven as prove table-3.2
// proves a row, and no point proof inside the region beats its certificate X.
#include <gtest/gtest.h>

#include <random>

#include "geometry/errors.hpp"
#include "verifier/alpha/search.hpp"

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

TEST(AlphaSearch, ACertificateAroundRow4) {
  const SearchOptions o = row4_region();
  const SearchResult r = search_alpha(o);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.complete);
  EXPECT_TRUE(o.region.contains(r.best.alpha[0], r.best.alpha[1]));
  EXPECT_TRUE(r.best.result.safety.safe);
  // The reported point is exactly prove table-3.2's proof at that α.
  const RowResult again = prove_point(o.setting, r.best.alpha[0], r.best.alpha[1], 1e-5, 0);
  EXPECT_EQ(again.column[0].bound, r.best_value);
  EXPECT_EQ(again.column[0].case_id, r.best.result.column[0].case_id);
  // X is at least the best proven bound and within the target gap of it.
  EXPECT_GE(r.no_alpha_beats, r.best_value);
  EXPECT_LE(r.no_alpha_beats - r.best_value, o.gap_deg);
  // Row 4 itself (α = (0.24999, 0.41189)) lies in the region: its bound cannot beat X.
  EXPECT_LE(prove_point(o.setting, 0.24999, 0.41189, 1e-5, 0).column[0].bound, r.no_alpha_beats);
  // Nor can any other point proof inside the region (safe or not: X covers the unsafe part
  // only where a box was not proven all-unsafe, so test the safe part, α_long < 1/4).
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 3; ++k) {
    const double al = o.region.lo[0] + u(rng) * (0.25 - o.region.lo[0]), as = o.region.lo[1] + u(rng) * o.region.width(1);
    const RowResult p = prove_point(o.setting, al, as, 1e-3, 0);
    if (p.safety.safe) {
      EXPECT_LE(p.column[0].bound, r.no_alpha_beats) << al << ", " << as;
    }
  }
}
