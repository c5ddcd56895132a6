#include "verifier/lattice/lemma11.hpp"

#include <chrono>

#include "verifier/lattice/proposition2.hpp"

namespace certimesh::verifier::lattice {

namespace lat = certimesh::lattice;

Lemma11Result prove_lemma11(const Lemma11Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Lemma11Result r;
  r.unit = o.unit;
  r.max_radius2 = o.max_radius2 ? *o.max_radius2 : covering_radius2_on_grid(lat::BCC(1), o.unit);
  const LatticeSymmetry sym(lat::SC(0), lat::SC(0), o.unit);
  TetClassifier all(sym);
  ExactCos lo{1, 1}, hi{-1, 1};  // cos 0°, cos 180°: widened below
  bool any = false;
  const auto test = [&](const Tet& t, const Circumsphere& s, bool planted) {
    const TetFacts f = tet_facts(t, s);
    if (!any || compare_cos(f.cos_min_dihedral(), lo) > 0) lo = f.cos_min_dihedral();
    if (!any || compare_cos(f.cos_max_dihedral(), hi) < 0) hi = f.cos_max_dihedral();
    any = true;
    if (!planted) all.add(t);
    for (int e = 0; e < 6; ++e) {
      if (angle_below(f.cos[e], kCos30))
        r.counterexamples.push_back({t, e, angle_deg_decimal(f.cos[e], 4), "dihedral angle below 30°"});
      else if (angle_above(f.cos[e], kCos135))
        r.counterexamples.push_back({t, e, angle_deg_decimal(f.cos[e], 4), "dihedral angle above 135°"});
    }
  };
  r.stats = enumerate_tetrahedra({lat::SC(0), lat::SC(0), o.unit, r.max_radius2}, [&](const Tet& t, const Circumsphere& s) { test(t, s, false); });
  for (const Tet& t : o.planted) {
    const Circumsphere s = circumsphere(t);
    if (!s.degenerate() && s.radius2() <= r.max_radius2) test(t, s, true);
  }
  r.orbits = all.orbit_count();
  const auto classes = all.classes();
  r.classes = int64_t(classes.size());
  for (const TetClass& c : classes) {
    const bool amin = angle_equals(c.facts.cos_min_dihedral(), kCos30), amax = angle_equals(c.facts.cos_max_dihedral(), kCos135);
    if (amin || amax) r.attaining.push_back({c.orbits.front().example, c.facts, amin, amax, int64_t(c.orbits.size())});
  }
  r.min_dihedral = angle_deg_decimal(lo, 4);
  r.max_dihedral = angle_deg_decimal(hi, 4);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace certimesh::verifier::lattice
