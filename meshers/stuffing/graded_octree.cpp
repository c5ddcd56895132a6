#include "meshers/stuffing/graded_octree.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdlib>
#include <span>
#include <tuple>
#include <type_traits>
#include <cmath>
#include <stdexcept>
#include <unistd.h>
#include <utility>

#include "geometry/errors.hpp"
#include "meshers/domains/evaluation_threads.hpp"
#include "meshers/stuffing/graded_lattice.hpp"
#include "meshers/stuffing/lattice_state.hpp"

namespace certimesh::stuffing {
namespace {

std::string cube_where(const Vec3i& c) {
  return "leaf cube (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

double physical_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 8e9;
}

// The nine probes of each cube, appended to `out`.
void append_probes(std::span<const Vec3i> cubes, std::vector<Vec3i>& out) {
  out.reserve(out.size() + kCubeProbes * cubes.size());
  for (const Vec3i& c : cubes)
    for (int k = 0; k < kCubeProbes; ++k) out.push_back(cube_probe(c, k));
}

// The sort key of zyx_ranks' words: a packed word itself, or a (key, index) pair's key.
uint64_t word_of(uint64_t e) { return e; }
uint64_t word_of(const std::pair<uint64_t, int32_t>& e) { return e.first; }

// Batches below this size are evaluated on the calling thread.
constexpr size_t kMinParallelBatch = 256;

// Whether a cube's nine probe values have one ≥ 0 and one ≤ 0.
bool crossing_values(const double* v) {
  bool nonneg = false, nonpos = false;
  for (int k = 0; k < kCubeProbes; ++k) {
    nonneg |= v[k] >= 0;
    nonpos |= v[k] <= 0;
  }
  return nonneg && nonpos;
}

// The continuation's visited cubes: a bit per cube of the search range when the range is
// small enough (≤ kMaxBits cubes: a test and set in place of a hash-table probe, ≈ 27 per
// crossing cube), else a PointIndex. Only membership and the count are read, so either
// gives the same batches.
class VisitedCubes {
 public:
  explicit VisitedCubes(const CubeRange& r) : lo_(r.lo) {
    double cubes = 1;
    for (int a = 0; a < 3; ++a) cubes *= double(r.hi[a] - r.lo[a] + 1);
    if (cubes > double(kMaxBits)) return;
    nx_ = r.hi.x - r.lo.x + 1;
    nxy_ = nx_ * (r.hi.y - r.lo.y + 1);
    bits_.assign(size_t((int64_t(cubes) + 63) / 64), 0);
  }
  // Whether c (inside the range) was new.
  bool insert(const Vec3i& c) {
    if (bits_.empty()) return sparse_.insert(c).second;
    const int64_t i = (c.x - lo_.x) + nx_ * (c.y - lo_.y) + nxy_ * (c.z - lo_.z);
    uint64_t& w = bits_[size_t(i >> 6)];
    const uint64_t bit = uint64_t(1) << (i & 63);
    if (w & bit) return false;
    w |= bit;
    ++count_;
    return true;
  }
  size_t size() const { return bits_.empty() ? sparse_.size() : count_; }

 private:
  static constexpr int64_t kMaxBits = int64_t(1) << 28;  // 32 MB
  Vec3i lo_;
  int64_t nx_ = 0, nxy_ = 0;
  std::vector<uint64_t> bits_;
  size_t count_ = 0;
  PointIndex sparse_;
};

// (c) for the leaves tested[0, n_tested) (the others of `leaves` too), with violated(i, k)
// telling whether probe k (cube_probe) of tested[i] is violated.
template <class Violated>
std::vector<Vec3i> extra_octants_where(const CubeSet& tested, size_t n_tested, const CubeSet& leaves, Violated&& violated, bool need_violated_centre) {
  PointIndex add;
  for (size_t i = 0; i < n_tested; ++i) {
    if (need_violated_centre && !violated(i, 8)) continue;
    const Vec3i& o = tested[i];
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int t = 0; t < 2; ++t) {
        // The face's corners in cyclic order: (0,0), (1,0), (1,1), (0,1) on axes (b, c).
        int q[4];
        const int bc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int j = 0; j < 4; ++j) q[j] = (t << a) | (bc[j][0] << b) | (bc[j][1] << c);
        const bool diag0 = violated(i, q[0]) && violated(i, q[2]);
        const bool diag1 = violated(i, q[1]) && violated(i, q[3]);
        if (!diag0 && !diag1) continue;
        const Vec3i n = o + axis_vector(a, t ? 1 : -1);
        if (!leaves.contains(n)) add.insert(n);
      }
    }
  }
  std::vector<Vec3i> out(add.begin(), add.end());
  std::sort(out.begin(), out.end(), ZyxLess{});
  return out;
}

}  // namespace

int32_t ProbeValues::id(const Vec3i& p) const {
  if (in_box_.holds(p)) return in_box_.find(p);
  const int32_t j = others_.find(p);
  return j < 0 ? -1 : others_ids_[size_t(j)];
}

int32_t ProbeValues::append(const Vec3i& p) {
  if (points_.size() >= size_t(INT32_MAX)) throw std::length_error("ProbeValues: more than 2^31 - 1 points");
  points_.push_back(p);
  return int32_t(points_.size() - 1);
}

