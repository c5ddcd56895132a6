// Test support: one proven column (JSON as reports::column_json writes it) against the
// committed reference — the printed bound exactly, the full bound to a relative tolerance,
// the subproblem count exactly.
//
// Why kBoundFullRelTol = 1e-12: every step that decides a bound is IEEE binary64 with
// directed rounding (no contraction, no fast-math) or correctly rounded MPFR, and the
// search is deterministic (one seed per column from fixed sample points; subproblems are
// independent, so the thread count does not matter) — on this machine bound_full repeats
// bit for bit (scripts/check-reports.sh). The one input that may differ between machines
// is libm's atan2 in the double point estimate that chooses the thresholds (it never
// proves anything); libms differ there by an ulp or two, which moves a threshold, and so
// the bound, by a few ulps. 1e-12 relative (< 2e-10° on angles ≤ 180°) allows thousands of
// ulps of such drift and is still five orders of magnitude below the 1e-5° tolerance, so
// any change in what is proven shows up.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace certimesh::test_support {

inline constexpr double kBoundFullRelTol = 1e-12;

inline void expect_column_matches_reference(const nlohmann::json& now, const nlohmann::json& ref, const std::string& what) {
  EXPECT_EQ(now["bound"], ref["bound"]) << what << ": bound changed against the reference";
  EXPECT_EQ(now["subproblems"], ref["subproblems"]) << what << ": subproblem count changed against the reference";
  EXPECT_EQ(now.contains("bound_full"), ref.contains("bound_full")) << what;
  if (now.contains("bound_full") && ref.contains("bound_full")) {
    const double a = now["bound_full"].get<double>(), b = ref["bound_full"].get<double>();
    EXPECT_LE(std::fabs(a - b), kBoundFullRelTol * std::fabs(b)) << what << ": full bound " << a << " != reference " << b;
  }
}

}  // namespace certimesh::test_support
