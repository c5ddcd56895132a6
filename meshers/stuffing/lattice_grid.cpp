#include "meshers/stuffing/lattice_grid.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

#include "geometry/errors.hpp"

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

std::pair<Vec3i, Vec3i> snapped_box(const Vec3d& lo_world, const Vec3d& hi_world, const Vec3d& origin, double h) {
  const double half = 0.5 * h;
  Vec3i lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double l = (lo_world[a] - origin[a]) / half, u = (hi_world[a] - origin[a]) / half;
    if (!std::isfinite(l) || !std::isfinite(u) || std::fabs(l) > 4e9 || std::fabs(u) > 4e9)
      throw InputError("the domain's box does not fit a lattice at spacing " + std::to_string(h));
    lo[a] = 2 * int64_t(std::floor(std::floor(l) / 2.0));
    hi[a] = 2 * int64_t(std::ceil(std::ceil(u) / 2.0));
  }
  return {lo, hi};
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
namespace {

// The bcc::kDirections index of the direction whose components have these signs (digit 0
// negative, 1 zero, 2 positive; x most significant): a black direction for one nonzero
// component, a red one for three, −1 otherwise.
constexpr std::array<int8_t, 27> kDirectionOfSigns = [] {
  std::array<int8_t, 27> t{};
  for (auto& d : t) d = -1;
  for (int d = 0; d < 14; ++d) {
    const Vec3i& v = bcc::kDirections[size_t(d)];
    int signs = 0;
    for (int a = 0; a < 3; ++a) signs = 3 * signs + (v[a] > 0 ? 2 : (v[a] < 0 ? 0 : 1));
    t[size_t(signs)] = int8_t(d);
  }
  return t;
}();

// The 7 directions after (0, 0, 0) in (z, y, x) order, in that order.
constexpr std::array<int, 7> kUpDirections = [] {
  std::array<int, 7> up{};
  int n = 0;
  for (int d = 0; d < 14; ++d)
    if (zyx_less(Vec3i{0, 0, 0}, bcc::kDirections[size_t(d)])) {
      int k = n++;
      for (; k > 0 && zyx_less(bcc::kDirections[size_t(d)], bcc::kDirections[size_t(up[size_t(k - 1)])]); --k) up[size_t(k)] = up[size_t(k - 1)];
      up[size_t(k)] = d;
    }
  return up;
}();
// kUpDirections as a mask of bcc::kDirections indices, and per up direction d the mask of
// those before d in kUpDirections.
constexpr uint32_t kUpMask = [] {
  uint32_t m = 0;
  for (int d : kUpDirections) m |= 1u << d;
  return m;
}();
constexpr std::array<uint32_t, 14> kUpBefore = [] {
  std::array<uint32_t, 14> t{};
  uint32_t before = 0;
  for (int d : kUpDirections) {
    t[size_t(d)] = before;
    before |= 1u << d;
  }
  return t;
}();

// The set bits of a direction mask (< 2^16; std::popcount is a library call on the
// project's baseline x86-64).
constexpr int directions_in(uint32_t m) {
  m = m - ((m >> 1) & 0x5555u);
  m = (m & 0x3333u) + ((m >> 2) & 0x3333u);
  m = (m + (m >> 4)) & 0x0F0Fu;
  return int((m + (m >> 8)) & 0x1Fu);
}

}  // namespace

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
  // Each point's neighbours, sorted and without repeats, compacted to the front of raw.
  first_.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const auto b = raw.begin() + count[i], e = raw.begin() + count[i + 1];
    std::sort(b, e);
    const auto u = std::unique(b, e);
    std::copy(b, u, raw.begin() + first_[i]);
    first_[i + 1] = first_[i] + (u - b);
  }
  raw.resize(size_t(first_.back()));
  // Edge ids in (smaller endpoint, larger endpoint) order. The smaller neighbours of j come
  // first in j's list, in the order this loop meets them: cursor[j] is the next one's slot.
  std::vector<int32_t> id(raw.size()), cursor(n, 0);
  for (size_t i = 0; i < n; ++i)
    for (int64_t k = first_[i]; k < first_[i + 1]; ++k) {
      const int32_t j = raw[size_t(k)];
      if (j < int32_t(i)) continue;
      id[size_t(k)] = int32_t(edge_count_++);
      id[size_t(first_[size_t(j)] + cursor[size_t(j)]++)] = id[size_t(k)];
    }
  adj_.resize(raw.size());
  red_len_ = h_ * std::sqrt(3.0) / 2;
  blue_len_ = 0.5 * h_ * std::sqrt(2.0);
  for (size_t i = 0; i < n; ++i)
    for (int64_t k = first_[i]; k < first_[i + 1]; ++k) adj_[size_t(k)] = make_edge(int32_t(i), raw[size_t(k)], id[size_t(k)]);
  sort_edges();
}

SparseLattice::Edge SparseLattice::make_edge(int32_t i, int32_t j, int32_t eid) const {
  const Vec3i v = points_[size_t(j)] - points_[size_t(i)];
  int nonzero = 0, signs = 0;
  int64_t m = 0;
  for (int a = 0; a < 3; ++a) {
    const int64_t av = v[a] < 0 ? -v[a] : v[a];
    if (av != 0 && m != 0 && av != m) throw std::logic_error("SparseLattice: an edge that is no black, red or blue edge");
    if (av != 0) ++nonzero, m = av;
    signs = 3 * signs + (v[a] > 0 ? 2 : (v[a] < 0 ? 0 : 1));
  }
  if (m > Edge::kMaxSpan) throw std::logic_error("SparseLattice: an edge longer than an Edge's span holds");
  Edge e(j, eid, 0, false, false, kDirectionOfSigns[size_t(signs)], int32_t(m));
  if (nonzero == 1) {
    e.color = 0;
  } else if (nonzero == 3) {
    e.color = 1;
    const Vec3i& p = points_[size_t(i)];
    e.odd_end = ((p.x % (2 * m)) + 2 * m) % (2 * m) == m;
  } else {
    e.color = 2;
    e.dir = -1;
  }
  e.owner = e.dir >= 0 ? (e.dir & 1) == 0 : i < j;
  return e;
}

