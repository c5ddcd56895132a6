// Theorem 14 / Table 4.2: the enumeration (removed points, face vertices, hull facets,
// p-tetrahedra with both diagonals of every square), the exact Q(√6) predicates, an
// independent floating-point re-check of the connectivity claim at sampled p, the σ-shrunk
// counterexample, and Table 4.2 to its printed precision.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <string>

#include "verifier/lattice/theorem14.hpp"
#include "verifier/lattice/theorem14_exact.hpp"
#include "verifier/lattice/theorem14_geometry.hpp"
#include "verifier/lattice/theorem14_symmetry.hpp"

namespace {
using namespace certimesh::verifier::lattice;
using certimesh::Vec3i;

TEST(LatticeTheorem14, Q6SignsAndOpenFaces) {
  const Q6 sigma = Q6::make(2, 1, 4);
  EXPECT_GT(cmp(sigma, Q6::rational(1112, 1000)), 0);
  EXPECT_LT(cmp(sigma, Q6::rational(1113, 1000)), 0);
  EXPECT_EQ((sigma * sigma - Q6::make(5, 2, 8)).sign(), 0);  // σ² = (5+2√6)/8
  EXPECT_EQ(sigma.str(), "(2+√6)/4");
  // D(p) = p_x − σ on (σ, 3/2]³: infimum 0 only on the open face -> strictly positive.
  Box3 open{};
  for (auto& r : open) r = {sigma, Q6::rational(3, 2), true, false};
  SepQuad lin{0, {4, 0, 0}, -8};  // 4x − 8 < 0: not positive (x <= 3/2)
  EXPECT_FALSE(strictly_positive(lin, open).strictly_positive);
  SepQuad q{1, {-2, 0, 0}, 1};  // (x−1)² + y² + z² > 0 everywhere on both boxes
  EXPECT_TRUE(strictly_positive(q, open).strictly_positive);
  // Open/closed decided exactly: x − 3/2 + ... with infimum 0 at the closed end 3/2.
  SepQuad e{0, {-2, 0, 0}, 3};  // 3 − 2x >= 0, zero at x = 3/2 (closed): not strictly positive
  EXPECT_FALSE(strictly_positive(e, open).strictly_positive);
  Box3 hopen = open;
  for (auto& r : hopen) r.hi_open = true;
  EXPECT_TRUE(strictly_positive(e, hopen).strictly_positive);  // zero only on the open face
  std::array<Q6, 3> p;
  EXPECT_TRUE(violating_point(e, open, true, p));
  EXPECT_EQ(p[0], Q6::rational(3, 2));
}

TEST(LatticeTheorem14, EnumerationSizes) {
  const int removed[] = {0, 8, 12, 18, 27}, face[] = {0, 24, 32, 42, 54}, ptets[] = {0, 80, 112, 152, 200};
  for (int id = 1; id <= 4; ++id) {
    const t14::Geometry g = t14::build_geometry(id);
    EXPECT_EQ(g.removed_count, removed[id]) << "case " << id;
    EXPECT_EQ(int(g.F.size()), face[id]) << "case " << id;
    // 6 face rectangles, 12 edge rectangles, 8 corner triangles.
    ASSERT_EQ(int(g.facets.size()), 26) << "case " << id;
    EXPECT_EQ(int(g.star.size()), ptets[id]) << "case " << id;
    std::map<int, int> by_size;  // facet point count -> triangles per facet
    for (int f = 0; f < int(g.facets.size()); ++f) {
      int n = 0;
      for (const auto& s : g.star) n += s.facet == f;
      const int k = int(g.facets[f].pts.size());
      if (k == 3) { EXPECT_EQ(n, 1); }
      // A 1×w grid of unit cells (w squares or √2×1 rectangles): both diagonals of each.
      if (k == 4) { EXPECT_EQ(n, 4); }
      if (k == 6) { EXPECT_EQ(n, 8); }
      if (k == 9) { EXPECT_EQ(n, 16); }
    }
  }
}

// Independent re-check in double precision at sampled points p: every p-tetrahedron's
// circumsphere has no lattice point of S strictly inside (margin), and the σ limit
// point really is cospherical with an edge vertex (the reason for σ).
TEST(LatticeTheorem14, SampledDelaunayRecheck) {
  std::mt19937 rng(14);
  for (int id = 1; id <= 4; ++id) {
    const t14::Geometry g = t14::build_geometry(id);
    for (int sample = 0; sample < 6; ++sample) {
      double p[3];
      for (int i = 0; i < 3; ++i) {
        std::uniform_real_distribution<double> u(g.blo_hi[i] + 1e-6, g.bhi_lo[i]);
        p[i] = u(rng);
      }
      for (const auto& s : g.star) {
        // circumcentre of (p, a, b, c) by solving 2(x_k − p)·c = |x_k|² − |p|²
        const Vec3i L[3] = {s.a, s.b, s.c};
        double A[3][3], rhs[3];
        for (int k = 0; k < 3; ++k) {
          double n2 = 0, p2 = 0;
          for (int i = 0; i < 3; ++i) {
            A[k][i] = 2.0 * (double(L[k][i]) - p[i]);
            n2 += double(L[k][i]) * double(L[k][i]);
            p2 += p[i] * p[i];
          }
          rhs[k] = n2 - p2;
        }
        const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
        ASSERT_GT(std::fabs(det), 1e-9);
        double c[3];
        for (int col = 0; col < 3; ++col) {
          double M[3][3];
          for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) M[r][k] = k == col ? rhs[r] : A[r][k];
          c[col] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                    M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) /
                   det;
        }
        double R2 = 0;
        for (int i = 0; i < 3; ++i) R2 += (c[i] - p[i]) * (c[i] - p[i]);
        const double R = std::sqrt(R2);
        for (int x = int(std::floor(c[0] - R)) - 1; x <= int(std::ceil(c[0] + R)) + 1; ++x)
          for (int y = int(std::floor(c[1] - R)) - 1; y <= int(std::ceil(c[1] + R)) + 1; ++y)
            for (int z = int(std::floor(c[2] - R)) - 1; z <= int(std::ceil(c[2] + R)) + 1; ++z) {
              const Vec3i q{x, y, z};
              if (g.removed(q)) continue;
              const double d2 = (x - c[0]) * (x - c[0]) + (y - c[1]) * (y - c[1]) + (z - c[2]) * (z - c[2]);
              bool on_facet = false;
              for (int t : g.facets[s.facet].pts) on_facet = on_facet || g.F[t] == q;
              if (on_facet) {
                EXPECT_GT(d2, R2 * (1 - 1e-9)) << "facet point inside, case " << id;
              } else {
                EXPECT_GT(d2, R2 * (1 + 1e-12)) << "case " << id << " q=" << x << "," << y << "," << z;
              }
            }
      }
    }
  }
  // (σ, σ, 3/2) lies on the sphere of centre (1/2, 1/2, 3/2), radius √3/2 (thesis §4.5).
  const double sg = (2 + std::sqrt(6.0)) / 4;
  EXPECT_NEAR(2 * (sg - 0.5) * (sg - 0.5), 0.75, 1e-15);
}

