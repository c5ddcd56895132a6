// Lattice refinement on CGAL's Delaunay_triangulation_3 (thesis Algorithms 1–6).
// The only translation unit that includes CGAL's triangulation; see lattice_refinement.hpp for
// the contract. The exact radicals (exact_radicals.*), the lattice-point choices
// (lattice_choice.*) and the exact quality test (quality_test.*) live beside it.
//
// How the loop runs. A FIFO queue holds cells, each as its handle and the serial number it
// was given when first queued (CellInfo; every cell new after an insertion is incident to
// the new vertex and numbered then). A numbered cell clears its flag in the refiner's live
// table when CGAL destroys it, so a popped entry is live iff its serial's flag is set; a
// destroyed cell's slot may be reused, never its serial. (A Delaunay cell destroyed by an
// insertion never comes back — the new vertex stays in its circumsphere — so this skips
// exactly the queued vertex quadruples that are no longer a cell.) Popping a live cell:
//   * infinite cell (a convex-hull facet): the empty-half-space rule of §4.4.1 — if the open
//     half-space beyond the facet meets Ω's bounding box (decided by CGAL's exact orientation
//     predicate on the box corners; Ω ⊂ bounds() is the CutFunction contract), the facet is
//     a fictive tetrahedron with infinite circumradius and goes to quality enforcement.
//   * finite cell proven outside Ω (f(centroid) + L·radius < 0 with a rounding margin):
//     ignored now and dropped from the output (conservative: kept whenever not proven out,
//     by the shape's interval enclosure over the tetrahedron's box or its Lipschitz bound).
//   * otherwise, size enforcement, then quality enforcement:
//       size: the search for empty balls centred in Ω. Candidates: (1) the circumcentre c
//         (a Voronoi vertex) when f(c) ≥ 0 and R > s(c): the closed ball B(c, s(c)) is
//         empty; (2) for each facet, the Voronoi edge (segment to the neighbour's
//         circumcentre, or the ray to infinity for a hull facet, clipped to the bounding
//         box) when f changes sign along it: bisection finds q ∈ Ω on ∂Ω's side; q is
//         equidistant to the facet's three vertices and no vertex is nearer, so B(q, s(q))
//         is empty iff |q − a| > s(q). Each edge is looked at from both cells, so an edge
//         whose far cell changed is re-examined when the new cell is popped.
//         Not searched: Voronoi faces tangent to ∂Ω and cell interiors ∩ ∂Ω (e.g. a box
//         corner strictly inside a Voronoi cell). The guarantee that is checked (every
//         circumradius whose centre lies in Ω is ≤ s(centre)) needs only candidate (1).
//       quality: exact test (dihedral < 30° or > 135°, or R/e > β); then Algorithm 1's case
//         analysis (no input vertices) or Algorithm 4/5/6 (input vertices).
// The first vertex comes from size enforcement at a point of Ω; while the triangulation is
// lower-dimensional, the half-space rule runs with a chosen normal (any half-space beyond a
// point, a line or a plane of all vertices is empty).
#include "meshers/refinement/lattice_refinement.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <unordered_map>

#include "geometry/errors.hpp"
#include "geometry/lattices.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/refinement/exact_radicals.hpp"
#include "meshers/refinement/lattice_choice.hpp"
#include "meshers/refinement/quality_test.hpp"

