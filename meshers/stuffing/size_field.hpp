// Sizing fields of the surface-graded mesher (issue 17): h(x) > 0, the black-edge length (world
// units) the background tetrahedra near x should not exceed. The mesher red-refines a
// background tetrahedron while its black edge is longer than h at all of its vertices
// (surface_graded_grid.hpp); h below the finest spacing H means "finest".
//
// `--size-field EXPR|FILE` (a FILE holds one EXPR):
//   const:H                        h = H
//   point:X,Y,Z:H0:G               h = H0 + G·|x − (X,Y,Z)|         (fine at a point)
//   plane:NX,NY,NZ,D:H0:G          h = H0 + G·|n·x − D| / |n|       (fine at a plane)
//   shell:X,Y,Z,R:H0:G             h = H0 + G·| |x − (X,Y,Z)| − R |  (fine on a sphere)
// H0 > 0, G ≥ 0. Without --size-field: curvature_size_field (below).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/domains/cut_function.hpp"

namespace certimesh::stuffing {

class SizeField {
 public:
  virtual ~SizeField() = default;
  virtual double at(const Vec3d& x) const = 0;
  virtual std::string describe() const = 0;
};

// EXPR, or the name of a file holding one; InputError (one line) on anything else.
std::unique_ptr<SizeField> parse_size_field(const std::string& expr_or_file);

// The sizing derived from the surface when no field is given: h(x) = c / |κ(x)|, clamped
// to [h_min, h_max], where κ(x) = div(∇f/|∇f|) at x is the mean curvature (sum of the
// principal curvatures) of f's level set through x, by central differences of step `step`
// (world units); c = 1 gives, on a sphere of radius R, h = R/2. Where ∇f vanishes or κ
// does, h = h_max. Cheap to evaluate, independent of the mesh; on a sphere it is constant
// on the surface (no grading there, by design of a curvature sizing).
std::unique_ptr<SizeField> curvature_size_field(const CutFunction& f, double c, double h_min, double h_max, double step);

// h remembered at every point it was asked at (bit-exact coordinates), so the grid, which
// asks at a vertex once per tetrahedron there and again in every retry and pinch round
// (nested lattices: the same doubles), evaluates an expensive field (the curvature one: 36
// evaluations of f) once per point. Values are h's, bit for bit. `h` must outlive it; not
// for concurrent use.
std::unique_ptr<SizeField> memoized_size_field(const SizeField& h);

// The sizing of a pinch round (the surface-graded stuffer's repair of a boundary that
// pinches, surface_graded_stuffer.hpp): inside a ball, h' = its spacing (the smallest of
// the balls holding x); elsewhere h' = max(h, finest), so the grid at a finer spacing
// refines nowhere below `finest` but in the balls, and above it exactly as h does there.
// The spacing in a ball is not min(h, spacing): the pinch says the feature is thinner than
// the grid whatever h says, and h below the spacing would only refine an earlier ball
// further without a pinch asking for it. `h` must outlive the field.
struct PinchBall {
  Vec3d centre;
  double radius = 0;
  double spacing = 0;
};
std::unique_ptr<SizeField> pinch_size_field(const SizeField& h, double finest, std::vector<PinchBall> balls);

}  // namespace certimesh::stuffing
