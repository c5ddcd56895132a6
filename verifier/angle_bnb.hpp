// Branch and bound for one angle subproblem over its (≤ 3) parameters, generic over the
// interval type I (IntervalFast inside a RoundingScope, or MpfrInterval).
//
// Guarantee: on return, every angle of the subproblem (over the closed parameter box)
// is ≥ result.bound (minimize) or ≤ result.bound (maximize), in degrees, unless
// result.degenerate, in which case the bound is 0° (resp. 180°).
//
// A box is discarded once the angle is proven on the right side of the threshold t:
// θ ≥ t ⟺ sin t·x − cos t·y ≤ 0 for (y, x) the atan2 arguments with y > 0, enclosed
// both naively and by the mean-value form through the Dual gradients; sin t, cos t are
// enclosed by MPFR. Where the angle is proven monotone in a parameter (the sign of
// x·∂y − y·∂x is fixed), that parameter is pinned to the box face where the extreme lies.
// The threshold follows the best value U found at box centres: t = max(⌊U⌋₄, U − tol) for
// a minimum (⌊·⌋₄: rounded down to 4 decimals, then up to a double), so the bound both
// rounds to the best 4-decimal figure and stays within tol of an attained angle.
// The search is the verifier's one engine (verifier/bnb/branch_and_bound.hpp): depth
// first, every free parameter bisected, the box bounded as it is once max_boxes boxes
// were evaluated or it is below min_width.
//
// solve_angle_over_alpha: the same search with α_long and α_short as two more parameters
// (box dimensions 3 and 4, over an α box; segment ends a + b·α are then enclosed for every
// α in it, verifier/segment_eval.hpp). Its bound holds for every α in the box and every
// configuration of the subproblem at that α. Its split rule bisects the dimensions whose
// share of the pruning function's spread is at least a quarter of the largest share.
#pragma once
#include <array>
#include <cstdint>

#include "cases/enumerator.hpp"
#include "verifier/alpha/alpha_box.hpp"
#include "verifier/angle_problem.hpp"
#include "verifier/bnb/leaf.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier {

struct BnbSettings {
  double tolerance_deg = 1e-4;
  double min_width = 1e-13;           // parameter-space width below which a box is not split
  int64_t max_boxes = 4'000'000;      // per subproblem; beyond, the remaining boxes are bounded as they are
  // true: the threshold rounds to the best 4-decimal figure within the tolerance (the
  // reports' bounds); false: it is exactly U − tol (U + tol), so a coarse tolerance really
  // is cheaper (screening: a valid bracket, bound ≤ extreme ≤ witness, of width ≤ tol).
  bool decimal_threshold = true;
};

struct BnbResult {
  double bound = 0;                   // proven (see above)
  bool degenerate = false;            // the angle's arguments reach y = 0 (a flat simplex)
  bool tolerance_met = true;          // every discarded box cleared the threshold
  double best = 0;                    // best angle found at a point (double estimate)
  std::array<double, 3> best_lambda{};  // its parameters (per segment: λ ∈ [0, 1]; unused: 0)
  std::array<double, 2> best_alpha{};   // and its α (the row's, or a point of the α box)
  int64_t boxes = 0;
};

enum class Backend : uint8_t { Double, Mpfr };

// Receives every closed box of the search (verifier/bnb/leaf.hpp): one component (0), regions
// tiling [0, 1]^n × {0}^(3−n) (dimension i: the i-th moving segment's λ), closed by
//   ThresholdSign     (bound t: sin t·x − cos t·y ≤ 0, resp. ≥ 0, over leaf.box, with y > 0),
//   TrivialThreshold  (bound t ≤ 0°, resp. ≥ 180°),
//   BoundAsIs         (budget or min_width reached: the atan2 enclosure over leaf.box),
//   Degenerate        (budget or min_width reached, y not certainly > 0: bound 0°, resp. 180°),
// after the pins (monotone parameters) in leaf.pins.
using AngleLeafObserver = bnb::LeafObserver<3>;

// seed: an angle known to be attained elsewhere (or ±inf), used for the first threshold.
// observer (optional): see AngleLeafObserver; it does not change the search.
BnbResult solve_angle(const AngleProblem& p, const cases::RowSpec& row, bool minimize, double seed, const BnbSettings& s, Backend backend,
                      AngleLeafObserver* observer = nullptr);

// The same leaves over [0, 1]^n × {0}^(3−n) × the α box (dimensions 3, 4: α_long, α_short).
using AlphaAngleLeafObserver = bnb::LeafObserver<5>;

// The subproblem over every α in `box` (of one regime: verifier/alpha/alpha_box.hpp); the
// search starts from the box's centre. result.best_alpha is where result.best was found.
BnbResult solve_angle_over_alpha(const AngleProblem& p, const alpha::AlphaBox& box, bool minimize, double seed, const BnbSettings& s,
                                 Backend backend, AlphaAngleLeafObserver* observer = nullptr);

// Quick double-precision evaluation at the segment ends and centre (for seeding).
double sample_angle(const AngleProblem& p, const cases::RowSpec& row, bool minimize, std::array<double, 3>* lambda);
double sample_angle(const AngleProblem& p, const AlphaValues<double>& alpha, bool minimize, std::array<double, 3>* lambda);

// The angle at the given parameters, evaluated with MPFR at `bits` bits; returns an
// enclosure [lo, hi] in degrees of the exact angle at those (exact double) parameters.
std::array<double, 2> angle_at(const AngleProblem& p, const cases::RowSpec& row, const std::array<double, 3>& lambda, int bits = 128);
std::array<double, 2> angle_at(const AngleProblem& p, const AlphaValues<double>& alpha, const std::array<double, 3>& lambda, int bits = 128);

}  // namespace certimesh::verifier