TEST(LatticeTheorem14, LatticeSpheresThroughFaceVertices) {
  // Case 4: the sphere of centre (2,2,2), radius 2 through the six face centres is empty of
  // S \ {p} and always contains p; no empty sphere through face vertices can exclude p.
  const auto g = t14::build_geometry(4);
  const auto lt = t14::lattice_tetrahedra(g);
  EXPECT_GE(lt.spheres_always_containing_p, 1);
  EXPECT_EQ(lt.spheres_kept, 0);
  EXPECT_TRUE(lt.notes.empty());
  // The unit-cube bounds (*): arccos(−√3/3) and 35.26°, ratio √3/2.
  EXPECT_TRUE(angle_equals(lt.max_angle.cos, kCosArccosMinusSqrt3over3));
  EXPECT_TRUE(angle_equals(lt.min_angle.cos, kCosArccosSqrt6over3));
}

TEST(LatticeTheorem14, ShrunkSigmaBreaksConnectivity) {
  for (double scale : {0.97, 0.9999}) {
    Theorem14Options o;
    o.sigma_scale = scale;
    o.only_case = 1;
    const auto g = t14::build_geometry(1, scale);
    const auto con = t14::check_connectivity(g);
    EXPECT_EQ(con.outcome, Outcome::Counterexample) << scale;
    ASSERT_FALSE(con.notes.empty());
    EXPECT_NE(con.notes[0].find("strictly inside the circumsphere"), std::string::npos) << con.notes[0];
    EXPECT_NE(con.notes[0].find("(0,0,1)"), std::string::npos) << con.notes[0];
  }
  // The theorem's σ itself: proven in all four cases.
  for (int id = 1; id <= 4; ++id) EXPECT_EQ(t14::check_connectivity(t14::build_geometry(id)).outcome, Outcome::Proven) << id;
}

