// The improvement step shared by `stuff --improve` and `improve MESH`: the bounds a row
// proves, running the improver, and the JSON block that reports it.
#pragma once
#include <limits>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "mesh/mesh_quality.hpp"
#include "mesh/tet_mesh.hpp"
#include "meshers/improve/improver.hpp"
#include "meshers/stuffing/alpha_table.hpp"

namespace certimesh::app {

// The mesh's angle extremes within b (NaN bounds do not bind; exposed plane angles only
// when it has a boundary): what --check-bounds tests.
bool within_bounds(const MeshQuality& q, const stuffing::AngleBounds& b);

// The --improve-goal / --improve-max / --improve-seconds values (CLI-level defaults live
// here). The goal is every dihedral angle in [goal, max]; max defaults to 180 − (32/15)·goal
// (116° at goal 30°) and sets the quality's bias to (180 − max) / goal.
struct ImproveArgs {
  double goal = 30;
  double max = std::numeric_limits<double>::quiet_NaN();
  double seconds = 0;
};

struct ImproveRun {
  TetMesh mesh;
  improve::ImproveStats stats;
  MeshQuality before, after;
  // The largest |f| over the boundary vertices (NaN without a domain): a stuffed mesh's cut
  // points and a projected vertex are both bisected to the same tolerance, so `after` stays
  // of the order of `before`.
  double boundary_max_abs_f_before = std::numeric_limits<double>::quiet_NaN();
  double boundary_max_abs_f_after = std::numeric_limits<double>::quiet_NaN();
};

// Improves `mesh` (whose quality is `before`) against `limits`, boundary vertices kept on f's
// zero-surface with bisection width `tolerance` (world units). Progress on a terminal only.
ImproveRun run_improvement(const TetMesh& mesh, const MeshQuality& before, const CutFunction* f, double tolerance,
                           const stuffing::AngleBounds& limits, const ImproveArgs& a, int threads);

// improvement{passes, operations{...}, seconds, stopped, ..., before{angles, histogram},
// after{...}, boundary_max_abs_cut_value{before, after}}.
nlohmann::json improvement_json(const ImproveRun& r, const ImproveArgs& a);

// One line for the terminal table.
std::string improvement_line(const ImproveRun& r);

}  // namespace certimesh::app
