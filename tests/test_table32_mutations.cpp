// Mutation tests: the proof notices a wrong α, a wrong diagonal rule, and each constraint
// rule dropped (the row and column where the bound changes; see reports/discrepancies.md).
// signed-vertices-fixed and no-cut-beside-warped admit hundreds of thousands of extra cases;
// their tests prove the cases a rule removes (orientation 0 only, to stay quick) and require
// a bound worse than the row's.
#include <gtest/gtest.h>

#include <set>

#include "meshers/stuffing/alpha_table.hpp"
#include "reports/table32_report.hpp"
#include "verifier/table32_prover.hpp"

using namespace certimesh;

namespace {

cases::RowSpec spec(int row) { return cases::row_spec(row); }

// The six bounds of a row, rounded outward to 4 decimals ("n/a" where unbounded).
std::array<std::string, 6> bounds(int row, const cases::RowSpec& s, const stuffing::StencilTable& table = stuffing::StencilTable::standard()) {
  verifier::ProveOptions o;
  o.count_rules = false;
  o.max_boxes_per_subproblem = 20000;  // mutated rows can degenerate: bound them quickly
  const auto r = verifier::prove_row(row, s, table, o);
  std::array<std::string, 6> out;
  for (int c = 0; c < 6; ++c) out[c] = r.column[c].bounded ? reports::outward4(r.column[c].bound, c % 2 == 0) : "n/a";
  return out;
}

uint32_t without(uint32_t rule) { return cases::kAllRules & ~rule; }

// The six bounds over the cases of `loose` (an enumeration without some rules) that `strict`
// (one with more rules) does not have, in orientation 0.
std::array<std::string, 6> bounds_of_removed(int row, const cases::RowSpec& loose, const cases::RowSpec& strict, int64_t* removed) {
  const auto& table = stuffing::StencilTable::standard();
  const auto a = cases::enumerate_cases(table, loose, false), b = cases::enumerate_cases(table, strict, false);
  std::set<std::string> kept;
  for (const auto& c : b.cases) kept.insert(c.id());
  cases::Enumeration extra;
  *removed = 0;
  for (const auto& c : a.cases) {
    if (kept.count(c.id())) continue;
    ++*removed;
    if (c.orientation == 0) extra.cases.push_back(c);
  }
  verifier::ProveOptions o;
  o.count_rules = false;
  o.max_boxes_per_subproblem = 20000;
  const auto r = verifier::prove_enumeration(row, loose, extra, o);
  std::array<std::string, 6> out;
  for (int c = 0; c < 6; ++c) out[c] = r.column[c].bounded ? reports::outward4(r.column[c].bound, c % 2 == 0) : "n/a";
  return out;
}

// Is some bound of `b` worse than `base`'s (a lower bound lower, an upper bound higher, or
// unbounded where base is bounded)?
bool worse_somewhere(const std::array<std::string, 6>& b, const std::array<std::string, 6>& base) {
  for (int c = 0; c < 6; ++c) {
    if (base[c] == "n/a") continue;
    if (b[c] == "n/a") return true;
    if (c % 2 == 0 ? std::stod(b[c]) < std::stod(base[c]) : std::stod(b[c]) > std::stod(base[c])) return true;
  }
  return false;
}

}  // namespace

TEST(Table32Mutations, PerturbedAlphaMovesTheBounds) {
  auto s = spec(3);
  const auto base = bounds(3, s);
  s.alpha_long += 0.01;
  const auto moved = bounds(3, s);
  EXPECT_NE(base[0], moved[0]);
  EXPECT_NE(base[1], moved[1]);
}

TEST(Table32Mutations, FlippedTruncatedEdgeDiagonalChangesTheBounds) {
  const stuffing::StencilTable flipped({false, true});
  EXPECT_EQ(bounds(2, spec(2))[0], "10.7843");
  EXPECT_EQ(bounds(2, spec(2), flipped)[0], "7.1620");  // a worse minimum dihedral angle
}

