// The scheme model (cases/scheme.*, cases/scheme_cases.cpp): the committed schemes parse, the
// interior-graded scheme's classes are the ones cases/graded_cases.cpp derives, its
// whole-class enumeration is the graded enumeration case for case, and bad files are
// rejected with a clear message.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "cases/graded_cases.hpp"
#include "cases/scheme.hpp"
#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"

using namespace certimesh;

namespace {

std::string schemes_dir() { return std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/"; }

const nlohmann::json& graded_reference() {
  static const nlohmann::json j = [] {
    std::ifstream in(std::string(CERTIMESH_SOURCE_DIR) + "/reports/table-3.2-graded.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

cases::GradedSpec graded_spec(const cases::WholeRules& r) {
  cases::GradedSpec g;
  g.extra_octants = r.extra_octants;
  g.diagonal_octants = r.diagonal_octants;
  g.red_target_neighbours_warp = r.red_target_neighbours_warp;
  return g;
}

std::string valid_text() {
  std::ifstream in(schemes_dir() + "interior-graded.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(SchemeFile, TheCommittedSchemesParse) {
  const auto u = cases::read_scheme(schemes_dir() + "uniform-bcc.json");
  EXPECT_TRUE(u.has_stuffed);
  EXPECT_EQ(u.stuffed_rules, uint32_t(cases::kAllRules));
  EXPECT_TRUE(u.whole.empty());
  EXPECT_EQ(u.rows.size(), 13u);
  const auto g = cases::read_scheme(schemes_dir() + "interior-graded.json");
  EXPECT_EQ(g.whole.size(), 5u);
  ASSERT_EQ(g.variants.size(), 3u);
  EXPECT_EQ(g.variants[0].name, "thesis");
}

TEST(SchemeFile, InteriorGradedClassesAreTheDerivedOnes) {
  const auto s = cases::read_scheme(schemes_dir() + "interior-graded.json");
  const auto& derived = cases::graded_classes();
  ASSERT_EQ(s.whole.size(), derived.size());
  for (size_t i = 0; i < derived.size(); ++i) {
    const auto& w = s.whole[i];
    const auto& g = derived[i];
    SCOPED_TRACE(g.tag);
    EXPECT_EQ(w.tag, g.tag);
    EXPECT_EQ(w.v, g.v);
    for (int k = 0; k < 4; ++k) {
      std::vector<int> dirs;
      for (const auto& wp : w.warps[k]) dirs.push_back(wp.leaf_direction);
      EXPECT_EQ(dirs, g.warp_directions[k]) << "vertex " << k;
    }
    int protected_mask = 0;
    if (g.protected_face >= 0)
      for (int j = 0; j < 3; ++j) protected_mask |= 1 << kTetFaces[g.protected_face][j];
    EXPECT_EQ(w.protected_mask, protected_mask);
    EXPECT_EQ(w.diagonal_mask, g.diagonal_mask);
  }
}

// Every row, every variant: the scheme's whole classes give the graded enumeration, case for
// case and in the same order (the fingerprint hashes the ordered case ids), and the same
// counts of what each rule removes.
TEST(SchemeCases, InteriorGradedEnumerationIsTheGradedOne) {
  const auto s = cases::read_scheme(schemes_dir() + "interior-graded.json");
  for (int row = 1; row <= 13; ++row)
    for (const auto& v : s.variants) {
      SCOPED_TRACE("row " + std::to_string(row) + " " + v.name);
      const auto spec = cases::scheme_row_spec(s, row);
      const auto a = cases::enumerate_whole_cases(s, spec, v.rules);
      const auto b = cases::enumerate_graded_cases(spec, graded_spec(v.rules));
      ASSERT_EQ(a.cases.size(), b.cases.size());
      EXPECT_EQ(a.fingerprint(), b.fingerprint());
      EXPECT_EQ(a.per_class, b.per_class);
      EXPECT_EQ(a.removed_by_rule, b.removed_by_rule);
      for (size_t i = 0; i < a.cases.size(); ++i) {
        ASSERT_EQ(a.cases[i].id(), b.cases[i].id());
        ASSERT_EQ(a.cases[i].surface_faces, b.cases[i].surface_faces);
      }
      const auto& ref = graded_reference()["rows"][row - 1]["case_fingerprint"][v.name];
      EXPECT_EQ(a.fingerprint(), ref["hash"].get<std::string>()) << "differs from the committed graded report";
    }
}

TEST(SchemeCases, ExtraOctantsRemovesExactlyTheWhollyWarpedProtectedFaces) {
  const auto s = cases::read_scheme(schemes_dir() + "interior-graded.json");
  const auto spec = cases::scheme_row_spec(s, 1);
  cases::WholeRules none;
  none.extra_octants = false;
  const auto with = cases::enumerate_whole_cases(s, spec, cases::WholeRules{});
  const auto without = cases::enumerate_whole_cases(s, spec, none);
  ASSERT_GT(without.cases.size(), with.cases.size());
  EXPECT_EQ(int64_t(without.cases.size() - with.cases.size()), with.removed_by_rule.at("extra-octants"));
  std::set<std::string> kept;
  for (const auto& c : with.cases) kept.insert(c.id());
  const auto& hp0 = s.whole[0];
  ASSERT_EQ(hp0.tag, "hp0");
  int removed = 0;
  for (const auto& c : without.cases) {
    if (kept.count(c.id())) continue;
    ++removed;
    ASSERT_EQ(c.class_tag, "hp0") << c.id();
    int warped = 0;
    for (int k = 0; k < 4; ++k) warped |= (c.v[k].kind == cases::PlacementKind::Zero) << k;
    EXPECT_EQ(warped, hp0.protected_mask) << c.id();
  }
  EXPECT_EQ(removed, int(without.cases.size() - with.cases.size()));
}

TEST(SchemeFile, BadInputIsRejectedWithWhereAndWhat) {
  const std::string ok = valid_text();
  EXPECT_NO_THROW(cases::parse_scheme(ok, "x.json"));
  const auto rejects = [&](const std::string& text, const std::string& needle) {
    try {
      cases::parse_scheme(text, "x.json");
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("x.json: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  rejects("{", "not JSON");
  rejects("[]", "JSON object");
  nlohmann::json j = nlohmann::json::parse(ok);
  const auto with = [&](auto edit) {
    nlohmann::json k = j;
    edit(k);
    return k.dump();
  };
  rejects(with([](auto& k) { k["format"] = "certimesh-scheme/4"; }), "format");
  rejects(with([](auto& k) { k["whole_classes"][0]["warp_directions"][0].push_back({{"d", {4, 0, 0}}, {"class", "black"}, {"odd_end", false}, {"alpha_scale", {1, 2}}}); }),
          "unknown key \"alpha_scale\"");
  rejects(with([](auto& k) { k["extra"] = 1; }), "unknown key \"extra\"");
  rejects(with([](auto& k) { k["rows"] = nlohmann::json::array({14}); }), "rows[]");
  rejects(with([](auto& k) { k["stuffed"]["rules"].push_back("no-such-rule"); }), "unknown rule");
  rejects(with([](auto& k) { k["stuffed"]["grid"] = "fcc"; }), "stuffed.grid");
  rejects(with([](auto& k) { std::swap(k["whole_classes"][0]["vertices"][0], k["whole_classes"][0]["vertices"][1]); }), "positively oriented");
  rejects(with([](auto& k) { k["whole_classes"][0]["vertices"][1] = k["whole_classes"][0]["vertices"][0]; }), "positively oriented");
  rejects(with([](auto& k) { k["whole_classes"][0]["vertices"][0][0] = 1.5; }), "must be an integer");
  rejects(with([](auto& k) { k["whole_classes"][0]["warp_directions"][0].push_back({4, 0, 0}); }), "not a leaf-lattice edge");
  rejects(with([](auto& k) { k["whole_classes"][0]["warp_directions"][0].push_back({{"d", {4, 0, 0}}, {"class", "blue"}, {"odd_end", false}}); }),
          "\"black\" or \"red\"");
  rejects(with([](auto& k) { k["whole_classes"][0]["warp_directions"][0].push_back({{"d", {0, 0, 0}}, {"class", "red"}, {"odd_end", false}}); }),
          "zero warp direction");
  rejects(with([](auto& k) {
            const auto& v = k["whole_classes"][0]["vertices"];
            k["whole_classes"][0]["warp_directions"][0].push_back({{"d", {v[1][0].template get<int>() - v[0][0].template get<int>(),
                                                                        v[1][1].template get<int>() - v[0][1].template get<int>(),
                                                                        v[1][2].template get<int>() - v[0][2].template get<int>()}},
                                                                  {"class", "red"}, {"odd_end", false}});
          }),
          "never negative");
  rejects(with([](auto& k) { k["whole_classes"][1]["tag"] = k["whole_classes"][0]["tag"]; }), "used twice");
  rejects(with([](auto& k) { k["whole_classes"][0]["protected_face"] = {0, 0, 1}; }), "repeats a vertex");
  rejects(with([](auto& k) { k["variants"] = nlohmann::json::array(); }), "variants");
  rejects(with([](auto& k) { k["variants"][0].erase("diagonal-octants"); }), "diagonal-octants");
  rejects(with([](auto& k) {
            k["stuffed"] = nullptr;
            k["whole_classes"] = nlohmann::json::array();
          }),
          "needs a stuffed part");
  EXPECT_THROW(cases::read_scheme("/nonexistent/scheme.json"), InputError);
}

// The optional "alpha", a scheme's own α (what stuff --graded-surface meshes at and prove
// scheme proves by default): read, validated with one line, written back by scheme_json; the
// best scheme's is the searched Kuhn α.
TEST(SchemeFile, OptionalAlphaIsReadValidatedAndWrittenBack) {
  nlohmann::json j = nlohmann::json::parse(valid_text());
  EXPECT_FALSE(cases::parse_scheme(j.dump(), "x.json").alpha);
  j["alpha"] = {{"alpha_long", 0.33}, {"alpha_short", 0.5}, {"found_by", "a search"}};
  const auto s = cases::parse_scheme(j.dump(), "x.json");
  ASSERT_TRUE(s.alpha);
  EXPECT_EQ(s.alpha->alpha_long, 0.33);
  EXPECT_EQ(s.alpha->alpha_short, 0.5);
  EXPECT_EQ(s.alpha->found_by, "a search");
  const auto back = cases::parse_scheme(cases::scheme_json(s).dump(), "round trip");
  ASSERT_TRUE(back.alpha);
  EXPECT_EQ(back.alpha->alpha_long, 0.33);
  EXPECT_EQ(back.alpha->alpha_short, 0.5);
  EXPECT_EQ(back.alpha->found_by, "a search");
  for (const auto& [bad, needle] : std::vector<std::pair<nlohmann::json, std::string>>{
           {0.33, "alpha must be"},
           {{{"alpha_long", 0}, {"alpha_short", 0.4}, {"found_by", "x"}}, "alpha.alpha_long must be a number in (0, 0.5]"},
           {{{"alpha_long", 0.3}, {"alpha_short", 0.51}, {"found_by", "x"}}, "alpha.alpha_short must be a number in (0, 0.5]"},
           {{{"alpha_long", "0.3"}, {"alpha_short", 0.4}, {"found_by", "x"}}, "alpha.alpha_long must be a number"},
           {{{"alpha_long", 0.3}, {"alpha_short", 0.4}}, "alpha has no \"found_by\""},
           {{{"alpha_long", 0.3}, {"alpha_short", 0.4}, {"found_by", "x"}, {"row", 9}}, "unknown key \"row\""}}) {
    nlohmann::json k = j;
    k["alpha"] = bad;
    try {
      cases::parse_scheme(k.dump(), "x.json");
      ADD_FAILURE() << "accepted: " << bad.dump();
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("x.json: ", 0), 0u) << m;
      EXPECT_NE(m.find(needle), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  const auto best = cases::read_scheme(schemes_dir() + "surface-graded.json");
  ASSERT_TRUE(best.alpha);
  EXPECT_EQ(best.alpha->alpha_long, 0.33);
  EXPECT_EQ(best.alpha->alpha_short, 0.41);
  EXPECT_FALSE(cases::read_scheme(schemes_dir() + "red-green-local-size-cut.json").alpha);
}

// Format 2: alpha_scale on a warp object; format 1 files read as before.
namespace {

std::string format2_text(const nlohmann::json& scale) {
  // A leaf BCC tetrahedron, no rule, one warp per vertex; vertex 0's along (4,0,0) scaled.
  nlohmann::json j = {{"format", "certimesh-scheme/2"}, {"name", "t"}, {"description", "t"}, {"rows", {1}}, {"stuffed", nullptr}};
  nlohmann::json c = {{"tag", "b"}, {"kind", "bcc"}, {"level", 0}, {"vertices", {{0, 0, 0}, {2, 0, 0}, {1, 1, 1}, {1, -1, 1}}}};
  nlohmann::json w0 = {{"d", {-4, 0, 0}}, {"class", "black"}, {"odd_end", false}};
  if (!scale.is_null()) w0["alpha_scale"] = scale;
  c["warp_directions"] = {{w0}, {{2, 0, 0}}, {{1, 1, -1}}, {{0, -2, 0}}};
  j["whole_classes"] = {c};
  j["variants"] = {{{"name", "v"}, {"extra-octants", false}, {"diagonal-octants", false}, {"red-target-neighbours-warp", false}}};
  return j.dump();
}

}  // namespace

TEST(SchemeFormat2, AlphaScaleIsReadReducedAndRangeChecked) {
  const auto s = cases::parse_scheme(format2_text({2, 4}), "x.json");
  EXPECT_EQ(s.format, 2);
  const auto& w = s.whole[0].warps[0][0];
  EXPECT_EQ(w.scale_num, 1);
  EXPECT_EQ(w.scale_den, 2);
  EXPECT_EQ(s.whole[0].scale(), 2);
  EXPECT_EQ(cases::parse_scheme(format2_text(nullptr), "x.json").whole[0].scale(), 1);
  for (const auto& [bad, needle] : {std::pair{nlohmann::json{3, 2}, "at most 1"}, std::pair{nlohmann::json{0, 2}, "alpha_scale[0]"},
                                    std::pair{nlohmann::json{1, 9}, "alpha_scale[1]"}, std::pair{nlohmann::json{1}, "[p, q]"}}) {
    try {
      cases::parse_scheme(format2_text(bad), "x.json");
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  // Scaled by 8 the class leaves the int8 coordinate range of case segments.
  nlohmann::json j = nlohmann::json::parse(format2_text({1, 8}));
  j["whole_classes"][0]["vertices"] = {{0, 0, 0}, {10, 0, 0}, {5, 5, 5}, {5, -5, 5}};
  j["whole_classes"][0]["warp_directions"] = {{j["whole_classes"][0]["warp_directions"][0][0]}, {}, {}, {}};
  EXPECT_THROW(cases::parse_scheme(j.dump(), "x.json"), InputError);
  // red-target-neighbours-warp reads leaf-lattice targets: not with scaled warps.
  j = nlohmann::json::parse(format2_text({1, 2}));
  j["variants"][0]["red-target-neighbours-warp"] = true;
  EXPECT_THROW(cases::parse_scheme(j.dump(), "x.json"), InputError);
}

// A warp along D with threshold (p/q)·α lands exactly where a warp along (p/q)·D with α
// lands: the enumerator scales the class by q and the warp by p.
TEST(SchemeFormat2, ScaledWarpLandsOnTheScaledSegment) {
  const auto s = cases::parse_scheme(format2_text({1, 2}), "x.json");
  const auto en = cases::enumerate_whole_cases(s, cases::row_spec(1), s.variants[0].rules);
  bool seen = false;
  for (const auto& c : en.cases) {
    if (c.v[0].kind != cases::PlacementKind::Zero) continue;
    seen = true;
    EXPECT_EQ(c.v[0].seg.P, (Vec3i{0, 0, 0}));
    EXPECT_EQ(c.v[0].seg.D, (Vec3i{-4, 0, 0}));  // 2·(1/2)·(−4,0,0)
    EXPECT_EQ(c.v[0].seg.lo, (cases::AlphaAffine{0, 0}));
    EXPECT_EQ(c.v[0].seg.hi, (cases::AlphaAffine{0, 1}));
    for (int k = 1; k < 4; ++k) EXPECT_EQ(c.v[k].seg.P, 2 * s.whole[0].v[k]) << k;  // the whole class scaled by 2
  }
  EXPECT_TRUE(seen);
  // Unscaled, the same file gives the class's own coordinates and the whole warp vector.
  const auto u = cases::parse_scheme(format2_text(nullptr), "x.json");
  for (const auto& c : cases::enumerate_whole_cases(u, cases::row_spec(1), u.variants[0].rules).cases) {
    if (c.v[0].kind == cases::PlacementKind::Zero) {
      EXPECT_EQ(c.v[0].seg.D, (Vec3i{-4, 0, 0}));
    }
    EXPECT_EQ(c.v[1].seg.P, u.whole[0].v[1]);
  }
}