TEST(LatticeTheorem14, Table42ToPrintedPrecision) {
  const auto r = prove_theorem14();
  ASSERT_EQ(r.cases.size(), 4u);
  EXPECT_EQ(r.outcome(), Outcome::Proven);
  const double mins[] = {31.962, 30.129, 30.0, 34.785}, ratios[] = {1.198, 1.267, 1.329, 1.367};
  const char* at[] = {"(σ, σ, σ)", "(σ, σ, 3−σ)", "(σ, 3−σ, 3−σ)", "(3−σ, 3−σ, 3−σ)"};
  for (int i = 0; i < 4; ++i) {
    const auto& c = r.cases[i];
    EXPECT_EQ(c.connectivity, Outcome::Proven);
    EXPECT_EQ(c.angles, Outcome::Proven);
    EXPECT_NEAR(c.min_dih.lo, mins[i], 5e-4) << i;
    EXPECT_NEAR(c.max_ratio.hi, ratios[i], 5e-4) << i;
    EXPECT_LE(c.min_dih.hi - c.min_dih.lo, 1e-5);
    EXPECT_EQ(c.attained_at, at[i]);
    EXPECT_GE(c.min_dih.lo, 30.0);
    EXPECT_LT(c.max_dih.hi, 127.903);
    EXPECT_LT(c.max_ratio.hi, 1.368);
  }
  EXPECT_NEAR(r.cases[2].max_dih.hi, 127.902, 5e-4);
  for (int i : {0, 1, 3}) EXPECT_NEAR(r.cases[i].max_dih.hi, 125.264, 5e-4);
}

// The two sanity checks of the enumeration decide the outcome: a failure is never "proven".
// (0) The removed points are the lattice points of R(p, 0): flipping the axis type of case 1's
// x axis makes the check derive σ from the wrong end of the range (3 − σ), which removes the
// wrong points; nothing else reads the axis types.
TEST(LatticeTheorem14, RemovedPointsCheckFailureIsNotProven) {
  auto g = t14::build_geometry(1);
  g.J[0] = true;
  const auto con = t14::check_connectivity(g);
  ASSERT_FALSE(con.notes.empty());
  EXPECT_NE(con.notes[0].find("R(p,0) does not remove exactly"), std::string::npos) << con.notes[0];
  EXPECT_NE(con.outcome, Outcome::Proven);
  Theorem14Options o;
  o.only_case = 1;
  o.mutate_before_connectivity = [](t14::Geometry& x) { x.J[0] = true; };
  const auto r = prove_theorem14(o);
  EXPECT_NE(r.cases.at(0).connectivity, Outcome::Proven);
  EXPECT_NE(r.outcome(), Outcome::Proven);  // so `prove theorem-14` exits 1
}

// (1) Every empty non-unit-cube sphere passes through box face vertices only: moving case
// 4's face centre (0,2,2) out of the face-vertex list (after the connectivity check, which
// reads it) leaves the sphere of centre (2,2,2) through a point that is no longer a face
// vertex.
TEST(LatticeTheorem14, EmptySphereThroughNonFaceVertexIsNotProven) {
  const auto move_face_centre = [](t14::Geometry& x) {
    for (auto& v : x.F)
      if (v == Vec3i{0, 2, 2}) v = Vec3i{-100, -100, -100};
  };
  auto g = t14::build_geometry(4);
  move_face_centre(g);
  const auto lt = t14::lattice_tetrahedra(g);
  ASSERT_FALSE(lt.notes.empty());
  EXPECT_NE(lt.notes[0].find("non-face vertex (0,2,2)"), std::string::npos) << lt.notes[0];
  Theorem14Options o;
  o.only_case = 4;
  o.mutate_before_lattice_tetrahedra = move_face_centre;
  const auto r = prove_theorem14(o);
  EXPECT_EQ(r.cases.at(0).connectivity, Outcome::Proven);
  EXPECT_NE(r.cases.at(0).angles, Outcome::Proven);
  EXPECT_NE(r.outcome(), Outcome::Proven);  // so `prove theorem-14` exits 1
}

