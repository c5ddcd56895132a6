// The warping rule (warping_rule.hpp): what it decides, that the thesis's rule reproduces
// the committed case enumerations, and that each mutation of it changes the mesher's output
// and — where the case model depends on it — the enumerated cases too: the mesher and the
// proof follow one rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <utility>
#include <nlohmann/json.hpp>

#include "cases/enumerator.hpp"
#include "cases/graded_cases.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "meshers/stuffing/warping_rule.hpp"
#include "support_stuffing.hpp"

using namespace certimesh;
using namespace certimesh::stuffing;
using bcc::EdgeColor;

namespace {

constexpr EdgeColor kBlack = EdgeColor::Black, kRed = EdgeColor::Red;

WarpingRule rule_of_row(int row, WarpingConventions c = {}) {
  const auto& r = alpha_row(row);
  return WarpingRule(r.alpha_long, r.alpha_short, r.ordered_warping, c);
}

cases::RowSpec mutated_spec(int row, WarpingConventions c) {
  cases::RowSpec s = cases::row_spec(row);
  s.warping = c;
  return s;
}

cases::Enumeration enumerated(const cases::RowSpec& spec) { return cases::enumerate_cases(StencilTable::standard(), spec, false); }

// Every lattice point of the cube [−w, w]³ (doubled coordinates) with value `inside`, the
// points in `negative` with −1; points beyond the cube are −1.
LatticeConfig block(int w, double inside, const std::vector<Vec3i>& negative) {
  LatticeConfig c;
  for (int64_t x = -w; x <= w; ++x)
    for (int64_t y = -w; y <= w; ++y)
      for (int64_t z = -w; z <= w; ++z)
        if (bcc::is_lattice_point({x, y, z})) c.values[{x, y, z}] = inside;
  for (const Vec3i& p : negative) c.values[{p.x, p.y, p.z}] = -1;
  return c;
}

StuffingResult mesh(const LatticeConfig& c, int row, WarpingConventions w) {
  StuffingOptions o = test_support::row_options(row, 1.0);
  o.warping = w;
  return stuff_uniform(*make_lattice_config_function(c, 1.0), o);
}

// The meshes of `cfg` by the thesis's rule and by `mutation`; they must differ.
std::pair<StuffingResult, StuffingResult> thesis_and_mutated(const LatticeConfig& cfg, int row, WarpingConventions mutation) {
  auto meshes = std::make_pair(mesh(cfg, row, {}), mesh(cfg, row, mutation));
  const TetMesh &a = meshes.first.mesh, &b = meshes.second.mesh;
  EXPECT_FALSE(a.vertices == b.vertices && a.tets == b.tets) << "the mutation did not change the mesh";
  return meshes;
}

bool has_vertex(const StuffingResult& r, const Vec3d& p) {
  return std::find(r.mesh.vertices.begin(), r.mesh.vertices.end(), p) != r.mesh.vertices.end();
}

// The negative odd point q = (1,1,1) inside a positive block (+3, so the block's border
// cuts lie a quarter from the outside points), every cut of q at its edge's midpoint: with
// α_short = ½ its eight red cuts are exactly α from both ends, at equal distances from q.
const Vec3i kQ{1, 1, 1};
LatticeConfig red_midpoints_around_q() {
  LatticeConfig c = block(6, 3, {kQ});
  for (const Vec3i& d : bcc::kDirections) c.set_cut(kQ, kQ + d, 0.5);
  return c;
}

// Row 13's red far ends: is every asterisk placement on a red line closed at α exactly
// where its lattice point has parity `closed_parity`? Counts the closed ones.
int64_t red_far_ends_closed_at_parity(const cases::Enumeration& en, int closed_parity) {
  int64_t closed = 0;
  for (const auto& c : en.cases)
    for (const auto& p : c.v) {
      if (p.kind != cases::PlacementKind::Zero || p.seg.color != kRed) continue;
      const bool far_closed = p.seg.hi == cases::AlphaAffine{0, 1} ? p.seg.hi_closed : p.seg.lo_closed;
      EXPECT_EQ(far_closed, bcc::parity(p.seg.P) == closed_parity) << c.id();
      closed += far_closed;
    }
  return closed;
}

}  // namespace

TEST(WarpingRule, ViolationIsBelowAlphaAndTheMidpointGoesToTheOddEnd) {
  const WarpingRule r3 = rule_of_row(3);
  EXPECT_TRUE(r3.violates(std::nextafter(0.24999, 0.0), kBlack, false));
  EXPECT_FALSE(r3.violates(0.24999, kBlack, false));
  EXPECT_TRUE(r3.violates(0.4, kRed, true));
  EXPECT_FALSE(r3.violates(0.40173, kRed, true));
  const WarpingRule r13 = rule_of_row(13);  // α_short = ½ (§3.6)
  EXPECT_TRUE(r13.violates(0.5, kRed, true));
  EXPECT_FALSE(r13.violates(0.5, kRed, false));
  EXPECT_FALSE(r13.violates(0.23573, kBlack, true));
  EXPECT_FALSE(rule_of_row(13, {.midpoint = MidpointEnd::Even}).violates(0.5, kRed, true));
  EXPECT_TRUE(rule_of_row(13, {.midpoint = MidpointEnd::Even}).violates(0.5, kRed, false));
  EXPECT_FALSE(rule_of_row(13, {.midpoint = MidpointEnd::Neither}).violates(0.5, kRed, true));
  // The convention binds only at α = ½ (a black edge never has it).
  EXPECT_FALSE(WarpingRule(0.5, 0.4, false).takes_alpha(kBlack, true));
}

