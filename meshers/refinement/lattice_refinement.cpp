// Lattice refinement on CGAL's Delaunay_triangulation_3 (thesis Algorithms 1–6).
// The only translation unit that includes CGAL; see lattice_refinement.hpp for the contract.
//
// How the loop runs. A FIFO queue holds cells, named by their four vertex handles (vertices
// are never removed, so handles stay valid; a popped cell that no longer exists is skipped
// via Triangulation_3::is_cell). Popping a live cell:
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
#include <CGAL/Gmpq.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <mpfr.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "geometry/errors.hpp"
#include "geometry/lattices.hpp"

namespace certimesh::refinement {
namespace {

namespace lat = certimesh::lattice;
using Q = CGAL::Gmpq;
using QV = Vec3<Q>;

struct VInfo {
  LabelKind kind = LabelKind::SC;
  int level = 0;
  VertexType type = VertexType::Size;
};

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<VInfo, K>;
using Cb = CGAL::Delaunay_triangulation_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using DT = CGAL::Delaunay_triangulation_3<K, Tds>;
using Point = K::Point_3;
using VH = DT::Vertex_handle;
using CH = DT::Cell_handle;

Vec3d vd(const Point& p) { return {p.x(), p.y(), p.z()}; }
QV vq(const Point& p) { return {Q(p.x()), Q(p.y()), Q(p.z())}; }
QV vq(const Vec3d& p) { return {Q(p.x), Q(p.y), Q(p.z)}; }
double qd(const Q& q) { return q.to_double(); }
Vec3d vd(const QV& p) { return {qd(p.x), qd(p.y), qd(p.z)}; }
double norm(const Vec3d& v) { return std::sqrt(dot(v, v)); }

Q pow2(int k) {
  Q r(1);
  if (k >= 0) mpq_mul_2exp(r.mpq(), r.mpq(), unsigned(k));
  else mpq_div_2exp(r.mpq(), r.mpq(), unsigned(-k));
  return r;
}
int64_t qfloor(const Q& q) {
  mpz_t z;
  mpz_init(z);
  mpz_fdiv_q(z, mpq_numref(q.mpq()), mpq_denref(q.mpq()));
  const int64_t r = mpz_get_si(z);
  mpz_clear(z);
  return r;
}

// ---- exact comparison of a rational with c0 + c2√2 + c3√3 + c5√5 + c6√6 ----------------------
struct Rad {
  Q c0 = 0, c2 = 0, c3 = 0, c5 = 0, c6 = 0;
};

void rad_bounds(const Rad& k, mpfr_prec_t prec, mpfr_t lo, mpfr_t hi) {
  mpfr_t s, c, t;
  mpfr_inits2(prec, s, c, t, (mpfr_ptr)0);
  mpfr_set_q(lo, k.c0.mpq(), MPFR_RNDD);
  mpfr_set_q(hi, k.c0.mpq(), MPFR_RNDU);
  const std::pair<const Q*, unsigned> terms[] = {{&k.c2, 2}, {&k.c3, 3}, {&k.c5, 5}, {&k.c6, 6}};
  for (const auto& [coef, n] : terms) {
    if (*coef == 0) continue;
    const bool pos = *coef > 0;
    // lower bound of coef·√n
    mpfr_sqrt_ui(s, n, pos ? MPFR_RNDD : MPFR_RNDU);
    mpfr_set_q(c, coef->mpq(), MPFR_RNDD);
    mpfr_mul(t, c, s, MPFR_RNDD);
    mpfr_add(lo, lo, t, MPFR_RNDD);
    mpfr_sqrt_ui(s, n, pos ? MPFR_RNDU : MPFR_RNDD);
    mpfr_set_q(c, coef->mpq(), MPFR_RNDU);
    mpfr_mul(t, c, s, MPFR_RNDU);
    mpfr_add(hi, hi, t, MPFR_RNDU);
  }
  mpfr_clears(s, c, t, (mpfr_ptr)0);
}

// sign(x − K) for x ≥ 0 rational and K > 0; with `square`, sign(x − K²) (i.e. √x vs K).
int cmp_rad(const Q& x, const Rad& k, bool square) {
  const int nrad = (k.c2 != 0) + (k.c3 != 0) + (k.c5 != 0) + (k.c6 != 0);
  const auto sgn = [](const Q& q) { return q > 0 ? 1 : q < 0 ? -1 : 0; };
  if (nrad == 0) return sgn(x - (square ? k.c0 * k.c0 : k.c0));
  if (nrad == 1 && k.c0 == 0 && !square) {  // x vs c√n, c > 0: compare squares
    const Q c = k.c2 != 0 ? k.c2 : k.c3 != 0 ? k.c3 : k.c5 != 0 ? k.c5 : k.c6;
    const int n = k.c2 != 0 ? 2 : k.c3 != 0 ? 3 : k.c5 != 0 ? 5 : 6;
    return sgn(x * x - c * c * Q(n));
  }
  if (nrad == 1 && k.c0 == 0 && square) {
    const Q c = k.c2 != 0 ? k.c2 : k.c3 != 0 ? k.c3 : k.c5 != 0 ? k.c5 : k.c6;
    const int n = k.c2 != 0 ? 2 : k.c3 != 0 ? 3 : k.c5 != 0 ? 5 : 6;
    return sgn(x - c * c * Q(n));
  }
  // K is irrational (a nonzero combination of independent square roots plus a rational),
  // so x ≠ K: intervals of growing precision separate them.
  for (mpfr_prec_t prec = 96; prec <= 16384; prec *= 2) {
    mpfr_t lo, hi, xl, xh;
    mpfr_inits2(prec, lo, hi, xl, xh, (mpfr_ptr)0);
    rad_bounds(k, prec, lo, hi);
    if (square) {
      if (mpfr_sgn(lo) <= 0) throw std::logic_error("cmp_rad: K not positive");
      mpfr_sqr(lo, lo, MPFR_RNDD);
      mpfr_sqr(hi, hi, MPFR_RNDU);
    }
    mpfr_set_q(xl, x.mpq(), MPFR_RNDD);
    mpfr_set_q(xh, x.mpq(), MPFR_RNDU);
    int r = 0;
    if (mpfr_cmp(xl, hi) > 0) r = 1;
    else if (mpfr_cmp(xh, lo) < 0) r = -1;
    mpfr_clears(lo, hi, xl, xh, (mpfr_ptr)0);
    if (r) return r;
  }
  throw std::logic_error("cmp_rad: could not separate a rational from an irrational constant");
}

// Constants (thesis §4.4–4.5), as multiples of 2^k.
const Q kHalf = Q(1, 2);
Rad rad_sqrt3_half() { return Rad{0, 0, Q(1, 2), 0, 0}; }  // √3/2 = r(SC_0)
Rad rad_sqrt5_half() { return Rad{0, 0, 0, Q(1, 2), 0}; }  // √5/2 = 2 r(BCC_0)
// with ρ = √3(2+√6)/4 = √3/2 + (3/4)√2:
Rad rad_A_rho() { return Rad{0, Q(3, 4), 1, 0, 0}; }                 // √3/2 + ρ
Rad rad_B_rho() { return Rad{0, Q(3, 4), Q(1, 2), Q(1, 2), 0}; }     // √5/2 + ρ
// (√3 + 2ρ = 2(√3/2 + ρ): the upper end of Algorithm 2's case 2 is the next j's case-1 start.)
Rad rad_alg5_radius() { return Rad{0, Q(3, 8), Q(3, 4), 0, 0}; }     // √3/2 + ρ/2 = r(SC_0) + ρ/2
Rad rad_alg5_dist() { return Rad{0, Q(3, 4), Q(3, 2), 0, 0}; }       // √3 + ρ (Lemma 16)
Rad rad_sigma() { return Rad{Q(1, 2), 0, 0, 0, Q(1, 4)}; }           // σ = (2+√6)/4

// r(L)² exactly (Proposition 2): r(SC_k)² = 3·4^k/4, r(BCC_k)² = 5·4^k/16.
Q covering_radius2(const lat::Lattice& L) {
  const Q f = pow2(2 * L.level);
  return L.kind == lat::LatticeKind::SC ? Q(3, 4) * f : Q(5, 16) * f;
}

int finer_rank(LabelKind kind, int level) { return kind == LabelKind::SC ? -2 * level : -2 * level + 1; }
bool is_zero(const QV& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

// ---- the exact quality test ----------------------------------------------------------------
// A magnitude type for a semi-static error bound: evaluating the same straight-line program
// on |inputs| with every − turned into + bounds |value|; the rounding error of the double
// evaluation (≤ 40 operations deep) is below 40·2^-53 times that bound.
struct Mag {
  double v = 0;
  Mag() = default;
  Mag(double x) : v(std::fabs(x)) {}
};
inline Mag operator+(Mag a, Mag b) { Mag r; r.v = a.v + b.v; return r; }
inline Mag operator-(Mag a, Mag b) { Mag r; r.v = a.v + b.v; return r; }
inline Mag operator*(Mag a, Mag b) { Mag r; r.v = a.v * b.v; return r; }

template <class T>
struct TetPolys {
  T dotn[6], n1[6], n2[6], e2[6];  // per edge: n1·n2, |n1|², |n2|², edge length²
  T D2, N2;                         // R² = N2 / D2
};
constexpr int kEdge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

template <class T>
TetPolys<T> tet_polys(const Vec3<T>* p) {
  TetPolys<T> r;
  for (int e = 0; e < 6; ++e) {
    const Vec3<T> a = p[kEdge[e][0]], ab = p[kEdge[e][1]] - a, ac = p[kEdge[e][2]] - a, ad = p[kEdge[e][3]] - a;
    const Vec3<T> m1 = cross(ab, ac), m2 = cross(ab, ad);
    r.dotn[e] = dot(m1, m2);
    r.n1[e] = dot(m1, m1);
    r.n2[e] = dot(m2, m2);
    r.e2[e] = dot(ab, ab);
  }
  const Vec3<T> u = p[1] - p[0], v = p[2] - p[0], w = p[3] - p[0];
  const Vec3<T> vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const T D = T(2) * dot(u, vw);
  const Vec3<T> N = dot(u, u) * vw + dot(v, v) * wu + dot(w, w) * uv;
  r.D2 = D * D;
  r.N2 = dot(N, N);
  return r;
}

// The sign tests of "bad": any edge with θ < 30° (n1·n2 > 0, 4(n1·n2)² > 3|n1|²|n2|²) or
// θ > 135° (n1·n2 < 0, 2(n1·n2)² > |n1|²|n2|²), or R² > β² e² for some edge.
template <class T>
std::array<T, 18 + 6> bad_terms(const TetPolys<T>& t, const T& beta2) {
  std::array<T, 24> s;
  for (int e = 0; e < 6; ++e) {
    s[e] = t.dotn[e];
    s[6 + e] = T(4) * t.dotn[e] * t.dotn[e] - T(3) * t.n1[e] * t.n2[e];
    s[12 + e] = T(2) * t.dotn[e] * t.dotn[e] - t.n1[e] * t.n2[e];
    s[18 + e] = t.N2 - beta2 * t.e2[e] * t.D2;
  }
  return s;
}
template <class S>
bool bad_from_signs(const S& sg) {
  for (int e = 0; e < 6; ++e) {
    if (sg(e) > 0 && sg(6 + e) > 0) return true;
    if (sg(e) < 0 && sg(12 + e) > 0) return true;
    if (sg(18 + e) > 0) return true;
  }
  return false;
}

struct QualityTester {
  Q beta2_q;
  double beta2_d;
  int64_t* exact_count;
  bool bad(const Point* pts) const {
    Vec3d pd[4];
    Vec3<Mag> pm[4];
    for (int i = 0; i < 4; ++i) pd[i] = vd(pts[i]), pm[i] = Vec3<Mag>{Mag(pd[i].x), Mag(pd[i].y), Mag(pd[i].z)};
    const auto vals = bad_terms(tet_polys(pd), beta2_d);
    const auto mags = bad_terms(tet_polys(pm), Mag(beta2_d * (1 + 1e-15)));
    int sg[24];
    bool decided = true;
    for (int i = 0; i < 24; ++i) {
      const double tol = 1e-12 * mags[i].v;
      sg[i] = vals[i] > tol ? 1 : vals[i] < -tol ? -1 : 0;
      if (sg[i] == 0) decided = false;
    }
    // If every sign is certain (or the undecided ones cannot change the answer), done.
    if (decided) return bad_from_signs([&](int i) { return sg[i]; });
    ++*exact_count;
    QV pq[4];
    for (int i = 0; i < 4; ++i) pq[i] = vq(pts[i]);
    const auto ex = bad_terms(tet_polys(pq), beta2_q);
    return bad_from_signs([&](int i) { return ex[i] > 0 ? 1 : ex[i] < 0 ? -1 : 0; });
  }
};

// Exact circumcentre and squared circumradius of four points.
struct QSphere {
  QV c;
  Q r2;
};
QSphere circumsphere_q(const Point* pts) {
  const QV a = vq(pts[0]), u = vq(pts[1]) - a, v = vq(pts[2]) - a, w = vq(pts[3]) - a;
  const QV vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  const Q D = Q(2) * dot(u, vw);
  const QV N = dot(u, u) * vw + dot(v, v) * wu + dot(w, w) * uv;
  const QV off{N.x / D, N.y / D, N.z / D};
  return {a + off, dot(off, off)};
}

// Lattice points of L in the world box [lo, hi] (padded by one lattice step).
template <class F>
void lattice_points_near(const lat::Lattice& L, const Vec3d& lo, const Vec3d& hi, F&& f) {
  const int u = lat::finest_unit(L);
  Vec3i a, b;
  for (int i = 0; i < 3; ++i) {
    a[i] = int64_t(std::floor(std::ldexp(lo[i], -u))) - 1;
    b[i] = int64_t(std::ceil(std::ldexp(hi[i], -u))) + 1;
  }
  lat::for_each_point_in_box(L, u, a, b, [&](const Vec3i& p) {
    const Vec3d w{std::ldexp(double(p.x), u), std::ldexp(double(p.y), u), std::ldexp(double(p.z), u)};
    f(w);
  });
}

struct Choice {
  Vec3d w;
  lat::Lattice L;
};

// ---- the refiner -----------------------------------------------------------------------------
class Refiner {
 public:
  Refiner(const CutFunction& f, const RefineOptions& o) : f_(f), o_(o) {
    const bool inputs = !o.input_vertices.empty();
    beta_ = inputs ? kBetaInput : kBetaLattice;
    tester_.beta2_q = inputs ? Q(1368 * 1368, 1000 * 1000) : Q(5, 4);
    tester_.beta2_d = inputs ? 1.368 * 1.368 : 1.25;
    tester_.exact_count = &stats_.exact_fallbacks;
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
  DT dt_;
  QualityTester tester_;
  double beta_ = kBetaLattice;
  Box3 box_;
  double diam_ = 1;
  Point corners_[8];
  std::vector<Vec3d> inputs_;
  std::deque<std::array<VH, 4>> queue_;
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
  VH insert(const Vec3d& w, LabelKind kind, int level, VertexType type, bool quality) {
    const auto n0 = dt_.number_of_vertices();
    VH v = dt_.insert(Point(w.x, w.y, w.z));
    if (dt_.number_of_vertices() == n0) throw std::logic_error("lattice refinement: the chosen lattice point is already a vertex");
    v->info() = VInfo{kind, level, type};
    ++stats_.lattice_vertices;
    if (quality) ++stats_.insertions_quality; else ++stats_.insertions_size;
    const int slot = type == VertexType::Size ? 0 : type == VertexType::Type1 ? 1 : type == VertexType::Type2 ? 2 : type == VertexType::Type3 ? 3 : type == VertexType::Type11 ? 4 : 5;
    ++stats_.insertions_type[slot];
    stats_.finest_level = std::min(stats_.finest_level, level);
    stats_.coarsest_level = std::max(stats_.coarsest_level, level);
    if (dt_.dimension() == 3) {
      std::vector<CH> cells;
      dt_.incident_cells(v, std::back_inserter(cells));
      for (CH c : cells) queue_.push_back({c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)});
    }
    return v;
  }
  void insert_choice(const Choice& c, VertexType type, bool quality) {
    insert(c.w, c.L.kind == lat::LatticeKind::SC ? LabelKind::SC : LabelKind::BCC, c.L.level, type, quality);
  }

  // -- forbidden regions (Definition 8) --
  // Is u in R(w, k) = {q : ‖q − w‖∞ ≤ 2^k (2+√6)/4}? Exact.
  bool in_forbidden(const Vec3d& u, const Vec3d& w, int k) const {
    const double h = std::ldexp(1.0, k);
    for (int a = 0; a < 3; ++a)
      if (std::fabs(u[a] - w[a]) > 1.2 * h) return false;
    const Q s = pow2(-k);
    for (int a = 0; a < 3; ++a) {
      Q d = Q(u[a]) - Q(w[a]);
      if (d < 0) d = -d;
      if (cmp_rad(d * s, rad_sigma(), false) > 0) return false;
    }
    return true;
  }
  std::optional<Vec3d> forbidden_input(const Vec3d& w, int k) const {
    for (const auto& u : inputs_)
      if (in_forbidden(u, w, k)) return u;
    return std::nullopt;
  }

  // -- Algorithm 2: refine an empty ball (centre c, squared radius r2) with safety 0 or ρ --
  Choice algorithm2(const QV& c, const Q& r2, bool safety) const {
    const Rad A = safety ? rad_A_rho() : rad_sqrt3_half();
    const Rad B = safety ? rad_B_rho() : rad_sqrt5_half();
    const double Ad = safety ? std::sqrt(3.0) + 0.75 * std::sqrt(2.0) : std::sqrt(3.0) / 2;
    const double rd = std::sqrt(qd(r2));
    if (!(rd > 0)) throw std::logic_error("algorithm 2: empty radius");
    int j = int(std::floor(std::log2(rd / Ad)));
    // r ∈ (2^j A, 2^(j+1) A]: exact.
    const auto gt = [&](int jj, const Rad& K) { return cmp_rad(r2 * pow2(-2 * jj), K, true) > 0; };
    for (int it = 0; it < 8 && !gt(j, A); ++it) --j;
    for (int it = 0; it < 8 && gt(j + 1, A); ++it) ++j;
    if (!gt(j, A) || gt(j + 1, A)) throw std::logic_error("algorithm 2: level search failed");
    const bool case1 = !gt(j, B);
    const lat::Lattice L = case1 ? lat::SC(j) : lat::BCC(j + 1);
    // The nearest point of L to c, exactly (Lemma 10 bounds its distance by r(L)).
    const Q step = case1 ? pow2(j) : pow2(j + 1);
    const auto round_coset = [&](const Q& shift) {
      QV w;
      for (int a = 0; a < 3; ++a) w[a] = Q(qfloor((c[a] - shift) / step + kHalf)) * step + shift;
      return w;
    };
    QV w = round_coset(Q(0));
    if (!case1) {
      const QV w2 = round_coset(pow2(j));
      if (dot(w2 - c, w2 - c) < dot(w - c, w - c)) w = w2;
    }
    return {vd(w), L};
  }

  // -- the point of lattice L in the closed ball of squared radius rB2 tangent at v in
  // direction dir (|dir|² = dir2), other than v; among those, nearest the ball's centre.
  // Exact membership: d = (w−v)·dir > 0 and |w−v|⁴·|dir|² ≤ 4·rB2·d².
  std::optional<Vec3d> tangent_ball_point(const lat::Lattice& L, const Point& vp, const QV& dir, const Q& dir2, const Q& rB2) const {
    const Vec3d v = vd(vp);
    const QV vqq = vq(vp);
    const double rb = std::sqrt(qd(rB2));
    const Vec3d dd = vd(dir);
    const Vec3d cen = v + (rb / norm(dd)) * dd;
    const Vec3d ext{rb, rb, rb};
    std::optional<Vec3d> best;
    double best_d = 1e300;
    lattice_points_near(L, cen - ext, cen + ext, [&](const Vec3d& w) {
      if (w == v) return;
      const QV x = vq(w) - vqq;
      const Q d = dot(x, dir);
      if (!(d > 0)) return;
      const Q x2 = dot(x, x);
      if (x2 * x2 * dir2 > Q(4) * rB2 * d * d) return;
      const double dc = norm(w - cen);
      if (!best || dc < best_d) best = w, best_d = dc;
    });
    return best;
  }
  // Points of L strictly inside the sphere (c, r2), nearest the centre (Lemma 12).
  std::optional<Vec3d> inside_sphere_point(const lat::Lattice& L, const QSphere& s) const {
    const Vec3d c = vd(s.c);
    const double r = std::sqrt(qd(s.r2));
    std::optional<Vec3d> best;
    double best_d = 1e300;
    lattice_points_near(L, c - Vec3d{r, r, r}, c + Vec3d{r, r, r}, [&](const Vec3d& w) {
      const QV x = vq(w) - s.c;
      if (!(dot(x, x) < s.r2)) return;
      const double dc = norm(w - c);
      if (!best || dc < best_d) best = w, best_d = dc;
    });
    return best;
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
    if (t.hull) return tangent_ball_point(L, v->point(), t.n, t.n2, rB2);
    const QV dir = t.sphere.c - vq(v->point());
    return tangent_ball_point(L, v->point(), dir, t.sphere.r2, rB2);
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
    const Choice ch = algorithm2(vq(c), Q(s) * Q(s), with_inputs());
    if (with_inputs()) {
      const int k = ch.L.kind == lat::LatticeKind::SC ? ch.L.level : ch.L.level - 1;
      if (forbidden_input(ch.w, k)) {
        note_once("size enforcement: forbidden region of the chosen point held an input vertex (rounded centre); skipped");
        ++stats_.skipped_choices;
        return false;
      }
    }
    if (dt_.number_of_vertices() > 0) {
      const VH nv = dt_.nearest_vertex(Point(ch.w.x, ch.w.y, ch.w.z));
      if (vd(nv->point()) == ch.w) {
        note_once("size enforcement: chosen point already a vertex (rounded centre); skipped");
        ++stats_.skipped_choices;
        return false;
      }
    }
    insert_choice(ch, VertexType::Size, false);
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
  if (tester_.bad(pts)) {
    Bad t;
    for (int i = 0; i < 4; ++i) t.verts.push_back(c->vertex(i));
    t.sphere = circumsphere_q(pts);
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
    v->info() = VInfo{LabelKind::Input, 0, VertexType::Input};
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
  for (auto c = dt_.all_cells_begin(); c != dt_.all_cells_end(); ++c) queue_.push_back({c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)});
  while (!queue_.empty()) {
    if (int64_t(dt_.number_of_vertices()) >= o_.max_vertices) {
      stats_.hit_vertex_limit = true;
      stats_.notes.push_back("stopped at the vertex limit; the quality guarantees do not hold");
      break;
    }
    const auto q = queue_.front();
    queue_.pop_front();
    CH c;
    if (!dt_.is_cell(q[0], q[1], q[2], q[3], c)) continue;
    if (process_cell(c)) {
      // The cell may survive (e.g. a hull insertion elsewhere): check it again later.
      CH c2;
      if (dt_.is_cell(q[0], q[1], q[2], q[3], c2)) queue_.push_back(q);
    }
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
    m.tets.push_back({idx(c->vertex(0)), idx(c->vertex(1)), idx(c->vertex(2)), idx(c->vertex(3))});
  }
  stats_.max_radius_edge_all_kept = stats_.max_radius_edge;
  // Input vertices not in any kept tetrahedron (outside Ω's proven-out part) still count.
  for (auto v = dt_.finite_vertices_begin(); v != dt_.finite_vertices_end(); ++v)
    if (v->info().kind == LabelKind::Input) idx(v);
  // min over vertices v ∈ Ω of nn(v) / lfs(v); lfs = min(lfs_i, lfs_s), lfs_s(v) = s(v) on Ω
  // because s is 1-Lipschitz (rate ≤ 1); lfs_i(v) = distance to the second-closest input
  // vertex (brute force over the input vertices).
  for (auto v = dt_.finite_vertices_begin(); v != dt_.finite_vertices_end(); ++v) {
    const Vec3d p = vd(v->point());
    if (fval(p) < 0) continue;
    std::vector<VH> adj;
    dt_.finite_adjacent_vertices(v, std::back_inserter(adj));
    double nn = 1e300;
    for (VH w : adj) nn = std::min(nn, norm(vd(w->point()) - p));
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

std::vector<Vec3d> read_points_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open points file");
  std::vector<Vec3d> pts;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::string tok[4];
    int n = 0;
    while (n < 4 && ss >> tok[n]) ++n;
    if (n == 0) continue;
    if (n != 3) throw InputError(path + ":" + std::to_string(no) + ": expected three coordinates 'x y z'");
    Vec3d p;
    for (int a = 0; a < 3; ++a) {
      size_t used = 0;
      double v;
      try {
        v = std::stod(tok[a], &used);
      } catch (const std::exception&) {
        throw InputError(path + ":" + std::to_string(no) + ": '" + tok[a] + "' is not a number");
      }
      if (used != tok[a].size()) throw InputError(path + ":" + std::to_string(no) + ": '" + tok[a] + "' is not a number");
      if (!std::isfinite(v)) throw InputError(path + ":" + std::to_string(no) + ": coordinate '" + tok[a] + "' is not finite");
      p[a] = v;
    }
    pts.push_back(p);
  }
  return pts;
}

}  // namespace certimesh::refinement
