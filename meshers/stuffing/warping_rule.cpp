#include "meshers/stuffing/warping_rule.hpp"

namespace certimesh::stuffing {

WarpingRule::WarpingRule(double alpha_long, double alpha_short, bool ordered, WarpingConventions conventions)
    : alpha_{alpha_long, alpha_short}, takes_alpha_{}, ordered_(ordered), conventions_(conventions) {
  // The midpoint convention (§3.6): with α_short = ½ a cut at a red edge's midpoint is
  // exactly α from both ends; it violates the one the convention names, so that no red cut
  // survives and no BCC tetrahedron becomes flat.
  if (alpha_short == 0.5) {
    takes_alpha_[int(bcc::EdgeColor::Red)][1] = conventions.midpoint == MidpointEnd::Odd;
    takes_alpha_[int(bcc::EdgeColor::Red)][0] = conventions.midpoint == MidpointEnd::Even;
  }
}

FractionRange WarpingRule::landing(bcc::EdgeColor c, bool odd_end) const {
  return {{0, 0, false}, {0, 1, takes_alpha(c, odd_end)}};
}

std::optional<FractionRange> WarpingRule::surviving_cuts(bcc::EdgeColor c, bool odd_end) const {
  // The far end is α from the other endpoint, whose parity is v's on a black edge and the
  // opposite on a red one.
  const bool other_odd = c == bcc::EdgeColor::Red ? !odd_end : odd_end;
  const FractionRange r{{0, 1, !takes_alpha(c, odd_end)}, {1, -1, !takes_alpha(c, other_odd)}};
  const double a = alpha(c), lo = r.lo.value(a), hi = r.hi.value(a);
  if (lo > hi || (lo == hi && !(r.lo.closed && r.hi.closed))) return std::nullopt;
  return r;
}

}  // namespace certimesh::stuffing
