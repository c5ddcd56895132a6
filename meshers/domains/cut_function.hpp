// A cut function f: R³ → R; the domain is {p : f(p) ≥ 0} (positive inside).
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "meshers/domains/enclosure.hpp"

namespace certimesh {

struct Box3 {
  Vec3d lo, hi;
};

class CutFunction {
 public:
  virtual ~CutFunction() = default;
  // f(p). Must be a function of p (the same p always gives the same value).
  virtual double value(const Vec3d& p) const = 0;
  // f at n points: out[k] = value(p[k]) exactly. Meshers evaluate lattice points and
  // bisection steps in batches through this; a function with a cost per call (one that
  // calls into Python, say) overrides it. Called from any thread, like value().
  virtual void values(const Vec3d* p, double* out, size_t n) const {
    for (size_t k = 0; k < n; ++k) out[k] = value(p[k]);
  }
  // The batch size this function would like (0: no preference, the mesher's own grain).
  // Only timing depends on it, never the mesh.
  virtual int64_t preferred_batch() const { return 0; }
  // A box outside of which f < 0: the mesher's lattice never needs to leave it.
  virtual Box3 bounds() const = 0;
  // Points inside the domain, at least one per connected component, for continuation
  // (§3.1.1). Empty: the function cannot promise that, and the mesher scans the box.
  virtual std::vector<Vec3d> seeds() const { return {}; }
  // Where segment a→b (f(a) and f(b) of opposite signs) crosses the zero-surface, as a
  // fraction of the way from a, if the function knows it exactly; otherwise the mesher
  // bisects or interpolates.
  virtual std::optional<double> crossing(const Vec3d& /*a*/, const Vec3d& /*b*/) const { return std::nullopt; }
  // An enclosure of f over the closed box (every f(p), p in the box, lies inside), if the
  // function can give one; meshers use it to prove f < 0 on an element.
  virtual std::optional<Enclosure> range(const Box3& /*box*/) const { return std::nullopt; }
  // An upper bound on |f(p) − f(q)| / |p − q| (Lipschitz constant), +∞ when none is known.
  // Meshers that drop elements where f is "proven negative" rely on it being a true bound.
  virtual double lipschitz() const { return std::numeric_limits<double>::infinity(); }
  // Human-readable description, e.g. "torus(R=1, r=0.4)".
  virtual std::string describe() const = 0;
};

using CutFunctionPtr = std::shared_ptr<const CutFunction>;

}  // namespace certimesh
