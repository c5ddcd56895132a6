// The CI gate of the general scheme prover (verifier/scheme_prover.*): the two committed
// schemes that model the existing meshers, run through the one general code path, give the
// committed reports' results for every row — uniform-bcc.json reports/table-3.2.json,
// interior-graded.json reports/table-3.2-graded.json (every protection) — bounds, case
// fingerprints and safety.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "reports/table32_report.hpp"
#include "support_sanitized_scale.hpp"
#include "verifier/scheme_prover.hpp"

using namespace certimesh;

namespace {

const nlohmann::json& committed(const std::string& name) {
  static std::map<std::string, nlohmann::json> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/" + name);
    it = cache.emplace(name, nlohmann::json::parse(in)).first;
  }
  return it->second;
}

cases::Scheme scheme(const std::string& file) { return cases::read_scheme(std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/" + file); }

double bound_of(const verifier::ColumnResult& col, int c) { return std::stod(reports::outward4(col.bound, c % 2 == 0)); }

// Row `row` of the committed report `report`, proven through the scheme `file` at the
// report's tolerance.
struct ReproducedRow {
  verifier::SchemeRowResult result;
  const nlohmann::json& reference;
};
ReproducedRow prove_like(const std::string& file, const std::string& report, int row) {
  const auto& ref = committed(report);
  const auto s = scheme(file);
  verifier::ProveOptions o;
  o.tolerance_deg = ref["tolerance_deg"].get<double>();
  return {verifier::prove_scheme_row(s, row, cases::scheme_row_spec(s, row), o), ref["rows"][row - 1]};
}

// Column c proven as the reference entry jc says: unbounded where it is null, else the same
// four-decimal bound attained in the same case. False when unbounded (nothing more to check).
bool expect_column(const verifier::ColumnResult& col, const nlohmann::json& jc, int c) {
  const char* name = verifier::column_name(verifier::Column(c));
  if (jc["bound"].is_null()) {
    EXPECT_FALSE(col.bounded) << name;
    return false;
  }
  EXPECT_TRUE(col.bounded) << name;
  if (!col.bounded) return false;
  EXPECT_EQ(bound_of(col, c), jc["bound"].get<double>()) << name;
  EXPECT_EQ(col.case_id, jc["case"].get<std::string>()) << name;
  return true;
}

// The headline variant of `s` proven at `spec` (tolerance 0.01°, one thread), checked safe,
// bounded and inside issue 17's 5° / 170° goal (min dihedral ≥ 5°, max ≤ 170°).
verifier::SchemeVariantResult proven_inside_goal(const cases::Scheme& s, int row, const cases::RowSpec& spec) {
  verifier::ProveOptions o;
  o.tolerance_deg = 1e-2;
  o.threads = 1;
  const auto r = verifier::prove_scheme_row(s, row, spec, o);
  if (r.variants.size() != 1) {
    ADD_FAILURE() << "expected one variant, got " << r.variants.size();
    return {};
  }
  const auto& v = r.variants.front();
  EXPECT_TRUE(v.safe);
  EXPECT_TRUE(v.combined[0].bounded && v.combined[1].bounded);
  EXPECT_GE(v.combined[0].bound, 5.0);
  EXPECT_LE(v.combined[1].bound, 170.0);
  return v;
}

}  // namespace

class SchemeRow : public ::testing::TestWithParam<int> {};

TEST_P(SchemeRow, UniformBccReproducesTable32) {
  const int row = GetParam();
  const auto [r, jr] = prove_like("uniform-bcc.json", "table-3.2.json", row);
  ASSERT_EQ(jr["row"], row);
  ASSERT_TRUE(r.has_stuffed);
  EXPECT_EQ(r.stuffed.case_fingerprint, jr["case_fingerprint"]["hash"].get<std::string>());
  EXPECT_EQ(r.stuffed.cases, jr["case_fingerprint"]["cases"].get<int64_t>());
  EXPECT_EQ(r.stuffed.safety.safe, jr["safe"].get<bool>());
  ASSERT_EQ(r.variants.size(), 1u);
  for (int c = 0; c < verifier::kColumns; ++c) {
    EXPECT_FALSE(r.variants[0].from_whole[c]);
    expect_column(r.variants[0].combined[c], jr[verifier::column_name(verifier::Column(c))], c);
  }
}

TEST_P(SchemeRow, InteriorGradedReproducesTheGradedTable) {
  const int row = GetParam();
  const auto [r, jr] = prove_like("interior-graded.json", "table-3.2-graded.json", row);
  ASSERT_EQ(jr["row"], row);
  EXPECT_EQ(r.stuffed.case_fingerprint, jr["case_fingerprint"]["uniform"].get<std::string>());
  ASSERT_EQ(r.variants.size(), 3u);
  for (const auto& v : r.variants) {
    SCOPED_TRACE(v.name);
    ASSERT_TRUE(v.has_whole);
    EXPECT_EQ(v.whole.case_fingerprint, jr["case_fingerprint"][v.name]["hash"].get<std::string>());
    EXPECT_EQ(v.whole.degenerate_cases, jr["case_fingerprint"][v.name]["subproblems"]["degenerate_cases"].get<int64_t>());
    for (int c = 0; c < verifier::kColumns; ++c) {
      const char* name = verifier::column_name(verifier::Column(c));
      const auto& jc = jr[name][v.name];
      if (expect_column(v.combined[c], jc, c)) {
        EXPECT_EQ(v.from_whole[c] ? v.combined[c].witness_case.class_tag : std::string("leaf BCC"), jc["attained_by"].get<std::string>()) << name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllRows, SchemeRow, ::testing::Range(1, 14), [](const auto& i) { return "row" + std::to_string(i.param); });

// Format 2's alpha_scale is geometry, not a new proof: a leaf BCC tetrahedron whose vertex 0
// warps along (−4,0,0) within α/2 has the bounds of the same tetrahedron warping along the
// leaf edge (−2,0,0) within α (the prover sees the class scaled by 2).
TEST(SchemeFormat2Prover, HalfAlphaAlongADoubleEdgeIsAlphaAlongTheEdge) {
  const auto text = [](const nlohmann::json& w0, const char* format) {
    nlohmann::json j = {{"format", format}, {"name", "t"}, {"description", "t"}, {"rows", {1}}, {"stuffed", nullptr}};
    nlohmann::json c = {{"tag", "b"}, {"kind", "bcc"}, {"level", 0}, {"vertices", {{0, 0, 0}, {2, 0, 0}, {1, 1, 1}, {1, -1, 1}}}};
    c["warp_directions"] = {{w0}, {{2, 0, 0}, {1, -1, -1}}, {{1, 1, -1}}, {{0, -2, 0}}};
    j["whole_classes"] = {c};
    j["variants"] = {{{"name", "v"}, {"extra-octants", false}, {"diagonal-octants", false}, {"red-target-neighbours-warp", false}}};
    return cases::parse_scheme(j.dump(), "t.json");
  };
  const auto scaled = text({{"d", {-4, 0, 0}}, {"class", "black"}, {"odd_end", false}, {"alpha_scale", {1, 2}}}, "certimesh-scheme/2");
  const auto leaf = text({-2, 0, 0}, "certimesh-scheme/1");
  const auto full = text({{"d", {-4, 0, 0}}, {"class", "black"}, {"odd_end", false}}, "certimesh-scheme/1");
  verifier::ProveOptions o;
  o.tolerance_deg = 1e-3;
  o.threads = 1;
  cases::RowSpec spec = cases::row_spec(1);
  spec.alpha_long = spec.alpha_short = 0.4;
  const auto a = verifier::prove_scheme_row(scaled, 0, spec, o), b = verifier::prove_scheme_row(leaf, 0, spec, o),
             f = verifier::prove_scheme_row(full, 0, spec, o);
  for (int c = 0; c < verifier::kColumns; ++c) {
    const auto& x = a.variants[0].combined[c];
    const auto& y = b.variants[0].combined[c];
    ASSERT_TRUE(x.bounded && y.bounded) << c;
    EXPECT_NEAR(x.bound, y.bound, 2 * o.tolerance_deg) << verifier::column_name(verifier::Column(c));
  }
  // The unscaled long warp is a different case set: the scale is not ignored.
  double most = 0;
  for (int c = 0; c < verifier::kColumns; ++c)
    if (f.variants[0].combined[c].bounded) most = std::max(most, std::abs(f.variants[0].combined[c].bound - a.variants[0].combined[c].bound));
  EXPECT_GT(most, 0.1);
}

// The headline of reports/surface-grading.md: on the red-green BCC refinement with the
// local-size warp limit, the uncut part (what no stencil table can change) clears the
// 5° / 170° goal at Table 3.1 rows 6 and 9 (screening tolerance; the report gives 1e-4).
TEST(SurfaceGradedUncut, RedGreenLocalSizeClearsFiveDegreesAtRows6And9) {
  const auto s = scheme("red-green-local-size-uncut.json");
  for (int row : {6, 9}) {
    SCOPED_TRACE(row);
    const auto v = proven_inside_goal(s, row, cases::scheme_row_spec(s, row));
    EXPECT_EQ(v.combined[0].witness_case.class_tag.rfind("green-3", 0), 0u) << v.combined[0].case_id;
  }
}

// reports/surface-grading.md's row 9 figures for red-green-local-size-cut.json (tolerance 0.01°).
constexpr double kRedGreenCutRow9[2] = {1.4339, 173.7683};
// Its session 6b figures for the octree and Kuhn families' full schemes: both limited by the
// cut prism (++−−) of the 45°/60°/90° "bisected BCC" shape (octree bisected, Kuhn B class).
constexpr double kOctreeKuhnCutRow9[2] = {1.5760, 174.9809};

// The committed full schemes, proven here at row 9: red-green-local-size-cut.json (uniform BCC stuffed
// part, red-green transition classes whole and cut), and the other two grid families'
// (octree-transition-cut.json, with the BCC stuffed part; kuhn-bisection-cut.json, whose
// uniform classes are in the patch): safe, bounded, at least as good as the figures
// reports/surface-grading.md gives (at this tolerance), the minimum attained by a cut case of
// the class named. Sanitized scale: red-green-local-size-cut.json alone (the three took 779 s
// sanitized) — it has both a stuffed part and transition classes whole and cut, so every code path
// the other two take runs; the Release build proves all three.
TEST(SurfaceGradedCut, CommittedSchemeIsProvenAtRow9) {
  struct Expected {
    const char* file;
    const double* bounds;
    const char* limiting;  // class tag prefix
    bool stuffed;
  };
  verifier::ProveOptions o;
  o.tolerance_deg = 1e-2;
  o.threads = 1;
  const Expected all[] = {Expected{"red-green-local-size-cut.json", kRedGreenCutRow9, "green", true},
                          Expected{"octree-transition-cut.json", kOctreeKuhnCutRow9, "bisected-L1", true},
                          Expected{"kuhn-bisection-cut.json", kOctreeKuhnCutRow9, "B-G2", false}};
  const std::size_t schemes = test_support::full_or_sanitized<std::size_t>(3, 1);
  for (std::size_t i = 0; i < schemes; ++i) {
    const Expected& e = all[i];
    SCOPED_TRACE(e.file);
    const auto s = scheme(e.file);
    EXPECT_EQ(s.has_stuffed, e.stuffed);
    const auto r = verifier::prove_scheme_row(s, 9, cases::scheme_row_spec(s, 9), o);
    ASSERT_EQ(r.variants.size(), 1u);
    const auto& v = r.variants[0];
    EXPECT_TRUE(v.safe);
    ASSERT_TRUE(v.combined[0].bounded && v.combined[1].bounded);
    EXPECT_GE(v.combined[0].bound, e.bounds[0] - 1e-2);
    EXPECT_LE(v.combined[1].bound, e.bounds[1] + 1e-2);
    EXPECT_TRUE(v.from_whole[0]);
    EXPECT_EQ(v.combined[0].witness_case.class_tag.rfind(e.limiting, 0), 0u) << v.combined[0].case_id;
    EXPECT_GE(v.combined[0].witness_case.orientation, 0) << "a cut case: " << v.combined[0].case_id;
  }
}

// reports/surface-grading.md session 7b: the best point of the Kuhn family's α search with the
// proof in the loop, (α_long, α_short), and kuhn-bisection-cut.json's min / max dihedral there
// (tolerance 0.01°; its stencils re-searched at this α are the committed ones).
constexpr double kKuhnSearchedAlpha[2] = {0.33, 0.41};
constexpr double kKuhnAtSearchedAlpha[2] = {5.3527, 169.0644};

// The Kuhn scheme at that α: safe, inside the 5° / 170° goal, the report's figures
// (to the tolerance), the minimum attained by a cut K case (a one-warp ++−− prism of the
// K class whose other diagonal group scores better: the tie-break's cost) and the maximum by
// an uncut C case (the half-pyramid warped along its red edges).
TEST(SurfaceGradedCut, KuhnSchemeAtTheSearchedAlphaReachesFiveDegreesAndOneSeventy) {
  const auto s = scheme("kuhn-bisection-cut.json");
  const auto v = proven_inside_goal(s, 0, cases::scheme_alpha_spec(s, kKuhnSearchedAlpha[0], kKuhnSearchedAlpha[1]));  // as prove scheme --alpha-*
  EXPECT_NEAR(v.combined[0].bound, kKuhnAtSearchedAlpha[0], 1e-2);
  EXPECT_NEAR(v.combined[1].bound, kKuhnAtSearchedAlpha[1], 1e-2);
  EXPECT_EQ(v.combined[0].witness_case.class_tag.rfind("K-G3", 0), 0u) << v.combined[0].case_id;
  EXPECT_GE(v.combined[0].witness_case.orientation, 0) << "a cut case: " << v.combined[0].case_id;
  EXPECT_EQ(v.combined[1].witness_case.class_tag.rfind("C-G1", 0), 0u) << v.combined[1].case_id;
  EXPECT_LT(v.combined[1].witness_case.orientation, 0) << "an uncut case: " << v.combined[1].case_id;
}
