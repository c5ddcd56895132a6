// The non-standard octree of graded isosurface stuffing (thesis §3.5.2–3.5.4).
//
// An octant may have any subset of its eight children. Every leaf is a cube of width w (the
// uniform mesher's spacing H). Integer cube keys: the level-L octant with key K covers the
// leaf cubes K·2^L + [0, 2^L)³; in the uniform mesher's doubled lattice coordinates its
// corners are 2^(L+1)·(K + {0,1}³) and its centre 2^(L+1)·K + 2^L·(1,1,1). So a leaf's
// corners are the even (black) BCC points and its centre the odd (red) one of the uniform
// grid with the same origin and H.
//
// Built from a cut function by
//   (a) continuation over leaf cubes from the function's seeds (scan fallback): a cube is
//       kept when one of its nine probe points (centre, 8 corners) is ≥ 0 and one is ≤ 0;
//   (b) the Continuation Condition, to closure;
//   (c) optionally the extra leaves that protect half-pyramids (a leaf with a violated
//       centre and a face with two opposite violated corners gets the leaf across that face;
//       "violated" = by a cut point under α_long/α_short before warping), alternating with
//       (b) until neither adds a leaf;
//   (d) octree = leaves + their ancestors up to the top level (the roots: the smallest level
//       at which the leaves' keys span at most two octants per axis, so up to 8 roots);
//   (e) the Weak Balance Condition, to closure.
// Optionally, before (e), octants above a coarsest level are split (OctreeOptions::max_level)
// and octants near the leaves are split to grade more gently (OctreeOptions::grading_layers).
//
// Sets of cubes and points are PointIndex (graded_point_index.hpp: open addressing, dense
// ids, insertion order); f is evaluated in batches on evaluation_threads() threads. Every
// step computes a closure or a set that does not depend on the order of its work, so the
// octree — and the mesh — is the same for every thread count.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/box_point_ids.hpp"
#include "meshers/stuffing/graded_point_index.hpp"
#include "meshers/stuffing/lattice_grid.hpp"
#include "meshers/stuffing/stuffing_options.hpp"

namespace certimesh::stuffing {

class Evaluator;
struct LeafLattice;

using CubeSet = PointIndex;
using PointSet = PointIndex;

// f at lattice points (doubled coordinates), memoised: each point is evaluated once.
// `eval` must be pure and safe to call from several threads at once: evaluate() runs a
// batch on evaluation_threads() threads. After an exception from `eval` or `batch` (bad
// input) the object is not to be used again.
//
// `along` (optional, for functions that read only signs): along(a, f(a), b) is f(b) derived
// from a nearby known point a without evaluating at b (CutFunction::sign_along: a closed
// triangle surface counts the segment's crossings), or nullopt to evaluate. evaluate() takes
// a as the batch's previous new point when it is near, else a neighbour known before the
// batch; the batch runs in chunks of kChunk new points whose first point never continues
// from inside the batch, so every value is the same for every thread count.
//
// `batch` (optional, for a cut function with a cost per call: CutFunction::preferred_batch)
// is eval on n points at once (out[k] = eval(p[k])): evaluate() then calls it once per chunk
// of `grain` new points, and `along` is not used.
class ProbeValues {
 public:
  using Along = std::function<std::optional<double>(const Vec3i& a, double value_a, const Vec3i& b)>;
  using Batch = std::function<void(const Vec3i* p, double* out, size_t n)>;
  explicit ProbeValues(std::function<double(const Vec3i&)> eval, Along along = {}, Batch batch = {}, int64_t grain = 64)
      : eval_(std::move(eval)), along_(std::move(along)), batch_(std::move(batch)), grain_(grain) {}
  double at(const Vec3i& p);
  // Evaluates every point of `points` not known yet (duplicates allowed), in parallel.
  // ids (optional) receives each point's id for value(): no second look-up.
  void evaluate(const std::vector<Vec3i>& points, std::vector<int32_t>* ids = nullptr);
  // f at the point with this id (from evaluate()).
  double value(int32_t id) const { return values_[size_t(id)]; }
  // Values derived by `along` so far (the rest of size() were evaluated).
  int64_t continued() const { return continued_; }
  // f at p, evaluated before (at() or evaluate()); std::logic_error otherwise.
  double known(const Vec3i& p) const;
  // The id (for value()) of p, or −1 when p was never evaluated.
  int32_t id(const Vec3i& p) const;
  // Points evaluated so far: the number of evaluations.
  size_t size() const { return points_.size(); }
  // Where most points will be (doubled coordinates, inclusive; from_function: its search
  // range): their ids are held by a BoxPointIds, the others' by a hash table. Ids, values
  // and the order of evaluation are the same either way.
  void index_box(const Vec3i& lo, const Vec3i& hi);

