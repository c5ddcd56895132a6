#include "verifier/lattice/theorem14_objective.hpp"

#include <algorithm>
#include <cmath>

#include "verifier/bnb/branch_and_bound.hpp"

namespace certimesh::verifier::lattice::t14 {

std::string point_str(const PointLabel& p) { return "(" + p.name[0] + ", " + p.name[1] + ", " + p.name[2] + ")"; }

namespace {

std::string coord_name(const Geometry& g, int i, double x) {
  if (x == g.blo_lo[i]) return g.lo_name[i];
  if (x == g.bhi_hi[i]) return g.hi_name[i];
  return dec(x, 9);
}
bool coord_open(const Geometry& g, int i, double x) {
  if (x == g.blo_lo[i]) return g.box[i].lo_open;
  if (x == g.bhi_hi[i]) return g.box[i].hi_open;
  return false;
}
PointLabel label(const Geometry& g, const std::array<double, 3>& m) {
  PointLabel pl;
  for (int i = 0; i < 3; ++i) {
    const IF c = coord_point(g, i, m[i]);
    pl.lo[i] = c.lower();
    pl.hi[i] = c.upper();
    pl.name[i] = coord_name(g, i, m[i]);
    pl.open[i] = coord_open(g, i, m[i]);
  }
  return pl;
}

struct TetBound {
  double up = -1e300;   // upper bound of the objective over the box
  double wit = -1e300;  // a value attained at wpt (lower bound)
  std::array<double, 3> wpt{};
  bool ok = true;
};

// Upper bound of max_k f_k over the box [lo, hi] (call inside a RoundingScope): the naive
// interval bound intersected with the mean-value form, after restricting every coordinate
// in which f_k is monotone to the end where it is largest. Components whose naive bound is
// <= cut need no refinement.
TetBound bound_tet(const Geometry& g, const TetD& t, Objective obj, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                   double cut) {
  TetBound r;
  std::array<D3, 6> f;
  if (!objective_components(dual_box(lo, hi), t, obj, f)) {
    r.ok = false;
    r.up = 1e300;
    return r;
  }
  std::array<std::array<double, 3>, 6> pts{};
  std::array<std::array<IF, 6>, 6> vals{};
  int npts = 0;
  for (int k = 0; k < 6; ++k) {
    double bound = f[k].v.upper();
    if (bound > cut) {
      const MonotoneRestriction rk = restrict_to_increasing(f[k], lo, hi);
      const std::array<double, 3>& m = rk.centre;
      int pi = -1;
      for (int q = 0; q < npts; ++q)
        if (pts[q] == m) pi = q;
      if (pi < 0) {
        pi = npts++;
        pts[pi] = m;
        if (!objective_components(point_enclosure(g, m), t, obj, vals[pi])) {
          r.ok = false;
          r.up = 1e300;
          return r;
        }
      }
      const IF& fm = vals[pi][k];
      const IF mv = mean_value_form(g, f[k], rk, fm);
      bound = std::min(bound, mv.upper());
      if (fm.lower() > r.wit) {
        r.wit = fm.lower();
        r.wpt = m;
      }
    }
    r.up = std::max(r.up, bound);
  }
  return r;
}

// Enclosure [lo, up] of the objective of tetrahedron t at the point m (its ends replaced by
// the enclosures of the true ends); false if not defined there.
bool point_value(const Geometry& g, const TetD& t, Objective obj, const std::array<double, 3>& m, double& lo, double& up) {
  RoundingScope rs;
  std::array<IF, 6> f;
  lo = up = -1e300;
  if (!objective_components(point_enclosure(g, m), t, obj, f)) return false;
  for (const IF& x : f) {
    lo = std::max(lo, x.lower());
    up = std::max(up, x.upper());
  }
  return true;
}

// The search as a branch-and-bound problem (verifier/bnb): one component per
// p-tetrahedron; the incumbent W is the largest value attained at a point so far.
class ObjectiveSearch {
 public:
  static constexpr int kDims = 3;
  struct State {
    std::vector<int> act;  // the tetrahedra not closed yet
  };
  using Evidence = bnb::NoEvidence;
  using NodeT = bnb::Node<kDims, State>;

  ObjectiveSearch(const Geometry& g, const std::vector<TetD>& tets, Objective obj, double W0, const ObjectiveSearchSettings& s)
      : g_(g), tets_(tets), obj_(obj), tol_(s.tolerance), max_depth_(s.max_depth) {
    out_.W = W0;
  }

  State all_tets() const {
    State s;
    for (int t = 0; t < int(tets_.size()); ++t) s.act.push_back(t);
    return s;
  }

  // The corners of the closed box (symbolic), before any box: the first witnesses.
  void seed_from_corners() {
    for (int mask = 0; mask < 8; ++mask) {
      std::array<double, 3> m;
      for (int i = 0; i < 3; ++i) m[i] = ((mask >> i) & 1) ? g_.bhi_hi[i] : g_.blo_lo[i];
      for (int t = 0; t < int(tets_.size()); ++t) {
        double lo, up;
        if (point_value(g_, tets_[t], obj_, m, lo, up) && lo > out_.W) {
          out_.W = lo;
          out_.witness_tet = t;
          out_.at = label(g_, m);
        }
      }
    }
  }

