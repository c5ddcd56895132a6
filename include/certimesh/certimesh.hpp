// certimesh's public C++ API: isosurface stuffing (uniform or graded) of a built-in shape, a
// triangle surface, a 3-D image or a cut function of your own; the quality of a mesh; the
// computer-assisted proof of Table 3.2. What the `certimesh` command line does, from code:
// the same options, the same statistics (as the JSON the CLI writes), the same messages.
//
//   find_package(certimesh CONFIG REQUIRED)
//   target_link_libraries(app PRIVATE certimesh::certimesh)
//
// Only the standard library appears here; the implementation (api/) is a thin facade over
// the library's internals, which are not installed as API.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace certimesh {

// Bad usage or bad input: an unknown shape, an out-of-range option, an unreadable file, NaN
// from a cut function. what() is the one line the CLI prints before exiting with code 2.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Point = std::array<double, 3>;

// A tetrahedral mesh. Tetrahedra are positively oriented; boundary triangles are
// counter-clockwise seen from outside.
struct Mesh {
  std::vector<Point> points;
  std::vector<std::array<int32_t, 4>> tets;      // indices into points
  std::vector<std::array<int32_t, 3>> boundary;  // the boundary of region 1
  std::vector<int8_t> regions;                   // per tet (1 inside, 2 outside); empty: all 1
  // The statistics `certimesh stuff --json` writes (quality, options, timings, Table 3.2's
  // published bounds for a row): a JSON object as text. Empty for a mesh read from a file.
  std::string stats_json;
};

// A cut function of your own, evaluated in batches: positive inside, negative outside.
struct BatchFunction {
  // values(xyz, n, out) sets out[k] = f(xyz[3k], xyz[3k+1], xyz[3k+2]) for k < n. It must be
  // a function of the point (the same point always gives the same value). It is called on
  // batches of lattice points and of bisection midpoints, from up to StuffOptions::threads
  // threads at once; an exception it throws stops the mesher and propagates from stuff().
  std::function<void(const double* xyz, size_t n, double* out)> values;
  Point lo{-1, -1, -1}, hi{1, 1, 1};  // f < 0 outside this box (required)
  // Points inside, at least one per connected component: the mesher grows the domain from
  // them (continuation). Empty: it scans the whole box.
  std::vector<Point> seeds;
  std::string name = "sdf";  // describes the function in the statistics and in messages
  size_t batch = 1 << 16;    // batch size it prefers (only timing depends on it)
};

// The options of `certimesh stuff` (README), by the same names. Exactly one of shape,
// surface, image (or a BatchFunction given to stuff()) says what to mesh.
struct StuffOptions {
  std::string shape;      // a shape expression: "sphere", "torus(1,0.4)", "union(...)" ...
  std::string surface;    // a triangle surface file (.off .obj .stl .ply)
  std::string image;      // a 3-D image (.nrrd .nhdr .mha .mhd), with iso or label
  std::optional<double> iso;
  std::optional<int64_t> label;
  bool invert = false;
  std::optional<double> spacing;       // H; default 0.1
  std::optional<double> cells_across;  // H = bounding-box diagonal / N (instead of spacing)
  int alpha_row = 0;                   // Table 3.1 row 1-13 or certimesh's row 14 (0: row 3, or the custom α)
  std::optional<double> alpha_long, alpha_short;
  bool ordered_warping = false;
  std::string cut = "bisection";       // or "linear"
  double tolerance = 1e-12;            // bisection tolerance, a fraction of H
  std::string search = "continuation"; // or "scan"
  std::string quadruple_zero = "discard";  // heuristic, keep, detect
  std::vector<double> qz_bounds;       // six numbers, for the heuristic with custom α
  bool graded = false;                 // graded interior (§3.5)
  std::string extra_octants = "diagonal";  // graded: thesis, none
  int max_level = -1;                  // graded: the coarsest octant level N >= 1 (-1: no limit)
  int grading_rate = -1;               // graded: layers per octant size N in 1..64 (-1: as fast as Weak Balance allows)
  bool double_sided = false;
  std::vector<double> box;             // X0,Y0,Z0,X1,Y1,Z1
  std::vector<double> origin;          // X,Y,Z
  int threads = 0;                     // threads for cut-function evaluations (0: all cores)
  // Improvement after stuffing (smoothing, flips), keeping the row's proven bounds
  // (`stuff --improve`): single-sided meshes only.
  bool improve = false;
  double improve_goal = 30;            // degrees: every dihedral angle in [goal, improve_max]
  std::optional<double> improve_max;   // degrees; default 180 - (32/15) goal: 116 at goal 30
  double improve_seconds = 0;          // stop after the pass that exceeds this (0: no limit)
};

// Isosurface stuffing of options.shape / surface / image (shape "torus" if none is given).
// Throws Error with the CLI's message on bad input; no mesh is returned then.
Mesh stuff(const StuffOptions& options);
// Isosurface stuffing of a batch cut function (options.shape, surface and image must be
// empty). The mesh is identical to the one a C++ CutFunction with the same values gives.
Mesh stuff(const BatchFunction& f, const StuffOptions& options);

// The quality statistics `certimesh quality --json` writes, as JSON text. A mesh without
// boundary triangles gets the boundary its tetrahedra imply. Throws Error on an index out of
// range.
std::string quality(const Mesh& mesh);

// Writes the mesh; the extension says the format: .vtu .mesh .msh .node .ele (volume) or
// .obj .stl .off (the boundary). Throws Error on an unknown extension or unwritable path.
void write(const Mesh& mesh, const std::string& path);
// Reads a volume mesh (.vtu .mesh .msh .node .ele) or a surface's boundary.
Mesh read(const std::string& path);

struct ProveOptions {
  std::vector<int> rows;         // Table 3.1 rows 1-13 and certimesh's row 14; empty: all
  double tolerance_deg = 1e-4;   // each bound within this of an attained angle
  std::string arith = "double";  // or "mpfr"
  int precision = 128;           // MPFR bits
  int threads = 0;               // 0: all cores
};
// The proof of Table 3.2 (`certimesh prove table-3.2 --json`): the report as JSON text, with
// each row's proven bounds, witnesses, safety and whether they match the thesis.
std::string prove_table_3_2(const ProveOptions& options);

// The library's version, e.g. "0.1.0".
std::string version();

}  // namespace certimesh
