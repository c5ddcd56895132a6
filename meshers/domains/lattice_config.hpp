// A lattice configuration: a cut function given by its values at BCC lattice points and its
// zero crossings on grid edges — the format in which certimesh writes proof witnesses, so
// that anyone can replay a bound through the mesher (`certimesh stuff --lattice-config`).
//
//   {"points": [[i,j,k,value], ...], "cuts": [[i1,j1,k1,i2,j2,k2,t], ...], "order": [[i,j,k], ...]}
//
// Lattice points in doubled integer coordinates (world = origin + (h/2)(i,j,k)); points not
// listed have value −1. A cut lies at fraction t ∈ (0,1) from the first point toward the
// second on that grid edge; a sign-changing edge with no listed cut is cut by linear
// interpolation. `order` (optional) lists points to consider first when warping.
//
// Optional "graded_surface": {"size_field": EXPR, "top_level": N, "grid": "red-green" | "kuhn"}
// — the configuration lives on the surface-graded mesher's grid of that family (`stuff
// --graded-surface`, issue 17; "grid" absent: red-green, the only family before it was
// recorded) built by that sizing field and top level, not on the uniform BCC grid: a cut may then lie on any edge of
// that grid (two distinct lattice points, e.g. a coarse edge); the mesher refuses a listed cut
// that is not one of its grid's edges. Scheme witnesses are written this way
// (`prove scheme --witness-dir`).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/grid_family.hpp"

namespace certimesh {

struct LatticeConfig {
  std::map<std::array<int64_t, 3>, double> values;
  // Keyed by the edge's endpoints in ascending order; t measured from the first.
  std::map<std::pair<std::array<int64_t, 3>, std::array<int64_t, 3>>, double> cuts;
  std::vector<Vec3i> order;
  // The surface-graded mesher's grid the configuration lives on (empty size_field: the BCC grid).
  struct GradedSurface {
    std::string size_field;
    int top_level = 0;
    stuffing::GridFamily grid = stuffing::GridFamily::RedGreen;
  };
  GradedSurface graded_surface;
  bool on_graded_surface() const { return !graded_surface.size_field.empty(); }

  void set_cut(const Vec3i& a, const Vec3i& b, double t_from_a);
  std::string to_json() const;
};

// Parses and validates (lattice points, grid edges — any two distinct lattice points on a
// graded surface —, finite values, t ∈ (0,1), no edge twice); throws InputError("FILE: ...") on any problem.
LatticeConfig parse_lattice_config(const std::string& json_text, const std::string& where);
LatticeConfig read_lattice_config(const std::string& path);

// The cut function of a configuration on a grid of spacing h with origin 0. value() is −1
// off the listed lattice points; crossing() gives the listed (or interpolated) cuts.
CutFunctionPtr make_lattice_config_function(const LatticeConfig& config, double h);

}  // namespace certimesh
