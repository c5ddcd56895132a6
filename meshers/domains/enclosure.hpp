// Enclosure: a closed interval [lo, hi] of doubles with +, −, ×, √, min, max that round
// outward without touching the rounding mode.
//
// Guarantee (under the default round-to-nearest mode): IEEE 754 rounds +, −, ×, √ correctly,
// so the exact result lies within one ulp of the computed one; each endpoint is moved one
// ulp outward (nextafter), hence the exact result of every operation on any values inside
// the operands lies inside the result. Used by cut functions to bound themselves over a box;
// the proof engine has its own interval types (verifier/interval/).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

namespace certimesh {

struct Enclosure {
  double lo, hi;

  static Enclosure point(double v) { return {v, v}; }
  static Enclosure widen(double lo, double hi) {
    return {std::nextafter(lo, -std::numeric_limits<double>::infinity()), std::nextafter(hi, std::numeric_limits<double>::infinity())};
  }
  friend Enclosure operator+(const Enclosure& a, const Enclosure& b) { return widen(a.lo + b.lo, a.hi + b.hi); }
  friend Enclosure operator-(const Enclosure& a, const Enclosure& b) { return widen(a.lo - b.hi, a.hi - b.lo); }
  friend Enclosure operator-(const Enclosure& a) { return {-a.hi, -a.lo}; }
  friend Enclosure operator*(const Enclosure& a, const Enclosure& b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return widen(*std::min_element(p, p + 4), *std::max_element(p, p + 4));
  }
  // x² over the interval (tighter than x·x when it contains 0).
  friend Enclosure square(const Enclosure& a) {
    const double m = std::max(a.lo * a.lo, a.hi * a.hi);
    if (a.lo <= 0 && a.hi >= 0) return {0, std::nextafter(m, std::numeric_limits<double>::infinity())};
    return widen(std::min(a.lo * a.lo, a.hi * a.hi), m);
  }
  friend Enclosure sqrt(const Enclosure& a) {
    const Enclosure w = widen(std::sqrt(std::max(0.0, a.lo)), std::sqrt(std::max(0.0, a.hi)));
    return {std::max(0.0, w.lo), w.hi};
  }
  // |x| over the interval.
  friend Enclosure abs(const Enclosure& a) {
    if (a.lo >= 0) return a;
    if (a.hi <= 0) return -a;
    return {0, std::max(-a.lo, a.hi)};
  }
  friend Enclosure max(const Enclosure& a, const Enclosure& b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }
  friend Enclosure min(const Enclosure& a, const Enclosure& b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
};

}  // namespace certimesh
