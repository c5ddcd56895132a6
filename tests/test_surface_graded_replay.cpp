// Issue 17, "the limiting cases named and replayed through the mesher": the witnesses of the
// committed surface-graded scheme as configurations of the surface-graded mesher
// (verifier/scheme_witness.hpp, `prove scheme --witness-dir`), meshed by `stuff
// --graded-surface --lattice-config` — the grid, class map, stencils, clamp and warping of a
// real mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cases/scheme.hpp"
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

// The row 9 proof run by the command, each of the six columns' witness written and replayed
// in it through the surface-graded mesher, then each file meshed by `stuff`. A realizable
// witness: the replayed angle equals the MPFR witness angle within 1e-6° (the realization
// pulls segment ends 1e-9 of their length inside, the mesher measures in double), and the
// mesh's extreme of that column lies between the proven bound and the witness angle (the
// witness tetrahedron is in the mesh, nothing beyond the bound is). An unrealizable one (the
// case model allows more than the mesher does) comes with its reason and the nearest
// realizable configuration, whose angles stay inside the bound. The dihedral columns, the
// scheme's headline, must replay.
TEST(SurfaceGradedReplay, RowNineWitnessesReplayThroughTheMesher) {
  const std::string dir = test_support::temp_path("scheme-witnesses"), proof = test_support::temp_path("scheme-proof.json");
  std::filesystem::remove_all(dir);
  const std::string scheme = std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/red-green-local-size-cut.json";
  const auto r = test_support::run_cli("prove scheme " + scheme + " --rows 9 --tolerance 1e-2 --threads 2 --witness-dir " + dir + " --json " + proof);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const nlohmann::json cols = read_json(proof)["rows"][0]["columns"];
  const char* names[6] = {"min_dihedral", "max_dihedral", "min_plane", "max_plane", "min_exposed_plane", "max_exposed_plane"};
  const char* quality[3] = {"dihedral_deg", "plane_deg", "exposed_plane_deg"};
  for (int c = 0; c < 6; ++c) {
    SCOPED_TRACE(names[c]);
    const auto& col = cols[names[c]];
    ASSERT_NE(col["attained_by"], "stuffed");  // row 9: every column is a cut green class's
    const double witness = col["witness"].get<double>(), bound = col["bound"].get<double>();
    const bool lower = c % 2 == 0;
    const std::string file = dir + "/row9-" + names[c] + ".json";
    const nlohmann::json w = read_json(file)["witness"];
    EXPECT_EQ(w["case"], col["case"]);
    const bool realized = !w.contains("not_realizable");
    if (c < 2) {
      EXPECT_TRUE(realized) << w.dump();
    }
    if (realized) {
      ASSERT_TRUE(col["replayed_angle"].is_number()) << col.dump();
      EXPECT_NEAR(col["replayed_angle"].get<double>(), witness, 1e-6);
      EXPECT_EQ(w["replayed_angle_deg"].get<double>(), col["replayed_angle"].get<double>());
    } else {
      EXPECT_FALSE(w["not_realizable"].get<std::string>().empty());
      ASSERT_TRUE(col["nearest_realizable_angle"].is_number()) << col.dump();
      const double near = col["nearest_realizable_angle"].get<double>();
      EXPECT_TRUE(lower ? near >= bound - 1e-9 : near <= bound + 1e-9) << near;
    }
    const std::string stats = test_support::temp_path("replay.json");
    const auto s = test_support::run_cli("stuff --graded-surface --lattice-config " + file + " --spacing 1 --alpha-row 9 --scheme " + scheme + " --json " + stats);
    ASSERT_EQ(s.code, 0) << s.out << s.err;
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
  std::filesystem::remove(file);
}

TEST(SurfaceGradedReplayInputs, RowsTheMesherDoesNotMeshAreNotRealized) {
  // The surface-graded mesher is single-sided with unordered warping: the scheme's ordered
  // (10) and double-sided (6) rows get a reason, not a configuration.
  const cases::Scheme s = cases::read_scheme(std::string(CERTIMESH_SOURCE_DIR) + "/cases/schemes/red-green-local-size-cut.json");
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