  // Bounds every open tetrahedron over the box (at its creation: the bound is the key),
  // takes their attained values as witnesses, and closes those within W + tolerance.
  template <class Closer>
  bool evaluate(NodeT& n, Closer& closer) {
    const std::vector<int>& act = n.state.act;
    std::vector<TetBound> bs(act.size());
    {
      RoundingScope rs;
      for (size_t j = 0; j < act.size(); ++j) bs[j] = bound_tet(g_, tets_[act[j]], obj_, n.box.lo, n.box.hi, out_.W + tol_);
    }
    for (size_t j = 0; j < act.size(); ++j)
      if (bs[j].wit > out_.W) {
        out_.W = bs[j].wit;
        out_.witness_tet = act[j];
        out_.at = label(g_, bs[j].wpt);
      }
    std::vector<int> open;
    n.key = -1e300;
    for (size_t j = 0; j < act.size(); ++j) {
      if (bs[j].up > out_.W + tol_) {
        open.push_back(act[j]);
        n.key = std::max(n.key, bs[j].up);
      } else {
        pruned_max_ = std::max(pruned_max_, bs[j].up);
        closer.close(act[j], bnb::Closure::EnclosureBound, bs[j].up);
      }
    }
    n.state.act = std::move(open);
    return !n.state.act.empty();
  }

  // W improved since the box was queued?
  template <class Closer>
  bool still_open(NodeT& n, Closer& closer) {
    if (!(n.key <= out_.W + tol_)) return true;
    pruned_max_ = std::max(pruned_max_, n.key);
    for (int t : n.state.act) closer.close(t, bnb::Closure::QueuedBound, n.key);
    return false;
  }

  template <class Closer>
  void exhausted(NodeT& n, bnb::Exhaustion why, Closer& closer) {
    undecided_max_ = std::max(undecided_max_, n.key);
    if (out_.undecided.size() < 3)
      out_.undecided.push_back("box " + box_str(n.box.lo, n.box.hi) +
                               (why == bnb::Exhaustion::BoxBudget ? " not closed (box budget exhausted)" : " not closed at depth " + std::to_string(max_depth_)));
    for (int t : n.state.act) closer.close(t, bnb::Closure::Undecided, n.key);
  }

  ObjectiveMax finish(const bnb::Stats& st) {
    out_.boxes = st.boxes;
    out_.UB = std::max({pruned_max_, undecided_max_, out_.W});
    snap_witness();
    return out_;
  }

 private:
  // Snap the witness to a box face it is next to when the face value is within the
  // tolerance (the extremes over the half-open box are approached on the closure).
  void snap_witness() {
    if (out_.witness_tet < 0) return;
    std::array<double, 3> m;
    for (int i = 0; i < 3; ++i) m[i] = 0.5 * (out_.at.lo[i] + out_.at.hi[i]);
    for (int i = 0; i < 3; ++i) {
      if (out_.at.name[i] == g_.lo_name[i] || out_.at.name[i] == g_.hi_name[i]) {
        m[i] = out_.at.name[i] == g_.lo_name[i] ? g_.blo_lo[i] : g_.bhi_hi[i];
        continue;
      }
      for (double e : {g_.blo_lo[i], g_.bhi_hi[i]}) {
        if (std::fabs(m[i] - e) > 1e-3) continue;
        std::array<double, 3> s = m;
        s[i] = e;
        double lo, up;
        if (point_value(g_, tets_[out_.witness_tet], obj_, s, lo, up) && up >= out_.W - tol_) m = s;
      }
    }
    out_.at = label(g_, m);
  }

  const Geometry& g_;
  const std::vector<TetD>& tets_;
  const Objective obj_;
  const double tol_;
  const int max_depth_;
  ObjectiveMax out_;
  double pruned_max_ = -1e300;     // largest bound of a closed box
  double undecided_max_ = -1e300;  // largest bound of an undecided box
};

struct ForwardObjectiveLeaves {
  Theorem14Observer* o;
  int case_id;
  Objective obj;
  void closed(const bnb::Leaf<3>& leaf) { o->objective_closed(case_id, obj, leaf); }
};

}  // namespace

ObjectiveMax maximize_objective(const Geometry& g, const std::vector<TetD>& tets, Objective obj, double W0, const ObjectiveSearchSettings& s,
                                Theorem14Observer* observer) {
  ObjectiveSearch search(g, tets, obj, W0, s);
  search.seed_from_corners();
  const bnb::Settings es{.order = bnb::Order::BestFirst, .split = bnb::SplitRule::WidestDim, .max_boxes = s.max_boxes, .max_depth = s.max_depth,
                         .on_exhausted = bnb::OnExhausted::RecordUndecided};
  ForwardObjectiveLeaves fwd{observer, g.id, obj};
  return search.finish(bnb::run(search, p_box(g), search.all_tets(), es, observer ? &fwd : nullptr));
}

}  // namespace certimesh::verifier::lattice::t14