int32_t ProbeValues::insert_other(const Vec3i& p, bool* added) {
  const auto [j, fresh] = others_.insert(p);
  *added = fresh;
  if (fresh) others_ids_.push_back(append(p));
  return others_ids_[size_t(j)];
}

int32_t ProbeValues::insert(const Vec3i& p, bool* added) {
  if (!in_box_.holds(p)) return insert_other(p, added);
  int32_t& id = in_box_.slot(p);
  *added = id < 0;
  if (id < 0) id = append(p);
  return id;
}

void ProbeValues::insert_all(const std::vector<Vec3i>& points, std::vector<int32_t>* ids) {
  constexpr size_t kAhead = 8;
  ids->resize(points.size());
  for (size_t k = 0; k < points.size(); ++k) {
    if (k + kAhead < points.size()) {
      const Vec3i& q = points[k + kAhead];
      in_box_.holds(q) ? in_box_.prefetch(q) : others_.prefetch(q);
    }
    bool added;
    (*ids)[k] = insert(points[k], &added);
  }
}

void ProbeValues::index_box(const Vec3i& lo, const Vec3i& hi) {
  in_box_.reset(lo, hi);
  others_.clear();
  others_ids_.clear();
  for (size_t id = 0; id < points_.size(); ++id) {
    const Vec3i& p = points_[id];
    if (in_box_.holds(p)) {
      in_box_.slot(p) = int32_t(id);
    } else {
      others_.insert(p);
      others_ids_.push_back(int32_t(id));
    }
  }
}

double ProbeValues::at(const Vec3i& p) {
  bool added;
  const int32_t id = insert(p, &added);
  if (!added) return values_[size_t(id)];
  const double v = eval_(p);
  values_.push_back(v);
  return v;
}

double ProbeValues::value_in_batch(size_t first, int64_t b, int64_t k, bool* continued) const {
  const Vec3i& p = points_[first + size_t(k)];
  *continued = false;
  if (!along_) return eval_(p);
  *continued = true;
  // The previous new point of the chunk when it is within two leaf widths (the shortest
  // segments first: a segment's cost grows with its length).
  const auto near = [&p](const Vec3i& q, int64_t r) { return std::abs(q.x - p.x) <= r && std::abs(q.y - p.y) <= r && std::abs(q.z - p.z) <= r; };
  const Vec3i* previous = k > b ? &points_[first + size_t(k) - 1] : nullptr;
  if (previous && near(*previous, 4))
    if (const std::optional<double> v = along_(*previous, values_[first + size_t(k) - 1], p)) return *v;
  // Else a BCC neighbour known before the batch (the 8 diagonal ones first: shorter).
  for (int d = 0; d < 14; ++d) {
    const Vec3i q = d < 8 ? Vec3i{p.x + ((d & 1) ? 1 : -1), p.y + ((d & 2) ? 1 : -1), p.z + ((d & 4) ? 1 : -1)} : p + axis_vector((d - 8) >> 1, (d & 1) ? 2 : -2);
    const int32_t id = this->id(q);
    if (id < 0 || size_t(id) >= first) continue;
    if (const std::optional<double> v = along_(q, values_[size_t(id)], p)) return *v;
    break;
  }
  // Else the previous point up to 16 leaf widths away, before a whole evaluation (a winding
  // number on a triangle surface): the background grid's coarse vertices, evaluated by the
  // stuffer, are rarely within two leaf widths of one another.
  if (previous && !near(*previous, 4) && near(*previous, 32))
    if (const std::optional<double> v = along_(*previous, values_[first + size_t(k) - 1], p)) return *v;
  *continued = false;
  return eval_(p);
}

void ProbeValues::evaluate(const std::vector<Vec3i>& points, std::vector<int32_t>* ids) {
  const size_t first = points_.size();
  std::vector<int32_t> own_ids;
  insert_all(points, ids ? ids : &own_ids);
  const int64_t n = int64_t(points_.size() - first);
  values_.resize(points_.size());
  const int threads = size_t(n) < kMinParallelBatch ? 1 : evaluation_threads();
  std::atomic<int64_t> continued{0};
  if (batch_) {
    parallel_chunks(n, threads, grain_, [&](int64_t b, int64_t e) { batch_(&points_[first + size_t(b)], &values_[first + size_t(b)], size_t(e - b)); });
  } else {
    const auto chunk = [&](int64_t b, int64_t e) {
      int64_t c = 0;
      for (int64_t k = b; k < e; ++k) {
        bool from_neighbour;
        values_[first + size_t(k)] = value_in_batch(first, b, k, &from_neighbour);
        c += from_neighbour;
      }
      continued += c;
    };
    // Chunks of kChunk on every thread count (parallel_chunks gives one thread [0, n)).
    parallel_chunks(n, threads, kChunk, [&](int64_t b, int64_t e) {
      for (int64_t c = b; c < e; c += kChunk) chunk(c, std::min(e, c + kChunk));
    });
  }
  continued_ += continued;
  if (threads > 1) add_batch_evaluations(n);
}

double ProbeValues::known(const Vec3i& p) const {
  const int32_t id = this->id(p);
  if (id < 0) throw std::logic_error("ProbeValues: a point that was never evaluated");
  return values_[size_t(id)];
}

bool crossing_cube(const Vec3i& cube, ProbeValues& f) {
  double v[kCubeProbes];
  for (int k = 0; k < kCubeProbes; ++k) v[k] = f.at(cube_probe(cube, k));
  return crossing_values(v);
}