TEST(WarpingRule, LandingFractionsAreClosedAtAlphaExactlyWhereTheMidpointIsTaken) {
  const FractionRange open{{0, 0, false}, {0, 1, false}}, closed{{0, 0, false}, {0, 1, true}};
  EXPECT_EQ(rule_of_row(3).landing(kRed, true), open);
  EXPECT_EQ(rule_of_row(13).landing(kBlack, true), open);
  EXPECT_EQ(rule_of_row(13).landing(kRed, false), open);
  EXPECT_EQ(rule_of_row(13).landing(kRed, true), closed);
  EXPECT_EQ(rule_of_row(13, {.midpoint = MidpointEnd::Even}).landing(kRed, false), closed);
}

TEST(WarpingRule, SurvivingCutsAreTheCentralPartAndNoneOnRedEdgesAtAlphaHalf) {
  const FractionRange central{{0, 1, true}, {1, -1, true}};
  for (bool odd : {false, true}) {
    EXPECT_EQ(rule_of_row(3).surviving_cuts(kBlack, odd), central);
    EXPECT_EQ(rule_of_row(3).surviving_cuts(kRed, odd), central);
    EXPECT_EQ(rule_of_row(13).surviving_cuts(kBlack, odd), central);
    EXPECT_FALSE(rule_of_row(13).surviving_cuts(kRed, odd).has_value());
    EXPECT_FALSE(rule_of_row(13, {.midpoint = MidpointEnd::Even}).surviving_cuts(kRed, odd).has_value());
    // Without a convention the midpoint itself survives.
    EXPECT_EQ(rule_of_row(13, {.midpoint = MidpointEnd::Neither}).surviving_cuts(kRed, odd), central);
  }
  EXPECT_TRUE(rule_of_row(3).cuts_survive(kRed));
  EXPECT_FALSE(rule_of_row(13).cuts_survive(kRed));
}

TEST(WarpingRule, TiesGoToTheFirstEdgeInTieBreakOrder) {
  const WarpingRule first = rule_of_row(3), last = rule_of_row(3, {.ties = TieBreak::LastEdge});
  EXPECT_TRUE(first.replaces(0.1, WarpingRule::kNone));
  EXPECT_FALSE(first.replaces(0.1, 0.1));
  EXPECT_TRUE(first.replaces(0.05, 0.1));
  EXPECT_TRUE(last.replaces(0.1, 0.1));
  EXPECT_FALSE(last.replaces(0.2, 0.1));
  EXPECT_FALSE(last.replaces(WarpingRule::kNone, WarpingRule::kNone));  // no cut is no candidate
}

TEST(WarpingRule, OrderedWarpingAimsOnlyAtPointsThatNeverWarp) {
  const WarpingRule any = rule_of_row(3), ordered = rule_of_row(5);
  EXPECT_TRUE(any.warps_toward_warping_points());
  EXPECT_FALSE(ordered.warps_toward_warping_points());
  int asked = 0;
  const auto violated = [&] { return ++asked, true; };
  EXPECT_FALSE(ordered.first_loop_target(true, violated));   // a violated positive point will warp
  EXPECT_FALSE(ordered.first_loop_target(false, violated));  // not positive: not asked
  EXPECT_EQ(asked, 1);
  EXPECT_TRUE(ordered.first_loop_target(true, [] { return false; }));
  const WarpingRule mutated = rule_of_row(5, {.ordered_targets_unviolated = false});
  EXPECT_TRUE(mutated.first_loop_target(true, violated));
  EXPECT_TRUE(mutated.warps_toward_warping_points());
}

TEST(WarpingRule, TheThesisRuleReproducesTheCommittedCaseEnumerations) {
  std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2.json");
  const auto ref = nlohmann::json::parse(in);
  for (int row : {1, 5, 8, 13}) {
    const auto en = enumerated(cases::row_spec(row));
    const auto& fp = ref["rows"][row - 1]["case_fingerprint"];
    EXPECT_EQ(en.fingerprint(), fp["hash"].get<std::string>()) << "row " << row;
    EXPECT_EQ(int64_t(en.cases.size()), fp["cases"].get<int64_t>()) << "row " << row;
  }
  // Row 13's red asterisk halves are closed at the odd ends only (the midpoint convention).
  EXPECT_GT(red_far_ends_closed_at_parity(enumerated(cases::row_spec(13)), 1), 0);
}

// --- Mutations: each changes the mesher's output, and the cases where they depend on it ---