TEST(Table32Mutations, ParityRule) {
  // Flipping the Parity Rule everywhere mirrors every stencil it shapes: the prism's two
  // diagonals still share no endpoint, the enumeration is the mirror image, and no bound
  // moves. Breaking that structure (a naive diagonal from the black edge's smaller end)
  // worsens the minimum dihedral angle, as §3.1.4 says.
  stuffing::StencilRules flip;
  flip.flip_parity_rule = true;
  const stuffing::StencilTable flipped(flip);
  EXPECT_NE(flipped.fingerprint(), stuffing::StencilTable::standard().fingerprint());
  EXPECT_EQ(bounds(2, spec(2), flipped), bounds(2, spec(2)));
  stuffing::StencilRules naive;
  naive.naive_whole_black_diagonal = true;
  const stuffing::StencilTable naive_table(naive);
  EXPECT_GT(naive_table.ambiguous_entries(), 0);
  EXPECT_EQ(stuffing::StencilTable::standard().ambiguous_entries(), 0);
  EXPECT_EQ(bounds(2, spec(2), naive_table)[0], "8.5350");
}

TEST(Table32Mutations, EachRuleBindsSomewhere) {
  auto s = spec(1);
  s.rules = without(cases::kNoMutualWarp);
  EXPECT_EQ(bounds(1, s)[2], "11.5604");  // min plane, row 1 (11.9072 with the rule)
  s = spec(5);
  s.rules = without(cases::kOrderedWarping);
  EXPECT_EQ(bounds(5, s)[0], "7.3437");  // min dihedral, row 5 (9.7766)
  s = spec(5);
  s.rules = without(cases::kQuadrupleZeroExcluded);
  EXPECT_EQ(bounds(5, s)[0], "0.0032");  // four warped vertices make slivers
  s = spec(13);
  s.rules = without(cases::kMidpointConvention);
  EXPECT_EQ(bounds(13, s)[3], "147.0470");  // max plane, row 13 (145.4921)
  s = spec(13);
  s.rules = without(cases::kCutCentralPart);
  EXPECT_NE(bounds(13, s)[2], "9.2685");  // cut points may reach lattice points
}

TEST(Table32Mutations, SignedVerticesFixedBinds) {
  // Warped + and − vertices: the cases the rule removes make a worse tetrahedron.
  const auto base = bounds(13, spec(13));
  auto loose = spec(13);
  loose.rules = without(cases::kSignedVerticesFixed);
  int64_t removed = 0;
  const auto b = bounds_of_removed(13, loose, spec(13), &removed);
  EXPECT_GT(removed, 100000);
  EXPECT_TRUE(worse_somewhere(b, base)) << b[0] << " " << b[1] << " " << b[2] << " " << b[3] << " " << b[4] << " " << b[5];
}

TEST(Table32Mutations, NoCutBesideWarpedBindsWithoutSignedVerticesFixed) {
  // With signed-vertices-fixed it removes nothing (implied by the labels: the case set is
  // the same); without it, the warps of ± vertices beside a cut it removes make a worse
  // tetrahedron than the row's.
  const auto& table = stuffing::StencilTable::standard();
  auto s = spec(13);
  s.rules = without(cases::kNoCutBesideWarped);
  EXPECT_EQ(cases::enumerate_cases(table, s, false).fingerprint(), cases::enumerate_cases(table, spec(13), false).fingerprint());
  const auto base = bounds(13, spec(13));
  auto strict = spec(13), loose = spec(13);
  strict.rules = without(cases::kSignedVerticesFixed);
  loose.rules = without(cases::kSignedVerticesFixed | cases::kNoCutBesideWarped);
  int64_t removed = 0;
  const auto b = bounds_of_removed(13, loose, strict, &removed);
  EXPECT_GT(removed, 0);
  EXPECT_TRUE(worse_somewhere(b, base)) << b[0] << " " << b[1] << " " << b[2] << " " << b[3] << " " << b[4] << " " << b[5];
}
