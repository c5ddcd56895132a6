#include "meshers/improve/insertion.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/tet_measures.hpp"
#include "meshers/improve/smoothing.hpp"

namespace certimesh::improve {
namespace {

constexpr size_t kMaxCavity = 24;
constexpr int kGrowRounds = 3;

// The cavity's outer faces as (tet, local index of the vertex the new point replaces).
void outer_faces(const TetComplex& c, const std::vector<int32_t>& cavity, std::vector<std::array<int32_t, 2>>& out) {
  out.clear();
  for (int32_t t : cavity)
    for (int i = 0; i < 4; ++i) {
      const int32_t n = c.neighbor(t, i);
      if (n == kNone || std::find(cavity.begin(), cavity.end(), n) == cavity.end()) out.push_back({t, i});
    }
}

}  // namespace

bool propose_insertion(const TetComplex& c, int32_t t, const OpSettings& s, Operation& op) {
  std::vector<int32_t> cavity{t};
  const auto p0 = c.corners(t);
  Vec3d x = 0.25 * (p0[0] + p0[1] + p0[2] + p0[3]);
  double old_worst = tet_quality(p0, s.bias);
  std::vector<std::array<int32_t, 2>> faces;
  std::vector<std::array<Vec3d, 4>> corners;
  std::vector<int> local;
  // Grow across every face whose new tet would not beat the cavity's worst, then move the
  // point to its star's optimum; repeat with the moved point.
  for (int round = 0; round < kGrowRounds; ++round) {
    outer_faces(c, cavity, faces);
    std::vector<int32_t> add;
    for (const auto& f : faces) {
      auto q = c.corners(f[0]);
      q[size_t(f[1])] = x;
      const int32_t n = c.neighbor(f[0], f[1]);
      if (n != kNone && !(tet_quality(q, s.bias) > old_worst + s.min_gain)) add.push_back(n);
    }
    std::sort(add.begin(), add.end());
    add.erase(std::unique(add.begin(), add.end()), add.end());
    if (cavity.size() + add.size() > kMaxCavity) return false;
    for (int32_t n : add) {
      if (std::find(cavity.begin(), cavity.end(), n) != cavity.end()) continue;
      cavity.push_back(n);
      old_worst = std::min(old_worst, tet_quality(c.corners(n), s.bias));
    }
    outer_faces(c, cavity, faces);
    corners.clear();
    local.clear();
    for (const auto& f : faces) {
      corners.push_back(c.corners(f[0]));
      local.push_back(f[1]);
    }
    optimize_point(corners, local, x, s.bias, 24);
    if (add.empty()) break;
  }
  // The proposal: every new tet (x, face) better than the cavity's worst and admissible.
  double worst = INFINITY;
  std::vector<Tet> tets;
  for (const auto& f : faces) {
    auto q = c.corners(f[0]);
    q[size_t(f[1])] = x;
    const double quality = tet_quality(q, s.bias);
    if (!(quality > old_worst + s.min_gain)) return false;
    // Only the face the new tet keeps from the old one can be a boundary face.
    if (!admissible(q, c.boundary_face(f[0], f[1]) ? 1u << f[1] : 0u, s.limits)) return false;
    Tet T = c.tet(f[0]);
    T[size_t(f[1])] = kNewVertex;
    tets.push_back(T);
    worst = std::min(worst, quality);
  }
  op = Operation{};
  op.kind = OpKind::Insertion;
  std::sort(cavity.begin(), cavity.end());
  op.old_tets = cavity;
  stamp(c, op);
  op.new_tets = tets;
  op.old_worst = old_worst;
  op.new_worst = worst;
  op.point = x;
  return true;
}

}  // namespace certimesh::improve
