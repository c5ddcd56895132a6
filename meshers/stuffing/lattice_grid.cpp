#include "meshers/stuffing/lattice_grid.hpp"

namespace certimesh::stuffing {

LatticeGrid::LatticeGrid(const Vec3i& lo_even, const Vec3i& n, const Vec3d& origin, double h)
    : lo_(lo_even), n_(n), origin_(origin), h_(h), per_parity_(n.x * n.y * n.z) {
  // Deltas are constant per parity: compute them around a point well inside.
  const Vec3i mid{lo_.x + 2 * (n_.x / 2), lo_.y + 2 * (n_.y / 2), lo_.z + 2 * (n_.z / 2)};
  for (int par = 0; par < 2; ++par) {
    const Vec3i p = mid + Vec3i{par, par, par};
    for (int d = 0; d < 14; ++d) delta_[par][d] = index(p + bcc::kDirections[d]) - index(p);
  }
  for (int o = 0; o < 12; ++o) {
    const auto& off = bcc::kOrientations[o].offset;
    TetLookup& t = tets_[o];
    for (int k = 0; k < 4; ++k) t.vertex[k] = index(mid + off[k]) - index(mid);
    for (int e = 0; e < 6; ++e) {
      const auto [i, j] = bcc::kTetEdgeVertices[e];
      const int d = bcc::direction_index(off[j] - off[i]);
      const bool first_owns = (d & 1) == 0;
      t.owner_is_first[e] = first_owns;
      t.edge_owner[e] = uint8_t(first_owns ? i : j);
      t.edge_slot[e] = uint8_t((first_owns ? d : (d ^ 1)) / 2);
    }
  }
}

bool LatticeGrid::contains(const Vec3i& p) const {
  if (!bcc::is_lattice_point(p)) return false;
  const int par = bcc::parity(p);
  for (int a = 0; a < 3; ++a) {
    const int64_t s = p[a] - lo_[a] - par;
    if (s < 0 || (s & 1) || s / 2 >= n_[a]) return false;
  }
  return true;
}

bool LatticeGrid::interior(const Vec3i& p) const {
  if (!contains(p)) return false;
  const int par = bcc::parity(p);
  for (int a = 0; a < 3; ++a) {
    const int64_t s = (p[a] - lo_[a] - par) / 2;
    if (s < kMargin || s >= n_[a] - kMargin) return false;
  }
  return true;
}

int64_t LatticeGrid::index(const Vec3i& p) const {
  const int par = bcc::parity(p);
  const int64_t x = (p.x - lo_.x - par) / 2, y = (p.y - lo_.y - par) / 2, z = (p.z - lo_.z - par) / 2;
  return par * per_parity_ + (z * n_.y + y) * n_.x + x;
}

Vec3i LatticeGrid::coords(int64_t idx) const {
  const int par = parity(idx);
  int64_t r = idx - par * per_parity_;
  const int64_t x = r % n_.x;
  r /= n_.x;
  const int64_t y = r % n_.y, z = r / n_.y;
  return {lo_.x + par + 2 * x, lo_.y + par + 2 * y, lo_.z + par + 2 * z};
}

bool LatticeGrid::anchor_ok(int64_t even_idx) const {
  int64_t r = even_idx;
  const int64_t x = r % n_.x;
  r /= n_.x;
  const int64_t y = r % n_.y, z = r / n_.y;
  return x >= 1 && y >= 1 && z >= 1 && x < n_.x - 1 && y < n_.y - 1 && z < n_.z - 1;
}

}  // namespace certimesh::stuffing
