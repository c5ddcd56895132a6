// The settings of Table 3.1 and their per-regime models (verifier/alpha/setting.hpp): the
// enumeration is one list of cases for every α of a regime — the fact that lets a bound
// hold over a box of α — and the structural problem set is what build_problems gives.
#include <gtest/gtest.h>

#include <random>

#include "cases/graded_cases.hpp"
#include "meshers/stuffing/stencil_table.hpp"
#include "verifier/alpha/setting.hpp"

using namespace certimesh;
using namespace certimesh::verifier;
using namespace certimesh::verifier::alpha;

namespace {

std::vector<Setting> uniform_settings() {
  std::vector<Setting> out;
  for (int k = 0; k < 4; ++k) {
    Setting s;
    s.ordered_warping = k & 1;
    s.double_sided = k & 2;
    out.push_back(s);
  }
  return out;
}

std::string fingerprint_at(const Setting& s, double al, double as) {
  return cases::enumerate_cases(stuffing::StencilTable::standard(), spec_at(s, al, as), false).fingerprint();
}

}  // namespace

TEST(AlphaSetting, TheEnumerationIsTheSameForEveryAlphaOfARegime) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 0.5);
  for (const Setting& s : uniform_settings()) {
    SCOPED_TRACE(s.str());
    const std::string open = fingerprint_at(s, 0.2, 0.3), mid = fingerprint_at(s, 0.2, 0.5);
    EXPECT_NE(open, mid) << "the midpoint convention changes the cases";
    // Ends of the domain and random points: α_long = ½ (a black central part that is a
    // point), α_short just below ½, tiny α.
    std::vector<std::array<double, 2>> at{{0.5, 0.3}, {0.3, 0.49999999}, {1e-6, 1e-6}, {0.5, 0.49}, {0.24999, 0.41189}};
    for (int k = 0; k < 4; ++k) at.push_back({std::max(1e-9, u(rng)), std::max(1e-9, std::min(u(rng), 0.4999))});
    for (const auto& a : at) EXPECT_EQ(fingerprint_at(s, a[0], a[1]), open) << a[0] << ", " << a[1];
    for (double al : {1e-6, 0.1, 0.25, 0.5}) EXPECT_EQ(fingerprint_at(s, al, 0.5), mid) << al;
  }
  // The graded extension likewise.
  cases::GradedSpec diagonal;
  diagonal.diagonal_octants = true;
  const auto graded = [&](double al, double as) { return cases::enumerate_graded_cases(spec_at(Setting{}, al, as), diagonal).fingerprint(); };
  EXPECT_EQ(graded(0.2, 0.3), graded(0.45, 0.01));
  EXPECT_EQ(graded(0.2, 0.5), graded(0.01, 0.5));
}

TEST(AlphaSetting, TheStructuralProblemSetIsBuildProblemsWhereNoCaseMayFlatten) {
  const Setting s;
  const RegimeModel m = build_regime_model(s, Regime::Open);
  ASSERT_EQ(m.parts.size(), 1u);
  const cases::RowSpec row = spec_at(s, 0.28511, 0.39882);  // row 2: no case may flatten
  const CasePart& part = m.parts[0];
  ASSERT_TRUE(degenerate_cases(part.enumeration, part.problems.case_representatives, AlphaBox::point(0.28511, 0.39882)).empty());
  const ProblemSet direct = build_problems(cases::enumerate_cases(stuffing::StencilTable::standard(), row, false), row);
  ASSERT_EQ(direct.dihedral.size(), part.problems.dihedral.size());
  ASSERT_EQ(direct.plane.size(), part.problems.plane.size());
  ASSERT_EQ(direct.exposed.size(), part.problems.exposed.size());
  for (size_t i = 0; i < direct.dihedral.size(); ++i) EXPECT_EQ(direct.dihedral[i].case_index, part.problems.dihedral[i].case_index);
  // Row 11's α makes a case flatten: the per-α decision finds it, as build_problems does.
  const auto d11 = degenerate_cases(part.enumeration, part.problems.case_representatives, AlphaBox::point(0.36378, 0.33951));
  const cases::RowSpec row11 = spec_at(s, 0.36378, 0.33951);
  const ProblemSet p11 = build_problems(cases::enumerate_cases(stuffing::StencilTable::standard(), row11, false), row11);
  ASSERT_EQ(d11.size(), p11.degenerate.size());
  EXPECT_FALSE(d11.empty());
  EXPECT_EQ(d11.front().case_index, p11.degenerate.front().case_index);
}

TEST(AlphaSetting, GradedSettingsAddTheExtension) {
  Setting s;
  s.graded = true;
  const RegimeModel m = build_regime_model(s, Regime::Open);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[1].name, "graded-diagonal");
  EXPECT_GT(m.parts[1].problems.plane.size(), 0u);
  EXPECT_EQ(s.str(), "unsafe, any order, single-sided, graded (diagonal extra octants)");
}
