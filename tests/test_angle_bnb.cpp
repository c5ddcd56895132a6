// Soundness of the angle branch and bound: proven bounds hold against dense sampling, the
// Dual enclosures contain MPFR point values and derivatives on a million random boxes, and
// the double and MPFR backends agree; the engine's leaves tile every parameter box and each
// one's bound holds at its region's centre.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "support_bnb_tiling.hpp"
#include "verifier/angle_bnb.hpp"
#include "verifier/angle_problem.hpp"
#include "verifier/dual.hpp"
#include "verifier/interval/mpfr_interval.hpp"
#include "verifier/interval/rounding.hpp"
#include "verifier/segment_eval.hpp"
#include "verifier/table32_prover.hpp"

using namespace certimesh;
using namespace certimesh::verifier;

namespace {

cases::RowSpec spec(int row) { return cases::row_spec(row); }

const ProblemSet& problems() {
  static const ProblemSet ps = build_problems(cases::enumerate_cases(stuffing::StencilTable::standard(), spec(2), false), spec(2));
  return ps;
}

struct RecordAngleLeaves : AngleLeafObserver {
  test::LeafRecorder<3> rec;
  void closed(const bnb::Leaf<3>& leaf) override { rec.closed(leaf); }
};

bnb::Box<3> parameter_box(const AngleProblem& p) {
  bnb::Box<3> b;
  int n = 0;
  for (int k = 0; k < (p.kind == AngleKind::Dihedral ? 2 : 3); ++k) n += !p.seg[k].is_point();
  for (int i = 0; i < n; ++i) b.hi[i] = 1;
  return b;
}

}  // namespace

TEST(AngleBnb, LeavesTileTheParameterBoxAndHoldTheirBounds) {
  // The observer sees every closed box: the regions tile [0, 1]^n, the bound is the
  // least (greatest) leaf bound, each leaf's bound holds at its region's centre (MPFR),
  // and observing changes nothing. With a small budget, BoundAsIs leaves tile it too.
  const auto row = spec(2);
  int leaves = 0, exhausted = 0;
  for (const auto* list : {&problems().dihedral, &problems().plane})
    for (size_t i = 0; i < list->size(); i += list->size() / 12 + 1) {
      const AngleProblem& p = (*list)[i];
      for (bool minimize : {true, false})
        for (int64_t budget : {int64_t(4'000'000), int64_t(7)}) {
          BnbSettings st;
          st.max_boxes = budget;
          RecordAngleLeaves obs;
          const BnbResult r = solve_angle(p, row, minimize, minimize ? 1e9 : -1e9, st, Backend::Double, &obs);
          const BnbResult plain = solve_angle(p, row, minimize, minimize ? 1e9 : -1e9, st, Backend::Double);
          EXPECT_EQ(r.bound, plain.bound);
          EXPECT_EQ(r.boxes, plain.boxes);
          EXPECT_EQ(r.best, plain.best);
          const auto& ls = obs.rec.leaves;
          ASSERT_FALSE(ls.empty());
          std::vector<bnb::Box<3>> regions;
          double extreme = minimize ? 1e300 : -1e300;
          for (const auto& l : ls) {
            regions.push_back(l.region);
            extreme = minimize ? std::min(extreme, l.bound) : std::max(extreme, l.bound);
            exhausted += l.exhaustion != bnb::Exhaustion::None;
            std::array<double, 3> c;
            for (int d = 0; d < 3; ++d) c[d] = l.region.midpoint(d);
            const auto a = angle_at(p, row, c, 128);
            if (minimize) EXPECT_GE(a[1], l.bound) << bnb::closure_name(l.closure);
            else EXPECT_LE(a[0], l.bound) << bnb::closure_name(l.closure);
            // The box the test ran on is the region with the pinned parameters on a face.
            for (int d = 0; d < 3; ++d) {
              const bool pinned = std::any_of(l.pins.begin(), l.pins.end(), [d](const bnb::Pin& q) { return q.dim == d; });
              if (!pinned) EXPECT_TRUE(l.box.lo[d] == l.region.lo[d] && l.box.hi[d] == l.region.hi[d]);
              else EXPECT_EQ(l.box.lo[d], l.box.hi[d]);
            }
          }
          EXPECT_TRUE(test::tiles(parameter_box(p), regions));
          EXPECT_EQ(extreme, r.bound);
          leaves += int(ls.size());
        }
    }
  EXPECT_GT(leaves, 1000);
  EXPECT_GT(exhausted, 0);
}

