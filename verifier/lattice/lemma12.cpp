#include "verifier/lattice/lemma12.hpp"

#include <chrono>

#include "verifier/lattice/proposition2.hpp"

namespace certimesh::verifier::lattice {

namespace lat = certimesh::lattice;

Lemma12Result prove_lemma12(const Lemma12Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Lemma12Result r;
  r.unit = o.unit;
  r.max_radius2 = o.max_radius2 ? *o.max_radius2 : covering_radius2_on_grid(lat::SC(0), o.unit);
  const LatticeSymmetry sym(lat::BCC(0), lat::SC(0), o.unit);
  TetClassifier all(sym), bad(sym);
  const auto test = [&](const Tet& t, const Circumsphere& s, bool planted) {
    if (!planted) all.add(t);
    const TetFacts f = tet_facts(t, s);
    int edge = -1;
    for (int e = 0; e < 6 && edge < 0; ++e)
      if (angle_below(f.cos[e], kCosArccosSqrt6over3) || angle_above(f.cos[e], kCosArccosMinusSqrt3over3)) edge = e;
    if (edge < 0) return;
    ++r.bad_angle;
    if (!planted) bad.add(t);
    if (!lattice_point_strictly_inside(s, lat::SC(0), o.unit))
      r.counterexamples.push_back({t, edge, angle_deg_decimal(f.cos[edge], 4), "angle outside [arccos(√6/3), arccos(−√3/3)] and no SC_0 point inside the circumsphere"});
  };
  r.stats = enumerate_tetrahedra({lat::BCC(0), lat::SC(0), o.unit, r.max_radius2}, [&](const Tet& t, const Circumsphere& s) { test(t, s, false); });
  for (const Tet& t : o.planted) {
    const Circumsphere s = circumsphere(t);
    if (!s.degenerate() && s.radius2() <= r.max_radius2) test(t, s, true);
  }
  r.orbits = all.orbit_count();
  r.bad_orbits = bad.orbit_count();
  r.bad_classes = int64_t(bad.classes().size());
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace certimesh::verifier::lattice