SparseLattice::SparseLattice(std::vector<Vec3i> points, const std::vector<std::array<int32_t, 14>>& neighbour, const Vec3d& origin, double h)
    : points_(std::move(points)), origin_(origin), h_(h) {
  const size_t n = points_.size();
  if (neighbour.size() != n) throw std::logic_error("SparseLattice: a neighbour table of another size");
  red_len_ = h_ * std::sqrt(3.0) / 2;
  blue_len_ = 0.5 * h_ * std::sqrt(2.0);
  // Edge ids in (smaller endpoint, larger endpoint) order, as the pair constructor numbers
  // them: points are in (z, y, x) order, so i's larger neighbours are those in directions
  // after (0, 0, 0) in that order (the up directions), and they rank as their directions
  // do. So the up edge (i, d) has id first_up[i] + the number of i's up directions before
  // d in that order, and a down edge (i, d) to j the id of j's up edge back.
  std::vector<uint16_t> present(n, 0);
  std::vector<int32_t> first_up(n, 0);
  first_.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    uint32_t mask = 0;
    for (int d = 0; d < 14; ++d) mask |= neighbour[i][size_t(d)] >= 0 ? 1u << d : 0u;
    present[i] = uint16_t(mask);
    first_[i + 1] = first_[i] + directions_in(mask);
    first_up[i] = int32_t(edge_count_);
    edge_count_ += directions_in(mask & kUpMask);
  }
  // Each point's edges in direction order: the pair constructor's tie-break order, as one
  // edge per direction leaves no tie. An edge along bcc::kDirections[d] is what make_edge
  // makes of it, read off d (a black edge spans 2 doubled units, a red one 1; a red edge's
  // odd end is an odd point), without classifying the coordinate difference: an up entry
  // (i, d) to j is checked to lead along d and j's entry back to be i; the up entries are
  // as many as the down ones, so (the entries back being distinct) every down entry is the
  // entry back of an up one. Written once each, in order (no zero-filling pass over the
  // lattice's largest array).
  adj_.reserve(size_t(first_[n]));
  for (size_t i = 0; i < n; ++i) {
    const bool odd = (points_[i].x & 1) != 0;
    for (uint32_t m = present[i]; m != 0; m &= m - 1) {
      const int d = std::countr_zero(m);
      const int32_t j = neighbour[i][size_t(d)];
      if (size_t(j) >= n) throw std::logic_error("SparseLattice: a neighbour table that is not symmetric or not along its direction");
      int32_t eid;
      if (kUpMask >> d & 1) {
        if (points_[size_t(j)] - points_[i] != bcc::kDirections[size_t(d)] || neighbour[size_t(j)][size_t(bcc::opposite(d))] != int32_t(i))
          throw std::logic_error("SparseLattice: a neighbour table that is not symmetric or not along its direction");
        eid = first_up[i] + directions_in(present[i] & kUpBefore[size_t(d)]);
      } else {
        const int back = bcc::opposite(d);
        eid = first_up[size_t(j)] + directions_in(present[size_t(j)] & kUpBefore[size_t(back)]);
      }
      const bool red = d >= 6;
      // Made whole, then stored: constructed in place, its bit-fields were each a
      // read-modify-write of the fresh array's memory.
      const Edge e(j, eid, red ? 1u : 0u, (d & 1) == 0, red && odd, d, red ? 1 : 2);
      adj_.push_back(e);
    }
  }
  if (2 * edge_count_ != first_[n]) throw std::logic_error("SparseLattice: a neighbour table that is not symmetric or not along its direction");
}

SparseLattice::SparseLattice(const SparseLattice& base, std::vector<Vec3i> points)
    : points_(std::move(points)), edge_count_(base.edge_count_), origin_(base.origin_), h_(base.h_), red_len_(base.red_len_), blue_len_(base.blue_len_) {
  // base's points keep their order among the new ones: one merge walk maps them.
  std::vector<int32_t> to_new(size_t(base.size()));
  size_t at = 0;
  for (size_t i = 0; i < base.points_.size(); ++i) {
    while (at < points_.size() && zyx_less(points_[at], base.points_[i])) ++at;
    if (at == points_.size() || !(points_[at] == base.points_[i])) throw std::logic_error("SparseLattice: the new points miss one of the base's");
    to_new[i] = int32_t(at++);
  }
  first_.assign(points_.size() + 1, 0);
  for (size_t i = 0; i < base.points_.size(); ++i) first_[size_t(to_new[i]) + 1] = base.first_[i + 1] - base.first_[i];
  for (size_t i = 0; i < points_.size(); ++i) first_[i + 1] += first_[i];
  // base's edge lists keep their order (the new points have none): a copy of base's with
  // the ends renumbered.
  adj_ = base.adj_;
  for (Edge& e : adj_) e.to = to_new[size_t(e.to)];
}

void SparseLattice::sort_edges() {
  for (size_t i = 0; i < points_.size(); ++i)
    std::sort(adj_.begin() + first_[i], adj_.begin() + first_[i + 1], [](const Edge& a, const Edge& b) {
      const int da = a.dir < 0 ? 14 : int(a.dir), db = b.dir < 0 ? 14 : int(b.dir);
      return da != db ? da < db : a.span < b.span;  // the same colour: length grows with span
    });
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