TEST(WarpingRuleMutation, MidpointToTheEvenEndChangesTheMeshAndTheCases) {
  const WarpingConventions even{.midpoint = MidpointEnd::Even};
  // Mesher: the thesis warps q (odd) onto a midpoint; the mutation warps q's eight even
  // neighbours instead.
  const auto [thesis, mutated] = thesis_and_mutated(red_midpoints_around_q(), 13, even);
  EXPECT_EQ(thesis.stats.warped_negative, mutated.stats.warped_negative + 1);
  EXPECT_EQ(mutated.stats.warped_positive, thesis.stats.warped_positive + 8);
  // Cases: the same placements, with the closed far ends moved from odd to even points.
  const auto a = enumerated(cases::row_spec(13)), b = enumerated(mutated_spec(13, even));
  ASSERT_EQ(a.cases.size(), b.cases.size());
  EXPECT_GT(red_far_ends_closed_at_parity(b, 0), 0);
  // The graded case model follows the same rule.
  const auto ga = cases::enumerate_graded_cases(cases::row_spec(13)), gb = cases::enumerate_graded_cases(mutated_spec(13, even));
  EXPECT_GT(red_far_ends_closed_at_parity(ga, 1), 0);
  EXPECT_GT(red_far_ends_closed_at_parity(gb, 0), 0);
}

TEST(WarpingRuleMutation, NoMidpointConventionChangesTheMeshAndTheCases) {
  const WarpingConventions neither{.midpoint = MidpointEnd::Neither};
  // Mesher: q is not violated; its red midpoint cuts survive as mesh vertices.
  const auto [thesis, mutated] = thesis_and_mutated(red_midpoints_around_q(), 13, neither);
  EXPECT_EQ(thesis.stats.warped_negative, mutated.stats.warped_negative + 1);
  EXPECT_TRUE(has_vertex(mutated, {0.25, 0.75, 0.75}) && has_vertex(mutated, {0.75, 0.75, 0.75}));
  // Cases: red cuts survive, so the stencils with a red +/− edge come back.
  const auto a = enumerated(cases::row_spec(13)), b = enumerated(mutated_spec(13, neither));
  EXPECT_GT(b.cases.size(), a.cases.size());
  EXPECT_NE(a.fingerprint(), b.fingerprint());
  // Graded: without it a red cut may survive, and red-target-neighbours-warp no longer holds.
  EXPECT_NE(cases::enumerate_graded_cases(cases::row_spec(13)).cases.size(),
            cases::enumerate_graded_cases(mutated_spec(13, neither)).cases.size());
}

TEST(WarpingRuleMutation, OrderedWarpsTowardWarpingPointsChangeTheMeshAndTheCases) {
  const WarpingConventions loose{.ordered_targets_unviolated = false};
  // Mesher (row 5, ordered): q's only violating cut leads to p, which a cut toward r
  // violates. The thesis leaves q and warps p; the mutation warps q toward p, then p.
  const Vec3i p{0, 0, 0}, q{2, 0, 0}, r{-2, 0, 0};
  LatticeConfig cfg = block(6, 1, {q, r});
  cfg.set_cut(q, p, 0.1);
  cfg.set_cut(p, r, 0.1);
  const auto [thesis, mutated] = thesis_and_mutated(cfg, 5, loose);
  EXPECT_EQ(thesis.stats.warped_positive, 1);
  EXPECT_EQ(thesis.stats.warped_negative, 0);
  EXPECT_EQ(mutated.stats.warped_positive, 1);
  EXPECT_EQ(mutated.stats.warped_negative, 1);
  // Cases: warps toward 0-labelled vertices come back, exactly what the enumerator's
  // ordered-warping rule counts as removed.
  const auto a = cases::enumerate_cases(StencilTable::standard(), cases::row_spec(5), true);
  const auto b = enumerated(mutated_spec(5, loose));
  EXPECT_EQ(int64_t(b.cases.size()) - int64_t(a.cases.size()), a.removed_by_rule.at("ordered-warping"));
  EXPECT_GT(a.removed_by_rule.at("ordered-warping"), 0);
  EXPECT_NE(a.fingerprint(), b.fingerprint());
}

TEST(WarpingRuleMutation, TiesToTheLastEdgeChangeTheMeshNotTheCases) {
  const WarpingConventions last{.ties = TieBreak::LastEdge};
  // Mesher: q's eight red midpoint cuts are equally near; the thesis takes direction 6,
  // (1,1,1), the mutation direction 13, (−1,1,1).
  const auto [thesis, mutated] = thesis_and_mutated(red_midpoints_around_q(), 13, last);
  EXPECT_TRUE(has_vertex(thesis, {0.75, 0.75, 0.75}) && !has_vertex(thesis, {0.25, 0.75, 0.75}));
  EXPECT_TRUE(has_vertex(mutated, {0.25, 0.75, 0.75}) && !has_vertex(mutated, {0.75, 0.75, 0.75}));
  // Cases: the case model lets a violated vertex warp along every violating edge, not only
  // the nearest, so the choice among them cannot change it.
  EXPECT_EQ(enumerated(cases::row_spec(13)).fingerprint(), enumerated(mutated_spec(13, last)).fingerprint());
}
