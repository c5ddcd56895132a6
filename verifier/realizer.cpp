#include "verifier/realizer.hpp"

#include <cmath>
#include <set>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/uniform_stuffer.hpp"
#include "verifier/segment_eval.hpp"

namespace certimesh::verifier {
namespace {

using stuffing::Sign;
using Key = std::array<int64_t, 3>;
Key key(const Vec3i& p) { return {p.x, p.y, p.z}; }

double alpha_of(bcc::EdgeColor c, const cases::RowSpec& row) { return c == bcc::EdgeColor::Black ? row.alpha_long : row.alpha_short; }

// The segment parameter s for λ, pulled 1e-9 of the segment inside both ends. Open ends
// must be; closed ends too, because an end at exactly α from a lattice point does not
// survive the mesher's fractions measured from the other end (1 − (1 − α) ≠ α in doubles).
// The lattice point itself (s = 0, an exact zero) is kept.
double param(const cases::Segment& sg, double lambda, const cases::RowSpec& row) {
  const double lo = alpha_value<double>(sg.lo, sg.color, row), hi = alpha_value<double>(sg.hi, sg.color, row);
  double s = lo + lambda * (hi - lo);
  if (s == 0) return 0;  // only a 0 vertex's own lattice point has s = 0
  const double inset = 1e-9 * std::fabs(hi - lo);
  if (s <= lo + inset) s = lo + inset;
  if (s >= hi - inset) s = hi - inset;
  return s;
}

}  // namespace

std::array<double, 4> witness_parameters(const AngleProblem& p, const cases::TetCase& c, const std::array<double, 3>& lambda,
                                         const cases::RowSpec& row) {
  std::array<double, 4> s;
  for (int k = 0; k < 4; ++k) s[k] = param(c.v[k].seg, 0.5, row);
  int dim = 0;
  const int movable = p.kind == AngleKind::Dihedral ? 2 : 3;
  for (int q = 0; q < movable; ++q) {
    const int k = p.at[q];
    if (p.seg[q].is_point()) continue;
    s[k] = param(c.v[k].seg, lambda[dim++], row);
  }
  if (p.kind == AngleKind::Dihedral)
    for (int q = 2; q < 4; ++q) s[p.at[q]] = param(c.v[p.at[q]].seg, p.endpoint[q] == 1 ? 1.0 : 0.0, row);
  return s;
}

Realization realize(const cases::TetCase& c, const std::array<double, 4>& s, const cases::RowSpec& row) {
  Realization r;
  r.s = s;
  const auto& off = bcc::kOrientations[c.orientation].offset;
  std::array<Sign, 4> label;
  for (int v = 0; v < 4; ++v) label[v] = c.tet < 0 ? Sign::Zero : stuffing::pattern_sign(c.pattern, v);
  // Which case vertex is which BCC vertex, and where each output vertex sits.
  std::array<int, 4> bcc_of{-1, -1, -1, -1};
  const auto& entry = stuffing::StencilTable::standard().entry(c.orientation, c.pattern);
  const auto& ref = c.tet < 0 ? std::array<uint8_t, 4>{0, 1, 2, 3} : entry.tets[c.tet].ref;
  for (int k = 0; k < 4; ++k) {
    const cases::Segment& sg = c.v[k].seg;
    r.position[k] = Vec3d(sg.P) + s[k] * Vec3d(sg.D);
    if (!stuffing::is_cut_ref(ref[k])) bcc_of[k] = ref[k];
  }
  std::map<Key, double>& val = r.config.values;
  // Original sign of each BCC vertex: labels, then warps.
  std::array<int, 4> sigma{};  // +1 / −1 / 0
  std::array<Vec3i, 4> target{};
  std::array<bool, 4> warped{};
  for (int v = 0; v < 4; ++v) sigma[v] = label[v] == Sign::Plus ? 1 : label[v] == Sign::Minus ? -1 : 0;
  for (int k = 0; k < 4; ++k) {
    const int v = bcc_of[k];
    if (v < 0 || label[v] != Sign::Zero || s[k] == 0) continue;
    warped[v] = true;
    const cases::Segment& sg = c.v[k].seg;
    target[v] = s[k] > 0 ? sg.P + sg.D : sg.P - sg.D;
  }
  // Warped vertices: sign opposite to their target's. Resolve targets that are themselves
  // warped tetrahedron vertices by fixing those first (no cycles: no-mutual-warp).
  for (int pass = 0; pass < 4; ++pass)
    for (int v = 0; v < 4; ++v) {
      if (!warped[v] || sigma[v] != 0) continue;
      int tsign = 0;
      bool in_tet = false;
      for (int u = 0; u < 4; ++u)
        if (off[u] == target[v]) {
          in_tet = true;
          tsign = sigma[u];
        }
      if (!in_tet) sigma[v] = 1;  // free choice; the target then gets −1
      else if (tsign != 0) sigma[v] = -tsign;
    }
  std::set<Key> fixed;  // points whose value is forced
  for (int v = 0; v < 4; ++v) {
    val[key(off[v])] = double(sigma[v]);
    fixed.insert(key(off[v]));
  }
  for (int v = 0; v < 4; ++v)
    if (warped[v] && !fixed.count(key(target[v]))) {
      val[key(target[v])] = -double(sigma[v]);
      fixed.insert(key(target[v]));
    }
  // Prescribed cuts: warps and cut-point vertices.
  for (int k = 0; k < 4; ++k) {
    const cases::Segment& sg = c.v[k].seg;
    if (c.v[k].kind == cases::PlacementKind::Cut) {
      r.config.set_cut(sg.P, sg.P + sg.D, s[k]);
    } else if (c.v[k].kind == cases::PlacementKind::Zero && s[k] != 0) {
      r.config.set_cut(sg.P, s[k] > 0 ? sg.P + sg.D : sg.P - sg.D, std::fabs(s[k]));
    }
  }
  // Points that must keep their state: unwarped tetrahedron vertices and warp targets keep
  // their sign and must not be violated; warped ones must warp to their own target first.
  std::vector<Vec3i> relevant;
  std::map<Key, int> role;  // 0 unwarped tet vertex, 1 warped tet vertex, 2 warp target
  for (int v = 0; v < 4; ++v) {
    relevant.push_back(off[v]);
    role[key(off[v])] = warped[v] ? 1 : 0;
  }
  for (int v = 0; v < 4; ++v)
    if (warped[v] && !role.count(key(target[v]))) {
      relevant.push_back(target[v]);
      role[key(target[v])] = 2;
    }
  // Neighbours take the sign that puts no cut next to a relevant point.
  for (const Vec3i& x : relevant) {
    const double want = val.count(key(x)) ? val[key(x)] : -1.0;
    if (want == 0) continue;  // an exact zero has no cuts
    for (int d = 0; d < 14; ++d) {
      const Vec3i n = x + bcc::kDirections[d];
      if (!val.count(key(n))) val[key(n)] = want > 0 ? 1.0 : -1.0;
    }
  }
  // Every sign change on an edge at a relevant point gets a cut that harms no one: central
  // when there is a central part; otherwise (α = 1/2) next to an outside point, or next to
  // a warped tetrahedron vertex but farther than its own target.
  const double tiny = 2.5e-10;
  for (const Vec3i& x : relevant)
    for (int d = 0; d < 14; ++d) {
      const Vec3i n = x + bcc::kDirections[d];
      const double vx = val.count(key(x)) ? val[key(x)] : -1.0, vn = val.count(key(n)) ? val[key(n)] : -1.0;
      if (!((vx > 0 && vn < 0) || (vx < 0 && vn > 0))) continue;
      const Key kx = key(x), kn = key(n);
      if (r.config.cuts.count(kx < kn ? std::make_pair(kx, kn) : std::make_pair(kn, kx))) continue;
      const double alpha = alpha_of(d < 6 ? bcc::EdgeColor::Black : bcc::EdgeColor::Red, row);
      double t = 0.5;  // from x
      if (alpha >= 0.5) {
        const int rx = role.count(kx) ? role[kx] : 3, rn = role.count(kn) ? role[kn] : 3;  // 3: unconstrained
        if (rn == 3) t = 0.75;
        else if (rx == 3) t = 0.25;
        else if (rn == 1) t = 0.5 + tiny;
        else if (rx == 1) t = 0.5 - tiny;
      }
      r.config.set_cut(x, n, t);
    }
  // Warping order: the tetrahedron's vertices first, a warped vertex before the
  // 0-labelled vertex it warps toward.
  std::vector<int> order;
  std::array<bool, 4> placed{};
  for (int round = 0; round < 4; ++round)
    for (int v = 0; v < 4; ++v) {
      if (placed[v]) continue;
      bool blocked = false;  // someone warps toward v and is not placed yet
      for (int u = 0; u < 4; ++u) blocked |= !placed[u] && u != v && warped[u] && target[u] == off[v];
      if (blocked && round < 3) continue;
      placed[v] = true;
      order.push_back(v);
    }
  for (int v : order) r.config.order.push_back(off[v]);
  return r;
}

int64_t emitted_at(const TetMesh& mesh, const std::array<Vec3d, 4>& want, std::array<Vec3d, 4>* P, int64_t from) {
  const auto near = [](const Vec3d& a, const Vec3d& b) { return std::fabs(a.x - b.x) + std::fabs(a.y - b.y) + std::fabs(a.z - b.z) < 1e-9; };
  for (size_t t = size_t(from); t < mesh.tets.size(); ++t) {
    bool all = true;
    for (int k = 0; k < 4 && all; ++k) {
      bool hit = false;
      for (int32_t v : mesh.tets[t])
        if (near(mesh.vertices[size_t(v)], want[size_t(k)])) (*P)[size_t(k)] = mesh.vertices[size_t(v)], hit = true;
      all = hit;
    }
    if (all) return int64_t(t);
  }
  return -1;
}

double witness_angle_deg(const AngleProblem& p, const std::array<Vec3d, 4>& P) {
  const auto at = [&](int q) { return P[size_t(p.at[q])]; };
  return p.kind == AngleKind::Dihedral ? dihedral_deg(at(0), at(1), at(2), at(3)) : plane_deg(at(0), at(1), at(2));
}

Replay replay(const Realization& r, const AngleProblem& p, const cases::RowSpec& row, bool keep_qz) {
  Replay out;
  const auto f = make_lattice_config_function(r.config, 1.0);
  stuffing::StuffingOptions o;
  o.spacing = 1.0;
  o.alpha_long = row.alpha_long;
  o.alpha_short = row.alpha_short;
  o.alpha_row.reset();
  o.ordered_warping = row.ordered_warping;
  o.warping = row.warping;  // the rule the cases were enumerated under
  o.quadruple_zero = keep_qz ? stuffing::QuadrupleZero::Keep : stuffing::QuadrupleZero::Discard;
  o.order_first = r.config.order;
  const auto res = stuffing::stuff_uniform(*f, o);
  // Find the emitted tetrahedron with the expected vertex positions (world = doubled/2).
  std::array<Vec3d, 4> want;
  for (int k = 0; k < 4; ++k) want[k] = 0.5 * r.position[k];
  std::array<Vec3d, 4> P;
  if (emitted_at(res.mesh, want, &P) >= 0) {
    out.found = true;
    out.angle_deg = witness_angle_deg(p, P);
    return out;
  }
  out.why = "no emitted tetrahedron at the witness positions (" + std::to_string(res.mesh.tets.size()) + " tetrahedra emitted)";
  return out;
}

}  // namespace certimesh::verifier
