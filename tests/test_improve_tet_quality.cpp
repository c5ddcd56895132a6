// The improver's objective and constraints: the biased quality, the dihedral gradients
// (against finite differences), admissibility against the row's limits.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/tet_measures.hpp"
#include "meshers/improve/tet_quality.hpp"

using namespace certimesh;
using namespace certimesh::improve;

namespace {
const std::array<Vec3d, 4> kRegular{Vec3d{1, 1, 1}, Vec3d{1, -1, -1}, Vec3d{-1, 1, -1}, Vec3d{-1, -1, 1}};
double deg(double r) { return r * 180 / kPi; }
}  // namespace

TEST(ImproveTetQuality, BiasedQualityOfKnownTetrahedra) {
  auto p = kRegular;
  if (orient6(p[0], p[1], p[2], p[3]) < 0) std::swap(p[2], p[3]);
  EXPECT_NEAR(deg(tet_quality(p, 1.4)), std::acos(1.0 / 3) * 180 / kPi, 1e-9);  // 70.53°
  EXPECT_NEAR(deg(tet_quality(p, 2.0)), (180 - std::acos(1.0 / 3) * 180 / kPi) / 2, 1e-9);
  // The Kuhn tet: 45° ×2, 60° ×2, 90° ×2 — limited by its 45° angles.
  const std::array<Vec3d, 4> kuhn{Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{1, 1, 0}, Vec3d{1, 1, 1}};
  EXPECT_NEAR(deg(tet_quality(kuhn, 1.4)), 45, 1e-9);
  EXPECT_NEAR(deg(tet_quality(kuhn, 2.0)), 45, 1e-9);  // and by its 90° angles
  // A 150° angle counts as (180 − 150)/bias: with bias 1.4, q ≥ 25° is [25°, 145°].
  const DihedralRange r{0.9, 150 * kPi / 180};
  EXPECT_NEAR(deg(biased_quality(r, 1.4)), 30 / 1.4, 1e-9);
  EXPECT_NEAR(180 - 1.4 * 25, 145, 1e-12);
  // Inverted or flat: below every real tetrahedron.
  EXPECT_LT(tet_quality(kuhn[0], kuhn[2], kuhn[1], kuhn[3], kDefaultBias), 0);
  EXPECT_LT(tet_quality(kuhn[0], kuhn[1], kuhn[2], Vec3d{0.5, 0.5, 0}, kDefaultBias), 0);
}

TEST(ImproveTetQuality, GradientsMatchFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Vec3d, 4> p;
    for (auto& v : p) v = {u(rng), u(rng), u(rng)};
    if (std::fabs(orient6(p[0], p[1], p[2], p[3])) < 0.05) continue;
    if (orient6(p[0], p[1], p[2], p[3]) < 0) std::swap(p[2], p[3]);
    for (int moving = 0; moving < 4; ++moving) {
      std::array<double, 6> ang;
      std::array<Vec3d, 6> grad;
      dihedral_gradients(p, moving, ang, grad);
      for (int axis = 0; axis < 3; ++axis) {
        const double h = 1e-6;
        auto plus = p, minus = p;
        plus[size_t(moving)][axis] += h;
        minus[size_t(moving)][axis] -= h;
        for (size_t k = 0; k < 6; ++k) {
          const auto& e = kTetEdges[k];
          const auto angle = [&](const std::array<Vec3d, 4>& q) {
            return dihedral_deg(q[size_t(e[0])], q[size_t(e[1])], q[size_t(e[2])], q[size_t(e[3])]) * kPi / 180;
          };
          const double fd = (angle(plus) - angle(minus)) / (2 * h);
          EXPECT_NEAR(grad[k][axis], fd, 1e-4 * (1 + std::fabs(fd))) << "trial " << trial << " corner " << moving << " edge " << k;
          EXPECT_NEAR(ang[k], angle(p), 1e-9);
        }
      }
    }
  }
}

TEST(ImproveTetQuality, AdmissibleEnforcesOrientationAndEveryLimit) {
  auto p = kRegular;
  if (orient6(p[0], p[1], p[2], p[3]) < 0) std::swap(p[2], p[3]);
  const AngleBounds none = kNoBounds;
  EXPECT_TRUE(admissible(p, 0, none));
  auto inv = p;
  std::swap(inv[0], inv[1]);
  EXPECT_FALSE(admissible(inv, 0, none));
  AngleBounds l = kNoBounds;
  l.min_dihedral = 71;  // the regular tet's 70.53° is below it
  EXPECT_FALSE(admissible(p, 0, l));
  l = kNoBounds;
  l.max_plane = 59.9;  // its faces are equilateral
  EXPECT_FALSE(admissible(p, 0, l));
  l = kNoBounds;
  l.min_exposed_plane = 60.1;
  EXPECT_TRUE(admissible(p, 0, l));   // no boundary face: exposed limits do not apply
  EXPECT_FALSE(admissible(p, 4, l));  // face 2 on the boundary
  EXPECT_FALSE(exposed_face_admissible(p[0], p[1], p[2], l));
}
