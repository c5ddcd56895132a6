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
  // A number with the sign of value(p): positive, negative, zero (of either sign) or NaN
  // exactly where value(p) is, for meshers that read only signs (stencil digits, the
  // bisection of cut points). Its magnitude is the function's own: the default is value(p);
  // a triangle surface skips the closest-point distance and keeps its winding number there.
  virtual double sign(const Vec3d& p) const { return value(p); }
  // sign(b), derived from sign_a = sign(a) (or a previous sign_along to a) without
  // evaluating at b, where the function can prove it — a closed triangle surface counts its
  // crossings with the segment a→b. nullopt: call sign(b).
  virtual std::optional<double> sign_along(const Vec3d& /*a*/, double /*sign_a*/, const Vec3d& /*b*/) const { return std::nullopt; }
  // Whether sign_along can ever give a value (false: it is always nullopt, and a caller
  // skips looking for a known neighbour to continue from).
  virtual bool has_sign_along() const { return false; }
  // f at n points: out[k] = value(p[k]) exactly. Meshers evaluate lattice points and
  // bisection steps in batches through values() or signs(); a function with a cost per call
  // (one that calls into Python, say) overrides both. Called from any thread, like value().
  virtual void values(const Vec3d* p, double* out, size_t n) const {
    for (size_t k = 0; k < n; ++k) out[k] = value(p[k]);
  }
  // sign() at n points: out[k] = sign(p[k]) exactly.
  virtual void signs(const Vec3d* p, double* out, size_t n) const {
    for (size_t k = 0; k < n; ++k) out[k] = sign(p[k]);
  }
  // The batch size this function would like (0: none — it is called point by point, with
  // sign_along's continuation). Positive: the domain search hands it whole chunks of that
  // size, without continuation. Only timing depends on it, never the mesh.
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
