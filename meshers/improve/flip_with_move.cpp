#include "meshers/improve/flip_with_move.hpp"

#include <algorithm>
#include <cmath>

#include "meshers/improve/smoothing.hpp"

namespace certimesh::improve {
namespace {

constexpr int kMoveIterations = 16;  // as smoothing's

int local_of(const Tet& T, int32_t v) {
  for (int i = 0; i < 4; ++i)
    if (T[size_t(i)] == v) return i;
  return -1;
}

}  // namespace

OpSettings raw_settings(const OpSettings& s) {
  OpSettings r = s;
  r.min_gain = -INFINITY;
  r.limits = kNoBounds;
  return r;
}

bool propose_flip_with_move(const TetComplex& c, const Operation& flip, const OpSettings& s, Operation& op) {
  if (flip.boundary_changes || flip.kind == OpKind::Insertion || flip.moved != kNone) return false;
  std::vector<int32_t> removed = flip.old_tets;
  std::sort(removed.begin(), removed.end());
  std::vector<int32_t> movable;
  for (const Tet& T : flip.new_tets)
    for (int32_t v : T)
      if (!c.on_boundary(v)) movable.push_back(v);
  std::sort(movable.begin(), movable.end());
  movable.erase(std::unique(movable.begin(), movable.end()), movable.end());

  double flip_old_worst = INFINITY;
  for (int32_t t : flip.old_tets) flip_old_worst = std::min(flip_old_worst, tet_quality(c.corners(t), s.bias));
  bool found = false;
  std::vector<int32_t> star, kept;
  std::vector<std::array<Vec3d, 4>> corners;
  std::vector<int> local;
  for (int32_t w : movable) {
    // w's star after the flip: its tets outside the cavity, and the new tets with w.
    c.star(w, star);
    kept.clear();
    for (int32_t t : star)
      if (!std::binary_search(removed.begin(), removed.end(), t)) kept.push_back(t);
    corners.clear();
    local.clear();
    double old_worst = flip_old_worst;
    for (int32_t t : kept) {
      corners.push_back(c.corners(t));
      local.push_back(c.local_index(t, w));
      old_worst = std::min(old_worst, tet_quality(corners.back(), s.bias));
    }
    // The new tets without w do not move: if one of them does not beat the old worst, no
    // position of w can (and the climb, the cost of this operation, is skipped).
    bool hopeless = false;
    for (const Tet& T : flip.new_tets) {
      const std::array<Vec3d, 4> p{c.position(T[0]), c.position(T[1]), c.position(T[2]), c.position(T[3])};
      const int i = local_of(T, w);
      if (i < 0) {
        hopeless = hopeless || !(tet_quality(p, s.bias) > old_worst + s.min_gain);
        continue;
      }
      corners.push_back(p);
      local.push_back(i);
    }
    if (hopeless) continue;
    Vec3d x = c.position(w);
    optimize_point(corners, local, x, s.bias, kMoveIterations);
    // The whole change: every new tet (w at x) against everything removed.
    std::vector<Tet> new_tets = flip.new_tets;
    for (int32_t t : kept) new_tets.push_back(c.tet(t));
    std::vector<int32_t> old_tets = flip.old_tets;
    old_tets.insert(old_tets.end(), kept.begin(), kept.end());
    const auto at = [&](const Tet& T) {
      std::array<Vec3d, 4> p;
      for (int i = 0; i < 4; ++i) p[size_t(i)] = T[size_t(i)] == w ? x : c.position(T[size_t(i)]);
      return p;
    };
    double worst = INFINITY;
    for (const Tet& T : new_tets) worst = std::min(worst, tet_quality(at(T), s.bias));
    if (!(worst > old_worst + s.min_gain) || (found && !(worst > op.new_worst))) continue;
    const std::vector<unsigned> masks = new_boundary_masks(c, old_tets, new_tets);
    bool ok = true;
    for (size_t k = 0; k < new_tets.size() && ok; ++k) ok = admissible(at(new_tets[k]), masks[k], s.limits);
    if (!ok) continue;
    found = true;
    op = Operation{};
    op.kind = OpKind::FlipWithMove;
    op.old_tets = std::move(old_tets);
    stamp(c, op);
    op.new_tets = std::move(new_tets);
    op.old_worst = old_worst;
    op.new_worst = worst;
    op.moved = w;
    op.point = x;
  }
  return found;
}

}  // namespace certimesh::improve
