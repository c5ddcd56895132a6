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
