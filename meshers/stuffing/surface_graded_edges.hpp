// The edges of the surface-graded mesher's background grid (surface_graded_grid.hpp) as a
// lattice topology, the interface the cut-point step (cut_points.cpp) reads, so the grid's
// cut points come from the one implementation the other meshers run.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/stuffing/graded_point_index.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {

// The grid's edges as a lattice topology (the interface cut_points.cpp reads): per vertex its
// neighbours in id order, each edge once with an id and its owner (the smaller id) — the
// end a cut fraction is measured from.
class SurfaceGradedEdges {
 public:
  // vertices: doubled finest-lattice coordinates; tets: index quadruples; origin, h: the
  // finest lattice's (world = origin + (h/2)·p).
  SurfaceGradedEdges(std::vector<Vec3i> vertices, const std::vector<std::array<int32_t, 4>>& tets, const Vec3d& origin, double h);
  int64_t size() const { return int64_t(points_.size()); }
  int64_t edge_count() const { return edge_count_; }
  const Vec3i& coords(int64_t i) const { return points_[size_t(i)]; }
  double h() const { return h_; }
  Vec3d world(int64_t i) const {
    const Vec3i& p = points_[size_t(i)];
    return {origin_.x + 0.5 * h_ * double(p.x), origin_.y + 0.5 * h_ * double(p.y), origin_.z + 0.5 * h_ * double(p.z)};
  }
  int degree(int64_t i) const { return int(first_[size_t(i) + 1] - first_[size_t(i)]); }
  int64_t neighbor_at(int64_t i, int k) const { return to_[size_t(first_[size_t(i)] + k)]; }
  int64_t edge_at(int64_t i, int k, bool* owner) const {
    *owner = i < neighbor_at(i, k);
    return id_[size_t(first_[size_t(i)] + k)];
  }
  double length_at(int64_t i, int k) const;
  // The edge between i and j, or −1.
  int64_t edge_id(int64_t i, int64_t j) const;
  // Squared length (doubled units) of i's shortest edge.
  int64_t shortest2(int64_t i) const { return shortest2_[size_t(i)]; }
  // The vertex at p, or −1 (its index is built on the first call: only a lattice
  // configuration's warping order asks).
  int64_t lookup(const Vec3i& p) const;
  // The grid's order: vertex ids ascending (warping_order.hpp).
  template <class F>
  void for_each_in_order(F&& fn) const {
    for (int64_t i = 0; i < size(); ++i) fn(i);
  }

 private:
  std::vector<Vec3i> points_;
  std::vector<int64_t> first_{0};
  std::vector<int32_t> to_, id_;
  std::vector<int64_t> shortest2_;
  int64_t edge_count_ = 0;
  Vec3d origin_{};
  double h_ = 1;
  mutable PointIndex index_;  // lookup's, empty until asked
};

// Step 2 (§3.1.2) on the grid: a cut point on every edge with a + and a − endpoint
// (cut fractions from the edge's smaller-id end).
void compute_cut_points(PointState& s, const SurfaceGradedEdges& g, Evaluator& f, bool linear, double tolerance);

}  // namespace certimesh::stuffing