int64_t enforce_continuation_condition(CubeSet& leaves, ProbeValues& f, const CubeRange& range, bool clip, size_t from, const LeafPoints* known) {
  // In rounds: the probes of a round's leaves are evaluated as one batch, then the rules
  // add the next round's leaves. The result is the closure, whatever the order.
  std::vector<Vec3i> work(leaves.begin() + std::ptrdiff_t(std::min(from, leaves.size())), leaves.end()), next, probes;
  std::vector<int32_t> ids;
  // The first round's leaves [0, n_known) have their probe ids: only the others' probes are
  // evaluated. Theirs are all known, so the batch's new points, and their order, are the same.
  size_t n_known = known ? std::min(known->size(), work.size()) : 0;
  int64_t added = 0;
  const auto add = [&](const Vec3i& n) {
    if (clip && !range.contains(n)) return;
    if (!leaves.insert(n).second) return;
    if (!range.contains(n))
      throw InputError("the isosurface reaches the border of the box the cut function declares as its bounds (" + cube_where(n) + ")");
    next.push_back(n);
    ++added;
  };
  while (!work.empty()) {
    probes.clear();
    append_probes(std::span(work).subspan(n_known), probes);
    f.evaluate(probes, &ids);
    next.clear();
    for (size_t i = 0; i < work.size(); ++i) {
      const Vec3i& o = work[i];
      // The table slots of a later leaf's face neighbours start loading (most are asked for).
      if (i + 4 < work.size())
        for (int face = 0; face < 6; ++face) leaves.prefetch(work[i + 4] + axis_vector(face >> 1, (face & 1) ? 1 : -1));
      // append_probes, cube_probe: corners 0..7, centre
      const int32_t* id = i < n_known ? (*known)[i].data() : &ids[kCubeProbes * (i - n_known)];
      const double c = f.value(id[8]);
      double v[8];
      for (int k = 0; k < 8; ++k) v[k] = f.value(id[k]);
      // The face neighbours the rules ask for (face 2a + t: across o's side t on axis a), in
      // the order of their first request: add() of a neighbour again changes nothing, so
      // each is added once, in the order the rules ask.
      int order[6], n_faces = 0;
      unsigned asked = 0;
      const auto ask = [&](int face) {
        if (!(asked >> face & 1)) order[n_faces++] = face;
        asked |= 1u << face;
      };
      // A face with a nonpositive and a nonnegative vertex: the same-size leaf across it.
      for (int a = 0; a < 3; ++a)
        for (int t = 0; t < 2; ++t) {
          bool nonpos = false, nonneg = false;
          for (int k = 0; k < 8; ++k)
            if (((k >> a) & 1) == t) {
              nonpos |= v[k] <= 0;
              nonneg |= v[k] >= 0;
            }
          if (nonpos && nonneg) ask(2 * a + t);
        }
      // A corner whose sign is opposite the centre's, or either zero: the three leaves
      // incident on that corner that share a face with o.
      for (int k = 0; k < 8; ++k) {
        if (!((v[k] > 0 && c < 0) || (v[k] < 0 && c > 0) || v[k] == 0 || c == 0)) continue;
        for (int a = 0; a < 3; ++a) ask(2 * a + ((k >> a) & 1));
      }
      for (int j = 0; j < n_faces; ++j) add(o + axis_vector(order[j] >> 1, (order[j] & 1) ? 1 : -1));
    }
    work.swap(next);
    n_known = 0;
  }
  return added;
}

std::vector<Vec3i> extra_octants_for(const CubeSet& leaves, const PointSet& violated, bool need_violated_centre) {
  return extra_octants_where(
      leaves, leaves.size(), leaves, [&](size_t i, int k) { return violated.contains(cube_probe(leaves[i], k)); }, need_violated_centre);
}

GradedOctree::GradedOctree(const std::vector<Vec3i>& leaves, const OctreeOptions& o) { build(CubeSet(leaves.begin(), leaves.end()), o); }

void GradedOctree::build(CubeSet leaves, const OctreeOptions& o) {
  int top = o.top_level;
  if (top < 0) {
    top = 0;
    if (!leaves.empty()) {
      Vec3i lo = *leaves.begin(), hi = lo;
      for (const Vec3i& c : leaves)
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], c[a]);
          hi[a] = std::max(hi[a], c[a]);
        }
      const auto spans_two = [&](int L) {
        for (int a = 0; a < 3; ++a)
          if ((hi[a] >> L) - (lo[a] >> L) > 1) return false;
        return true;
      };
      while (!spans_two(top)) ++top;
    }
  }
  if (top > 40) throw InputError("graded octree: top level " + std::to_string(top) + " is too deep");
  levels_.assign(size_t(top) + 1, {});
  levels_[0] = std::move(leaves);
  for (int L = 1; L <= top; ++L) {
    levels_[size_t(L)].reserve(levels_[size_t(L) - 1].size() / 2);
    for (const Vec3i& k : levels_[size_t(L) - 1]) levels_[size_t(L)].insert({k.x >> 1, k.y >> 1, k.z >> 1});
  }
  if (o.max_level >= 1 && o.max_level < top) {
    // Octants per level once every one above max_level is split, each costing some bytes
    // (kBytesPerOctant) in the octree and the background grid.
    constexpr double kBytesPerOctant = 1000;
    double octants = double(levels_[size_t(top)].size()), total = octants;
    for (int L = top - 1; L >= o.max_level; --L) total += (octants *= 8);
    if (o.memory_limit_bytes > 0 && total * kBytesPerOctant > o.memory_limit_bytes)
      throw InputError("graded octree: --max-level " + std::to_string(o.max_level) + " would split the " + std::to_string(levels_[size_t(top)].size()) +
                       " level-" + std::to_string(top) + " roots into about " + std::to_string(int64_t(total)) + " octants, more than the " +
                       std::to_string(int64_t(o.memory_limit_bytes / 1e6)) + " MB this machine allows");
    for (int L = top; L > o.max_level; --L) {
      const CubeSet& keys = levels_[size_t(L)];
      for (size_t i = 0; i < keys.size(); ++i)
        for (int c = 0; c < 8; ++c)
          if (levels_[size_t(L) - 1].insert(2 * keys[i] + Vec3i{c & 1, (c >> 1) & 1, c >> 2}).second) ++stats_.max_level_added;
    }
  }
  if (o.grading_layers >= 1) grade(o.grading_layers, o.memory_limit_bytes);
  if (o.weak_balance) weak_balance();
}

