// Issue 17, "the limiting cases named and replayed through the mesher": the witnesses of the
// committed surface-graded schemes (red-green and Kuhn) as configurations of the surface-graded mesher
// (verifier/scheme_witness.hpp, `prove scheme --witness-dir`), meshed by `stuff
// --graded-surface --lattice-config` — the grid, class map, stencils, clamp and warping of a
// real mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cases/scheme.hpp"
#include "cases/surface_patches.hpp"
#include "geometry/errors.hpp"
#include "meshers/domains/lattice_config.hpp"
#include "support_cli.hpp"
#include "verifier/scheme_witness.hpp"

namespace certimesh {
namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return nlohmann::json::parse(in);
}

// The proof run by `prove scheme SCHEME ROWS --witness-dir` (ROWS: one row, `--rows N` or
// `--alpha-long A --alpha-short B`), each of the six columns'
// witness written and replayed in it through the surface-graded mesher on the scheme's grid,
// then each file meshed by `stuff --graded-surface --grid GRID ALPHA`. A realizable witness: the
// replayed angle equals the MPFR witness angle within 1e-6° (the realization pulls segment
// ends 1e-9 of their length inside, the mesher measures in double), and the mesh's extreme of
// that column lies between the proven bound and the witness angle (the witness tetrahedron is
// in the mesh, nothing beyond the bound is). An unrealizable one (the case model allows more
// than the mesher does) comes with its reason and the nearest realizable configuration, whose
// angles stay inside the bound. The dihedral columns, the scheme's headline, must replay.
// Returns how many columns were realized.
int expect_witnesses_replay(const std::string& scheme_file, const std::string& rows, const std::string& alpha, const std::string& row, const std::string& grid) {
  const std::string dir = test_support::temp_path("scheme-witnesses-" + grid), proof = test_support::temp_path("scheme-proof-" + grid + ".json");
  std::filesystem::remove_all(dir);
  const std::string scheme = std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/" + scheme_file;
  const auto r = test_support::run_cli("prove scheme " + scheme + " " + rows + " --tolerance 1e-2 --threads 2 --witness-dir " + dir + " --json " + proof);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  if (r.code != 0) return 0;
  const nlohmann::json cols = read_json(proof)["rows"][0]["columns"];
  const char* names[6] = {"min_dihedral", "max_dihedral", "min_plane", "max_plane", "min_exposed_plane", "max_exposed_plane"};
  const char* quality[3] = {"dihedral_deg", "plane_deg", "exposed_plane_deg"};
  int realized_columns = 0;
  for (int c = 0; c < 6; ++c) {
    SCOPED_TRACE(names[c]);
    const auto& col = cols[names[c]];
    EXPECT_NE(col["attained_by"], "stuffed");  // every column is a cut or warped whole class's
    if (col["attained_by"] == "stuffed") continue;
    const double witness = col["witness"].get<double>(), bound = col["bound"].get<double>();
    const bool lower = c % 2 == 0;
    const std::string file = dir + "/" + row + "-" + names[c] + ".json";
    const nlohmann::json cfg = read_json(file);
    EXPECT_EQ(cfg["graded_surface"]["grid"], grid);
    const nlohmann::json& w = cfg["witness"];
    EXPECT_EQ(w["case"], col["case"]);
    EXPECT_NE(w["replay"].get<std::string>().find("--grid " + grid), std::string::npos) << w["replay"];
    const bool realized = !w.contains("not_realizable");
    realized_columns += realized;
    if (c < 2) {
      EXPECT_TRUE(realized) << w.dump();
    }
    if (realized) {
      EXPECT_TRUE(col["replayed_angle"].is_number()) << col.dump();
      if (!col["replayed_angle"].is_number()) continue;
      EXPECT_NEAR(col["replayed_angle"].get<double>(), witness, 1e-6);
      EXPECT_EQ(w["replayed_angle_deg"].get<double>(), col["replayed_angle"].get<double>());
    } else {
      EXPECT_FALSE(w["not_realizable"].get<std::string>().empty());
      EXPECT_TRUE(col["nearest_realizable_angle"].is_number()) << col.dump();
      if (!col["nearest_realizable_angle"].is_number()) continue;
      const double near = col["nearest_realizable_angle"].get<double>();
      EXPECT_TRUE(lower ? near >= bound - 1e-9 : near <= bound + 1e-9) << near;
    }
    const std::string stats = test_support::temp_path("replay.json");
    const auto s = test_support::run_cli("stuff --graded-surface --grid " + grid + " --lattice-config " + file + " --spacing 1 " + alpha + " --scheme " + scheme +
                                         " --json " + stats);
    EXPECT_EQ(s.code, 0) << s.out << s.err;
    if (s.code != 0) continue;
    EXPECT_NE(s.out.find(std::string("attains ") + names[c] + " "), std::string::npos) << s.out;
    const double m = read_json(stats)[quality[c / 2]][lower ? "min" : "max"].get<double>();
    EXPECT_TRUE(lower ? m >= bound - 1e-9 : m <= bound + 1e-9) << m;
    if (realized) {
      EXPECT_TRUE(lower ? m <= witness + 1e-6 : m >= witness - 1e-6) << m;
    }
    std::filesystem::remove(stats);
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove(proof);
  return realized_columns;
}

// The red-green scheme at row 9 on the red-green grid.
TEST(SurfaceGradedReplay, RowNineWitnessesReplayThroughTheMesher) { expect_witnesses_replay("surface-graded.json", "--rows 9", "--alpha-row 9", "row9", "red-green"); }

// The Kuhn scheme the Kuhn mesher uses, at the searched alpha where it proves >= 5 / <= 170
// degrees, on the Kuhn grid: its six limiting cases realized (the plane columns' warp toward a
// class vertex that warps later, by the configuration's warping order) and replayed.
TEST(SurfaceGradedReplay, KuhnSchemeWitnessesReplayThroughTheKuhnMesher) {
  const std::string alpha = "--alpha-long 0.33 --alpha-short 0.41";
  EXPECT_EQ(expect_witnesses_replay("kuhn-bisection-g3-s3-cut.json", alpha, alpha, "row0", "kuhn"), 6);
}

TEST(SurfaceGradedReplayInputs, GradedSurfaceConfigurationsParseAndAreRefusedElsewhere) {
  // A cut on a coarse edge (not a BCC edge) only on a graded surface.
  const std::string coarse = R"({"points": [[0,0,0,1], [4,0,0,-1]], "cuts": [[0,0,0,4,0,0,0.3]])";
  EXPECT_THROW(parse_lattice_config(coarse + "}", "x"), InputError);
  const LatticeConfig c = parse_lattice_config(coarse + R"(, "graded_surface": {"size_field": "const:1", "top_level": 1}})", "x");
  EXPECT_TRUE(c.on_graded_surface());
  EXPECT_EQ(parse_lattice_config(c.to_json(), "again").graded_surface.size_field, "const:1");
  EXPECT_THROW(parse_lattice_config(coarse + R"(, "graded_surface": {"size_field": "const:1"}})", "x"), InputError);
  EXPECT_THROW(parse_lattice_config(coarse + R"(, "graded_surface": {"size_field": "const:1", "top_level": 13}})", "x"), InputError);
  // The grid family: absent, red-green (every file written before it was recorded); written
  // and read back; any other value or key refused.
  using stuffing::GridFamily;
  EXPECT_EQ(c.graded_surface.grid, GridFamily::RedGreen);
  EXPECT_EQ(parse_lattice_config(c.to_json(), "again").graded_surface.grid, GridFamily::RedGreen);
  const LatticeConfig k = parse_lattice_config(coarse + R"(, "graded_surface": {"size_field": "const:1", "top_level": 1, "grid": "kuhn"}})", "x");
  EXPECT_EQ(k.graded_surface.grid, GridFamily::Kuhn);
  EXPECT_EQ(parse_lattice_config(k.to_json(), "again").graded_surface.grid, GridFamily::Kuhn);
  EXPECT_EQ(parse_lattice_config(coarse + R"(, "graded_surface": {"size_field": "const:1", "top_level": 1, "grid": "red-green"}})", "x").graded_surface.grid,
            GridFamily::RedGreen);
  for (const char* bad : {R"("grid": "octree")", R"("grid": 1)", R"("grids": "kuhn")"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_lattice_config(coarse + R"(, "graded_surface": {"size_field": "const:1", "top_level": 1, )" + bad + "}}", "x"), InputError);
  }
  // The CLI: a graded configuration needs --graded-surface and brings its own grid; a listed
  // cut off the grid's edges is refused.
  const std::string file = test_support::temp_path("graded-config.json");
  {
    std::ofstream(file) << R"({"points": [[0,0,0,1], [8,8,8,-1]], "cuts": [[0,0,0,8,8,8,0.5]], "graded_surface": {"size_field": "const:1", "top_level": 1}})";
  }
  const auto plain = test_support::run_cli("stuff --lattice-config " + file + " --spacing 1 -q");
  EXPECT_EQ(plain.code, 2);
  EXPECT_NE(plain.err.find("mesh it with --graded-surface"), std::string::npos) << plain.err;
  const auto sized = test_support::run_cli("stuff --graded-surface --lattice-config " + file + " --spacing 1 --size-field const:2 -q");
  EXPECT_EQ(sized.code, 2);
  EXPECT_NE(sized.err.find("come from the lattice configuration"), std::string::npos) << sized.err;
  const auto off = test_support::run_cli("stuff --graded-surface --lattice-config " + file + " --spacing 1 -q");
  EXPECT_EQ(off.code, 2);
  EXPECT_NE(off.err.find("not on an edge of the surface-graded grid"), std::string::npos) << off.err;
  // The configuration's grid is the one meshed on: a --grid that contradicts it is refused in
  // one line; one that agrees is no error (the same refusal as without it).
  const auto kuhn = test_support::run_cli("stuff --graded-surface --grid kuhn --lattice-config " + file + " --spacing 1 -q");
  EXPECT_EQ(kuhn.code, 2);
  EXPECT_NE(kuhn.err.find("--grid kuhn contradicts"), std::string::npos) << kuhn.err;
  EXPECT_EQ(std::count(kuhn.err.begin(), kuhn.err.end(), '\n'), 1) << kuhn.err;
  const auto agreed = test_support::run_cli("stuff --graded-surface --grid red-green --lattice-config " + file + " --spacing 1 -q");
  EXPECT_EQ(agreed.code, 2);
  EXPECT_NE(agreed.err.find("not on an edge of the surface-graded grid"), std::string::npos) << agreed.err;
  std::filesystem::remove(file);
}

TEST(SurfaceGradedReplayInputs, SchemesNameTheGridFamilyTheirWitnessesAreRealizedOn) {
  // "grid" in the scheme: the Kuhn schemes say kuhn, the red-green ones (no key) are red-green;
  // scheme_json writes it back (only when not red-green: those files read and write as before).
  const std::string dir = std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/";
  const cases::Scheme kuhn = cases::read_scheme(dir + "kuhn-bisection-g3-s3-cut.json");
  EXPECT_EQ(kuhn.grid, stuffing::GridFamily::Kuhn);
  EXPECT_EQ(cases::read_scheme(dir + "kuhn-bisection-cut.json").grid, stuffing::GridFamily::Kuhn);
  const cases::Scheme rg = cases::read_scheme(dir + "surface-graded.json");
  EXPECT_EQ(rg.grid, stuffing::GridFamily::RedGreen);
  EXPECT_EQ(cases::parse_scheme(cases::scheme_json(kuhn).dump(), "round trip").grid, stuffing::GridFamily::Kuhn);
  EXPECT_FALSE(cases::scheme_json(rg).contains("grid"));
  nlohmann::json bad = nlohmann::json::parse(cases::scheme_json(rg).dump());
  bad["grid"] = "octree";
  EXPECT_THROW(cases::parse_scheme(bad.dump(), "bad"), InputError);
}

TEST(SurfaceGradedReplayInputs, RowsTheMesherDoesNotMeshAreNotRealized) {
  // The surface-graded mesher is single-sided with unordered warping: the scheme's ordered
  // (10) and double-sided (6) rows get a reason, not a configuration.
  const cases::Scheme s = cases::read_scheme(std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/surface-graded.json");
  cases::TetCase c;
  c.class_tag = s.whole.back().tag;
  for (int row : {6, 10}) {
    const verifier::ClassRealization r = verifier::realize_class_witness(s, c, {}, cases::scheme_row_spec(s, row));
    EXPECT_NE(r.unrealizable.find(row == 10 ? "ordered" : "double-sided"), std::string::npos) << r.unrealizable;
    EXPECT_FALSE(r.nearest);
  }
}

}  // namespace
}  // namespace certimesh
