#include "verifier/lattice/theorem14.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <mpfr.h>

#include "verifier/interval/atan2_bounds.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/lattice/decimal.hpp"
#include "verifier/lattice/exact_tet.hpp"
#include "verifier/lattice/theorem14_exact.hpp"
#include "verifier/lattice/theorem14_geometry.hpp"
#include "verifier/lattice/theorem14_min_angle30.hpp"
#include "verifier/lattice/theorem14_objective.hpp"
#include "verifier/lattice/theorem14_symmetry.hpp"

namespace certimesh::verifier::lattice {

std::string outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Proven: return "proven";
    case Outcome::Counterexample: return "counterexample";
    case Outcome::Undecided: return "undecided";
  }
  return "?";
}

Outcome Theorem14Result::outcome() const {
  Outcome o = reduction == Outcome::Proven ? Outcome::Proven : Outcome::Undecided;
  for (const auto& c : cases)
    for (Outcome x : {c.connectivity, c.angles}) {
      if (x == Outcome::Counterexample) return Outcome::Counterexample;
      if (x == Outcome::Undecided) o = Outcome::Undecided;
    }
  return cases.empty() ? Outcome::Undecided : o;
}

const char* objective_name(Objective o) {
  switch (o) {
    case Objective::MinDihedralCot: return "min dihedral";
    case Objective::MaxDihedralNegCot: return "max dihedral";
    case Objective::RadiusEdgeRatioSquared: return "max radius-edge";
  }
  return "?";
}

std::vector<std::string> Theorem14Result::failure_lines() const {
  std::vector<std::string> out;
  for (const auto& c : cases)
    for (const auto& n : c.notes) out.push_back("case " + std::to_string(c.id) + ": " + n);
  for (const auto& n : notes) out.push_back(n);
  return out;
}