// OctreeOptions::grading_layers: top-down, so that an octant split at level L is tested
// again as a parent at level L − 1; the octants a leaf lies in ("holders") at each level
// come from the leaves alone. Every octant of the result is one of the result for a larger
// N, so counts grow with N.
void GradedOctree::grade(int layers, double memory_limit_bytes) {
  const int top = top_level();
  const int64_t N = layers;
  std::vector<CubeSet> holders(size_t(top) + 1);
  double estimate = 0;  // octants the splits may add, at most
  for (int L = 2; L <= top; ++L) {
    for (const Vec3i& k : levels_[0]) holders[size_t(L)].insert({k.x >> L, k.y >> L, k.z >> L});
    estimate += 8 * double(holders[size_t(L)].size()) * double(2 * N + 1) * double(2 * N + 1) * double(2 * N + 1);
  }
  constexpr double kBytesPerOctant = 1000;  // as for max_level: octree and background grid
  if (memory_limit_bytes > 0 && estimate * kBytesPerOctant > memory_limit_bytes)
    throw InputError("graded octree: --grading-rate " + std::to_string(layers) + " could add about " + std::to_string(int64_t(estimate)) +
                     " octants, more than the " + std::to_string(int64_t(memory_limit_bytes / 1e6)) + " MB this machine allows");
  for (int L = top; L >= 2; --L) {
    const CubeSet& keys = levels_[size_t(L)];
    const CubeSet& near = holders[size_t(L)];
    for (size_t i = 0; i < keys.size(); ++i) {
      const Vec3i K = keys[i];
      bool split = false;
      for (int64_t dz = -N; dz <= N && !split; ++dz)
        for (int64_t dy = -N; dy <= N && !split; ++dy)
          for (int64_t dx = -N; dx <= N && !split; ++dx) split = near.contains({K.x + dx, K.y + dy, K.z + dz});
      if (!split) continue;
      for (int c = 0; c < 8; ++c)
        if (levels_[size_t(L) - 1].insert(2 * K + Vec3i{c & 1, (c >> 1) & 1, c >> 2}).second) ++stats_.grading_added;
    }
  }
}

// Weak Balance Condition (§3.5.4): an octant o that intersects an edge e of the octree
// shorter than half o's width gets every child that intersects e's interior. e's open
// segment lies in the open cell, face or edge of a coarser grid that contains its midpoint
// m, so "intersects e's interior" = "contains m" (closed cubes).
//
// Top-down from the roots, every child containing m of an octant containing m at a level
// ≥ l + 2 (l: e's level) must exist: e forces every cube containing m at the levels
// l + 1 .. top − 1 below an existing root. At a level j the cubes containing m are the
// ancestor A_j of e's octant q and, where m lies on A_j's boundary, the neighbours of A_j
// across the faces and edges of A_j that m lies on (never across a corner: m is interior
// along e). Over q's twelve edges: the neighbours A_j + δ, δ ≠ 0 with one or two nonzero
// components, each on an axis where q touches A_j's boundary, on that side. Once q touches
// no face of A_j, it touches none of any coarser ancestor. The forced set depends on the
// octree only through its roots, and its cubes are coarser than q; so one pass over the
// levels from the finest up, each level complete when it is read, reaches the closure.
void GradedOctree::weak_balance() {
  const int top = top_level();
  const CubeSet& roots = levels_[size_t(top)];
  // The octants this inserted lately (direct-mapped by a hash of level and key): siblings,
  // and neighbouring families, ask for the same octants again and again, and an octant once
  // inserted stays, so a repeat is skipped without the level's hash-table look-up (the
  // tables and their order are the same).
  struct Recent {
    Vec3i c;
    int j = -1;
  };
  constexpr size_t kRecent = 4096;
  std::vector<Recent> recent(kRecent);
  const auto slot_of = [](int j, const Vec3i& c) {
    const uint64_t h = (uint64_t(c.x) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(c.y) * 0xC2B2AE3D27D4EB4Full) ^ (uint64_t(c.z) * 0x165667B19E3779F9ull) ^ uint64_t(j);
    return size_t((h ^ (h >> 29)) & (kRecent - 1));
  };
  for (int l = 0; l + 2 <= top; ++l) {
    const CubeSet& keys = levels_[size_t(l)];
    for (size_t qi = 0; qi < keys.size(); ++qi) {
      const Vec3i q = keys[qi];
      const Vec3i root{q.x >> (top - l), q.y >> (top - l), q.z >> (top - l)};
      for (int j = l + 1; j <= top - 1; ++j) {
        const int64_t mask = (int64_t(1) << (j - l)) - 1;
        const Vec3i A{q.x >> (j - l), q.y >> (j - l), q.z >> (j - l)};
        int side[3];  // −1, +1: q touches A's face on that side; 0: neither
        for (int a = 0; a < 3; ++a) side[a] = (q[a] & mask) == 0 ? -1 : ((q[a] & mask) == mask ? 1 : 0);
        if (side[0] == 0 && side[1] == 0 && side[2] == 0) break;
        for (int d = 1; d < 8; ++d) {
          if (d == 7) continue;  // a corner neighbour: no edge midpoint is on three planes
          Vec3i C = A;
          bool ok = true;
          for (int a = 0; a < 3 && ok; ++a)
            if ((d >> a) & 1) {
              ok = side[a] != 0;
              C[a] += side[a];
            }
          if (!ok) continue;
          const Vec3i r{C.x >> (top - j), C.y >> (top - j), C.z >> (top - j)};
          if (!(r == root) && !roots.contains(r)) continue;
          Recent& seen = recent[slot_of(j, C)];
          if (seen.j == j && seen.c == C) continue;
          seen = {C, j};
          if (levels_[size_t(j)].insert(C).second) ++stats_.balance_added;
        }
      }
    }
  }
}

