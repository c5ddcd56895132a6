// Putting a boundary vertex back on the zero-surface of the cut function after it moved in
// the surface's tangent plane: along the vertex normal, to the sign change of f nearest the
// point, located the way isosurface stuffing locates its cut points (cut_points.cpp): the
// cut function's exact crossing() when it has one, else bisection until the bracket is at
// most `tolerance` wide, the point being the bracket's midpoint. So a projected vertex is
// as close to the surface as a stuffed one (within tolerance/2 of a sign change of f).
#pragma once
#include <cstdint>
#include <optional>

#include "meshers/domains/cut_function.hpp"

namespace certimesh::improve {

class SurfaceProjector {
 public:
  // tolerance: the bisection bracket width in world units (stuffing's tolerance · H).
  SurfaceProjector(const CutFunction& f, double tolerance) : f_(&f), tolerance_(tolerance) {}

  // The zero of f on the segment from p along ±n (n of unit length) no farther than
  // `reach`, on the side f's sign at p points to (inside, f > 0: outward along +n), found
  // among the nested brackets reach/4, reach/2, reach. Nothing if f has no sign change
  // there. Counts cut-function calls in *evaluations. Pure: safe on any thread.
  std::optional<Vec3d> project(const Vec3d& p, const Vec3d& n, double reach, int64_t* evaluations) const;

  const CutFunction& function() const { return *f_; }
  double tolerance() const { return tolerance_; }

 private:
  const CutFunction* f_;
  double tolerance_;
};

}  // namespace certimesh::improve