 private:
  static constexpr int64_t kChunk = 64;
  // The value of new point index_[first + k], the chunk's new points before it (from b)
  // done; *continued: derived by along_.
  double value_in_batch(size_t first, int64_t b, int64_t k, bool* continued) const;
  std::function<double(const Vec3i&)> eval_;
  Along along_;
  Batch batch_;
  int64_t grain_;
  // p's id, p added (a new id) when it is new; *added: whether it was.
  int32_t insert(const Vec3i& p, bool* added);
  int32_t insert_other(const Vec3i& p, bool* added);  // insert() of a point in_box_ does not hold
  int32_t append(const Vec3i& p);                      // p's new id
  // insert() of each point in order, prefetching a few ahead; ids[k]: points[k]'s.
  void insert_all(const std::vector<Vec3i>& points, std::vector<int32_t>* ids);
  int64_t continued_ = 0;
  std::vector<Vec3i> points_;        // by id: the order of first insertion
  BoxPointIds in_box_;               // ids of the points in index_box's box it holds
  PointIndex others_;                // the other points; others_ids_[their PointIndex id]: id
  std::vector<int32_t> others_ids_;
  std::vector<double> values_;  // by id
};

// s along axis a.
inline Vec3i axis_vector(int a, int64_t s) {
  Vec3i v{0, 0, 0};
  v[a] = s;
  return v;
}

// Doubled coordinates of a leaf cube's probes: corner k (bit a of k: +2 on axis a) and centre.
inline Vec3i cube_corner(const Vec3i& c, int k) { return {2 * c.x + 2 * (k & 1), 2 * c.y + (k & 2), 2 * c.z + ((k & 4) >> 1)}; }
inline Vec3i cube_centre(const Vec3i& c) { return {2 * c.x + 1, 2 * c.y + 1, 2 * c.z + 1}; }
// Probe k of a cube: corners 0..7, centre 8.
inline constexpr int kCubeProbes = 9;
inline Vec3i cube_probe(const Vec3i& c, int k) { return k == 8 ? cube_centre(c) : cube_corner(c, k); }
// Per leaf (CubeSet id), the ids of its probes (cube_probe order) among some point set's.
using LeafPoints = std::vector<std::array<int32_t, kCubeProbes>>;
// A cube with a probe ≥ 0 and a probe ≤ 0.
bool crossing_cube(const Vec3i& cube, ProbeValues& f);

// Inclusive range of cube keys a search may visit; a leaf outside it is an error (the
// cut function is nonnegative beyond the bounds it declares).
struct CubeRange {
  Vec3i lo{INT32_MIN, INT32_MIN, INT32_MIN}, hi{INT32_MAX, INT32_MAX, INT32_MAX};
  bool contains(const Vec3i& c) const {
    for (int a = 0; a < 3; ++a)
      if (c[a] < lo[a] || c[a] > hi[a]) return false;
    return true;
  }
};

// (b) The Continuation Condition (thesis §3.5.3, verbatim): "If a leaf octant o has a square
// face s with at least one nonpositive vertex and one nonnegative vertex (a zero vertex
// counts as both), then we must create a leaf octant (the same size as o) adjoining the
// other side of s. Moreover, if a leaf octant o has a corner vertex v whose sign is opposite
// the sign of o's center point, or if either sign is zero, then we must create the three
// leaf octants incident on v that share a square face with o." Adds leaves until it holds;
// returns how many it added. A leaf outside `range` is an InputError, or with `clip` left
// out (the double-sided mesh's box: the condition then holds inside the range's border).
// `from`: the leaves with a smaller id already meet the condition (an earlier call's result):
// only the later ones are checked, which gives the same leaves, in the same order.
// `known` (optional): the probe ids (ProbeValues::id, cube_probe order) of the leaves from,
// from + 1, …, from + known->size() − 1, evaluated already: their probes are not looked up
// again (the same values, so the same leaves).
int64_t enforce_continuation_condition(CubeSet& leaves, ProbeValues& f, const CubeRange& range = {}, bool clip = false, size_t from = 0,
                                       const LeafPoints* known = nullptr);

// (c) One round of the extra-octant rule for the given violated points (doubled
// coordinates): returns the leaves to add (not yet leaves), sorted (z, y, x).
// need_violated_centre: the thesis's rule (a leaf with a violated centre and a face with two
// violated opposite corners); false: certimesh's diagonal rule (the face's corners alone
// decide).
std::vector<Vec3i> extra_octants_for(const CubeSet& leaves, const PointSet& violated, bool need_violated_centre = true);

struct OctreeOptions {
  bool weak_balance = true;  // (e); off only to show what it adds
  int top_level = -1;        // −1: the smallest level whose keys span ≤ 2 octants per axis
  // The coarsest octant level wanted (≥ 1; −1: no limit): every octant above it gets all
  // eight children, before (e). No leaf is added, so the extra leaves of (c) still protect
  // every leaf half-pyramid.
  int max_level = -1;
  // Layers per size (≥ 1; −1: none): a level-L octant, L ≥ 2, within this many level-L
  // widths of an octant that holds a leaf (Chebyshev distance of their keys ≤ N) gets all
  // eight children, before (e), after max_level. So around the leaves every level ℓ ≥ 1
  // reaches at least N level-(ℓ+1) widths out before a coarser octant begins: sizes double
  // at most once per N layers, and a larger N grades more gently. No leaf is added (level-1
  // octants are never split).
  int grading_layers = -1;
  double memory_limit_bytes = 0;  // max_level, grading_layers: the octants they would add must fit (0: no check)
};

struct GradedOctreeStats {
  std::string domain_search;        // "continuation" or "scan (...)"
  int64_t crossing_cubes = 0;       // (a)
  int64_t continuation_added = 0;   // (b)
  int64_t extra_octants = 0;        // (c)
  int64_t balance_added = 0;        // (e): octants created by the Weak Balance Condition
  int64_t max_level_added = 0;      // octants created to respect OctreeOptions::max_level
  int64_t grading_added = 0;        // octants created to respect OctreeOptions::grading_layers
  int64_t probe_evaluations = 0;
};

class GradedOctree {
 public:
  // From explicit leaf cubes (keys at level 0): leaves + ancestors, then (e).
  explicit GradedOctree(const std::vector<Vec3i>& leaves, const OctreeOptions& o = {});
  // From a cut function, steps (a)–(e). `probes` memoises f on the lattice of spacing
  // options.spacing and origin options.origin (the caller reuses it for the mesh); `lattice`
  // (optional) receives the leaf lattice (graded_lattice.hpp) of the final leaves that step
  // (c) built, with its cut points, or an empty one when (c) is off.
  static GradedOctree from_function(const CutFunction& f, const StuffingOptions& options, ProbeValues& probes, Evaluator& eval,
                                    LeafLattice* lattice = nullptr);

