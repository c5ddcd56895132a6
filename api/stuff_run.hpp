// One `stuff` run, shared by the CLI (app/cmd_stuff.cpp) and the public API (api/certimesh.cpp):
// the public StuffOptions resolved into the mesher's options and a cut function, the mesh,
// its quality and the statistics JSON. One source for the options' checks and messages and
// for the statistics, so the command line and the library cannot drift apart.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "certimesh/certimesh.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"

namespace certimesh::api {

// The mesher's options of `a` (α row or custom α, cut, search, quadruple-zero rule, graded
// octants, box, origin; the spacing as given, default 0.1). Throws InputError with the CLI's
// message on a bad value or combination.
stuffing::StuffingOptions stuffing_options(const StuffOptions& a);

// The cut function `a` names: its surface, its image (with iso or label), or its shape
// expression ("torus" when none is given). Throws InputError on a bad name or file.
CutFunctionPtr cut_function(const StuffOptions& a);

struct StuffRun {
  stuffing::StuffingOptions options;  // as meshed (the spacing resolved)
  stuffing::StuffingResult result;
  MeshQuality quality;
  nlohmann::json stats;  // what `certimesh stuff --json` writes
  // The row's bounds (graded: the proven graded bounds) hold on the mesh; true without a row.
  bool within_bounds = true;
  std::string improvement_line;  // the terminal table's improvement line (a.improve only)
};

// The evaluation threads from a.threads (0: all cores). Called before the cut function is
// built: a triangle surface's construction uses them too.
void use_threads(const StuffOptions& a);

// o with the spacing from a.cells_across when given (bounding-box diagonal / N; a.spacing
// must then be absent), else o itself. InputError on a bad value.
stuffing::StuffingOptions resolve_spacing(const CutFunction& f, stuffing::StuffingOptions o, const StuffOptions& a);

// Meshes f with options o: the spacing from a.cells_across when given (a.spacing must then
// be absent), uniform or graded by a.graded, improved when a.improve (bounds kept); then
// quality and statistics. The threads are use_threads(a)'s. Throws InputError on bad input
// (nothing is returned then).
StuffRun run_stuff(const CutFunction& f, stuffing::StuffingOptions o, const StuffOptions& a);

}  // namespace certimesh::api