int64_t GradedOctree::octant_count() const {
  int64_t n = 0;
  for (const auto& l : levels_) n += int64_t(l.size());
  return n;
}

std::vector<Vec3i> GradedOctree::sorted_level(int L) const {
  std::vector<Vec3i> out(levels_[size_t(L)].begin(), levels_[size_t(L)].end());
  std::sort(out.begin(), out.end(), ZyxLess{});
  return out;
}

std::vector<int32_t> GradedOctree::sorted_ids(int L) const { return zyx_order(levels_[size_t(L)].keys()); }

std::vector<int32_t> zyx_order(const std::vector<Vec3i>& points) {
  const std::vector<int32_t> rank = zyx_ranks(points);
  std::vector<int32_t> out(rank.size());
  for (size_t i = 0; i < rank.size(); ++i) out[size_t(rank[i])] = int32_t(i);
  return out;
}

std::vector<int32_t> zyx_ranks(const std::vector<Vec3i>& points) {
  std::vector<int32_t> rank(points.size());
  if (points.empty()) return rank;
  Vec3i lo = points[0], hi = lo;
  for (const Vec3i& p : points)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  constexpr int64_t kSpan = int64_t(1) << 21;
  if (hi.x - lo.x < kSpan && hi.y - lo.y < kSpan && hi.z - lo.z < kSpan) {
    // One key per point, (z, y, x) from the most significant end, each coordinate in as
    // many bits as its span needs; sorted by least significant digit first (stable, so the
    // order std::sort gives the (key, index) pairs), a few passes over the points in place
    // of a comparison sort's log n. A key of ≤ 32 bits shares one word with its index (the
    // low half, which no digit reads): half the bytes moved per pass. The passes' digits
    // are of equal width (≤ kMaxDigit bits) and counted in one read of the keys; a pass
    // whose digit is the same for every key is skipped (it would move nothing).
    const int bx = std::bit_width(uint64_t(hi.x - lo.x)), by = std::bit_width(uint64_t(hi.y - lo.y)), bz = std::bit_width(uint64_t(hi.z - lo.z));
    const int bits = bx + by + bz;
    const auto key = [&](const Vec3i& p) { return uint64_t(p.z - lo.z) << (bx + by) | uint64_t(p.y - lo.y) << bx | uint64_t(p.x - lo.x); };
    constexpr int kMaxDigit = 11;
    const int passes = (bits + kMaxDigit - 1) / kMaxDigit;
    const int digit = passes > 0 ? (bits + passes - 1) / passes : 0;
    const uint64_t mask = (uint64_t(1) << digit) - 1;
    // Sorts words by bits [low, low + bits) in place; rank[index(word)] = its position.
    const auto sort_words = [&](auto& k, int low, auto index) {
      std::vector<size_t> start(size_t(passes) << digit);
      for (const auto& e : k)
        for (int d = 0; d < passes; ++d) ++start[(size_t(d) << digit) + size_t((word_of(e) >> (low + d * digit)) & mask)];
      std::vector<std::remove_reference_t<decltype(k[0])>> tmp(k.size());
      for (int d = 0; d < passes; ++d) {
        size_t* c = &start[size_t(d) << digit];
        if (std::find(c, c + (size_t(1) << digit), k.size()) != c + (size_t(1) << digit)) continue;  // one digit for all
        size_t sum = 0;
        for (size_t b = 0; b <= mask; ++b) sum += std::exchange(c[b], sum);
        for (const auto& e : k) tmp[c[size_t((word_of(e) >> (low + d * digit)) & mask)]++] = e;
        k.swap(tmp);
      }
      for (size_t r = 0; r < k.size(); ++r) rank[size_t(index(k[r]))] = int32_t(r);
    };
    if (bits <= 32) {
      std::vector<uint64_t> k(points.size());
      for (size_t i = 0; i < points.size(); ++i) k[i] = key(points[i]) << 32 | uint64_t(i);
      sort_words(k, 32, [](uint64_t e) { return uint32_t(e); });
    } else {
      std::vector<std::pair<uint64_t, int32_t>> k(points.size());
      for (size_t i = 0; i < points.size(); ++i) k[i] = {key(points[i]), int32_t(i)};
      sort_words(k, 0, [](const std::pair<uint64_t, int32_t>& e) { return e.second; });
    }
    return rank;
  }
  std::vector<int32_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int32_t(i);
  std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) { return zyx_less(points[size_t(a)], points[size_t(b)]); });
  for (size_t r = 0; r < order.size(); ++r) rank[size_t(order[r])] = int32_t(r);
  return rank;
}

