// LatticeState: what the stuffing pipeline knows about each lattice point and grid edge.
// Filled in order by domain search (values), cut points, warping; read by the stencils.
#pragma once
#include <cmath>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/errors.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/graded_point_index.hpp"
#include "meshers/stuffing/lattice_grid.hpp"
#include "meshers/stuffing/stencil_table.hpp"
#include "meshers/stuffing/warping_rule.hpp"

namespace certimesh::stuffing {

// Sign digit per point: 0 negative, 1 zero, 2 positive (the stencil pattern digits), 3 not
// in P (never evaluated).
inline constexpr uint8_t kNotInP = 3;
inline constexpr uint8_t digit_of(double v) { return v > 0 ? 2 : (v < 0 ? 0 : 1); }

struct CutPoint {
  int64_t edge;  // edge id of the topology (LatticeGrid: owner·7 + slot)
  double t;      // fraction from the owner endpoint
  Vec3d pos;
};

// Per point and per edge of a lattice topology (LatticeGrid or SparseLattice, indexed as
// the topology indexes them).
struct PointState {
  std::vector<double> value;     // f at lattice points (or only its sign: find_domain); NaN where not in P
  std::vector<uint8_t> digit;    // sign digit after warping (warped points become 1)
  std::vector<int32_t> edge_cut; // per edge: index into cuts, or −1
  std::vector<CutPoint> cuts;
  std::vector<int32_t> warped_to;  // per point: the cut point it moved to, or −1

  bool in_p(int64_t i) const { return digit[i] != kNotInP; }
  // Is there a surviving cut point on the edge between i and j?
  // (Exactly when the endpoints are + and −: a warped endpoint has digit 1.)
  bool has_cut(int64_t i, int64_t j) const {
    const int s = int(digit[i]) + int(digit[j]);
    return s == 2 && digit[i] != 1;  // {0,2} or {2,0}
  }
};

struct LatticeState : PointState {
  LatticeGrid grid;
  Vec3i region_lo, region_hi;    // doubled coordinates of the points that may be evaluated
  bool region_is_clip = false;   // true: a box the user gave (positive points may touch it)

  bool in_region(const Vec3i& p) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] < region_lo[a] || p[a] > region_hi[a]) return false;
    return true;
  }
};

// Output vertex ids of a stuffed mesh, created on first use: a lattice point at its (warped)
// position, a cut point at its position. Shared by the uniform and graded meshers.
template <class G>
struct OutputVertices {
  const PointState& s;
  const G& g;
  std::vector<Vec3d>& out;
  std::vector<int32_t> of_point, of_cut;
  OutputVertices(const PointState& st, const G& grid, std::vector<Vec3d>& vertices)
      : s(st), g(grid), out(vertices), of_point(size_t(grid.size()), -1), of_cut(st.cuts.size(), -1) {}
  int32_t point(int64_t i) {
    int32_t& id = of_point[size_t(i)];
    if (id < 0) {
      id = int32_t(out.size());
      out.push_back(s.warped_to[i] >= 0 ? s.cuts[s.warped_to[i]].pos : g.world(i));
    }
    return id;
  }
  int32_t cut(int64_t edge) {
    const int32_t c = s.edge_cut[size_t(edge)];
    if (c < 0) throw std::logic_error("stencil refers to a cut point that does not exist");
    int32_t& id = of_cut[size_t(c)];
    if (id < 0) {
      id = int32_t(out.size());
      out.push_back(s.cuts[c].pos);
    }
    return id;
  }
  // The output vertices of a stencil tetrahedron of the BCC tetrahedron with points v[0..3];
  // edge_of(e) is the edge id of its edge e (bcc::kTetEdgeVertices order).
  template <class EdgeOf>
  std::array<int32_t, 4> stencil_tet(const StencilTet& t, const int64_t (&v)[4], EdgeOf&& edge_of) {
    std::array<int32_t, 4> ids;
    for (int k = 0; k < 4; ++k) {
      const uint8_t r = t.ref[k];
      ids[k] = is_cut_ref(r) ? cut(edge_of(r - kCutRef0)) : point(v[r]);
    }
    return ids;
  }
};

// Counts evaluations and rejects NaN with a clear error.
class Evaluator {
 public:
  explicit Evaluator(const CutFunction& f) : f_(f) {}
  double operator()(const Vec3d& p) {
    ++count_;
    return checked(f_, p);
  }
  // f(p), or InputError if it is NaN; thread-safe (no counting).
  static double checked(const CutFunction& f, const Vec3d& p) { return not_nan(f, p, f.value(p)); }
  // f.sign(p) (a number with f's sign), or InputError if it is NaN; thread-safe.
  static double checked_sign(const CutFunction& f, const Vec3d& p) { return not_nan(f, p, f.sign(p)); }
  // v, or InputError if v (f's value or sign at p) is NaN.
  static double not_nan(const CutFunction& f, const Vec3d& p, double v) {
    if (std::isnan(v)) throw InputError("cut function " + f.describe() + " returned NaN at (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
    return v;
  }
  int64_t count() const { return count_; }
  // Evaluations made outside operator() (parallel batches call the function directly).
  void add_count(int64_t n) { count_ += n; }
  const CutFunction& function() const { return f_; }

 private:
  const CutFunction& f_;
  int64_t count_ = 0;
};

// Step 1 (§3.1.1): evaluate f on P — every lattice point with f ≥ 0 and every grid
// neighbour of one — by continuation from the function's seeds, or by scanning the region.
// Returns how the domain was found ("continuation", or "scan" with the reason).
// signs_only: s.value holds f.sign() instead of f's value (for meshers that read only the
// signs: every cut method but linear interpolation), continued along lattice edges by
// f.sign_along() where the function can.
std::string find_domain(LatticeState& s, Evaluator& f, bool scan, bool signs_only = false);

// Step 2 (§3.1.2): a cut point on every edge with a + and a − endpoint (both in P).
// One implementation for both topologies (cut_points.cpp).
void compute_cut_points(LatticeState& s, Evaluator& f, bool linear, double tolerance);
// Cut fractions already computed, from the edge's owner: the graded mesher computes its
// leaf cuts once for the extra-octant rule and reuses them. An edge is keyed by the sum of
// its endpoints (doubled coordinates), which tells the black (one-axis, length H) and red
// (body-diagonal) edges of the BCC lattice apart: a black edge's sum has even coordinates,
// one of them off the others' residue mod 4 (its axis); a red edge's, odd ones whose residues
// mod 4 give its direction. Only such edges may be cached.
struct CutCache {
  PointIndex edges;         // endpoint sums
  std::vector<double> t;    // by edges id
};
void compute_cut_points(PointState& s, const SparseLattice& g, Evaluator& f, bool linear, double tolerance, CutCache* cache = nullptr);

struct WarpStats {
  int64_t warped_positive = 0, warped_negative = 0;
};
// Step 3 (§3.1.3): warp violated points onto their nearest violating cut point, by `rule`
// (warping_rule.hpp), `order_first` first. One implementation for both topologies
// (warping.cpp).
WarpStats warp_lattice(LatticeState& s, const WarpingRule& rule, const std::vector<Vec3i>& order_first);
WarpStats warp_lattice(PointState& s, const SparseLattice& g, const WarpingRule& rule, const std::vector<Vec3i>& order_first);
// Which points a surviving cut point violates by `rule` (before warping: every cut); 1 per
// violated point.
std::vector<uint8_t> violated_points(const PointState& s, const SparseLattice& g, const WarpingRule& rule);

}  // namespace certimesh::stuffing
