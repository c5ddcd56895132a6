// Re-evaluating the closing test of one leaf of an angle subproblem, in Arb ball arithmetic,
// from the certificate's data only: the solved subproblem's segments (exact), α (exact
// doubles), the leaf's dyadic region, its pins and its test.
//
// The angle is θ = atan2(y, x) with, for a dihedral angle at edge ab of abcd (thesis 3.1),
//   u = b − a, v = c − a, w = d − a:  y = √(u·u)·[u, v, w],  x = (u·u)(v·w) − (u·v)(u·w),
// and for a plane angle ∠bac (thesis 3.2), u = b − a, v = c − a:  y = ‖u × v‖, x = u·v.
// y ≥ 0 is known a priori (dihedral: the subproblem is positively oriented over its whole
// box, checked exactly at its corners before any leaf; plane: a norm). So, for a
// threshold t ∈ (0°, 180°) and (x, y) ≠ 0 over the box,  θ ≥ t  ⟺  sin t·x − cos t·y ≤ 0
// and θ ≤ t ⟺ sin t·x − cos t·y ≥ 0 (the half-plane through the ray at angle t).
//
// Tests (FORMAT.md, "Leaf block"):
//   pins             before the test, in order: the sign of ∂θ/∂λ (that of x·∂y − y·∂x) on
//                    the region with the earlier pins collapsed is the recorded one, and the
//                    face is where the extreme lies (increasing: a minimum at the low face)
//   threshold-sign   the sign above, over the box: naive enclosure or mean-value form
//   trivial-threshold t ≤ 0° (minimum) or t ≥ 180° (maximum)
//   bound-as-is      the atan2 enclosure of the box (its four corners) is on the right side
//   degenerate       claims only 0° (minimum) or 180° (maximum)
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "checker/ball.hpp"

namespace certimesh::check {

struct SolvedSegment {
  std::array<int64_t, 3> P{}, D{};
  bool black = true;
  int8_t lo_a = 0, lo_b = 0, hi_a = 0, hi_b = 0;  // parameter ends a + b·α
  bool point() const { return lo_a == hi_a && lo_b == hi_b; }
};

// A segment's constants as balls (exact): X(λ) = P + (lo + λ·(hi − lo))·D.
struct SegmentBalls {
  Ball lo, diff;
  std::array<Ball, 3> P, D;
};

struct Solved {
  bool dihedral = true;
  std::array<SolvedSegment, 4> seg{};
  int dims = 0;                 // free parameters: the moving segments among a, b (dihedral) or a, b, c
  std::array<int, 3> seg_of_dim{};
  std::array<int, 4> dim_of_seg{-1, -1, -1, -1};
  std::array<SegmentBalls, 4> ball;
};
Solved make_solved(bool dihedral, const std::array<SolvedSegment, 4>& seg, double alpha_long, double alpha_short);

enum class AngleTest : uint8_t { ThresholdSign = 0, TrivialThreshold = 1, BoundAsIs = 2, Degenerate = 3 };
const char* angle_test_name(uint8_t t);

struct AngleLeaf {
  uint8_t test = 0, pins = 0;
  std::array<uint8_t, 3> depth{};
  std::array<uint64_t, 3> index{};
  std::array<uint8_t, 3> pin{};  // bits 0-1 dimension, bit 2 high face, bit 3 derivative positive
  double bound = 0;
};

// nullopt: the leaf's test holds; else what failed.
std::optional<std::string> check_angle_leaf(const Solved& q, bool minimize, const AngleLeaf& leaf);
// An enclosure of the angle (degrees) at the parameters λ (one per free dimension).
Ball angle_at(const Solved& q, const std::array<double, 3>& lambda);

}  // namespace certimesh::check
