#include "verifier/lattice/theorem14_symmetry.hpp"

#include <algorithm>
#include <array>

namespace certimesh::verifier::lattice::t14 {
namespace {

struct Range {
  Q6 lo, hi;
  bool lo_open = false, hi_open = false;
  bool is_I = false;
};

// x → x + n and x → n − x of r.
Range translated(const Range& r, int n) { return {r.lo + Q6::rational(n), r.hi + Q6::rational(n), r.lo_open, r.hi_open, r.is_I}; }
Range reflected(const Range& r, int n) { return {Q6::rational(n) - r.hi, Q6::rational(n) - r.lo, r.hi_open, r.lo_open, r.is_I}; }

// Does r meet [0, 1]?
bool meets_unit(const Range& r) {
  const int a = cmp(r.lo, Q6::rational(1)), b = cmp(r.hi, Q6::rational(0));
  return (a < 0 || (a == 0 && !r.lo_open)) && (b > 0 || (b == 0 && !r.hi_open));
}

// Is r inside (lo, hi) + n (open) or [lo, hi] + n (closed) for the n with r's lower end in reach?
bool inside_class(const Range& r, const Q6& lo, const Q6& hi, bool open) {
  for (int n = -6; n <= 6; ++n) {
    const Q6 l = lo + Q6::rational(n), h = hi + Q6::rational(n);
    const int a = cmp(r.lo, l), b = cmp(r.hi, h);
    const bool lo_ok = a > 0 || (a == 0 && (!open || r.lo_open));
    const bool hi_ok = b < 0 || (b == 0 && (!open || r.hi_open));
    if (lo_ok && hi_ok) return true;
  }
  return false;
}

}  // namespace

SymmetryReduction check_symmetry_reduction(const AxisRange& box_I, const AxisRange& box_J, const Q6& sigma) {
  SymmetryReduction out;
  const Range I{box_I.lo, box_I.hi, box_I.lo_open, box_I.hi_open, true};
  const Range J{box_J.lo, box_J.hi, box_J.lo_open, box_J.hi_open, false};
  std::vector<Range> images;
  for (const Range& base : {I, J})
    for (int n = -6; n <= 6; ++n)
      for (const Range& r : {translated(base, n), reflected(base, n)})
        if (meets_unit(r)) images.push_back(r);
  out.images = int(images.size());
  // The two classes of an axis coordinate: (σ, 3−σ) + Z (two points removed), [3−σ, 1+σ] + Z (three).
  for (const Range& r : images) {
    const bool ok = r.is_I ? inside_class(r, sigma, Q6::rational(3) - sigma, true) : inside_class(r, Q6::rational(3) - sigma, Q6::rational(1) + sigma, false);
    if (!ok) out.notes.push_back(std::string("an image of ") + (r.is_I ? "I" : "J") + " [" + r.lo.str() + ", " + r.hi.str() + "] leaves its class");
  }
  // Sweep: the union of the images covers [0, 1]. Sorted by lower end (closed before open).
  std::sort(images.begin(), images.end(), [](const Range& a, const Range& b) {
    const int c = cmp(a.lo, b.lo);
    return c != 0 ? c < 0 : (!a.lo_open && b.lo_open);
  });
  Q6 reach = Q6::rational(0);
  bool reach_closed = false;  // covered so far: [0, reach) or [0, reach]
  bool started = false;
  for (const Range& r : images) {
    const int c = cmp(r.lo, reach);
    const bool connects = started ? (c < 0 || (c == 0 && (reach_closed || !r.lo_open))) : (c < 0 || (c == 0 && !r.lo_open));
    if (!connects) break;
    started = true;
    const int d = cmp(r.hi, reach);
    if (d > 0) {
      reach = r.hi;
      reach_closed = !r.hi_open;
    } else if (d == 0) {
      reach_closed = reach_closed || !r.hi_open;
    }
  }
  const int e = cmp(reach, Q6::rational(1));
  const bool covered = started && (e > 0 || (e == 0 && reach_closed));
  if (!covered) out.notes.push_back("the images of I and J leave a gap in [0, 1] at " + reach.str());
  // Axis permutations: every I/J assignment to the axes is a permutation of a box's.
  for (int mask = 0; mask < 8; ++mask) {
    std::array<int, 3> axes{0, 1, 2};
    bool found = false;
    do {
      // After the permutation, the axes of type J must be the last ones (case id = 1 + #J).
      int j = 0;
      for (int i = 0; i < 3; ++i) j += mask >> axes[i] & 1;
      bool sorted = true;
      for (int i = 0; i < 3; ++i) sorted = sorted && (((mask >> axes[i]) & 1) != 0) == (i >= 3 - j);
      found = found || sorted;
    } while (!found && std::next_permutation(axes.begin(), axes.end()));
    if (found) ++out.patterns;
    else out.notes.push_back("axis types " + std::to_string(mask) + " are no permutation of a box");
  }
  out.holds = out.notes.empty() && out.patterns == 8;
  return out;
}

}  // namespace certimesh::verifier::lattice::t14