namespace {

using t14::Geometry;
using t14::ObjectiveMax;
using t14::dec;

// An enclosure [lo, hi] of a value in an objective's space (cot, −cot or ratio squared).
struct ObjectiveEnclosure {
  double lo = 0, hi = 0;
};

ObjectiveEnclosure cot_enclosure(const ExactCos& c) {
  MpfrInterval::PrecisionScope ps(128);
  const auto m = [](i128 v) { return MpfrInterval((long long)v); };
  const MpfrInterval x = m(c.x), s = sqrt(m(c.d - c.x * c.x));
  const MpfrInterval r = x / s;
  return {r.lower(), r.upper()};
}
ObjectiveEnclosure ratio_enclosure(const Ratio& r) {
  MpfrInterval::PrecisionScope ps(128);
  const MpfrInterval v = MpfrInterval((long long)r.num) / MpfrInterval((long long)r.den);
  return {v.lower(), v.upper()};
}

// The exact extremes of the tetrahedra without p, as enclosures in each objective's space:
// cot of the smallest lattice angle, −cot of the largest, the largest ratio squared.
std::array<ObjectiveEnclosure, kObjectives> lattice_objective_values(const t14::LatticeTets& lt) {
  const ObjectiveEnclosure mx = cot_enclosure(lt.max_angle.cos);
  return {cot_enclosure(lt.min_angle.cos), ObjectiveEnclosure{-mx.hi, -mx.lo}, ratio_enclosure(lt.max_ratio.ratio2)};
}

const t14::LatticeExtreme& lattice_extreme(const t14::LatticeTets& lt, Objective obj) {
  switch (obj) {
    case Objective::MinDihedralCot: return lt.min_angle;
    case Objective::MaxDihedralNegCot: return lt.max_angle;
    case Objective::RadiusEdgeRatioSquared: break;
  }
  return lt.max_ratio;
}

std::string decimal3(double lo, double hi, bool& ambiguous) {
  mpfr_t a, b;
  mpfr_init2(a, 64);
  mpfr_init2(b, 64);
  mpfr_set_d(a, lo, MPFR_RNDD);
  mpfr_set_d(b, hi, MPFR_RNDU);
  std::string s;
  ambiguous = false;
  try {
    s = enclosure_decimal(a, b, 3, DecimalRounding::Nearest).str();
  } catch (const std::exception&) {
    ambiguous = true;
    s = enclosure_decimal(a, b, 4, DecimalRounding::Down).str() + "…" + enclosure_decimal(a, b, 4, DecimalRounding::Up).str();
  }
  mpfr_clear(a);
  mpfr_clear(b);
  return s;
}

// The printed value of an extremum: "≈31.962°", "30.0000…30.0001°", with " (*)" for a
// unit-cube shape.
void set_text(Extremum& e, const char* unit) {
  bool amb = false;
  const std::string v = decimal3(e.lo, e.hi, amb);
  e.text = (amb ? "" : "≈") + v + unit + (e.source.rfind("unit cube", 0) == 0 ? " (*)" : "");
}

// The extremum of an objective from its search: the objective enclosure [W, UB] (a
// lattice value enters with its exact enclosure), where it is attained, converted to
// degrees or to the ratio.
Extremum extremum_of(const Geometry& g, const ObjectiveMax& b, Objective obj, const t14::LatticeExtreme& lat, const ObjectiveEnclosure& latv) {
  Extremum e;
  double vlo = b.W, vhi = b.UB;
  if (b.witness_tet < 0) {
    vlo = latv.lo;
    vhi = std::max(latv.hi, b.UB);
    e.source = lat.source;
    e.at = lat.where;
    e.on_open_face = false;
  } else {
    const t14::StarTet& s = g.star[b.witness_tet];
    e.source = "tetrahedron (p, " + t14::point_str(s.a) + ", " + t14::point_str(s.b) + ", " + t14::point_str(s.c) + ")";
    e.at = t14::point_str(b.at);
    e.on_open_face = b.at.open[0] || b.at.open[1] || b.at.open[2];
  }
  if (obj == Objective::MinDihedralCot) {
    const AngleRangeDeg a = atan2_bounds(1.0, 1.0, vlo, vhi);
    e.lo = a.lo_deg;
    e.hi = a.hi_deg;
  } else if (obj == Objective::MaxDihedralNegCot) {
    const AngleRangeDeg a = atan2_bounds(1.0, 1.0, -vhi, -vlo);
    e.lo = a.lo_deg;
    e.hi = a.hi_deg;
  } else {
    Interval r = sqrt(Interval(std::max(vlo, 0.0), vhi));
    e.lo = r.lower();
    e.hi = r.upper();
  }
  return e;
}

// Sizes of the enumeration, connectivity and the tetrahedra without p (exact).
Theorem14Case exact_part(Geometry& g, t14::LatticeTets& lt, const Theorem14Options& opt) {
  Theorem14Case c;
  c.id = g.id;
  c.box = g.name;
  c.removed = int(g.removed_count);
  c.face_vertices = int(g.F.size());
  c.facets = int(g.facets.size());
  c.p_tetrahedra = int(g.star.size());
  const t14::Connectivity con = t14::check_connectivity(g);
  c.connectivity_checks = con.checks;
  c.connectivity = con.outcome;
  for (const auto& n : con.notes) c.notes.push_back("connectivity: " + n);
  if (opt.mutate_before_lattice_tetrahedra) opt.mutate_before_lattice_tetrahedra(g);
  lt = t14::lattice_tetrahedra(g);
  c.lattice_spheres = lt.spheres_kept;
  c.lattice_tetrahedra = lt.tets_kept;
  for (const auto& n : lt.notes) c.notes.push_back("lattice tetrahedra: " + n);
  return c;
}

// The three objectives by branch and bound over the tetrahedra with vertex p, their
// extremes and printed values. Returns whether a box stayed undecided.
bool bound_objectives(const Geometry& g, const std::vector<t14::TetD>& tets, const t14::LatticeTets& lt, const Theorem14Options& opt,
                      Theorem14Case& c) {
  const auto latv = lattice_objective_values(lt);
  t14::ObjectiveSearchSettings s;
  s.max_depth = opt.max_depth;
  std::array<ObjectiveMax, kObjectives> b;
  for (int o = 0; o < kObjectives; ++o) b[o] = t14::maximize_objective(g, tets, Objective(o), latv[o].lo, s, opt.observer);
  c.boxes = b[0].boxes + b[1].boxes + b[2].boxes;
  bool undecided = false;
  std::array<Extremum*, kObjectives> e{&c.min_dih, &c.max_dih, &c.max_ratio};
  for (int o = 0; o < kObjectives; ++o) {
    const Objective obj = Objective(o);
    *e[o] = extremum_of(g, b[o], obj, lattice_extreme(lt, obj), latv[o]);
    for (const auto& u : b[o].undecided) {
      c.notes.push_back(std::string(objective_name(obj)) + ": undecided " + u);
      undecided = true;
    }
  }
  set_text(c.min_dih, "°");
  set_text(c.max_dih, "°");
  set_text(c.max_ratio, "");
  c.min_dihedral = c.min_dih.text;
  c.max_dihedral = c.max_dih.text;
  c.max_radius_edge = c.max_ratio.text;
  c.min_dihedral_value = std::round(0.5 * (c.min_dih.lo + c.min_dih.hi) * 1000) / 1000;
  c.max_dihedral_value = std::round(0.5 * (c.max_dih.lo + c.max_dih.hi) * 1000) / 1000;
  c.max_radius_edge_value = std::round(0.5 * (c.max_ratio.lo + c.max_ratio.hi) * 1000) / 1000;
  c.attained_at = c.min_dih.at;
  return undecided;
}

// The statement of Theorem 14 for this box: [30°, 127.903°] and 1.368. The interval
// enclosures decide every threshold except the infimum 30° of case 3 (a p-tetrahedron as
// p tends to the open-face corner (σ, 3−σ, 3−σ)), which is decided exactly by
// prove_min_angle_30.
void decide_statement(const Geometry& g, const std::vector<t14::TetD>& tets, const Theorem14Options& opt, bool undecided, Theorem14Case& c) {
  const double kMaxDeg = 127.903, kMaxRatio = 1.368;
  bool fail = false;
  if (c.min_dih.hi < 30.0) {
    fail = true;
    c.notes.push_back("min dihedral " + dec(c.min_dih.hi, 6) + "° < 30° at p = " + c.min_dih.at + " (" + c.min_dih.source + ")");
  }
  if (c.max_dih.lo > kMaxDeg) {
    fail = true;
    c.notes.push_back("max dihedral " + dec(c.max_dih.lo, 6) + "° > 127.903° at p = " + c.max_dih.at + " (" + c.max_dih.source + ")");
  }
  if (c.max_ratio.lo > kMaxRatio) {
    fail = true;
    c.notes.push_back("radius-edge ratio " + dec(c.max_ratio.lo, 6) + " > 1.368 at p = " + c.max_ratio.at + " (" + c.max_ratio.source + ")");
  }
  bool min_ok = c.min_dih.lo >= 30.0;
  if (!min_ok && c.min_dih.hi >= 30.0) {
    // The infimum is 30° to within the enclosure: decide ">= 30°" exactly at the corner.
    const t14::MinAngle30 s = t14::prove_min_angle_30(g, tets, opt.max_depth, 200000, opt.observer);
    c.boxes += s.boxes;
    for (const auto& n : s.notes) c.notes.push_back(n);
    if (s.outcome == Outcome::Counterexample) fail = true;
    min_ok = s.outcome == Outcome::Proven;
    if (min_ok) {
      c.min_dih.lo = std::max(c.min_dih.lo, 30.0);
      set_text(c.min_dih, "°");
      c.min_dihedral = c.min_dih.text;
      c.notes.push_back("min dihedral >= 30° proven: interval bounds away from the limit point, and " + std::to_string(s.exact_corners) +
                        " exact Q(√6) checks at box corners and along closure edges where the bound is monotone");
    }
  }
  const bool ok = min_ok && c.max_dih.hi < kMaxDeg && c.max_ratio.hi < kMaxRatio;
  if (fail)
    c.angles = Outcome::Counterexample;
  else if (ok && !undecided)
    c.angles = Outcome::Proven;
  else {
    c.angles = Outcome::Undecided;
    if (!ok) c.notes.push_back("angle bounds not decided against [30°, 127.903°] / 1.368");
  }
}

Theorem14Case prove_case(int id, const Theorem14Options& opt) {
  Geometry g = t14::build_geometry(id, opt.sigma_scale);
  if (opt.mutate_before_connectivity) opt.mutate_before_connectivity(g);
  t14::LatticeTets lt;
  Theorem14Case c = exact_part(g, lt, opt);
  const std::vector<t14::TetD> tets = t14::star_tets(g);
  // The angles rest on the complete list of tetrahedra without p: if that list's sanity
  // check failed, they are undecided.
  const bool undecided = bound_objectives(g, tets, lt, opt, c) || !lt.consistent;
  decide_statement(g, tets, opt, undecided, c);
  return c;
}

}  // namespace

Theorem14Result prove_theorem14(const Theorem14Options& options) {
  Theorem14Result r;
  // The boxes of cases 1 (I³) and 4 (J³) give I and J as the proof uses them.
  const t14::SymmetryReduction red =
      t14::check_symmetry_reduction(t14::build_geometry(1, options.sigma_scale).box[0], t14::build_geometry(4, options.sigma_scale).box[0], Q6::make(2, 1, 4));
  r.reduction = red.holds ? Outcome::Proven : Outcome::Undecided;
  for (const auto& n : red.notes) r.notes.push_back("reduction to four boxes: " + n);
  for (int id = 1; id <= 4; ++id) {
    if (options.only_case != 0 && options.only_case != id) continue;
    if (options.progress) std::fprintf(stderr, "theorem-14: case %d ...\n", id);
    r.cases.push_back(prove_case(id, options));
  }
  if (options.sigma_scale != 1.0) r.notes.push_back("σ scaled by " + dec(options.sigma_scale, 6) + " (the same points removed): not the theorem's σ");
  return r;
}

}  // namespace certimesh::verifier::lattice
