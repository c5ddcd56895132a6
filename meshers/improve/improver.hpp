// Mesh improvement that keeps the proof (Klingner and Shewchuk 2007, "Aggressive
// Tetrahedral Mesh Improvement", adapted): passes of optimization-based smoothing and
// topological transformations (2-3, 3-2, 4-4 flips, edge removal, boundary flips, ...) on
// the tetrahedra whose biased dihedral quality (tet_quality.hpp) is below the goal, until
// the goal is reached or a pass gains nothing.
//
// Monotone: an operation is applied only if the worst quality of the tets it creates beats
// the worst of those it removes, every new tet is positively oriented by the exact
// predicate and within `limits` (the row's proven bounds) and within the mesh's dihedral
// extremes at the start of the pass; so neither the worst quality nor the minimum dihedral
// angle ever decreases, nor the maximum increase, from one pass to the next.
//
// Deterministic: the output is a function of the input and the options (not of the thread
// count, unless max_seconds stops it). Smoothing runs on independent sets of vertices in
// parallel; topological operations are proposed in parallel on a frozen mesh and
// committed one by one in a fixed order, skipping those an earlier commit made stale.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mesh/tet_mesh.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/improve/operation.hpp"
#include "meshers/improve/tet_quality.hpp"

namespace certimesh::improve {

struct ImproveOptions {
  // Target: every tet's biased quality at least this (degrees): every dihedral angle in
  // [goal, 180° − bias·goal] (tet_quality.hpp).
  double goal_deg = 30;
  double bias = kDefaultBias;
  double max_seconds = 0;  // 0: no time limit; else stop after the pass that exceeds it
  int max_passes = 60;
  int threads = 1;
  AngleBounds limits = kNoBounds;  // the proven bounds no new tet may leave
  // The zero-surface boundary vertices stay on; null: boundary vertices do not move.
  const CutFunction* surface = nullptr;
  double projection_tolerance = 0;  // bisection bracket width, world units (stuffing: tolerance·H)
  bool change_boundary = true;      // boundary flips allowed
  bool progress = false;            // a progress line on stderr
  // Tests: verify the whole complex after every topological operation (linear time each).
  bool check_each_operation = false;
};

// One pass's result, for the statistics and the monotonicity tests.
struct PassRecord {
  double worst_quality_deg;  // the minimum biased quality
  double min_dihedral_deg, max_dihedral_deg;
  int64_t below_goal;        // tets whose quality is below the goal
  int64_t tetrahedra;
  int64_t operations;        // applied in this pass
};

struct ImproveStats {
  int passes = 0;
  std::array<int64_t, kOpKinds> operations{};  // applied, by OpKind
  double seconds = 0;
  int64_t cut_function_evaluations = 0;
  double volume_change = 0;       // total, from boundary moves and flips
  std::string stopped;            // "goal", "no progress", "time limit", "pass limit", "empty"
  PassRecord before{}, after{};
  std::vector<PassRecord> history;  // after each pass
};

struct ImproveResult {
  TetMesh mesh;  // the input itself when nothing was applied
  ImproveStats stats;
};

// Throws InputError if the mesh is not a valid tet complex (inverted tets, a face with
// three tets, ...).
ImproveResult improve_mesh(const TetMesh& mesh, const ImproveOptions& options);

// {passes, operations{kind: count}, seconds, stopped, cut_function_evaluations,
//  volume_change, goal_deg, bias, worst_quality_deg{before, after}, history[...]}.
nlohmann::json improvement_to_json(const ImproveStats& s, const ImproveOptions& o);

}  // namespace certimesh::improve
