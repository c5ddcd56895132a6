#include "verifier/certificate/angle_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <span>
#include <stdexcept>
#include <unordered_map>

#include "geometry/fnv1a.hpp"
#include "geometry/tet_measures.hpp"
#include "verifier/certificate/byte_writer.hpp"
#include "verifier/certificate/format.hpp"
#include "verifier/parallel_for.hpp"

namespace certimesh::verifier::certificate {
namespace {

// ---- Exact (formal) positions: a coordinate is c + el·α_long + es·α_short ------------------

struct Coord {
  int64_t c = 0, el = 0, es = 0;
  Coord operator+(const Coord& o) const { return {c + o.c, el + o.el, es + o.es}; }
  Coord operator-(const Coord& o) const { return {c - o.c, el - o.el, es - o.es}; }
  Coord operator-() const { return {-c, -el, -es}; }
  bool operator==(const Coord&) const = default;
};
using Pt = std::array<Coord, 3>;
Pt operator+(const Pt& a, const Pt& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Pt operator-(const Pt& a, const Pt& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// The two ends of a segment's closure: P + (a + b·α)·D.
struct Ends {
  Pt e0, e1;
};
Pt end_point(const cases::Segment& s, const cases::AlphaAffine& t) {
  Pt p;
  const bool black = s.color == bcc::EdgeColor::Black;
  for (int i = 0; i < 3; ++i) p[i] = {s.P[i] + t.a * s.D[i], black ? t.b * s.D[i] : 0, black ? 0 : t.b * s.D[i]};
  return p;
}
Ends ends(const cases::Segment& s) { return {end_point(s, s.lo), end_point(s, s.hi)}; }

// The 48 signed axis permutations, numbered as in checker/FORMAT.md: g = 8·p + s, p indexing
// the axis permutations {012, 021, 102, 120, 201, 210}, bit a of s negating output axis a;
// (g v)[a] = ±v[perm_p[a]].
constexpr int kPerms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
Pt apply(int g, const Pt& v) {
  Pt r;
  for (int a = 0; a < 3; ++a) {
    const Coord& x = v[kPerms[g / 8][a]];
    r[a] = (g >> a & 1) ? -x : x;
  }
  return r;
}

bool same_set(const Ends& a, const Ends& b) { return (a.e0 == b.e0 && a.e1 == b.e1) || (a.e0 == b.e1 && a.e1 == b.e0); }
Ends moved(int g, const Ends& e, const Pt& t) { return {apply(g, e.e0) + t, apply(g, e.e1) + t}; }

// Is there a translation t with g(from[j]) + t = to[j] for every j (as point sets)?
bool maps_onto(int g, const Ends* from, const Ends* to, int n) {
  const Pt a0 = apply(g, from[0].e0), a1 = apply(g, from[0].e1);
  for (const Pt& t : {to[0].e0 - a0, to[0].e0 - a1}) {
    bool ok = true;
    for (int j = 0; j < n && ok; ++j) ok = same_set(moved(g, from[j], t), to[j]);
    if (ok) return true;
  }
  return false;
}

// The variant order of a subproblem's segments: dihedral (b, a, d, c), plane (a, c, b).
constexpr int kDihedralSwap[4] = {1, 0, 3, 2};
constexpr int kPlaneSwap[3] = {0, 2, 1};

// (g | variant << 6) mapping subproblem s onto q.
uint8_t subproblem_transform(const AngleProblem& s, const AngleProblem& q) {
  const int n = s.kind == AngleKind::Dihedral ? 4 : 3;
  std::array<Ends, 4> to{}, from{};
  for (int j = 0; j < n; ++j) to[j] = ends(q.seg[j]);
  for (int v = 0; v < 2; ++v) {
    for (int j = 0; j < n; ++j) from[j] = ends(s.seg[v == 0 ? j : (n == 4 ? kDihedralSwap[j] : kPlaneSwap[j])]);
    for (int g = 0; g < 48; ++g)
      if (maps_onto(g, from.data(), to.data(), n)) return uint8_t(g | v << 6);
  }
  throw std::logic_error("certificate: no isometry maps a subproblem onto its class representative");
}

// The 24 vertex permutations in lexicographic order.
const std::array<std::array<int, 4>, 24>& vertex_perms() {
  static const std::array<std::array<int, 4>, 24> p = [] {
    std::array<std::array<int, 4>, 24> out{};
    std::array<int, 4> q{0, 1, 2, 3};
    int n = 0;
    do out[n++] = q;
    while (std::next_permutation(q.begin(), q.end()));
    return out;
  }();
  return p;
}

// (g, π): g(case c's vertex π[k]) + t = representative r's vertex k for every k, with the
// face opposite π[k] exposed in c exactly when the face opposite k is exposed in r.
std::pair<uint8_t, uint8_t> case_transform(const cases::TetCase& c, const cases::TetCase& r) {
  std::array<Ends, 4> ce, re;
  for (int k = 0; k < 4; ++k) ce[k] = ends(c.v[k].seg), re[k] = ends(r.v[k].seg);
  const auto& perms = vertex_perms();
  for (int g = 0; g < 48; ++g)
    for (int pi = 0; pi < 24; ++pi) {
      const auto& p = perms[pi];
      bool ok = true;
      for (int k = 0; k < 4 && ok; ++k) ok = (c.surface_faces >> p[k] & 1) == (r.surface_faces >> k & 1);
      if (!ok) continue;
      std::array<Ends, 4> from;
      for (int k = 0; k < 4; ++k) from[k] = ce[p[k]];
      if (maps_onto(g, from.data(), re.data(), 4)) return {uint8_t(g), uint8_t(pi)};
    }
  throw std::logic_error("certificate: no isometry maps a case onto its representative");
}

// ---- Encodings -------------------------------------------------------------------------------

uint8_t placement_code(const cases::Placement& p) {
  switch (p.kind) {
    case cases::PlacementKind::Plus: return kPlacementFixed;
    case cases::PlacementKind::Cut: return kPlacementCut;
    case cases::PlacementKind::Zero: break;
  }
  const int d = bcc::direction_index(p.seg.D);
  if (d < 0) throw std::logic_error("certificate: an asterisk placement off the lattice directions");
  const int line = d / 2;
  int part;
  if (p.seg.lo == cases::AlphaAffine{0, 0}) part = d % 2 == 0 ? 1 : 2;  // the half toward P + D
  else if (p.seg.hi == cases::AlphaAffine{0, 0}) part = d % 2 == 0 ? 2 : 1;
  else if (d % 2 == 0) part = 0;
  else throw std::logic_error("certificate: a whole asterisk line along a non-owned direction");
  return uint8_t(kPlacementZero0 + 3 * line + part);
}

void put_segment(ByteWriter& w, const cases::Segment& s) {
  for (int i = 0; i < 3; ++i) w.i8(int(s.P[i]));
  for (int i = 0; i < 3; ++i) w.i8(int(s.D[i]));
  w.u8(s.color == bcc::EdgeColor::Black ? 0 : 1);
  w.i8(s.lo.a), w.i8(s.lo.b), w.i8(s.hi.a), w.i8(s.hi.b);
}

int free_dims(const AngleProblem& p) {
  const int movable = p.kind == AngleKind::Dihedral ? 2 : 3;
  int n = 0;
  for (int k = 0; k < movable; ++k) n += !p.seg[k].is_point();
  return n;
}

LeafTest leaf_test(bnb::Closure c) {
  switch (c) {
    case bnb::Closure::ThresholdSign: return LeafTest::ThresholdSign;
    case bnb::Closure::TrivialThreshold: return LeafTest::TrivialThreshold;
    case bnb::Closure::BoundAsIs: return LeafTest::BoundAsIs;
    case bnb::Closure::Degenerate: return LeafTest::Degenerate;
    default: break;
  }
  throw std::logic_error(std::string("certificate: an angle leaf closed by ") + bnb::closure_name(c));
}

// The leaves of one subproblem's branch and bound, encoded as they arrive (checker/FORMAT.md,
// "Leaf block"): every region is a product of dyadic intervals [k·2^−d, (k+1)·2^−d].
class LeafBlock final : public AngleLeafObserver {
 public:
  explicit LeafBlock(int dims) : n_(dims) {}
  void closed(const bnb::Leaf<3>& leaf) override {
    if (leaf.component != 0) throw std::logic_error("certificate: an angle leaf of component " + std::to_string(leaf.component));
    const bool repeat = count_ > 0 && leaf.bound == last_;
    if (leaf.pins.count > 3) throw std::logic_error("certificate: more than three pins");
    w_.u8(unsigned(leaf_test(leaf.closure)) | (repeat ? 0x10u : 0u) | unsigned(leaf.pins.count) << 5);
    for (int i = 0; i < n_; ++i) {
      const int d = leaf.depth[i];
      const double k = std::ldexp(leaf.region.lo[i], d);
      if (d < 0 || d > 1000 || k != std::floor(k) || std::ldexp(k + 1, -d) != leaf.region.hi[i])
        throw std::logic_error("certificate: a leaf region that is not a dyadic interval of its depth");
      w_.varint(uint64_t(d));
      w_.varint(uint64_t(k));
    }
    for (int i = n_; i < 3; ++i)
      if (leaf.region.lo[i] != 0 || leaf.region.hi[i] != 0) throw std::logic_error("certificate: an unused dimension is not the point 0");
    for (const bnb::Pin& p : leaf.pins) w_.u8(unsigned(p.dim) | (p.high_face ? 4u : 0u) | (p.derivative_sign > 0 ? 8u : 0u));
    if (!repeat) w_.f64(leaf.bound);
    last_ = leaf.bound;
    ++count_;
  }
  void put(ByteWriter& out) const {
    out.varint(uint64_t(count_));
    out.bytes(w_.data());
  }
  int64_t count() const { return count_; }

 private:
  int n_;
  ByteWriter w_;
  int64_t count_ = 0;
  double last_ = 0;
};

struct KeyHash {
  size_t operator()(std::span<const int8_t> k) const { return size_t(Fnv1a().bytes(k).value()); }
};

}  // namespace

struct AngleCertificate::Pending {
  ByteWriter head;  // everything before the columns
  std::array<std::vector<std::unique_ptr<LeafBlock>>, kColumns> blocks;
  int row = 0;
};

AngleCertificate::AngleCertificate() = default;
AngleCertificate::~AngleCertificate() = default;

void AngleCertificate::begin(int row, const cases::RowSpec& spec, const cases::Enumeration& en, const ProblemSet& ps, const cases::GradedSpec* graded,
                             double tolerance_deg) {
  pending_ = std::make_unique<Pending>();
  Pending& P = *pending_;
  P.row = row;
  ByteWriter& w = P.head;
  const int ncases = int(en.cases.size());
  const bool dihedral_bounded = ps.degenerate.empty();
  w.u8(graded ? 1 : 0);
  w.u8(unsigned(row));
  w.f64(spec.alpha_long);
  w.f64(spec.alpha_short);
  w.u8((spec.ordered_warping ? 1u : 0u) | (spec.double_sided ? 2u : 0u));
  w.u8(graded ? (graded->extra_octants ? 1u : 0u) | (graded->red_target_neighbours_warp ? 2u : 0u) | (graded->diagonal_octants ? 4u : 0u) : 0u);
  w.f64(tolerance_deg);
  if (graded) {
    const auto& classes = cases::graded_classes();
    w.u8(unsigned(classes.size()));
    for (const auto& g : classes) {
      w.u8(unsigned(g.kind));
      w.u8(unsigned(g.level));
      w.str(g.tag);
      for (const auto& v : g.v)
        for (int i = 0; i < 3; ++i) w.svarint(v[i]);
      w.u8(g.has_base_cube ? 1 : 0);
      for (int i = 0; i < 3; ++i) w.svarint(g.base_cube[i]);
      w.i8(g.protected_face);
      w.u8(unsigned(g.diagonal_mask));
      for (const auto& dirs : g.warp_directions) {
        w.u8(unsigned(dirs.size()));
        for (int d : dirs) w.u8(unsigned(d));
      }
    }
  }
  // The cases.
  w.varint(uint64_t(ncases));
  for (const auto& c : en.cases) {
    if (graded) {
      w.u8(unsigned(c.graded_class));
    } else {
      w.u8(unsigned(c.orientation));
      w.u8(unsigned(c.pattern));
      w.u8(c.tet < 0 ? 255u : unsigned(c.tet));
    }
    for (const auto& p : c.v) w.u8(placement_code(p));
  }
  // Each case's representative (the first case with its congruence key, as build_problems
  // merges) and the isometry onto it.
  std::vector<CaseKey> ckeys(static_cast<size_t>(ncases));
  parallel_for(ncases, 0, [&](int64_t i) { ckeys[i] = case_congruence_key(en.cases[i]); });
  std::vector<int> rep(static_cast<size_t>(ncases));
  {
    std::unordered_map<CaseKey, int, KeyHash> first;
    for (int i = 0; i < ncases; ++i) rep[i] = first.emplace(ckeys[i], i).first->second;
  }
  std::vector<std::pair<uint8_t, uint8_t>> cmap(static_cast<size_t>(ncases));
  parallel_for(ncases, 0, [&](int64_t i) {
    if (rep[i] != i) cmap[i] = case_transform(en.cases[i], en.cases[rep[i]]);
  });
  for (int i = 0; i < ncases; ++i) {
    w.varint(uint64_t(i - rep[i]));
    if (rep[i] != i) w.u8(cmap[i].first), w.u8(cmap[i].second);
  }
  // Each representative's subproblems: the solved subproblem of its class and the isometry.
  std::array<std::unordered_map<SubproblemKey, int, KeyHash>, 3> cls;
  const std::array<const std::vector<AngleProblem>*, 3> lists{&ps.dihedral, &ps.plane, &ps.exposed};
  for (int l = 0; l < 3; ++l)
    for (int i = 0; i < int(lists[l]->size()); ++i) cls[l].emplace(subproblem_congruence_key((*lists[l])[i]), i);
  std::map<int, std::array<int, 4>> degenerate;
  for (const auto& d : ps.degenerate) degenerate[d.case_index] = d.corner;
  std::vector<int> reps;
  for (int i = 0; i < ncases; ++i)
    if (rep[i] == i) reps.push_back(i);
  std::vector<std::string> entries(reps.size());
  parallel_for(int64_t(reps.size()), 0, [&](int64_t r) {
    const int ci = reps[r];
    const cases::TetCase& c = en.cases[ci];
    ByteWriter e;
    const auto target = [&](int l, const AngleProblem& s) {
      const auto it = cls[l].find(subproblem_congruence_key(s));
      if (it == cls[l].end()) throw std::logic_error("certificate: a subproblem of no solved class");
      e.varint(uint64_t(it->second));
      e.u8(subproblem_transform(s, (*lists[l])[it->second]));
    };
    const auto dg = degenerate.find(ci);
    e.u8(dg != degenerate.end() ? 1 : 0);
    if (dg != degenerate.end()) {
      unsigned corner = 0;
      for (int k = 0; k < 4; ++k) corner |= unsigned(dg->second[k] != 0) << k;
      e.u8(corner);
    } else if (dihedral_bounded) {
      for (const AngleProblem& s : dihedral_subproblems(c, ci)) target(0, s);
    }
    for (const AngleProblem& s : plane_subproblems(c, ci)) {
      target(1, s);
      if (s.exposed) target(2, s);
    }
    entries[r] = e.take();
  });
  w.u8(dihedral_bounded ? 1 : 0);
  for (const auto& e : entries) w.bytes(e);
  // The solved subproblems' segments.
  for (int l = 0; l < 3; ++l) {
    const auto& list = *lists[l];
    const bool listed = l > 0 || dihedral_bounded;
    w.varint(listed ? list.size() : 0);
    if (!listed) continue;
    for (const auto& q : list) {
      const int n = q.kind == AngleKind::Dihedral ? 4 : 3;
      for (int j = 0; j < n; ++j) put_segment(w, q.seg[j]);
    }
  }
  for (int c = 0; c < kColumns; ++c) {
    const auto& list = *lists[c / 2];
    if (c < 2 && !dihedral_bounded) continue;
    for (const auto& q : list) P.blocks[c].push_back(std::make_unique<LeafBlock>(free_dims(q)));
  }
}

AngleLeafObserver* AngleCertificate::leaf_observer(Column column, int64_t problem) {
  auto& b = pending_->blocks[int(column)];
  if (problem < 0 || problem >= int64_t(b.size())) throw std::logic_error("certificate: leaf observer of an unknown subproblem");
  return b[size_t(problem)].get();
}

void AngleCertificate::end(const RowResult& r) {
  Pending& P = *pending_;
  ByteWriter w;
  w.bytes(P.head.data());
  for (int c = 0; c < kColumns; ++c) {
    const ColumnResult& col = r.column[c];
    const auto& blocks = P.blocks[c];
    // 0: bounded (leaves follow), 1: unbounded (a case can become flat), 2: no subproblem.
    const unsigned status = col.bounded ? 0u : (c < 2 && r.degenerate_cases > 0) ? 1u : 2u;
    w.u8(unsigned(c));
    w.u8(status);
    w.f64(col.bounded ? col.bound : 0.0);
    if (status != 0) continue;
    w.varint(uint64_t(col.problem));
    for (double x : col.lambda) w.f64(x);
    w.f64(col.witness_enclosure[0]);
    w.f64(col.witness_enclosure[1]);
    for (const auto& b : blocks) {
      if (b->count() == 0) throw std::logic_error("certificate: a solved subproblem without leaves");
      b->put(w);
    }
  }
  done_.push_back(w.take());
  pending_.reset();
}

std::vector<std::string> AngleCertificate::take_sections() { return std::move(done_); }

std::string safety_section(int row, const SafetyResult& s) {
  ByteWriter w;
  w.u8(unsigned(row));
  w.u8(s.safe ? 1 : 0);
  w.u8(s.approaches_degenerate ? 1 : 0);
  w.varint(uint64_t(s.checked));
  return w.take();
}

}  // namespace certimesh::verifier::certificate