TEST(AngleBnb, ProvenBoundsHoldAgainstDenseSampling) {
  const auto row = spec(2);
  std::mt19937_64 rng(5);
  int checked = 0;
  for (const auto* list : {&problems().dihedral, &problems().plane})
    for (size_t i = 0; i < list->size(); i += list->size() / 150 + 1) {
      const AngleProblem& p = (*list)[i];
      for (bool minimize : {true, false}) {
        BnbSettings st;
        st.tolerance_deg = 1e-4;
        const BnbResult r = solve_angle(p, row, minimize, minimize ? 1e9 : -1e9, st, Backend::Double);
        ASSERT_FALSE(r.degenerate);
        for (int k = 0; k < 300; ++k) {
          std::array<double, 3> lam;
          for (auto& l : lam) l = std::uniform_real_distribution<double>(0, 1)(rng);
          const auto a = angle_at(p, row, lam, 128);
          if (minimize) EXPECT_GE(a[1], r.bound);
          else EXPECT_LE(a[0], r.bound);
          ++checked;
        }
      }
    }
  EXPECT_GT(checked, 50000);
}

TEST(AngleBnb, DualEnclosuresContainPointValuesAndDerivatives) {
  // A million random boxes on random subproblems, each evaluated in Dual<IntervalFast>
  // (its enclosures must be proper: finite, lower <= upper); every 16th is compared with
  // MPFR (the slow part): the enclosure of the atan2 arguments over the box contains the
  // 256-bit MPFR value at a random point inside, and its gradient contains the MPFR Dual
  // gradient there. The counts are of boxes that passed those checks, not loop iterations.
  const auto row = spec(2);
  const auto& list = problems().dihedral;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  using DF = Dual<IntervalFast, 3>;
  using DM = Dual<MpfrInterval, 3>;
  int64_t proper = 0, compared = 0, failures = 0;
  MpfrInterval::PrecisionScope prec(256);
  for (int64_t n = 0; n < 1000000; ++n) {
    const AngleProblem& p = list[size_t(rng() % list.size())];
    double lo[2], hi[2], pt[2];
    for (int d = 0; d < 2; ++d) {
      const double a = u(rng), w = std::pow(2.0, -double(rng() % 20));
      lo[d] = std::max(0.0, a - w);
      hi[d] = std::min(1.0, a + w);
      pt[d] = lo[d] + u(rng) * (hi[d] - lo[d]);
    }
    Atan2Args<DF> gf;
    {
      RoundingScope up;
      std::array<Vec3<DF>, 4> v;
      for (int k = 0; k < 4; ++k) {
        DF lam(0);
        if (k < 2) {
          lam.v = IntervalFast(lo[k], hi[k]);
          lam.d[k] = IntervalFast(1);
        }
        v[k] = segment_point<DF>(p.seg[k], lam, row);
      }
      gf = dihedral_args(v[0], v[1], v[2], v[3]);
    }
    const auto is_proper = [](const IntervalFast& x) { return std::isfinite(x.lower()) && std::isfinite(x.upper()) && x.lower() <= x.upper(); };
    bool good = is_proper(gf.y.v) && is_proper(gf.x.v);
    for (int d = 0; d < 2; ++d) good &= is_proper(gf.y.d[d]) && is_proper(gf.x.d[d]);
    proper += good;
    if (n % 16 != 0) continue;
    std::array<Vec3<DM>, 4> w;
    for (int k = 0; k < 4; ++k) {
      DM lam(0);
      if (k < 2) {
        lam.v = MpfrInterval(pt[k]);
        lam.d[k] = MpfrInterval(1);
      }
      w[k] = segment_point<DM>(p.seg[k], lam, row);
    }
    const auto gm = dihedral_args(w[0], w[1], w[2], w[3]);
    const auto inside = [](const IntervalFast& box, const MpfrInterval& v) { return box.lower() <= v.lower() && v.upper() <= box.upper(); };
    bool ok = inside(gf.y.v, gm.y.v) && inside(gf.x.v, gm.x.v);
    for (int d = 0; d < 2; ++d) ok &= inside(gf.y.d[d], gm.y.d[d]) && inside(gf.x.d[d], gm.x.d[d]);
    failures += !ok;
    compared += ok;
  }
  EXPECT_EQ(proper, 1000000);
  EXPECT_EQ(compared, 1000000 / 16);
  EXPECT_EQ(failures, 0);
}

