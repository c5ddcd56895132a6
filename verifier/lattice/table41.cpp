#include "verifier/lattice/table41.hpp"

#include <chrono>

#include "verifier/lattice/proposition2.hpp"

namespace certimesh::verifier::lattice {

namespace lat = certimesh::lattice;

Table41Part table41_part(const Table41Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Table41Part part;
  part.fine = o.fine;
  part.coarse = o.coarse ? *o.coarse : lat::next_coarser(o.fine);
  part.unit = o.unit;
  part.radius_from_lemma10 = !o.max_radius2;
  part.max_radius2 = o.max_radius2 ? *o.max_radius2 : covering_radius2_on_grid(part.coarse, o.unit);

  const LatticeSymmetry sym(part.fine, part.coarse, part.unit);
  TetClassifier classifier(sym);
  part.stats = enumerate_tetrahedra({part.fine, part.coarse, part.unit, part.max_radius2}, [&](const Tet& t, const Circumsphere& s) {
    if (lattice_point_strictly_inside(s, part.coarse, part.unit)) return;
    ++part.empty_tetrahedra;
    classifier.add(t);
  });
  part.orbits = classifier.orbit_count();
  for (const TetClass& c : classifier.classes()) {
    Table41Row r;
    r.lattice = lat::kind_name(part.fine.kind);
    r.min_dihedral = angle_deg_decimal(c.facts.cos_min_dihedral(), 4);
    r.max_dihedral = angle_deg_decimal(c.facts.cos_max_dihedral(), 4);
    r.radius_edge = sqrt_decimal(c.facts.radius_edge2, 4);
    int inside = 0;
    for (const TetOrbit& orb : c.orbits)
      inside += lattice_point_strictly_inside(circumsphere(orb.example), part.fine, part.unit) ? 1 : 0;
    r.same_lattice_inside = inside == int(c.orbits.size());
    r.same_lattice_inside_mixed = inside != 0 && inside != int(c.orbits.size());
    r.example = c.orbits.front().example;
    r.facts = c.facts;
    r.orbits = int64_t(c.orbits.size());
    r.members = c.members;
    part.rows.push_back(r);
  }
  part.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return part;
}

Table41 table41() {
  Table41 t;
  t.parts.push_back(table41_part({lat::SC(0), std::nullopt, 0, std::nullopt}));
  t.parts.push_back(table41_part({lat::BCC(1), std::nullopt, 0, std::nullopt}));
  return t;
}

}  // namespace certimesh::verifier::lattice