namespace certimesh::refinement {
namespace {

namespace lat = certimesh::lattice;

struct VInfo {
  LabelKind kind = LabelKind::SC;
  int level = 0;
  VertexType type = VertexType::Size;
  double nearest = 1e300;  // distance to the nearest adjacent vertex (filled by finish)
};

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<VInfo, K>;
// The serial number of a cell (-1 until the refiner numbers it) and the refiner's live
// table, whose flag the cell clears when it is destroyed. A copy is another cell: unnumbered.
struct CellInfo {
  int64_t serial = -1;
  std::vector<uint8_t>* live = nullptr;
  int8_t outside = -1;  // Refiner::cell_outside, once known (a cell's vertices never change)
  CellInfo() = default;
  CellInfo(const CellInfo&) {}
  CellInfo& operator=(const CellInfo&) { return *this; }
  ~CellInfo() {
    if (live) (*live)[size_t(serial)] = 0;
  }
};
using Cb = CGAL::Triangulation_cell_base_with_info_3<CellInfo, K, CGAL::Delaunay_triangulation_cell_base_3<K>>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using DT = CGAL::Delaunay_triangulation_3<K, Tds>;
using Point = K::Point_3;
using VH = DT::Vertex_handle;
using CH = DT::Cell_handle;

// The CGAL point overloads beside the Vec3d / rational ones of exact_radicals.hpp.
using refinement::vd;
using refinement::vq;
Vec3d vd(const Point& p) { return {p.x(), p.y(), p.z()}; }
QV vq(const Point& p) { return {Q(p.x()), Q(p.y()), Q(p.z())}; }

int finer_rank(LabelKind kind, int level) { return kind == LabelKind::SC ? -2 * level : -2 * level + 1; }
bool is_zero(const QV& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

// ---- the refiner -----------------------------------------------------------------------------
class Refiner {
 public:
  // β² exactly: (√5/2)² = 5/4 without input vertices, 1.368² = (171/125)² = 29241/15625 with.
  Refiner(const CutFunction& f, const RefineOptions& o)
      : f_(f), o_(o), tester_(o.input_vertices.empty() ? 5 : 29241, o.input_vertices.empty() ? 4 : 15625, &quality_counts_) {
    beta_ = o.input_vertices.empty() ? kBetaLattice : kBetaInput;
    box_ = f.bounds();
    Vec3d ext = box_.hi - box_.lo;
    diam_ = norm(ext);
    for (const auto& p : o.input_vertices)
      for (int a = 0; a < 3; ++a) box_.lo[a] = std::min(box_.lo[a], p[a]), box_.hi[a] = std::max(box_.hi[a], p[a]);
    for (int i = 0; i < 8; ++i)
      corners_[i] = Point(i & 1 ? box_.hi.x : box_.lo.x, i & 2 ? box_.hi.y : box_.lo.y, i & 4 ? box_.hi.z : box_.lo.z);
  }

  RefineResult run();

 private:
  const CutFunction& f_;
  const RefineOptions& o_;
  std::vector<uint8_t> live_;  // per serial number: the cell still exists (declared before dt_: outlives its cells)
  DT dt_;
  CH hint_;  // the cell being refined (process_cell), where locate() starts its walk
  QualityCounts quality_counts_;
  QualityTester tester_;
  double beta_ = kBetaLattice;
  Box3 box_;
  double diam_ = 1;
  Point corners_[8];
  std::vector<Vec3d> inputs_;
  struct Queued {
    CH c;
    int64_t serial;
  };
  std::deque<Queued> queue_;
  std::vector<CH> new_cells_;  // reused by insert()
  void enqueue(CH c) {
    CellInfo& info = c->info();
    if (info.serial < 0) {
      info.serial = int64_t(live_.size());
      info.live = &live_;
      live_.push_back(1);
    }
    queue_.push_back({c, info.serial});
  }
  bool live(const Queued& q) const { return live_[size_t(q.serial)] != 0; }
  RefineStats stats_;
  bool with_inputs() const { return !inputs_.empty(); }

  double fval(const Vec3d& p) const {
    const double v = f_.value(p);
    if (std::isnan(v)) throw InputError("cut function returned NaN at (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
    return v;
  }
  double sizing(const Vec3d& p) const {
    const Sizing& s = o_.sizing;
    if (s.rate == 0 || s.source == Sizing::Source::None) return std::min(s.size, s.max_size);
    double d = 0;
    if (s.source == Sizing::Source::Point) d = norm(p - s.point);
    else d = std::fabs(fval(p)) / o_.lipschitz;
    return std::min(s.max_size, s.size + s.rate * d);
  }
  // Proven: f < 0 on the ball (g, rad).
  bool proven_outside(const Vec3d& g, double rad) const {
    const double v = fval(g);
    return v + o_.lipschitz * rad * (1 + 1e-9) + 1e-12 * diam_ < 0;
  }
  bool cell_outside(CH c) const {
    int8_t& known = c->info().outside;
    if (known < 0) known = cell_outside_uncached(c);
    return known != 0;
  }
  bool cell_outside_uncached(CH c) const {
    Vec3d p[4];
    for (int i = 0; i < 4; ++i) p[i] = vd(c->vertex(i)->point());
    const Vec3d g = 0.25 * (p[0] + p[1] + p[2] + p[3]);
    double rad = 0;
    for (auto& q : p) rad = std::max(rad, norm(q - g));
    // Analytic shapes bound themselves over the tetrahedron's bounding box (outward-rounded
    // interval evaluation); every shape may also be bounded through its Lipschitz constant.
    Box3 box{p[0], p[0]};
    for (const auto& q : p)
      for (int a = 0; a < 3; ++a) box.lo[a] = std::min(box.lo[a], q[a]), box.hi[a] = std::max(box.hi[a], q[a]);
    if (const auto r = f_.range(box); r && r->hi < 0) return true;
    return proven_outside(g, rad);
  }

  // -- insertion --
  // Where a point is: the cell holding it, found by a walk from the cell being refined
  // (hint_, which holds the new point in its circumsphere). Only a point strictly inside a
  // cell has one answer; for a point on a facet, edge or vertex, or outside the hull, the
  // cell a walk ends in — and with it the order of the cells the insertion creates, hence the
  // queue order and the mesh — depends on where it starts, so those are located from
  // CGAL's default start, exactly as an unhinted insert would.
  struct Located {
    Point p;
    DT::Locate_type lt = DT::OUTSIDE_AFFINE_HULL;
    int li = 0, lj = 0;
    CH c;
  };
  Located locate(const Vec3d& w) const {
    Located l;
    l.p = Point(w.x, w.y, w.z);
    if (hint_ != CH() && dt_.dimension() == 3) {
      l.c = dt_.locate(l.p, l.lt, l.li, l.lj, hint_);
      if (l.lt == DT::CELL) return l;
    }
    l.c = dt_.locate(l.p, l.lt, l.li, l.lj);
    return l;
  }
  VH insert(const Vec3d& w, LabelKind kind, int level, VertexType type, bool quality) { return insert(locate(w), kind, level, type, quality); }
  VH insert(const Located& l, LabelKind kind, int level, VertexType type, bool quality) {
    if (l.lt == DT::VERTEX) throw std::logic_error("lattice refinement: the chosen lattice point is already a vertex");
    VH v = dt_.insert(l.p, l.lt, l.c, l.li, l.lj);
    v->info().kind = kind, v->info().level = level, v->info().type = type;
    ++stats_.lattice_vertices;
    if (quality) ++stats_.insertions_quality; else ++stats_.insertions_size;
    const int slot = type == VertexType::Size ? 0 : type == VertexType::Type1 ? 1 : type == VertexType::Type2 ? 2 : type == VertexType::Type3 ? 3 : type == VertexType::Type11 ? 4 : 5;
    ++stats_.insertions_type[slot];
    stats_.finest_level = std::min(stats_.finest_level, level);
    stats_.coarsest_level = std::max(stats_.coarsest_level, level);
    if (dt_.dimension() == 3) {
      new_cells_.clear();
      dt_.incident_cells(v, std::back_inserter(new_cells_));
      for (CH c : new_cells_) enqueue(c);
    }
    return v;
  }
  static LabelKind label_kind(const lat::Lattice& L) { return L.kind == lat::LatticeKind::SC ? LabelKind::SC : LabelKind::BCC; }
  void insert_choice(const Choice& c, VertexType type, bool quality) { insert(c.w, label_kind(c.L), c.L.level, type, quality); }

  // -- forbidden regions (Definition 8) --
  std::optional<Vec3d> forbidden_input(const Vec3d& w, int k) const {
    for (const auto& u : inputs_)
      if (in_forbidden(u, w, k)) return u;
    return std::nullopt;
  }

  // A fictive or real tetrahedron handed to quality enforcement.
  struct Bad {
    std::vector<VH> verts;          // finite vertices
    bool hull = false;              // circumsphere = the open half-space {x : (x − a)·n > 0}
    QV n;                           // outward normal (hull)
    Q n2;
    Point a;                        // a point on the plane (hull)
    QSphere sphere;                 // finite: exact circumsphere
  };
  bool strictly_inside(const Bad& t, const Vec3d& w) const {
    if (t.hull) return dot(vq(w) - vq(t.a), t.n) > 0;
    const QV x = vq(w) - t.sphere.c;
    return dot(x, x) < t.sphere.r2;
  }
  bool radius_gt(const Bad& t, const Q& r2) const { return t.hull || t.sphere.r2 > r2; }
  std::optional<Vec3d> tangent_in(const Bad& t, const lat::Lattice& L, VH v, const Q& rB2) const {
    if (t.hull) return tangent_ball_point(L, vd(v->point()), t.n, t.n2, rB2);
    const QV dir = t.sphere.c - vq(v->point());
    return tangent_ball_point(L, vd(v->point()), dir, t.sphere.r2, rB2);
  }

  VH finest_refinement_vertex(const Bad& t) const {
    VH best;
    int rank = std::numeric_limits<int>::min();
    for (VH v : t.verts)
      if (v->info().kind != LabelKind::Input) {
        const int r = finer_rank(v->info().kind, v->info().level);
        if (r > rank) rank = r, best = v;
      }
    return best;
  }

  // Algorithm 1, quality enforcement (no input vertices).
  void algorithm1(const Bad& t) {
    const VH v = finest_refinement_vertex(t);
    const VInfo& in = v->info();
    if (in.kind == LabelKind::SC) {
      const lat::Lattice Lc = lat::BCC(in.level + 1);
      const Q rB2 = covering_radius2(Lc);
      if (!radius_gt(t, rB2)) throw std::logic_error("Lemma 11 violated: a bad SC tetrahedron with R <= r(BCC_{k+1})");
      const auto w = tangent_in(t, Lc, v, rB2);
      if (!w) throw std::logic_error("Lemma 10 violated: no BCC point in the tangent ball");
      insert(*w, LabelKind::BCC, Lc.level, VertexType::Type1, true);
    } else {
      const lat::Lattice Lc = lat::SC(in.level);
      const Q rB2 = covering_radius2(Lc);
      std::optional<Vec3d> w;
      if (radius_gt(t, rB2)) {
        w = tangent_in(t, Lc, v, rB2);
        if (!w) throw std::logic_error("Lemma 10 violated: no SC point in the tangent ball");
      } else {
        w = inside_sphere_point(Lc, t.sphere);
        if (!w) throw std::logic_error("Lemma 12 violated: no SC point inside the circumsphere");
      }
      insert(*w, LabelKind::SC, Lc.level, VertexType::Type2, true);
    }
  }

  std::vector<VH> input_vertices_of(const Bad& t) const {
    std::vector<VH> r;
    for (VH v : t.verts)
      if (v->info().kind == LabelKind::Input) r.push_back(v);
    return r;
  }

  // Algorithm 6: Algorithm 2 with safety ρ on the empty circumsphere (or, for a hull facet,
  // on an empty open ball tangent to the hull plane at a facet vertex).
  void algorithm6(const Bad& t) {
    ++stats_.algorithm6_calls;
    QV c;
    Q r2;
    if (!t.hull) {
      c = t.sphere.c;
      r2 = t.sphere.r2;
    } else {
      // Radius about the facet's longest edge (at least the finest lattice step nearby):
      // centre a + τ n with τ rational, so the squared radius τ²|n|² is exact.
      double e = 0;
      for (size_t i = 0; i < t.verts.size(); ++i)
        for (size_t j = i + 1; j < t.verts.size(); ++j) e = std::max(e, norm(vd(t.verts[i]->point()) - vd(t.verts[j]->point())));
      if (e == 0) e = o_.sizing.size;
      const double nn = std::sqrt(qd(t.n2));
      const Q tau(std::ldexp(std::round(std::ldexp(e / nn, 20)), -20) + std::ldexp(1.0, -40));
      const QV a = vq(t.verts[0]->point());
      c = a + tau * t.n;
      r2 = tau * tau * t.n2;
    }
    const Choice ch = algorithm2(c, r2, with_inputs());
    const int k = ch.L.kind == lat::LatticeKind::SC ? ch.L.level : ch.L.level - 1;
    if (forbidden_input(ch.w, k)) throw std::logic_error("algorithm 6: the chosen point's forbidden region holds an input vertex");
    if (!strictly_inside(t, ch.w) && !t.hull) throw std::logic_error("algorithm 6: chosen point not inside the empty ball");
    insert_choice(ch, VertexType::Type3, true);
  }

  // Algorithm 5 (t has a refinement vertex; u1 an input vertex near it).
  void algorithm5(const Bad& t, const Vec3d& u1) {
    ++stats_.algorithm5_calls;
    const VH v = finest_refinement_vertex(t);
    const VInfo& in = v->info();
    const int k = in.kind == LabelKind::SC ? in.level : in.level - 1;
    const Q s2 = pow2(-2 * k);
    const bool c21 = t.hull || cmp_rad(t.sphere.r2 * s2, rad_alg5_radius(), true) > 0;
    bool other_input = false;
    for (VH x : input_vertices_of(t))
      if (vd(x->point()) != u1) other_input = true;
    if (!c21 && other_input) return algorithm6(t);  // 2.3
    // 2.1 / 2.2: a point w of SC_k strictly inside the circumsphere, with u1 ∉ R(w, k) and
    // |w − v| ≤ 2^k (√3 + ρ) (the properties the analysis uses; the thesis's B' and
    // Corollary 15 both produce such a point). Among them, nearest v.
    const Vec3d vp = vd(v->point());
    const QV vqq = vq(v->point());
    const double ext = std::ldexp(std::sqrt(3.0) + std::sqrt(3.0) * (2 + std::sqrt(6.0)) / 4, k) * 1.01;
    std::optional<Vec3d> best;
    double best_d = 1e300;
    lattice_points_near(lat::SC(k), vp - Vec3d{ext, ext, ext}, vp + Vec3d{ext, ext, ext}, [&](const Vec3d& w) {
      if (w == vp) return;
      const double dv = norm(w - vp);
      if (best && dv >= best_d) return;
      if (!strictly_inside(t, w)) return;
      const QV x = vq(w) - vqq;
      if (cmp_rad(dot(x, x) * s2, rad_alg5_dist(), true) > 0) return;
      if (in_forbidden(u1, w, k)) return;
      best = w, best_d = dv;
    });
    if (!best) {
      note_once("algorithm 5 found no candidate; fell back to algorithm 6");
      ++stats_.algorithm5_fallbacks;
      return algorithm6(t);
    }
    if (forbidden_input(*best, k)) return algorithm6(t);
    insert(*best, LabelKind::SC, k, VertexType::Type2, true);
  }

  // Algorithm 4 (t has at least one refinement vertex).
  void algorithm4(const Bad& t) {
    const VH v = finest_refinement_vertex(t);
    const VInfo in = v->info();
    const auto inputs = input_vertices_of(t);
    if (in.kind == LabelKind::SC) {
      const int k = in.level;
      const lat::Lattice Lc = lat::BCC(k + 1);
      const Q rB2 = covering_radius2(Lc);
      if (!radius_gt(t, rB2)) {
        if (inputs.empty()) throw std::logic_error("Lemma 11 violated (algorithm 4, case 1.1.3)");
        return algorithm5(t, vd(inputs[0]->point()));
      }
      const auto w = tangent_in(t, Lc, v, rB2);
      if (!w) throw std::logic_error("Lemma 10 violated (algorithm 4, case 1.1.1)");
      if (const auto u = forbidden_input(*w, k)) return algorithm5(t, *u);
      insert(*w, LabelKind::BCC, k + 1, VertexType::Type11, true);
    } else {
      const int m = in.level;  // BCC_{k+1}, m = k + 1
      const lat::Lattice Lc = lat::SC(m);
      const Q rB2 = covering_radius2(Lc);
      std::optional<Vec3d> w;
      if (radius_gt(t, rB2)) {
        w = tangent_in(t, Lc, v, rB2);
        if (!w) throw std::logic_error("Lemma 10 violated (algorithm 4, case 1.2.1)");
      } else if (!inputs.empty()) {
        return algorithm5(t, vd(inputs[0]->point()));
      } else {
        w = inside_sphere_point(Lc, t.sphere);
        if (!w) throw std::logic_error("Lemma 12 violated (algorithm 4, case 1.2.3)");
      }
      if (const auto u = forbidden_input(*w, m)) return algorithm5(t, *u);
      insert(*w, LabelKind::SC, m, VertexType::Type12, true);
    }
  }

  void enforce_quality(const Bad& t) {
    if (!with_inputs()) return algorithm1(t);
    if (finest_refinement_vertex(t) != VH()) return algorithm4(t);
    return algorithm6(t);
  }

  // Size enforcement: refine the empty closed ball (c, s).
  bool enforce_size(const Vec3d& c, double s) {
    const Choice ch = algorithm2(c, s, with_inputs());
    if (with_inputs()) {
      const int k = ch.L.kind == lat::LatticeKind::SC ? ch.L.level : ch.L.level - 1;
      if (forbidden_input(ch.w, k)) {
        note_once("size enforcement: forbidden region of the chosen point held an input vertex (rounded centre); skipped");
        ++stats_.skipped_choices;
        return false;
      }
    }
    const Located l = locate(ch.w);
    if (l.lt == DT::VERTEX) {
      note_once("size enforcement: chosen point already a vertex (rounded centre); skipped");
      ++stats_.skipped_choices;
      return false;
    }
    insert(l, label_kind(ch.L), ch.L.level, VertexType::Size, false);
    return true;
  }
  void note_once(const std::string& s) {
    if (std::find(stats_.notes.begin(), stats_.notes.end(), s) == stats_.notes.end()) stats_.notes.push_back(s);
  }

  // Half-space beyond the hull facet (a, b, c) — infinite vertex at index `inf` of the
  // positively oriented cell — meets the bounding box?
  bool halfspace_meets_box(CH c, int inf) const {
    for (const Point& q : corners_) {
      Point p[4];
      for (int i = 0; i < 4; ++i) p[i] = i == inf ? q : c->vertex(i)->point();
      if (CGAL::orientation(p[0], p[1], p[2], p[3]) == CGAL::POSITIVE) return true;
    }
    return false;
  }

  bool process_cell(CH c);
  void bootstrap();
  void finish(RefineResult& out);
};

bool Refiner::process_cell(CH c) {
  if (dt_.is_infinite(c)) {
    const int inf = c->index(dt_.infinite_vertex());
    if (!halfspace_meets_box(c, inf)) return false;
    Bad t;
    t.hull = true;
    Point p[3];
    int n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != inf) p[n++] = c->vertex(i)->point(), t.verts.push_back(c->vertex(i));
    // Outward normal: orientation(p with q at inf) > 0 for q outside. For inf at an even/odd
    // position the facet orientation flips; compute n and fix its sign with a point outside.
    const QV a = vq(p[0]);
    QV nn = cross(vq(p[1]) - a, vq(p[2]) - a);
    // the opposite finite... use the cell's neighbour across the facet: its far vertex is inside.
    CH nb = c->neighbor(inf);
    const VH inside = nb->vertex(nb->index(c));
    if (dot(vq(inside->point()) - a, nn) > 0) nn = -nn;
    t.n = nn;
    t.n2 = dot(nn, nn);
    t.a = p[0];
    ++stats_.insertions_hull;
    enforce_quality(t);
    return true;
  }
  Point pts[4];
  for (int i = 0; i < 4; ++i) pts[i] = c->vertex(i)->point();
  if (cell_outside(c)) return false;
  const Point cc = CGAL::circumcenter(pts[0], pts[1], pts[2], pts[3]);
  const Vec3d ccd = vd(cc);
  const double R = std::sqrt(CGAL::squared_distance(cc, pts[0]));
  if (fval(ccd) >= 0) {
    const double s = sizing(ccd);
    if (R > s * (1 + 1e-9) && enforce_size(ccd, s)) return true;
  }
  if (o_.check_voronoi_edges) {
    const bool in_c = fval(ccd) >= 0;
    for (int i = 0; i < 4; ++i) {
      CH nb = c->neighbor(i);
      Vec3d far;
      if (dt_.is_infinite(nb)) {
        // Ray from cc away from vertex i across facet i, clipped to the box.
        const Vec3d a = vd(pts[(i + 1) % 4]), b = vd(pts[(i + 2) % 4]), d = vd(pts[(i + 3) % 4]);
        Vec3d nrm = cross(b - a, d - a);
        if (dot(nrm, vd(pts[i]) - a) > 0) nrm = -1.0 * nrm;
        far = ccd + (2 * diam_ / std::max(norm(nrm), 1e-300)) * nrm;
      } else {
        Point q[4];
        for (int j = 0; j < 4; ++j) q[j] = nb->vertex(j)->point();
        far = vd(CGAL::circumcenter(q[0], q[1], q[2], q[3]));
      }
      const bool in_far = fval(far) >= 0;
      if (in_c == in_far) continue;
      Vec3d lo = in_c ? ccd : far, hi = in_c ? far : ccd;  // f(lo) ≥ 0 > f(hi)
      for (int it = 0; it < 60; ++it) {
        const Vec3d mid = 0.5 * (lo + hi);
        (fval(mid) >= 0 ? lo : hi) = mid;
      }
      const double s = sizing(lo);
      const double dist = norm(lo - vd(pts[(i + 1) % 4]));
      if (dist > s * (1 + 1e-9) && enforce_size(lo, s)) {
        ++stats_.insertions_voronoi_edge;
        return true;
      }
    }
  }
  Vec3d ptsd[4];
  for (int i = 0; i < 4; ++i) ptsd[i] = vd(pts[i]);
  if (tester_.bad(ptsd)) {
    Bad t;
    for (int i = 0; i < 4; ++i) t.verts.push_back(c->vertex(i));
    t.sphere = circumsphere_q(ptsd);
    enforce_quality(t);
    return true;
  }
  return false;
}

void Refiner::bootstrap() {
  // Lower-dimensional triangulations: the half-space rule with a chosen normal.
  while (dt_.dimension() < 3) {
    if (int64_t(dt_.number_of_vertices()) >= o_.max_vertices) return;
    std::vector<VH> vs;
    for (auto it = dt_.finite_vertices_begin(); it != dt_.finite_vertices_end(); ++it) vs.push_back(it);
    Bad t;
    t.hull = true;
    t.verts = vs;
    const QV a = vq(vs[0]->point());
    QV n{Q(1), Q(0), Q(0)};
    if (dt_.dimension() == 1) {
      const QV d = vq(vs[1]->point()) - a;
      const Vec3d dd = vd(d);
      const int ax = std::fabs(dd.x) <= std::fabs(dd.y) && std::fabs(dd.x) <= std::fabs(dd.z) ? 0 : std::fabs(dd.y) <= std::fabs(dd.z) ? 1 : 2;
      QV e{Q(0), Q(0), Q(0)};
      e[ax] = Q(1);
      n = cross(d, e);
    } else if (dt_.dimension() == 2) {
      QV best_n{Q(0), Q(0), Q(0)};
      for (size_t i = 1; i < vs.size() && is_zero(best_n); ++i)
        for (size_t j = i + 1; j < vs.size(); ++j) {
          const QV m = cross(vq(vs[i]->point()) - a, vq(vs[j]->point()) - a);
          if (!is_zero(m)) { best_n = m; break; }
        }
      n = best_n;
      const Vec3d mid = 0.5 * (box_.lo + box_.hi);
      if (dot(vq(mid) - a, n) < 0) n = -n;
    }
    t.n = n;
    t.n2 = dot(n, n);
    t.a = vs[0]->point();
    ++stats_.insertions_hull;
    enforce_quality(t);
  }
}

RefineResult Refiner::run() {
  const auto t0 = std::chrono::steady_clock::now();
  // Validate.
  const Sizing& sz = o_.sizing;
  if (!(sz.size > 0) || !std::isfinite(sz.size)) throw InputError("--size must be a positive finite number, got " + std::to_string(sz.size));
  if (!(sz.rate >= 0 && sz.rate <= 1)) throw InputError("grading rate must lie in [0, 1], got " + std::to_string(sz.rate));
  if (!(sz.max_size >= sz.size)) throw InputError("--max-size must be at least --size");
  if (!(o_.lipschitz > 0)) throw InputError("--lipschitz must be a positive number");  // +∞: never drop
  for (int a = 0; a < 3; ++a)
    if (!(box_.hi[a] > box_.lo[a]) || !std::isfinite(box_.lo[a]) || !std::isfinite(box_.hi[a])) throw InputError("domain has no volume: its bounding box is empty along axis " + std::string(1, "xyz"[a]));
  // A point of Ω with f > 0.
  std::optional<Vec3d> seed;
  for (const auto& s : f_.seeds())
    if (fval(s) > 0) { seed = s; break; }
  if (!seed) {
    const Vec3d mid = 0.5 * (box_.lo + box_.hi);
    if (fval(mid) > 0) seed = mid;
  }
  const Box3 fb = f_.bounds();
  for (int n = 4; !seed && n <= 64; n *= 2)
    for (int i = 0; i <= n && !seed; ++i)
      for (int j = 0; j <= n && !seed; ++j)
        for (int k = 0; k <= n && !seed; ++k) {
          const Vec3d p{fb.lo.x + (fb.hi.x - fb.lo.x) * i / n, fb.lo.y + (fb.hi.y - fb.lo.y) * j / n, fb.lo.z + (fb.hi.z - fb.lo.z) * k / n};
          if (fval(p) > 0) seed = p;
        }
  if (!seed) throw InputError("domain has no volume: f > 0 nowhere on a 65^3 sample of its bounding box");
  // Input vertices (Algorithm 3).
  for (size_t i = 0; i < o_.input_vertices.size(); ++i) {
    const Vec3d& p = o_.input_vertices[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw InputError("input vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
    const auto n0 = dt_.number_of_vertices();
    VH v = dt_.insert(Point(p.x, p.y, p.z));
    if (dt_.number_of_vertices() == n0) throw InputError("input vertex " + std::to_string(i + 1) + " duplicates an earlier one");
    v->info().kind = LabelKind::Input, v->info().level = 0, v->info().type = VertexType::Input;
    inputs_.push_back(p);
  }
  stats_.input_vertices = int64_t(inputs_.size());
  if (inputs_.empty()) {
    enforce_size(*seed, sizing(*seed));
    stats_.finest_level = stats_.coarsest_level = dt_.finite_vertices_begin()->info().level;
  } else {
    stats_.finest_level = 1000, stats_.coarsest_level = -1000;
  }
  bootstrap();
  for (auto c = dt_.all_cells_begin(); c != dt_.all_cells_end(); ++c) enqueue(c);
  while (!queue_.empty()) {
    if (int64_t(dt_.number_of_vertices()) >= o_.max_vertices) {
      stats_.hit_vertex_limit = true;
      stats_.notes.push_back("stopped at the vertex limit; the quality guarantees do not hold");
      break;
    }
    const Queued q = queue_.front();
    queue_.pop_front();
    if (!live(q)) continue;
    // The cell may survive its own refinement (e.g. a hull insertion elsewhere): check it again later.
    hint_ = q.c;
    const bool refined = process_cell(q.c);
    hint_ = CH();
    if (refined && live(q)) queue_.push_back(q);
  }
  const auto t1 = std::chrono::steady_clock::now();
  RefineResult out;
  finish(out);
  stats_.seconds_refine = std::chrono::duration<double>(t1 - t0).count();
  stats_.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.stats = stats_;
  return out;
}

void Refiner::finish(RefineResult& out) {
  stats_.quality_tests_integer = quality_counts_.integer;
  stats_.quality_tests_filter = quality_counts_.filter;
  stats_.exact_fallbacks = quality_counts_.rational;
  stats_.triangulation_vertices = int64_t(dt_.number_of_vertices());
  stats_.triangulation_cells = int64_t(dt_.number_of_finite_cells());
  std::unordered_map<const void*, int32_t> index;
  TetMesh& m = out.mesh;
  const auto idx = [&](VH v) {
    auto [it, fresh] = index.try_emplace(&*v, int32_t(m.vertices.size()));
    if (fresh) {
      m.vertices.push_back(vd(v->point()));
      out.labels.push_back(VertexLabel{v->info().kind, v->info().level, v->info().type});
    }
    return it->second;
  };
  for (auto c = dt_.finite_cells_begin(); c != dt_.finite_cells_end(); ++c) {
    if (cell_outside(c)) {
      ++stats_.dropped_tetrahedra;
      continue;
    }
    Point pts[4];
    for (int i = 0; i < 4; ++i) pts[i] = c->vertex(i)->point();
    const Point cc = CGAL::circumcenter(pts[0], pts[1], pts[2], pts[3]);
    const double R = std::sqrt(CGAL::squared_distance(cc, pts[0]));
    double e = 1e300;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) e = std::min(e, std::sqrt(CGAL::squared_distance(pts[i], pts[j])));
    stats_.max_radius_edge = std::max(stats_.max_radius_edge, R / e);
    if (fval(vd(cc)) >= 0) stats_.max_circumradius_over_sizing = std::max(stats_.max_circumradius_over_sizing, R / sizing(vd(cc)));
    // CGAL cells are positively oriented.
    const std::array<int32_t, 4> t{idx(c->vertex(0)), idx(c->vertex(1)), idx(c->vertex(2)), idx(c->vertex(3))};
    m.tets.push_back(t);
    // The boundary, read off the triangulation: the facets between a kept cell and a dropped
    // or infinite one (neighbor(k) is across the facet opposite vertex k), outward like the
    // stuffers' boundary. The quality check compares it with the tet list's one-owner faces
    // (boundary_mismatch), so the two derivations check each other.
    for (int k = 0; k < 4; ++k)
      if (const CH nb = c->neighbor(k); dt_.is_infinite(nb) || cell_outside(nb)) {
        const auto& F = kTetFaces[size_t(k)];
        m.boundary.push_back({t[size_t(F[0])], t[size_t(F[1])], t[size_t(F[2])]});
      }
  }
  stats_.max_radius_edge_all_kept = stats_.max_radius_edge;
  // Input vertices not in any kept tetrahedron (outside Ω's proven-out part) still count.
  for (auto v = dt_.finite_vertices_begin(); v != dt_.finite_vertices_end(); ++v)
    if (v->info().kind == LabelKind::Input) idx(v);
  // min over vertices v ∈ Ω of nn(v) / lfs(v); lfs = min(lfs_i, lfs_s), lfs_s(v) = s(v) on Ω
  // because s is 1-Lipschitz (rate ≤ 1); lfs_i(v) = distance to the second-closest input
  // vertex (brute force over the input vertices).
  // nn(v): one pass over the finite edges (the adjacent vertices of v are its finite edges'
  // other ends; |a − b| and |b − a| round alike).
  for (auto e = dt_.finite_edges_begin(); e != dt_.finite_edges_end(); ++e) {
    const VH a = e->first->vertex(e->second), b = e->first->vertex(e->third);
    const double d = norm(vd(b->point()) - vd(a->point()));
    a->info().nearest = std::min(a->info().nearest, d);
    b->info().nearest = std::min(b->info().nearest, d);
  }
  for (auto v = dt_.finite_vertices_begin(); v != dt_.finite_vertices_end(); ++v) {
    const Vec3d p = vd(v->point());
    if (fval(p) < 0) continue;
    const double nn = v->info().nearest;
    double lfs = sizing(p);
    if (inputs_.size() >= 2) {
      double d1 = 1e300, d2 = 1e300;
      for (const auto& u : inputs_) {
        const double d = norm(u - p);
        if (d < d1) d2 = d1, d1 = d;
        else if (d < d2) d2 = d;
      }
      lfs = std::min(lfs, d2);
    }
    ++stats_.min_nn_over_lfs_vertices;
    stats_.min_nn_over_lfs = std::min(stats_.min_nn_over_lfs, nn / lfs);
  }
  if (stats_.finest_level > stats_.coarsest_level) stats_.finest_level = stats_.coarsest_level = 0;
}

}  // namespace

RefineResult refine(const CutFunction& f, const RefineOptions& options) {
  Refiner r(f, options);
  return r.run();
}

}  // namespace certimesh::refinement
