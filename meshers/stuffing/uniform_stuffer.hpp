// Uniform isosurface stuffing (thesis §3.1): BCC grid, cut points, warping, stencils.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mesh/tet_mesh.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/stencil_table.hpp"
#include "meshers/stuffing/stuffing_options.hpp"

namespace certimesh::stuffing {

// What the graded mesher (graded_stuffer.hpp) adds to the statistics. Kinds are indexed by
// BackgroundKind: BCC, bisected, quadrisected, half-pyramid.
struct GradedStats {
  int octree_depth = 0;                       // level of the roots (leaves are level 0)
  int64_t leaves = 0, octants = 0;
  int64_t crossing_cubes = 0;                 // leaves found by continuation over cubes
  int64_t continuation_added = 0;             // leaves the Continuation Condition added
  int64_t extra_octants = 0;                  // leaves added to protect half-pyramids
  int64_t balance_added = 0;                  // octants the Weak Balance Condition added
  int64_t max_level_added = 0;                // octants added to respect graded_max_level
  int64_t grading_added = 0;                  // octants added to respect graded_grading_rate
  int64_t background_vertices = 0;
  std::array<int64_t, 4> background_tets{};   // per kind
  std::array<int64_t, 4> output_tets{};       // per kind of the background tetrahedron it came from
  double seconds_octree = 0;                  // steps (a)–(e), part of seconds_cut_function
};

struct StuffingStats {
  std::string domain_search;           // "continuation" or "scan (...)"
  int64_t lattice_points = 0;          // |P|
  int64_t cut_function_evaluations = 0;
  int64_t cut_points = 0;              // before warping
  int64_t warped_positive = 0, warped_negative = 0;
  int64_t quadruple_zero_total = 0;    // BCC tetrahedra with four 0 vertices
  int64_t quadruple_zero_kept = 0;
  int64_t quadruple_zero_good = 0;     // positively oriented and within the bounds (detect)
  int64_t nonconforming_faces = 0;     // faces with more than two owners (must be 0)
  double seconds_cut_function = 0;     // domain search + cut points: dominated by f
  double seconds_meshing = 0;          // warping + stencils + boundary
  std::optional<double> cpu_seconds_meshing;  // the meshing phase's process CPU time (every thread; process_cpu_clock.hpp), where the mesher measures it
  double seconds_total = 0;
  std::string stencil_fingerprint;
  std::vector<std::string> notes;      // advice (e.g. detect: lattice too coarse)
  std::optional<GradedStats> graded;   // set by stuff_graded
};

struct StuffingResult {
  TetMesh mesh;
  StuffingStats stats;
};

// Meshes {f ≥ 0} (and with double_sided its complement in the box). Throws InputError on
// bad options, NaN values, or a grid that would not fit in memory.
StuffingResult stuff_uniform(const CutFunction& f, const StuffingOptions& options,
                             const StencilTable& table = StencilTable::standard());

}  // namespace certimesh::stuffing
