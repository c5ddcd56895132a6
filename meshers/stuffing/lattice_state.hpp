// LatticeState: what the stuffing pipeline knows about each lattice point and grid edge.
// Filled in order by domain search (values), cut points, warping; read by the stencils.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "geometry/errors.hpp"
#include "meshers/domains/cut_function.hpp"
#include "meshers/stuffing/lattice_grid.hpp"

namespace certimesh::stuffing {

// Sign digit per point: 0 negative, 1 zero, 2 positive (the stencil pattern digits), 3 not
// in P (never evaluated).
inline constexpr uint8_t kNotInP = 3;
inline constexpr uint8_t digit_of(double v) { return v > 0 ? 2 : (v < 0 ? 0 : 1); }

struct CutPoint {
  int64_t edge;  // grid edge id (owner·7 + slot)
  double t;      // fraction from the owner endpoint
  Vec3d pos;
};

struct LatticeState {
  LatticeGrid grid;
  Vec3i region_lo, region_hi;    // doubled coordinates of the points that may be evaluated
  bool region_is_clip = false;   // true: a box the user gave (positive points may touch it)
  std::vector<double> value;     // f at lattice points; NaN where not in P
  std::vector<uint8_t> digit;    // sign digit after warping (warped points become 1)
  std::vector<int32_t> edge_cut; // per grid edge: index into cuts, or −1
  std::vector<CutPoint> cuts;
  std::vector<int32_t> warped_to;  // per point: the cut point it moved to, or −1

  bool in_p(int64_t i) const { return digit[i] != kNotInP; }
  bool in_region(const Vec3i& p) const {
    for (int a = 0; a < 3; ++a)
      if (p[a] < region_lo[a] || p[a] > region_hi[a]) return false;
    return true;
  }
  // Is there a surviving cut point on the edge between i and its neighbour in direction d?
  // (Exactly when the endpoints are + and −: a warped endpoint has digit 1.)
  bool has_cut(int64_t i, int64_t j) const {
    const int s = int(digit[i]) + int(digit[j]);
    return s == 2 && digit[i] != 1;  // {0,2} or {2,0}
  }
};

// Counts evaluations and rejects NaN with a clear error.
class Evaluator {
 public:
  explicit Evaluator(const CutFunction& f) : f_(f) {}
  double operator()(const Vec3d& p) {
    ++count_;
    const double v = f_.value(p);
    if (std::isnan(v)) throw InputError("cut function " + f_.describe() + " returned NaN at (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
    return v;
  }
  int64_t count() const { return count_; }
  const CutFunction& function() const { return f_; }

 private:
  const CutFunction& f_;
  int64_t count_ = 0;
};

// Step 1 (§3.1.1): evaluate f on P — every lattice point with f ≥ 0 and every grid
// neighbour of one — by continuation from the function's seeds, or by scanning the region.
// Returns how the domain was found ("continuation", or "scan" with the reason).
std::string find_domain(LatticeState& s, Evaluator& f, bool scan);

// Step 2 (§3.1.2): a cut point on every grid edge with a + and a − endpoint.
void compute_cut_points(LatticeState& s, Evaluator& f, bool linear, double tolerance);

struct WarpStats {
  int64_t warped_positive = 0, warped_negative = 0;
};
// Step 3 (§3.1.3): warp violated points onto their nearest violating cut point.
WarpStats warp_lattice(LatticeState& s, double alpha_long, double alpha_short, bool ordered, const std::vector<Vec3i>& order_first);

}  // namespace certimesh::stuffing
