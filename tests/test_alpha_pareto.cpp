// verifier/alpha/pareto.cpp: the nondominated filter of proven points (scores: min columns
// maximized, max columns minimized) and the front's input checks. The search itself is
// exercised end to end by CliSearchAlpha.ParetoFrontIsProvenAndPlotted.
#include "verifier/alpha/pareto.hpp"

#include <gtest/gtest.h>

#include "geometry/errors.hpp"

using namespace certimesh;
using namespace certimesh::verifier::alpha;
using certimesh::verifier::Column;

namespace {

PointProof point(double min_dihedral, double max_dihedral) {
  PointProof p;
  p.alpha = {min_dihedral / 100, max_dihedral / 1000};
  p.result.column[int(Column::MinDihedral)].bound = min_dihedral;
  p.result.column[int(Column::MaxDihedral)].bound = max_dihedral;
  p.feasible = true;
  return p;
}

}  // namespace

TEST(AlphaPareto, KeepsExactlyTheNondominatedPoints) {
  // (min, max): (9, 158), (10, 160) and (11, 165) trade off; (9, 161) is dominated by (10, 160),
  // and the repeated (10, 160) is kept once.
  const std::vector<PointProof> pts{point(10, 160), point(9, 161), point(9, 158), point(10, 160), point(11, 165)};
  const auto f = nondominated(pts, Column::MinDihedral, Column::MaxDihedral);
  ASSERT_EQ(f.size(), 3u);  // (9, 158), (10, 160) once, (11, 165); (9, 161) dominated
  EXPECT_EQ(f[0].result.column[int(Column::MaxDihedral)].bound, 158);  // best second score first
  EXPECT_EQ(f[1].result.column[int(Column::MinDihedral)].bound, 10);
  EXPECT_EQ(f[2].result.column[int(Column::MinDihedral)].bound, 11);
}

TEST(AlphaPareto, RejectsTheSameColumnTwiceAndBadSteps) {
  ParetoOptions o;
  o.first = o.second = Column::MinDihedral;
  EXPECT_THROW(pareto_front(o), InputError);
  o.second = Column::MaxDihedral;
  o.steps = 51;
  EXPECT_THROW(pareto_front(o), InputError);
}

TEST(AlphaPareto, RejectsASeedOutsideTheDomain) {
  ParetoOptions o;
  o.seeds = {{0.3, 0.6}};
  EXPECT_THROW(pareto_front(o), InputError);
  o.seeds = {{0, 0.4}};
  EXPECT_THROW(pareto_front(o), InputError);
}

// A seed (row 2's α, near the optimum of min dihedral: alpha-search.md's certificate) is
// proven, joins the front's candidates, and the searches' final proofs of it are read from
// the shared cache instead of run again; a seed outside the box is left out.
TEST(AlphaParetoSlow, SeedsAreProvenOnceAndJoinTheFront) {
  ParetoOptions o;
  o.base.region = {{0.284, 0.398}, {0.286, 0.400}};
  o.base.gap_deg = 0.05;
  o.base.max_proofs = 3;
  o.base.threads = 2;
  o.steps = 0;
  o.seeds = {{0.28511, 0.39882}, {0.26649, 0.36918}};  // rows 2 and 1; row 1 lies outside the box
  const ParetoResult r = pareto_front(o);
  ASSERT_EQ(r.seeds.size(), 1u);
  const PointProof& seed = r.seeds[0];
  ASSERT_TRUE(seed.feasible);
  EXPECT_GE(r.reused_point_proofs, 1) << "min_dihedral alone proves the seed again, from the cache";
  ASSERT_EQ(r.steps.size(), 2u);
  const SearchResult& first_alone = r.steps[1].search;
  ASSERT_TRUE(first_alone.found);
  EXPECT_GE(first_alone.best_value, seed.result.column[int(Column::MinDihedral)].bound) << "the seed is a candidate of every search";
  // Some point of the front is at least as good as the seed in both columns.
  bool covered = false;
  for (const PointProof& p : r.front)
    covered |= p.result.column[int(Column::MinDihedral)].bound >= seed.result.column[int(Column::MinDihedral)].bound &&
               p.result.column[int(Column::MaxDihedral)].bound <= seed.result.column[int(Column::MaxDihedral)].bound;
  EXPECT_TRUE(covered);
}

// The reuse the front's steps rely on (search.hpp's ProofCache): the same search again with
// the cache runs no proof and reaches the same result; a cache of another setting is refused.
// (No budget: the search closes every box, so the second run cannot go further on the proofs
// it did not pay for.)
TEST(AlphaParetoSlow, ASearchAgainWithTheCacheRunsNoProofAndAgrees) {
  SearchOptions o;
  o.region = {{0.284, 0.398}, {0.286, 0.400}};
  o.gap_deg = 0.5;
  o.threads = 2;
  ProofCache cache;
  o.cache = &cache;
  const SearchResult a = search_alpha(o);
  const SearchResult b = search_alpha(o);
  EXPECT_TRUE(a.complete);
  EXPECT_GT(a.screens + a.point_proofs, 0);
  EXPECT_EQ(b.screens, 0);
  EXPECT_EQ(b.point_proofs, 0);
  EXPECT_EQ(b.reused_point_proofs, a.point_proofs);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_EQ(a.best.alpha, b.best.alpha);
  EXPECT_EQ(a.best_value, b.best_value);
  o.setting.safe = true;
  EXPECT_THROW(search_alpha(o), InputError);
}