TEST(AngleBnb, DoubleAndMpfrBackendsAgree) {
  // The whole of row 13 on both backends: the same bounds to the tolerance.
  ProveOptions o;
  o.count_rules = false;
  o.tolerance_deg = 1e-4;
  const auto d = prove_row(13, spec(13), stuffing::StencilTable::standard(), o);
  o.backend = Backend::Mpfr;
  o.mpfr_precision = 64;
  const auto m = prove_row(13, spec(13), stuffing::StencilTable::standard(), o);
  for (int c = 0; c < kColumns; ++c) {
    ASSERT_EQ(d.column[c].bounded, m.column[c].bounded);
    EXPECT_NEAR(d.column[c].bound, m.column[c].bound, o.tolerance_deg) << column_name(Column(c));
  }
  EXPECT_EQ(d.safety.safe, m.safety.safe);
}

TEST(AngleBnb, OverAnAlphaBoxLeavesTileTheBoxAndBoundsHoldAtEveryAlpha) {
  // α as two more parameters: the leaves tile [0, 1]^n × {0}^(3−n) × the α box, and the
  // bound holds (MPFR, 128 bits) at random λ and random α of the box.
  struct Record : AlphaAngleLeafObserver {
    test::LeafRecorder<5> rec;
    void closed(const bnb::Leaf<5>& leaf) override { rec.closed(leaf); }
  };
  const auto row = spec(2);
  const alpha::AlphaBox box{{row.alpha_long - 1e-3, row.alpha_short - 2e-3}, {row.alpha_long + 1e-3, row.alpha_short}};
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0;
  for (const auto* list : {&problems().dihedral, &problems().plane})
    for (size_t i = 0; i < list->size(); i += list->size() / 25 + 1) {
      const AngleProblem& p = (*list)[i];
      for (bool minimize : {true, false}) {
        BnbSettings st;
        st.tolerance_deg = 1e-3;
        st.max_boxes = 100'000;  // the bound holds whatever the budget (boxes left are bounded as they are)
        Record obs;
        const BnbResult r = solve_angle_over_alpha(p, box, minimize, minimize ? 1e9 : -1e9, st, Backend::Double, &obs);
        ASSERT_FALSE(r.degenerate);
        std::vector<bnb::Box<5>> regions;
        for (const auto& l : obs.rec.leaves) regions.push_back(l.region);
        bnb::Box<5> root;
        const bnb::Box<3> pb = parameter_box(p);
        for (int d = 0; d < 3; ++d) root.lo[d] = pb.lo[d], root.hi[d] = pb.hi[d];
        for (int a = 0; a < 2; ++a) root.lo[3 + a] = box.lo[a], root.hi[3 + a] = box.hi[a];
        EXPECT_TRUE(test::tiles(root, regions));
        EXPECT_TRUE(box.contains(r.best_alpha[0], r.best_alpha[1]));
        for (int k = 0; k < 40; ++k) {
          std::array<double, 3> lam;
          for (auto& l : lam) l = u(rng);
          const AlphaValues<double> at{box.lo[0] + u(rng) * box.width(0), box.lo[1] + u(rng) * box.width(1)};
          const auto a = angle_at(p, at, lam, 128);
          if (minimize) EXPECT_GE(a[1], r.bound);
          else EXPECT_LE(a[0], r.bound);
          ++checked;
        }
      }
    }
  EXPECT_GT(checked, 3000);
}