  int top_level() const { return int(levels_.size()) - 1; }
  // Level L's keys; their ids (PointIndex) index per-octant arrays.
  const CubeSet& level(int L) const { return levels_[size_t(L)]; }
  bool has(int L, const Vec3i& key) const { return L >= 0 && L <= top_level() && levels_[size_t(L)].contains(key); }
  int64_t leaf_count() const { return int64_t(levels_[0].size()); }
  int64_t octant_count() const;
  // Per level, the keys in ascending (z, y, x) order (deterministic iteration), or their ids.
  std::vector<Vec3i> sorted_level(int L) const;
  std::vector<int32_t> sorted_ids(int L) const;
  const GradedOctreeStats& stats() const { return stats_; }

  static int64_t width(int L) { return int64_t(2) << L; }  // doubled units
  static Vec3i min_corner(int L, const Vec3i& key) { return width(L) * key; }
  static Vec3i centre(int L, const Vec3i& key) { return width(L) * key + Vec3i{width(L) / 2, width(L) / 2, width(L) / 2}; }
  // Corner k of the octant (bit a of k: the far side on axis a); k = 8: its centre.
  static Vec3i vertex(int L, const Vec3i& key, int k) {
    const int64_t W = width(L);
    return k == 8 ? centre(L, key) : min_corner(L, key) + Vec3i{W * (k & 1), W * ((k >> 1) & 1), W * ((k >> 2) & 1)};
  }

 private:
  GradedOctree() = default;
  void build(CubeSet leaves, const OctreeOptions& o);
  void grade(int layers, double memory_limit_bytes);
  void weak_balance();
  std::vector<CubeSet> levels_;
  GradedOctreeStats stats_;
};

// The positions of distinct `points` in ascending (z, y, x) order: rank[i] is point i's.
std::vector<int32_t> zyx_ranks(const std::vector<Vec3i>& points);
// The indices of distinct `points` in ascending (z, y, x) order (zyx_ranks inverted).
std::vector<int32_t> zyx_order(const std::vector<Vec3i>& points);

}  // namespace certimesh::stuffing
