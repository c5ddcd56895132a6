// α_long × α_short as parameters of a proof: a point or a closed box of them, and the
// enumeration regime a box belongs to.
//
// Where the case enumeration depends on α (cases/enumerator.cpp asks the mesher's
// stuffing::WarpingRule, and that rule reads α's value in exactly one place): a cut at
// exactly α from an end violates that end only under the midpoint convention, which the
// rule applies iff α_short == ½. Everything else the enumerator takes from the rule is a
// fraction a + b·α with fixed integers a, b (landing (0, α), central part [α, 1 − α]) and
// a non-emptiness test that holds for every α ≤ ½ (α ≤ 1 − α; a red central part that
// shrinks to the midpoint at α_short = ½ is emptied by the convention, a black one at
// α_long = ½ keeps its closed midpoint). So on (0, ½] × (0, ½) the enumeration is one and
// the same list of cases (tests/test_alpha_box.cpp compares fingerprints), and on
// (0, ½] × {½} it is another:
//   Regime::Open      α_short < ½: the cases are placements whose segment ends are a + b·α,
//                     and a bound over a closed α box of them holds over the box's part
//                     with α_short < ½ (a box may reach α_short = ½ as a closure; the
//                     point α_short = ½ itself belongs to the other regime);
//   Regime::Midpoint  α_short = ½ exactly (the midpoint convention): a separate line.
// α = 0 lies outside the mesher's domain (0, ½]; a box may touch it as a closure.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace certimesh::verifier::alpha {

enum class Regime : uint8_t { Open, Midpoint };
inline const char* regime_name(Regime r) { return r == Regime::Open ? "alpha_short<1/2" : "alpha_short=1/2"; }
inline Regime regime_of(double alpha_short) { return alpha_short == 0.5 ? Regime::Midpoint : Regime::Open; }

struct AlphaBox {
  std::array<double, 2> lo{}, hi{};  // [0] α_long (black edges), [1] α_short (red edges)

  static AlphaBox point(double alpha_long, double alpha_short) { return {{alpha_long, alpha_short}, {alpha_long, alpha_short}}; }
  bool is_point() const { return lo == hi; }
  double width(int i) const { return hi[i] - lo[i]; }
  // The centre, rounded to nearest (an α inside the box).
  std::array<double, 2> centre() const { return {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])}; }
  bool contains(double alpha_long, double alpha_short) const {
    return lo[0] <= alpha_long && alpha_long <= hi[0] && lo[1] <= alpha_short && alpha_short <= hi[1];
  }
  // The regime whose cases this box is proven with: Midpoint only for the line
  // α_short = ½ itself.
  Regime regime() const { return lo[1] == 0.5 && hi[1] == 0.5 ? Regime::Midpoint : Regime::Open; }
  std::string str() const;  // "[l0, l1] x [s0, s1]" (shortest round-trip decimals)
  friend bool operator==(const AlphaBox&, const AlphaBox&) = default;
};

// The shortest decimal that reads back as v.
std::string shortest(double v);

}  // namespace certimesh::verifier::alpha
