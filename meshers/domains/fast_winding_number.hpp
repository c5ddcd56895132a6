// The generalized winding number of a triangle surface (Jacobson et al. 2013), fast by the
// hierarchy of Barill et al. 2018 ("Fast winding numbers for soups and clouds"): far from a
// BVH node its triangles are replaced by the dipole term and its first-order correction
// (Barill's "order 2") about their area-weighted centre; near it, every triangle's solid angle is summed
// exactly (Van Oosterom–Strackee). The winding number is 1 inside a closed, outward
// oriented surface, 0 outside, and degrades gracefully on holes and self-intersections.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/domains/triangle_bvh.hpp"

namespace certimesh {

// Signed solid angle of triangle (a, b, c) seen from p, divided by 4π: positive when p is
// behind the triangle (against its normal (b−a)×(c−a)). Zero-area triangles give 0.
double triangle_winding(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c);

class FastWindingNumber {
 public:
  FastWindingNumber() = default;
  // `bvh` must outlive this object and be built over the same triangles.
  explicit FastWindingNumber(const TriangleBvh& bvh);

  // The hierarchical approximation: a node is expanded when p is farther than beta times
  // its radius from its centre (beta = 2 in the paper; larger is more accurate).
  double approximate(const Vec3d& p, double beta) const;
  // The exact sum over every triangle (O(n): for tests and for the last fallback).
  double exact(const Vec3d& p) const;
  // What the cut function uses: the approximation at beta = 2 when it is at least 0.25 from
  // ½; else at beta = 8 when at least 0.02 from ½; else (on the surface, or on the spanning
  // "film" where a hole makes w continuous) the exact sum for up to kExactLimit triangles,
  // beta = 16 beyond. The expansion is first order in the node's extent (error O((R/r)²)
  // per node; measured on bumpy spheres: at most 0.04 at beta = 2, 0.0013 at beta = 8), so
  // the margins are six to fifteen times the largest error seen.
  double evaluate(const Vec3d& p) const;
  static constexpr std::size_t kExactLimit = 2048;

 private:
  struct Expansion {
    Vec3d centre;        // area-weighted centroid
    Vec3d dipole;        // Σ a_t n_t (n_t unit normal)
    double quad[3][3];   // Σ a_t n_t (c_t − centre)ᵀ
    double radius;       // max distance from centre to a corner
  };
  const TriangleBvh* bvh_ = nullptr;
  std::vector<Expansion> exp_;
};

}  // namespace certimesh
