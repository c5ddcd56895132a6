#include "meshers/domains/fast_winding_number.hpp"

#include <cmath>

#include "meshers/domains/evaluation_threads.hpp"

namespace certimesh {
namespace {

constexpr double kInv4Pi = 0.07957747154594767;  // 1 / (4π)
double norm(const Vec3d& v) { return std::sqrt(dot(v, v)); }

}  // namespace

double triangle_winding(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d x = a - p, y = b - p, z = c - p;
  const double lx = norm(x), ly = norm(y), lz = norm(z);
  const double num = triple(x, y, z);
  if (num == 0) return 0;  // p in the triangle's plane (or a zero-area triangle)
  const double den = lx * ly * lz + dot(x, y) * lz + dot(y, z) * lx + dot(z, x) * ly;
  return 2 * std::atan2(num, den) * kInv4Pi;
}

FastWindingNumber::FastWindingNumber(const TriangleBvh& bvh) : bvh_(&bvh) {
  const auto& nodes = bvh.nodes();
  exp_.resize(nodes.size());
  // Children come after their parent in the node array: accumulate bottom-up.
  std::vector<double> area(nodes.size(), 0.0);
  std::vector<Vec3d> weighted(nodes.size());
  for (int32_t i = int32_t(nodes.size()) - 1; i >= 0; --i) {
    const auto& nd = nodes[i];
    Expansion& e = exp_[i];
    e.dipole = {0, 0, 0};
    if (nd.leaf()) {
      for (int32_t k = nd.first; k < nd.first + nd.count; ++k) {
        const auto& c = bvh.corners(k);
        const Vec3d n2 = cross(c[1] - c[0], c[2] - c[0]);  // 2·area·n
        const double a = 0.5 * norm(n2);
        area[i] += a;
        weighted[i] = weighted[i] + (a / 3.0) * (c[0] + c[1] + c[2]);
        e.dipole = e.dipole + 0.5 * n2;
      }
    } else {
      const int32_t l = i + 1, r = nd.first;
      area[i] = area[l] + area[r];
      weighted[i] = weighted[l] + weighted[r];
      e.dipole = exp_[l].dipole + exp_[r].dipole;
    }
    e.centre = area[i] > 0 ? (1.0 / area[i]) * weighted[i] : 0.5 * (nd.lo + nd.hi);
    // The quadrupole and radius need every triangle of the node: gather them by the leaf
    // range (a subtree's leaves are contiguous in leaf order).
  }
  // Leaf-slot range of every node, then second moments and radii directly (the same sums
  // in the same order as over the corners, from each triangle's area vector and centroid
  // computed once; the largest squared distance's root is the largest distance).
  std::vector<int32_t> lo(nodes.size()), hi(nodes.size());
  for (int32_t i = int32_t(nodes.size()) - 1; i >= 0; --i) {
    if (nodes[i].leaf()) {
      lo[i] = nodes[i].first;
      hi[i] = nodes[i].first + nodes[i].count;
    } else {
      lo[i] = lo[i + 1];
      hi[i] = hi[nodes[i].first];
    }
  }
  const int32_t slots = int32_t(bvh.order().size());
  std::vector<Vec3d> area_normal(static_cast<size_t>(slots)), centroid(static_cast<size_t>(slots));
  for (int32_t k = 0; k < slots; ++k) {
    const auto& c = bvh.corners(k);
    area_normal[k] = 0.5 * cross(c[1] - c[0], c[2] - c[0]);
    centroid[k] = (1.0 / 3.0) * (c[0] + c[1] + c[2]);
  }
  parallel_chunks(int64_t(nodes.size()), evaluation_threads(), 64, [&](int64_t begin, int64_t end) {
    for (int64_t i = begin; i < end; ++i) {
      Expansion& e = exp_[size_t(i)];
      for (auto& row : e.quad) row[0] = row[1] = row[2] = 0;
      double r2 = 0;
      for (int32_t k = lo[i]; k < hi[i]; ++k) {
        const Vec3d& n = area_normal[k];
        const Vec3d d = centroid[k] - e.centre;
        for (int r = 0; r < 3; ++r)
          for (int s = 0; s < 3; ++s) e.quad[r][s] += n[r] * d[s];
        for (const Vec3d& v : bvh.corners(k)) {
          const Vec3d u = v - e.centre;
          const double q = dot(u, u);
          if (q > r2) r2 = q;
        }
      }
      e.radius = std::sqrt(r2);
    }
  });
}

double FastWindingNumber::approximate(const Vec3d& p, double beta) const {
  if (!bvh_ || bvh_->nodes().empty()) return 0;
  const auto& nodes = bvh_->nodes();
  double w = 0;
  int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int32_t i = stack[--top];
    const Expansion& e = exp_[i];
    const Vec3d r = e.centre - p;
    const double r2 = dot(r, r);
    if (r2 > beta * beta * e.radius * e.radius) {
      const double rl = std::sqrt(r2), inv3 = 1.0 / (r2 * rl), inv5 = inv3 / r2;
      // n·K(r) + Σ_ij M_ij ∂_j K_i(r), K(r) = r/|r|³, ∂_j K_i = δ_ij/|r|³ − 3 r_i r_j/|r|⁵.
      double t = dot(e.dipole, r) * inv3;
      double rmr = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) rmr += r[a] * e.quad[a][b] * r[b];
      t += (e.quad[0][0] + e.quad[1][1] + e.quad[2][2]) * inv3 - 3 * rmr * inv5;
      w += t * kInv4Pi;
      continue;
    }
    const auto& nd = nodes[i];
    if (nd.leaf()) {
      for (int32_t k = nd.first; k < nd.first + nd.count; ++k) {
        const auto& c = bvh_->corners(k);
        w += triangle_winding(p, c[0], c[1], c[2]);
      }
      continue;
    }
    stack[top++] = nd.first;
    stack[top++] = i + 1;
  }
  return w;
}

double FastWindingNumber::exact(const Vec3d& p) const {
  if (!bvh_) return 0;
  double w = 0;
  for (int32_t k = 0; k < int32_t(bvh_->order().size()); ++k) {
    const auto& c = bvh_->corners(k);
    w += triangle_winding(p, c[0], c[1], c[2]);
  }
  return w;
}

double FastWindingNumber::evaluate(const Vec3d& p) const {
  double w = approximate(p, 2.0);
  if (std::fabs(w - 0.5) >= 0.25) return w;
  w = approximate(p, 8.0);
  if (std::fabs(w - 0.5) >= 0.02) return w;
  // Within 0.02 of ½: on the "soap film" over a hole or on the surface itself. Small
  // surfaces are summed exactly; large ones at beta = 16 (error about 1/4 of beta 8's).
  return bvh_->order().size() <= kExactLimit ? exact(p) : approximate(p, 16.0);
}

}  // namespace certimesh
