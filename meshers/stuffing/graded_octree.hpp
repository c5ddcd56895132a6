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
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/lattice_grid.hpp"
#include "meshers/stuffing/stuffing_options.hpp"

namespace certimesh::stuffing {

class Evaluator;
struct CutCache;

using CubeSet = std::unordered_set<Vec3i, Vec3iHash>;
using PointSet = std::unordered_set<Vec3i, Vec3iHash>;

// f at lattice points (doubled coordinates), memoised. `eval` is called once per point.
class ProbeValues {
 public:
  explicit ProbeValues(std::function<double(const Vec3i&)> eval) : eval_(std::move(eval)) {}
  double at(const Vec3i& p);
  const std::unordered_map<Vec3i, double, Vec3iHash>& known() const { return map_; }
  size_t size() const { return map_.size(); }

 private:
  std::function<double(const Vec3i&)> eval_;
  std::unordered_map<Vec3i, double, Vec3iHash> map_;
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
// returns how many it added.
int64_t enforce_continuation_condition(CubeSet& leaves, ProbeValues& f, const CubeRange& range = {});

// (c) One round of the extra-octant rule for the given violated points (doubled
// coordinates): returns the leaves to add (not yet leaves). need_violated_centre: the
// thesis's rule (a leaf with a violated centre and a face with two violated opposite
// corners); false: certimesh's diagonal rule (the face's corners alone decide).
std::vector<Vec3i> extra_octants_for(const CubeSet& leaves, const PointSet& violated, bool need_violated_centre = true);

struct OctreeOptions {
  bool weak_balance = true;  // (e); off only to show what it adds
  int top_level = -1;        // −1: the smallest level whose keys span ≤ 2 octants per axis
};

struct GradedOctreeStats {
  std::string domain_search;        // "continuation" or "scan (...)"
  int64_t crossing_cubes = 0;       // (a)
  int64_t continuation_added = 0;   // (b)
  int64_t extra_octants = 0;        // (c)
  int64_t balance_added = 0;        // (e): octants created by the Weak Balance Condition
  int64_t probe_evaluations = 0;
};

class GradedOctree {
 public:
  // From explicit leaf cubes (keys at level 0): leaves + ancestors, then (e).
  explicit GradedOctree(const std::vector<Vec3i>& leaves, const OctreeOptions& o = {});
  // From a cut function, steps (a)–(e). `probes` memoises f on the lattice of spacing
  // options.spacing and origin options.origin (the caller reuses it for the mesh); `cuts`
  // (optional) receives the leaf cut points that step (c) computed.
  static GradedOctree from_function(const CutFunction& f, const StuffingOptions& options, ProbeValues& probes, Evaluator& eval,
                                    CutCache* cuts = nullptr);

  int top_level() const { return int(levels_.size()) - 1; }
  const CubeSet& level(int L) const { return levels_[size_t(L)]; }
  bool has(int L, const Vec3i& key) const { return L >= 0 && L <= top_level() && levels_[size_t(L)].count(key) > 0; }
  int64_t leaf_count() const { return int64_t(levels_[0].size()); }
  int64_t octant_count() const;
  // Per level, the keys in ascending (z, y, x) order (deterministic iteration).
  std::vector<Vec3i> sorted_level(int L) const;
  const GradedOctreeStats& stats() const { return stats_; }

  static int64_t width(int L) { return int64_t(2) << L; }  // doubled units
  static Vec3i min_corner(int L, const Vec3i& key) { return width(L) * key; }
  static Vec3i centre(int L, const Vec3i& key) { return width(L) * key + Vec3i{width(L) / 2, width(L) / 2, width(L) / 2}; }

 private:
  GradedOctree() = default;
  void build(const CubeSet& leaves, const OctreeOptions& o);
  std::vector<CubeSet> levels_;
  GradedOctreeStats stats_;
};

}  // namespace certimesh::stuffing
