// Witnesses (verifier/alpha/witness.hpp): their enclosure over an α box contains the
// witness angle (MPFR) at random α of the box, and their estimates agree with it.
#include <gtest/gtest.h>

#include <random>

#include "verifier/alpha/column_prover.hpp"
#include "verifier/alpha/witness.hpp"

using namespace certimesh;
using namespace certimesh::verifier;
using namespace certimesh::verifier::alpha;

TEST(AlphaWitness, RangeOverABoxContainsTheAngleAtEveryAlpha) {
  const RegimeModel m = build_regime_model(Setting{}, Regime::Open);
  std::vector<AngleWitness> ws;
  for (int c = 0; c < kColumns; ++c) {
    ColumnProofOptions o;
    o.near_witnesses = 10;
    const ColumnProof p = prove_column_over(m, AlphaBox::point(0.27, 0.38), Column(c), o);
    ws.push_back(p.witness);
    ws.insert(ws.end(), p.near.begin(), p.near.end());
    EXPECT_TRUE(witness_bounds(p.witness, Column(c)));
  }
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0, tight = 0;
  for (const AngleWitness& w : ws)
    for (double width : {1e-1, 1e-2, 1e-4, 0.0}) {
      const double l0 = 0.05 + u(rng) * 0.4, s0 = 0.05 + u(rng) * 0.4;
      const AlphaBox box{{l0, s0}, {l0 + width, s0 + width}};
      const AngleRange r = angle_range(w, box);
      if (!r.ok) continue;
      for (int k = 0; k < 20; ++k) {
        const AlphaValues<double> at{box.lo[0] + u(rng) * box.width(0), box.lo[1] + u(rng) * box.width(1)};
        const auto a = angle_at(w.problem, at, w.lambda, 128);
        if (r.flat && a[0] == 0 && a[1] == 180) continue;  // flat or inverted at this α: no bound is proven there
        EXPECT_LE(r.lo, a[0]);
        EXPECT_GE(r.hi, a[1]);
        EXPECT_NEAR(angle_estimate(w, at.along, at.ashort), 0.5 * (a[0] + a[1]), 1e-9);
        ++checked;
      }
      if (width == 1e-4) tight += r.hi - r.lo < 0.1;
    }
  EXPECT_GT(checked, 3000);
  EXPECT_GT(tight, int(ws.size()) / 2) << "the mean-value form keeps small boxes tight";
}

TEST(AlphaWitness, OrientRangeEnclosesTheTripleProduct) {
  FlatWitness f;
  // A red-edge tetrahedron whose last vertex moves with α_long along z.
  f.vertex[0].P = {0, 0, 0};
  f.vertex[1].P = {2, 0, 0};
  f.vertex[2].P = {1, 1, 1};
  f.vertex[3].P = {1, -1, 1};
  f.vertex[3].D = {0, 0, 2};
  f.vertex[3].color = bcc::EdgeColor::Black;
  f.vertex[3].lo = f.vertex[3].hi = {0, -1};  // −α_long
  const AlphaBox box{{0.1, 0.2}, {0.3, 0.4}};
  const auto r = orient_range(f, box);
  // [b−a, c−a, d−a] with d = (1, −1, 1 − 2α): −4 + 8α·... evaluate at the ends exactly.
  for (double al : {0.1, 0.2, 0.3}) {
    const double dz = 1 - 2 * al;
    const double t = 2 * (1 * dz - 1 * (-1)) - 0;  // (2,0,0)·((1,1,1)×(1,−1,dz)) = 2(dz + 1)
    EXPECT_LE(r[0], t);
    EXPECT_GE(r[1], t);
  }
}

// Boxes touching α = 0, where a witness's vertex on a segment end part of length → 0 makes
// the configuration flat in the box's closure: the enclosure is then one-sided
// (AngleRange::flat) and still holds at every α of the box where the configuration is not
// flat; most such witnesses of the min dihedral still get a useful upper bound (< 180°),
// which is what closes the search's boxes near α = 0 (they stayed open at U ≈ 62° before).
TEST(AlphaWitness, BoxesTouchingAlphaZeroGetOneSidedRanges) {
  const RegimeModel m = build_regime_model(Setting{}, Regime::Open);
  std::vector<AngleWitness> ws;
  for (const auto& at : {std::array<double, 2>{0.02, 0.03}, {0.27, 0.38}, {0.01, 0.2}}) {
    ColumnProofOptions o;
    o.near_witnesses = 12;
    o.max_boxes = 2000;  // a bracket is enough: only the witnesses are used
    const ColumnProof p = prove_column_over(m, AlphaBox::point(at[0], at[1]), Column::MinDihedral, o);
    ws.push_back(p.witness);
    ws.insert(ws.end(), p.near.begin(), p.near.end());
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int flat = 0, useful = 0, checked = 0;
  for (const AngleWitness& w : ws)
    for (double width : {0.05, 0.01, 0.002}) {
      const AlphaBox box{{0, 0}, {width, width}};
      const AngleRange r = angle_range(w, box);
      if (!r.ok || !r.flat) continue;
      ++flat;
      useful += r.hi < 180;
      for (int k = 0; k < 20; ++k) {
        const AlphaValues<double> at{(0.001 + u(rng)) * box.width(0) / 1.001, (0.001 + u(rng)) * box.width(1) / 1.001};
        const auto a = angle_at(w.problem, at, w.lambda, 128);
        if (a[0] == 0 && a[1] == 180) continue;  // flat at this α: the verifier proves no bound there
        EXPECT_LE(r.lo, a[0]);
        EXPECT_GE(r.hi, a[1]);
        ++checked;
      }
    }
  EXPECT_GT(flat, 0);
  EXPECT_GT(useful, 0);
  EXPECT_GT(checked, 100);
}
