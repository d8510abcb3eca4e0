// Re-expressing section results about another reference point and axes: the transformations of
// section_properties.hpp and input::matrices_about, checked by the properties that define the centres.
#include <gtest/gtest.h>

#include <cmath>

#include "rota/input/reference.hpp"
#include "rota/section/section_properties.hpp"
#include "../test_support.hpp"

namespace {

using namespace rota;
using section::Matrix4;
using section::Matrix6;

constexpr double kSide = 0.1;

// A square of aluminium with a stiff, light quadrant (x2 > 0, x3 > 0): no symmetry, so every centre
// is off the origin, the centres differ from each other and the principal axes are rotated.
struct TwoMaterialSquare : ::testing::Test {
  static void SetUpTestSuite() {
    const section::MaterialTable mats = {
        {"alu", section::Material::isotropic("alu", 7.0e10, 0.33, 2700.0)},
        {"stiff", section::Material::isotropic("stiff", 4.0e11, 0.25, 1500.0)}};
    const section::SectionMesh mesh = test::square_user_mesh(
        kSide, 8, mats, [](double x2, double x3) { return x2 > 0 && x3 > 0 ? "stiff" : "alu"; });
    result = new section::SectionResult(section::analyze_section(mesh));
  }
  static void TearDownTestSuite() { delete result; }
  static const section::SectionResult& r() { return *result; }
  static section::SectionResult* result;
};
section::SectionResult* TwoMaterialSquare::result = nullptr;

input::ResolvedReference about(const std::string& name, const Eigen::Vector2d& point, double axes_deg) {
  return {name, point, axes_deg};
}

Eigen::Matrix2d rotation(double deg) {
  const double a = deg * M_PI / 180.0;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

TEST_F(TwoMaterialSquare, CentresAreDistinctAndOffTheOrigin) {
  // Guards the other tests against a section so symmetric that they would pass trivially.
  EXPECT_GT(r().tension_center.norm(), 0.05 * kSide);
  EXPECT_GT(r().shear_center.norm(), 0.05 * kSide);
  EXPECT_GT((r().mass_center - r().tension_center).norm(), 0.05 * kSide);
  EXPECT_GT(std::abs(r().principal_axis_deg), 1.0);
}

TEST_F(TwoMaterialSquare, TransformThenBackReturnsK) {
  const Eigen::Vector2d p(0.013, -0.021);
  const double angle = 37.0;
  const Matrix6 K1 = section::transform_stiffness(r().stiffness, p, angle);
  // The old origin seen from the new frame: -p in the rotated axes; then rotate back.
  const Eigen::Vector2d back = rotation(angle).transpose() * -p;
  const Matrix6 K2 = section::transform_stiffness(K1, back, -angle);
  EXPECT_LE((K2 - r().stiffness).norm(), 1e-12 * r().stiffness.norm());
}

TEST_F(TwoMaterialSquare, AboutTheTensionCentreExtensionDoesNotCoupleToBending) {
  const Matrix6 K = section::transform_stiffness(r().stiffness, r().tension_center, 0.0);
  const double scale = std::sqrt(K(0, 0) * K(4, 4));
  EXPECT_LE(std::abs(K(0, 4)), 1e-10 * scale);
  EXPECT_LE(std::abs(K(0, 5)), 1e-10 * scale);
}

TEST_F(TwoMaterialSquare, AboutTheShearCentreTheShearCentreIsAtTheOrigin) {
  const input::MatricesAbout m = input::matrices_about(r(), about("shear_center", r().shear_center, 0.0));
  EXPECT_LE(section::shear_center(m.compliance).norm(), 1e-10 * kSide);
  // The reported compliance is the inverse of the reported stiffness.
  EXPECT_LE((m.compliance * m.stiffness - Matrix6::Identity()).norm(), 1e-9);
}

TEST_F(TwoMaterialSquare, PrincipalAxesAtTheTensionCentreUncoupleBending) {
  const input::Reference requested{"tension_center", {}, "principal", 0.0};
  const input::ResolvedReference ref = input::resolve(requested, r());
  EXPECT_EQ(ref.point, r().tension_center);
  EXPECT_EQ(ref.axes_deg, r().principal_axis_deg);
  const Matrix4 K4 = input::matrices_about(r(), ref).stiffness_4x4;
  EXPECT_LE(std::abs(K4(2, 3)), 1e-10 * std::sqrt(K4(2, 2) * K4(3, 3)));
  // In the section axes they are coupled.
  const Matrix4 K4s = input::matrices_about(r(), about("tension_center", r().tension_center, 0.0)).stiffness_4x4;
  EXPECT_GT(std::abs(K4s(2, 3)), 1e-3 * std::sqrt(K4s(2, 2) * K4s(3, 3)));
}

TEST_F(TwoMaterialSquare, AboutTheMassCentreTheFirstMomentsVanish) {
  const Matrix6 M = input::matrices_about(r(), about("mass_center", r().mass_center, 0.0)).mass_matrix;
  const double m = r().mass_per_length;
  // The first moments m x2, m x3 sit where translations meet rotations.
  const std::pair<int, int> first_moments[] = {{0, 4}, {0, 5}, {1, 3}, {2, 3}};
  for (auto [i, j] : first_moments) {
    EXPECT_LE(std::abs(M(i, j)), 1e-12 * m * kSide) << i << "," << j;
    EXPECT_LE(std::abs(M(j, i)), 1e-12 * m * kSide) << j << "," << i;
  }
  EXPECT_NEAR(M(0, 0), m, 1e-12 * m);
  // The polar moment of inertia is least about the mass centre.
  EXPECT_LT(M(3, 3), r().mass_matrix(3, 3));
}

TEST_F(TwoMaterialSquare, StrainEnergyIsInvariant) {
  section::Vector6 psi;
  psi << 1e-3, -2e-4, 5e-4, 3e-3, -1e-2, 7e-3;
  const Eigen::Vector2d p(-0.02, 0.031);
  const double angle = -63.0;
  const Matrix6 K1 = section::transform_stiffness(r().stiffness, p, angle);
  const section::Vector6 psi1 = section::strain_transformation(p, angle) * psi;
  const double energy = psi.dot(r().stiffness * psi);
  EXPECT_NEAR(psi1.dot(K1 * psi1), energy, 1e-12 * energy);
}

TEST_F(TwoMaterialSquare, TheOriginInSectionAxesChangesNothing) {
  const input::MatricesAbout m = input::matrices_about(r(), input::resolve(input::Reference{}, r()));
  EXPECT_EQ(m.reference.name, "origin");
  EXPECT_EQ(m.stiffness, r().stiffness);
  EXPECT_EQ(m.compliance, r().compliance);
  EXPECT_EQ(m.mass_matrix, r().mass_matrix);
  EXPECT_LE((m.stiffness_4x4 - r().stiffness_4x4).norm(), 1e-14 * r().stiffness_4x4.norm());
}

TEST(ReferenceOptions, CommandLineForms) {
  input::Reference ref;
  input::set_point(ref, "shear_center");
  EXPECT_EQ(ref.point, "shear_center");
  input::set_point(ref, "-0.5,2e-3");
  EXPECT_EQ(ref.point, "given");
  EXPECT_EQ(ref.at, Eigen::Vector2d(-0.5, 2e-3));
  input::set_axes(ref, "principal");
  EXPECT_EQ(ref.axes, "principal");
  input::set_axes(ref, "-15.5");
  EXPECT_EQ(ref.axes, "angle");
  EXPECT_EQ(ref.angle_deg, -15.5);
  for (const char* bad : {"foo", "1", "1,", "1,2,3", ",2", "1,x", "nan,0", "Origin"}) {
    EXPECT_THROW(input::set_point(ref, bad), std::invalid_argument) << bad;
  }
  for (const char* bad : {"", "deg", "30deg", "inf", "1e999"}) {
    EXPECT_THROW(input::set_axes(ref, bad), std::invalid_argument) << bad;
  }
}

}  // namespace
