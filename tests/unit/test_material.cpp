// Lamina stiffness, its rotation into section axes, and the ply-angle convention.
#include <gtest/gtest.h>

#include "rota/section/material.hpp"
#include "rota/section/section_constants.hpp"

using namespace rota::section;

namespace {
const Material kAS4 = Material::orthotropic("as4", 20.59e6, 1.42e6, 1.42e6, 0.87e6, 0.87e6, 0.696e6, 0.30, 0.30,
                                            0.34, 1.44e-4);
}

TEST(Material, OrthotropicComplianceReturnsTheEngineeringConstants) {
  const Matrix6 S = kAS4.compliance();
  EXPECT_NEAR(1.0 / S(0, 0), 20.59e6, 1e-3);
  EXPECT_NEAR(1.0 / S(1, 1), 1.42e6, 1e-4);
  EXPECT_NEAR(-S(0, 1) / S(0, 0), 0.30, 1e-12);
  EXPECT_NEAR(-S(1, 2) / S(1, 1), 0.34, 1e-12);
  EXPECT_NEAR(1.0 / S(3, 3), 0.696e6, 1e-4);
  EXPECT_NEAR(1.0 / S(5, 5), 0.87e6, 1e-4);
  EXPECT_TRUE(kAS4.positive_definite());
}

TEST(Material, IsotropicIsInvariantUnderAnyPlyRotation) {
  const Material m = Material::isotropic("al", 10.6e6, 0.325, 2.5e-4);
  for (double wall : {0.0, 37.0, 180.0, 270.0})
    for (double ply : {-45.0, 15.0, 90.0}) {
      const Matrix6 C = rotate_stiffness(m.stiffness, ply_axes(wall, ply));
      EXPECT_LT((C - m.stiffness).norm(), 1e-9 * m.stiffness.norm());
    }
}

TEST(Material, NonPhysicalPoissonRatioIsNotPositiveDefinite) {
  const Material bad = Material::orthotropic("bad", 1.0, 1.0, 1.0, 0.4, 0.4, 0.4, 1.2, 0.3, 0.3, 1.0);
  EXPECT_FALSE(bad.positive_definite());
}

TEST(PlyAngle, FibreAtZeroFollowsTheBeamAxisAndAtNinetyTheWallDirection) {
  // Top wall of a box: s points toward -x2 (counter-clockwise seen from the tip).
  Eigen::Matrix3d a = ply_axes(180.0, 0.0);
  EXPECT_NEAR(a(0, 0), 1.0, 1e-14);
  a = ply_axes(180.0, 90.0);
  EXPECT_NEAR(a(1, 0), -1.0, 1e-14);  // fibre along -x2
  // Wall normal of the bottom wall (s = +x2) points up, into the box.
  a = ply_axes(0.0, 30.0);
  EXPECT_NEAR(a(2, 2), 1.0, 1e-14);
}

TEST(PlyAngle, RotatedFibreCouplesExtensionWithInPlaneShear) {
  // A fibre turned from x1 toward s couples e11 with the shear 2e1s; reversing the angle
  // reverses the coupling and keeps the direct terms.
  const Matrix6 Cp = rotate_stiffness(kAS4.stiffness, ply_axes(0.0, 15.0));
  const Matrix6 Cm = rotate_stiffness(kAS4.stiffness, ply_axes(0.0, -15.0));
  EXPECT_GT(std::abs(Cp(0, 5)), 1e5);
  EXPECT_NEAR(Cp(0, 5), -Cm(0, 5), 1e-6 * std::abs(Cp(0, 5)));
  EXPECT_NEAR(Cp(0, 0), Cm(0, 0), 1e-9 * Cp(0, 0));
  EXPECT_GT(Cp(0, 5), 0.0);  // positive angle: stretching along x1 shears toward +s
}

TEST(ReducedStiffness, UniaxialFibreGivesTheFibreModulusAndShearModulus) {
  const Eigen::Matrix3d Q = reduced_stiffness(kAS4.stiffness);
  EXPECT_NEAR(Q(0, 0), 20.59e6, 1e-3);  // zero in-plane stresses: Q11 = E1
  EXPECT_NEAR(Q(2, 2), 0.87e6, 1e-4);   // x-eta (12) shear
  EXPECT_NEAR(Q(1, 1), 0.87e6, 1e-4);   // x-zeta (13) shear: G13
  EXPECT_NEAR(Q(0, 1), 0.0, 1e-6);
}