// The emptiness search window (outward-rounded, not long-double estimates): the integers
// just outside it on each axis are farther than radius + 1 from the centre, decided exactly
// in integers — at magnitudes where a double estimate of the centre is already inexact.
TEST(LatticeTheorem14, SphereWindowHoldsEveryPointWithinRadiusPlusOne) {
  std::mt19937_64 rng(14);
  for (int n = 0; n < 20000; ++n) {
    const i128 D = i128(1 + rng() % 1000000) * (rng() % 2 ? 1 : -1);
    const int64_t scale = int64_t(1) << (rng() % 40);
    std::array<i128, 3> N;
    for (auto& c : N) c = i128(int64_t(rng() % 2000001) - 1000000) * scale + int64_t(rng() % 1000);
    const i128 r = i128(rng() % 1000000) * (D < 0 ? -D : D) / 1000;
    const i128 R2N = r * r + i128(rng() % 1000);
    const auto w = t14::sphere_window(N, D, R2N);
    const i128 ad = D < 0 ? -D : D;
    for (int a = 0; a < 3; ++a) {
      ASSERT_LE(w[a].first, w[a].second);
      for (const int64_t q : {w[a].first - 1, w[a].second + 1}) {
        const i128 num = (D < 0 ? -N[a] : N[a]);
        const i128 dist = ad * q - num;          // |D|·(q − centre)
        const i128 excess = (dist < 0 ? -dist : dist) - ad;  // |D|·(|q − centre| − 1)
        ASSERT_GT(excess, 0) << "axis " << a;
        ASSERT_GT(excess * excess, R2N) << "axis " << a << ": q = " << q << " is within radius + 1";
      }
    }
  }
}

// Checked __int128 arithmetic: an intermediate product that wraps throws instead of
// passing the guard on its (wrapped) result.
TEST(LatticeTheorem14, Q6OverflowIsLoud) {
  const Q6 big = Q6::make(i128(1) << 100, 0, 1);
  EXPECT_THROW(big * big, std::overflow_error);  // 2^200 wraps to 0 in plain __int128
  EXPECT_THROW(Q6::make(0, i128(1) << 99, 1) * Q6::make(0, i128(1) << 30, 1), std::overflow_error);
  EXPECT_THROW((Q6::make(i128(1) << 70, 1, 1) * Q6::make(i128(1) << 70, 0, 1)), std::overflow_error);
  EXPECT_THROW(Q6::make(i128(1) << 100, 1, 3) + Q6::make(i128(1) << 100, 1, (i128(1) << 40) + 1), std::overflow_error);
  EXPECT_THROW(cmul(i128(1) << 64, i128(1) << 63), std::overflow_error);
  EXPECT_EQ(cmul(i128(1) << 62, i128(1) << 63), i128(1) << 125);
  EXPECT_EQ((Q6::make(3, 1, 2) * Q6::make(3, -1, 2)), Q6::rational(3, 4));  // (9 − 6)/4
}

// The reduction of every p to the four boxes, machine-checked: it holds for the theorem's σ,
// and a σ whose I and J leave a gap (or overlap the other class) is caught.
TEST(LatticeTheorem14, ReductionToFourBoxesBySymmetry) {
  const Q6 sigma = Q6::make(2, 1, 4);
  const AxisRange I = t14::build_geometry(1).box[0], J = t14::build_geometry(4).box[0];
  const auto r = t14::check_symmetry_reduction(I, J, sigma);
  EXPECT_TRUE(r.holds) << (r.notes.empty() ? "" : r.notes[0]);
  EXPECT_EQ(r.patterns, 8);
  EXPECT_GE(r.images, 4);
  // I cut short at 1.4: (1.4, 1.6) and its translates are in no box's image.
  AxisRange short_I = I;
  short_I.hi = Q6::rational(7, 5);
  const auto gap = t14::check_symmetry_reduction(short_I, J, sigma);
  EXPECT_FALSE(gap.holds);
  ASSERT_FALSE(gap.notes.empty());
  EXPECT_NE(gap.notes.back().find("gap"), std::string::npos) << gap.notes.back();
  // J reaching below 3 − σ: points there have two removed points per axis, not three.
  AxisRange wide_J = J;
  wide_J.lo = Q6::rational(29, 10) - sigma;
  EXPECT_FALSE(t14::check_symmetry_reduction(I, wide_J, sigma).holds);
  // I closed at σ: the point σ itself (three points removed) would be counted as I.
  AxisRange closed_I = I;
  closed_I.lo_open = false;
  EXPECT_FALSE(t14::check_symmetry_reduction(closed_I, J, sigma).holds);
  Theorem14Options o;
  o.max_depth = 2;
  o.only_case = 1;
  EXPECT_EQ(prove_theorem14(o).reduction, Outcome::Proven);
}

int run(const std::string& args) {
  const int s = std::system((std::string(CERTIMESH_CLI) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

TEST(LatticeTheorem14, CliOutcomes) {
  EXPECT_EQ(run("prove theorem-14"), 0);
  EXPECT_EQ(run("prove theorem-14 --max-depth 3"), 1);  // undecided boxes
  EXPECT_EQ(run("prove theorem-14 --max-depth 41"), 2);
}

}  // namespace
