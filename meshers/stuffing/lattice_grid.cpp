#include "meshers/stuffing/lattice_grid.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace certimesh::stuffing {

LatticeGrid::LatticeGrid(const Vec3i& lo_even, const Vec3i& n, const Vec3d& origin, double h)
    : lo_(lo_even), n_(n), origin_(origin), h_(h), red_len_(h * std::sqrt(3.0) / 2), per_parity_(n.x * n.y * n.z) {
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

namespace certimesh::stuffing {

SparseLattice::SparseLattice(std::vector<Vec3i> points, std::vector<std::pair<int32_t, int32_t>> edges, const Vec3d& origin, double h)
    : points_(std::move(points)), origin_(origin), h_(h) {
  // Deduplicate per point: bucket both directions, then sort each point's short list.
  const size_t n = points_.size();
  std::vector<int64_t> count(n + 1, 0);
  for (const auto& e : edges) {
    if (e.first == e.second || e.first < 0 || e.second < 0 || size_t(e.first) >= n || size_t(e.second) >= n)
      throw std::logic_error("SparseLattice: bad edge");
    ++count[size_t(e.first) + 1];
    ++count[size_t(e.second) + 1];
  }
  for (size_t i = 0; i < n; ++i) count[i + 1] += count[i];
  std::vector<int32_t> raw(static_cast<size_t>(count[n]));
  {
    std::vector<int64_t> at(count.begin(), count.end() - 1);
    for (const auto& e : edges) {
      raw[size_t(at[size_t(e.first)]++)] = e.second;
      raw[size_t(at[size_t(e.second)]++)] = e.first;
    }
  }
  edges.clear();
  edges.shrink_to_fit();
  first_.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const auto b = raw.begin() + count[i], e = raw.begin() + count[i + 1];
    std::sort(b, e);
    first_[i + 1] = first_[i] + (std::unique(b, e) - b);
  }
  adj_.resize(size_t(first_.back()));
  const double red_len = h_ * std::sqrt(3.0) / 2;
  const auto make = [&](int32_t i, int32_t j, int32_t id) {
    const Vec3i v = points_[size_t(j)] - points_[size_t(i)];
    int nonzero = 0;
    int64_t m = 0;
    for (int a = 0; a < 3; ++a)
      if (v[a] != 0) {
        ++nonzero;
        m = std::max<int64_t>(m, v[a] < 0 ? -v[a] : v[a]);
      }
    Edge e{j, id, 0, false, false, -1, 0};
    Vec3i unit{0, 0, 0};
    for (int a = 0; a < 3; ++a) unit[a] = v[a] == 0 ? 0 : (v[a] > 0 ? 1 : -1);
    bool equal = true;
    for (int a = 0; a < 3; ++a) equal &= v[a] == 0 || (v[a] < 0 ? -v[a] : v[a]) == m;
    if (!equal) throw std::logic_error("SparseLattice: an edge that is no black, red or blue edge");
    if (nonzero == 1) {
      e.color = 0;
      e.dir = int8_t(bcc::direction_index(2 * unit));
      e.length = h_ * double(m / 2) + (m % 2 ? h_ * 0.5 : 0.0);
    } else if (nonzero == 3) {
      e.color = 1;
      e.dir = int8_t(bcc::direction_index(unit));
      e.length = red_len * double(m);
      const Vec3i& p = points_[size_t(i)];
      e.odd_end = ((p.x % (2 * m)) + 2 * m) % (2 * m) == m;
    } else {
      e.color = 2;
      e.length = 0.5 * h_ * std::sqrt(2.0) * double(m);
    }
    e.owner = e.dir >= 0 ? (e.dir & 1) == 0 : i < j;
    return e;
  };
  // Edge ids in (smaller endpoint, larger endpoint) order.
  std::vector<int32_t> id_of(size_t(first_.back()), -1);  // per (i, k) before the tie sort
  for (size_t i = 0; i < n; ++i)
    for (int64_t k = 0; k < first_[i + 1] - first_[i]; ++k) {
      const int32_t j = raw[size_t(count[i] + k)];
      if (j > int32_t(i)) id_of[size_t(first_[i] + k)] = int32_t(edge_count_++);
    }
  for (size_t i = 0; i < n; ++i)
    for (int64_t k = 0; k < first_[i + 1] - first_[i]; ++k) {
      const int32_t j = raw[size_t(count[i] + k)];
      int32_t id = id_of[size_t(first_[i] + k)];
      if (j < int32_t(i)) {  // the smaller endpoint j assigned it: find i in j's list
        const auto b = raw.begin() + count[size_t(j)], e = b + (first_[size_t(j) + 1] - first_[size_t(j)]);
        id = id_of[size_t(first_[size_t(j)] + (std::lower_bound(b, e, int32_t(i)) - b))];
      }
      adj_[size_t(first_[i] + k)] = make(int32_t(i), j, id);
    }
  for (size_t i = 0; i < points_.size(); ++i)
    std::sort(adj_.begin() + first_[i], adj_.begin() + first_[i + 1], [](const Edge& a, const Edge& b) {
      const int da = a.dir < 0 ? 14 : a.dir, db = b.dir < 0 ? 14 : b.dir;
      return da != db ? da < db : a.length < b.length;
    });
}

std::vector<Vec3i> sorted_unique_points(const std::vector<Vec3i>& v, std::vector<int32_t>& index) {
  std::unordered_map<Vec3i, int32_t, Vec3iHash> first;
  first.reserve(v.size() / 4 + 16);
  std::vector<Vec3i> pts;
  index.resize(v.size());
  for (size_t k = 0; k < v.size(); ++k) {
    const auto [it, fresh] = first.try_emplace(v[k], int32_t(pts.size()));
    if (fresh) pts.push_back(v[k]);
    index[k] = it->second;
  }
  std::vector<int32_t> order(pts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int32_t(i);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) { return zyx_less(pts[size_t(a)], pts[size_t(b)]); });
  std::vector<int32_t> rank(pts.size());
  std::vector<Vec3i> out(pts.size());
  for (size_t r = 0; r < order.size(); ++r) {
    rank[size_t(order[r])] = int32_t(r);
    out[r] = pts[size_t(order[r])];
  }
  for (auto& i : index) i = rank[size_t(i)];
  return out;
}

int64_t SparseLattice::lookup(const Vec3i& p) const {
  const auto it = std::lower_bound(points_.begin(), points_.end(), p, ZyxLess{});
  return it != points_.end() && *it == p ? int64_t(it - points_.begin()) : -1;
}

const SparseLattice::Edge* SparseLattice::find_edge(int64_t i, int64_t j) const {
  for (const Edge* e = edges_begin(i); e != edges_end(i); ++e)
    if (e->to == j) return e;
  return nullptr;
}

}  // namespace certimesh::stuffing