GradedOctree GradedOctree::from_function(const CutFunction& f, const StuffingOptions& o, ProbeValues& probes, Evaluator& eval, LeafLattice* lattice_out) {
  GradedOctreeStats st;
  const double h = o.spacing;
  const bool two_sides = o.double_sided;
  // The cubes a search may visit. One-sided: the function's bounds, padded (a leaf beyond is
  // an error). Double-sided: the box's cubes (the box snapped outward to the lattice, as the
  // uniform mesher snaps it) and one layer around them; leaves beyond are left out, and the
  // cubes of both layers along the box's faces are leaves (graded_stuffer.hpp says why).
  CubeRange range;
  Vec3i box_lo, box_hi;  // double-sided: the box, doubled coordinates
  if (two_sides) {
    std::tie(box_lo, box_hi) = snapped_box(o.box->first, o.box->second, o.origin, h);
    for (int a = 0; a < 3; ++a) {
      range.lo[a] = box_lo[a] / 2 - 1;
      range.hi[a] = box_hi[a] / 2;
    }
  } else {
    const Box3 b = f.bounds();
    for (int a = 0; a < 3; ++a) {
      const double l = (b.lo[a] - o.origin[a]) / h, u = (b.hi[a] - o.origin[a]) / h;
      if (!std::isfinite(l) || !std::isfinite(u) || std::fabs(l) > 1e9 || std::fabs(u) > 1e9)
        throw InputError("the domain's box does not fit a lattice at spacing " + std::to_string(h));
      range.lo[a] = int64_t(std::floor(l)) - 2;
      range.hi[a] = int64_t(std::floor(u)) + 2;
    }
  }
  // Every probe of the search, and most of the stuffer's, is a corner or centre of a cube
  // of the range: their ids in bricks over it (no hash probes, no rehashing).
  probes.index_box(2 * range.lo, 2 * range.hi + Vec3i{2, 2, 2});
  const auto in_box = [&](const Vec3i& p) {
    for (int a = 0; a < 3; ++a)
      if (p[a] < box_lo[a] || p[a] > box_hi[a]) return false;
    return true;
  };
  const double limit = o.memory_limit_bytes > 0 ? o.memory_limit_bytes : 0.8 * physical_memory();
  // Every cube and probe costs some bytes here and later (the lattice, the background
  // grid); a search that would exceed the limit stops with an error instead of exhausting
  // memory.
  constexpr double kBytesPerEntry = 160;
  const auto check_memory = [&](size_t entries, const char* what) {
    if (double(entries) * kBytesPerEntry > limit)
      throw InputError(std::string("graded octree: the ") + what + " needs more than the " + std::to_string(int64_t(limit / 1e6)) +
                       " MB this machine allows at spacing " + std::to_string(h));
  };
  // Cubes with a coordinate within one of the range's ends lie wholly outside the declared
  // bounds (at most touching them), where f must not be positive.
  const auto outside = [&](const Vec3i& c) {
    for (int a = 0; a < 3; ++a)
      if (c[a] <= range.lo[a] + 1 || c[a] >= range.hi[a] - 1) return true;
    return false;
  };
  // Whether cube c, with probe values v (cube_probe order), is a crossing cube.
  const auto crossing_with = [&](const Vec3i& c, const double* v) {
    if (!two_sides && outside(c)) {
      bool positive = false;
      for (int k = 0; k < kCubeProbes; ++k) positive |= v[k] > 0;
      if (positive) throw InputError("cut function is positive at " + cube_where(c) + ", outside the box it declares as its bounds");
    }
    return crossing_values(v);
  };
  const auto crossing_inside = [&](const Vec3i& c) {
    double v[kCubeProbes];
    for (int k = 0; k < kCubeProbes; ++k) v[k] = probes.at(cube_probe(c, k));
    return crossing_with(c, v);
  };
  // Cube i of a batch whose probes (append_probes) were evaluated with these ids.
  const auto crossing_in_batch = [&](const Vec3i& c, const int32_t* ids) {
    double v[kCubeProbes];
    for (int k = 0; k < kCubeProbes; ++k) v[k] = probes.value(ids[k]);
    return crossing_with(c, v);
  };
  std::vector<int32_t> probe_ids;

  // (a) Continuation over cubes, breadth first: each round's new neighbours of the
  // previous round's crossing cubes are evaluated as one batch. The cubes visited are the
  // crossing cubes reachable from the seeds and their neighbours, whatever the order.
  CubeSet leaves;
  // Per leaf found by (a) (leaf id order), its probes' ids: (b)'s first round reads them.
  LeafPoints leaf_probes;
  const auto add_leaf = [&](const Vec3i& c, const int32_t* ids) {
    leaves.insert(c);
    leaf_probes.push_back({});
    std::copy(ids, ids + kCubeProbes, leaf_probes.back().begin());
  };
  bool scan = o.search == DomainSearch::Scan || two_sides;  // double-sided: as the uniform mesher
  st.domain_search = scan ? "scan" : "continuation";
  if (!scan) {
    VisitedCubes visited(range);
    const auto seeds = f.seeds();
    if (seeds.empty()) {
      scan = true;
      st.domain_search = "scan (the cut function gives no seed points)";
    }
    std::vector<Vec3i> frontier;
    for (const Vec3d& seed : seeds) {
      Vec3i c;
      for (int a = 0; a < 3; ++a) c[a] = int64_t(std::floor((seed[a] - o.origin[a]) / h));
      bool found = false;
      // Walk from the seed's cube along +x until a crossing cube.
      for (; range.contains(c); c.x += 1) {
        if (crossing_inside(c)) {
          found = true;
          break;
        }
      }
      if (!found) {
        scan = true;
        st.domain_search = "scan (a seed point has no crossing cube along +x)";
        break;
      }
      if (visited.insert(c)) {
        int32_t ids[kCubeProbes];
        for (int k = 0; k < kCubeProbes; ++k) ids[k] = probes.id(cube_probe(c, k));  // crossing_inside evaluated them
        add_leaf(c, ids);
        frontier.push_back(c);
      }
    }
    std::vector<Vec3i> batch, next, batch_probes;
    while (!scan && !frontier.empty()) {
      batch.clear();
      for (const Vec3i& c : frontier)
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const Vec3i n{c.x + dx, c.y + dy, c.z + dz};
              if (range.contains(n) && visited.insert(n)) batch.push_back(n);
            }
      check_memory(visited.size() + probes.size() + 9 * batch.size(), "continuation");
      batch_probes.clear();
      append_probes(batch, batch_probes);
      probes.evaluate(batch_probes, &probe_ids);
      next.clear();
      for (size_t i = 0; i < batch.size(); ++i)
        if (crossing_in_batch(batch[i], &probe_ids[kCubeProbes * i])) {
          add_leaf(batch[i], &probe_ids[kCubeProbes * i]);
          next.push_back(batch[i]);
        }
      frontier.swap(next);
    }
  }
  if (scan) {
    leaves.clear();
    leaf_probes.clear();
    double cubes = 1;
    for (int a = 0; a < 3; ++a) cubes *= double(range.hi[a] - range.lo[a] - 1);
    check_memory(size_t(3 * cubes), "scan of the bounds box");
    // In batches of whole rows of about kScanBatch cubes.
    constexpr size_t kScanBatch = 16384;
    std::vector<Vec3i> rows, row_probes;
    const auto flush = [&] {
      row_probes.clear();
      append_probes(rows, row_probes);
      probes.evaluate(row_probes, &probe_ids);
      for (size_t i = 0; i < rows.size(); ++i)
        if (crossing_in_batch(rows[i], &probe_ids[kCubeProbes * i])) add_leaf(rows[i], &probe_ids[kCubeProbes * i]);
      rows.clear();
    };
    for (int64_t z = range.lo.z + 1; z < range.hi.z; ++z)
      for (int64_t y = range.lo.y + 1; y < range.hi.y; ++y) {
        for (int64_t x = range.lo.x + 1; x < range.hi.x; ++x) rows.push_back({x, y, z});
        if (rows.size() >= kScanBatch) flush();
      }
    flush();
  }
  st.crossing_cubes = int64_t(leaves.size());
  if (two_sides) {
    // The two layers of cubes along the box's faces, inside and outside.
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (const int64_t at : {range.lo[a], range.lo[a] + 1, range.hi[a] - 1, range.hi[a]})
        for (int64_t u = range.lo[b]; u <= range.hi[b]; ++u)
          for (int64_t v = range.lo[c]; v <= range.hi[c]; ++v) {
            Vec3i k;
            k[a] = at;
            k[b] = u;
            k[c] = v;
            leaves.insert(k);
          }
    }
  }
  if (leaves.empty()) throw InputError("the cut function " + f.describe() + " has no zero-surface at spacing " + std::to_string(h) + " (no cube has a probe >= 0 and a probe <= 0)");

  // (b), (c): Continuation Condition, and the extra leaves that protect half-pyramids, until
  // neither adds a leaf.
  // A round after the first reuses the previous round's cut fractions (cuts: by the edges'
  // endpoint sums), so every cut is computed once.
  CutCache cuts;
  const auto remember_cuts = [&cuts](const SparseLattice& g, const PointState& ps) {
    // The keys first, then one insert_all (it prefetches: the cuts are scattered over the
    // table); a key is new iff its id is the next one.
    std::vector<Vec3i> keys;
    std::vector<double> t;
    for (int64_t i = 0; i < g.size(); ++i)
      for (const SparseLattice::Edge* e = g.edges_begin(i); e != g.edges_end(i); ++e) {
        if (!e->owner || ps.edge_cut[size_t(e->id)] < 0) continue;
        keys.push_back(g.coords(i) + g.coords(e->to));
        t.push_back(ps.cuts[size_t(ps.edge_cut[size_t(e->id)])].t);
      }
    std::vector<int32_t> ids;
    cuts.edges.reserve(cuts.edges.size() + keys.size());
    cuts.edges.insert_all(keys, &ids);
    for (size_t k = 0; k < keys.size(); ++k)
      if (size_t(ids[k]) == cuts.t.size()) cuts.t.push_back(t[k]);
  };
  const auto keep = [lattice_out](LeafLattice& ll, PointState& ps) {
    if (!lattice_out) return;
    ll.edge_cut = std::move(ps.edge_cut);
    ll.cuts = std::move(ps.cuts);
    *lattice_out = std::move(ll);
  };
  // After a local round (below) no lattice of every leaf exists: the caller's gets the
  // fractions of every cut leaf edge instead.
  const auto keep_fractions = [lattice_out, &cuts] {
    if (!lattice_out) return;
    *lattice_out = {};
    lattice_out->cache = std::move(cuts);
  };
  size_t closed = 0;  // leaves [0, closed) meet the Continuation Condition
  size_t asked = 0;   // leaves [0, asked) were in the last round's lattice
  while (true) {
    st.continuation_added += enforce_continuation_condition(leaves, probes, range, two_sides, closed, closed == 0 ? &leaf_probes : nullptr);
    closed = leaves.size();
    leaf_probes = {};
    check_memory(leaves.size() + probes.size(), "octree");
    if (o.graded_extra_octants == ExtraOctants::None) break;
    // A round after the first asks the rule only near the leaves added since the last round
    // (fresh): leaves are only added, and cut fractions come from the cache, so elsewhere
    // every probe keeps its leaf edges, their cuts and its violated mark, and the leaves the
    // rule asked for there are leaves already. A fresh leaf's edges reach the probes of the
    // leaves within one (Chebyshev distance) of it, and those probes' edges lie in the leaves
    // within two: the round's lattice is theirs, and the rule is asked for the first ones
    // (tested). The same leaves result as from the lattice of every leaf; local while the
    // neighbourhoods are smaller than all leaves.
    const bool local = asked > 0 && 125 * (leaves.size() - asked) < leaves.size();
    CubeSet near;
    size_t n_tested = leaves.size();
    if (local) {
      for (int ring = 1; ring <= 2; ++ring) {
        for (size_t i = asked; i < leaves.size(); ++i)
          for (int64_t dz = -ring; dz <= ring; ++dz)
            for (int64_t dy = -ring; dy <= ring; ++dy)
              for (int64_t dx = -ring; dx <= ring; ++dx) {
                const Vec3i n = leaves[i] + Vec3i{dx, dy, dz};
                if (leaves.contains(n)) near.insert(n);
              }
        if (ring == 1) n_tested = near.size();
      }
    }
    asked = leaves.size();
    const CubeSet& round_leaves = local ? near : leaves;
    // The leaf lattice (graded_lattice.hpp), its cut points and violated points.
    std::vector<int32_t> probe_ids;  // per lattice point, its id in probes
    LeafLattice ll = leaf_lattice(round_leaves, probes, o.origin, h, &probe_ids);
    PointState ps;
    ps.value.resize(size_t(ll.lattice.size()));
    ps.digit.resize(ps.value.size());
    for (size_t i = 0; i < ps.value.size(); ++i) {
      const Vec3i& p = ll.lattice.coords(int64_t(i));
      if (two_sides && !in_box(p)) {  // not in P: no cut, never violated
        ps.value[i] = std::nan("");
        ps.digit[i] = kNotInP;
        continue;
      }
      ps.value[i] = probes.value(probe_ids[i]);
      ps.digit[i] = digit_of(ps.value[i]);
    }
    ps.edge_cut.assign(size_t(ll.lattice.edge_count()), -1);
    ps.warped_to.assign(ps.value.size(), -1);
    compute_cut_points(ps, ll.lattice, eval, o.cut == CutMethod::Linear, o.bisection_tolerance, cuts.t.empty() ? nullptr : &cuts);
    const std::vector<uint8_t> vio = violated_points(ps, ll.lattice, warping_rule(o));
    const std::vector<Vec3i> add = extra_octants_where(
        round_leaves, n_tested, leaves, [&](size_t i, int k) { return vio[size_t(ll.leaf_points[i][size_t(k)])] != 0; },
        o.graded_extra_octants == ExtraOctants::Thesis);
    if (add.empty()) {
      local ? keep_fractions() : keep(ll, ps);
      break;
    }
    int64_t added = 0;
    for (const Vec3i& c : add) {
      if (!range.contains(c)) {
        if (two_sides) continue;  // beyond the box's outer layer
        throw InputError("the isosurface reaches the border of the box the cut function declares as its bounds (" + cube_where(c) + ")");
      }
      leaves.insert(c);
      ++added;
    }
    if (added == 0) {
      local ? keep_fractions() : keep(ll, ps);
      break;
    }
    st.extra_octants += added;
    if (cuts.t.empty()) remember_cuts(ll.lattice, ps);  // with the cache, compute_cut_points filled it
  }

  GradedOctree t;
  OctreeOptions oo;
  oo.max_level = o.graded_max_level;
  oo.grading_layers = o.graded_grading_rate;
  oo.memory_limit_bytes = limit;
  t.build(std::move(leaves), oo);
  st.balance_added = t.stats_.balance_added;
  st.max_level_added = t.stats_.max_level_added;
  st.grading_added = t.stats_.grading_added;
  st.probe_evaluations = int64_t(probes.size());
  t.stats_ = st;
  return t;
}

}  // namespace certimesh::stuffing
