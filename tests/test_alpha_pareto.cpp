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
