// A triangle surface (OBJ, STL, OFF, PLY, or a tet mesh's boundary) as a cut function.
//
// The sign is the generalized winding number w (inside where w ≥ ½; robust to
// self-intersections, small holes and non-manifold pieces), evaluated fast by the
// hierarchy of fast_winding_number.hpp; the value is ± the unsigned distance to the
// surface (closest point through a BVH), so linear cut points work too. Meshers that need
// only the sign call sign()/sign_along(), which skip the distance (see sign()). On construction
// the surface is cleaned: exactly coincident vertices are merged, zero-area triangles are
// dropped, orientation is made consistent across manifold edges (a breadth-first walk per
// component, keeping the majority's orientation) and a globally inverted surface (negative
// enclosed volume) is flipped. What was repaired is in report() and describe().
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "meshers/domains/cut_function.hpp"
#include "meshers/domains/fast_winding_number.hpp"
#include "meshers/domains/triangle_bvh.hpp"

namespace certimesh {

struct TriangleSurfaceReport {
  int64_t input_triangles = 0;
  int64_t merged_vertices = 0;         // coincident vertices merged into one
  int64_t degenerate_dropped = 0;      // zero-area triangles (repeated or collinear corners)
  int64_t reoriented = 0;              // triangles flipped to agree with their neighbours
  int64_t orientation_conflicts = 0;   // manifold edges still inconsistent (non-orientable)
  int64_t boundary_edges = 0;          // edges with one triangle (holes)
  int64_t nonmanifold_edges = 0;       // edges with three or more triangles
  int64_t components = 0;              // connected through manifold edges
  bool inverted = false;               // the whole surface was flipped (negative volume)
  bool closed = false;                 // every edge in two consistently oriented triangles
  double volume = 0;                   // enclosed (signed) volume after the repairs
};

class TriangleSurface final : public CutFunction {
 public:
  // Throws InputError("<name>: ...") on a surface without a triangle of positive area or
  // with non-finite coordinates.
  TriangleSurface(std::vector<Vec3d> vertices, std::vector<std::array<int32_t, 3>> triangles, std::string name);

  double value(const Vec3d& p) const override;
  // value(p)'s sign without the distance. Zero exactly where value(p) is (the closest point
  // is computed only where p is not clearly off the surface); otherwise, on a closed
  // surface, the integer nearest to w minus ½ (w is an integer off a closed surface), on an
  // open one ±1.
  double sign(const Vec3d& p) const override;
  // Closed surfaces: w(b) = w(a) + the signed count of the segment's crossings, where the
  // BVH certifies them exactly (TriangleBvh::certified_crossings) and a and b are clear of
  // the surface; nullopt elsewhere, on open surfaces (w is not constant off them), and from a
  // point on the surface (sign_a = 0). Wherever the hierarchical w(b) is within ½ of the
  // integer it approximates — its escalation keeps it far closer — this is sign(b) exactly.
  std::optional<double> sign_along(const Vec3d& a, double sign_a, const Vec3d& b) const override;
  bool has_sign_along() const override { return true; }
  Box3 bounds() const override;
  std::vector<Vec3d> seeds() const override { return seeds_; }
  std::optional<double> crossing(const Vec3d& a, const Vec3d& b) const override;
  std::string describe() const override;

  double winding_number(const Vec3d& p) const { return wn_.evaluate(p); }
  double unsigned_distance(const Vec3d& p) const;
  // The surface's own bounding box (bounds() pads it).
  const Box3& box() const { return box_; }
  const TriangleSurfaceReport& report() const { return report_; }
  const std::vector<Vec3d>& vertices() const { return vertices_; }
  // After the repairs: the triangles the function uses, outward oriented where possible.
  const std::vector<std::array<int32_t, 3>>& triangles() const { return triangles_; }
  const TriangleBvh& bvh() const { return bvh_; }
  const FastWindingNumber& winding() const { return wn_; }

 private:
  void clean_and_orient();
  void find_seeds();
  std::optional<double> film_crossing(const Vec3d& a, const Vec3d& b) const;

  std::string name_;
  std::vector<Vec3d> vertices_;
  std::vector<std::array<int32_t, 3>> triangles_;
  TriangleSurfaceReport report_;
  Box3 box_;
  TriangleBvh bvh_;
  FastWindingNumber wn_;
  std::vector<Vec3d> seeds_;
  std::vector<int32_t> component_;  // per triangle, its component through manifold edges
};

// Reads a surface with read_mesh (any format it knows; a tet mesh gives its boundary) and
// makes the cut function. Errors are InputErrors naming the file.
CutFunctionPtr load_triangle_surface(const std::string& path);

}  // namespace certimesh
