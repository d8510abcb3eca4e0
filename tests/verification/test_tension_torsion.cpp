// The tension-torsion (trapeze) effect with a given k_A (`properties.k_A`): the rotating torsion
// frequency of a uniform hingeless blade against an independent solution of its torsion equation,
//   d/dx [(GJ + T(x) k_A^2) phi'] - m Omega^2 (k_m2^2 - k_m1^2) phi + m k_m^2 omega^2 phi = 0,
//   T(x) = m Omega^2 (R^2 - x^2) / 2,  phi(0) = 0,  phi'(R) = 0,
// (the centrifugal tension stiffening the twist through k_A, and the propeller moment), solved by
// second-order finite differences on 400 intervals (error ~1e-6 of omega). The blade: R = 5 m,
// 300 rpm, m = 10 kg/m, k_m1 = 0.01 m, k_m2 = 0.04 m, GJ = 300 N m^2, stiff in bending and
// extension (EA = 1e9 N): T k_A^2 at the root is 0.9 GJ for k_A = 0.05 m, so the effect is large.
// Asserted: ROTA's 1T (20 elements) within 0.2 % of the torsion equation's for k_A = 0.05 m and
// for the default (k_A^2 = (EI_flap + EI_lag) / EA), and k_A raising the frequency as it must.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "../beam_support.hpp"
#include "rota/beam/beam_section.hpp"
#include "rota/input/blade_case.hpp"
#include "rota/input/case_file.hpp"
#include "rota/structure/free_vibration.hpp"

using namespace rota;

namespace {

constexpr double kR = 5.0, kRpm = 300.0, kMass = 10.0, kKm1 = 0.01, kKm2 = 0.04, kGJ = 300.0;
constexpr double kEA = 1e9, kEIflap = 2e5, kEIlag = 5e5;

// The lowest torsion frequency [rad/s] of the equation above, by finite differences.
double torsion_equation_frequency(double kA2) {
  const double Om = kRpm * M_PI / 30.0, I = kMass * (kKm1 * kKm1 + kKm2 * kKm2);
  const double propeller = kMass * Om * Om * (kKm2 * kKm2 - kKm1 * kKm1);
  const int n = 400;  // intervals; unknowns phi_1 .. phi_n at x_i = i h (phi_0 = 0)
  const double h = kR / n;
  auto stiffness = [&](double x) { return kGJ + 0.5 * kMass * Om * Om * (kR * kR - x * x) * kA2; };
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd M = Eigen::VectorXd::Constant(n, I);
  for (int i = 1; i <= n; ++i) {
    const int r = i - 1;
    const double km = stiffness((i - 0.5) * h) / (h * h);
    K(r, r) += km + propeller;
    if (i > 1) K(r, r - 1) = K(r - 1, r) = -km;
    if (i < n) K(r, r) += stiffness((i + 0.5) * h) / (h * h);
  }
  // the free end phi'(R) = 0: its node owns half a cell (the last row halved keeps K symmetric)
  K(n - 1, n - 1) = stiffness((n - 0.5) * h) / (h * h) + 0.5 * propeller;
  M(n - 1) = 0.5 * I;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Eigen::MatrixXd(M.asDiagonal()));
  return std::sqrt(es.eigenvalues()(0));
}

double rota_torsion_frequency(double kA) {
  beam::EngineeringProperties p;
  p.EA = kEA, p.GJ = kGJ, p.EI_flap = kEIflap, p.EI_lag = kEIlag, p.mass = kMass;
  p.k_m1 = kKm1, p.k_m2 = kKm2, p.k_A = kA;
  const beam::StructuralCase c = test::uniform_blade(beam::from_engineering(p), 0.0, kR, 20, kRpm);
  const beam::BladeModel model(c);
  structure::ModesOptions o;
  o.count = 12;
  const structure::ModesResult r = structure::solve_modes(model, o);
  for (const structure::Mode& m : r.modes)
    if (m.label == "1T") return 2.0 * M_PI * m.frequency_hz;
  ADD_FAILURE() << "no 1T among the lowest " << o.count << " modes";
  return NAN;
}

}  // namespace

TEST(TensionTorsion, GivenRadiusMatchesTheTorsionEquation) {
  const double given = rota_torsion_frequency(0.05), by_default = rota_torsion_frequency(0.0);
  const double eq_given = torsion_equation_frequency(0.05 * 0.05);
  const double eq_default = torsion_equation_frequency((kEIflap + kEIlag) / kEA);
  const double eq_none = torsion_equation_frequency(0.0);
  std::printf("1T [rad/s]: k_A = 0.05: ROTA %.6f, equation %.6f (%+.4f %%); default k_A: ROTA %.6f, equation %.6f "
              "(%+.4f %%); no trapeze term: %.6f\n",
              given, eq_given, 100.0 * (given / eq_given - 1.0), by_default, eq_default,
              100.0 * (by_default / eq_default - 1.0), eq_none);
  EXPECT_NEAR(given, eq_given, 2e-3 * eq_given);
  EXPECT_NEAR(by_default, eq_default, 2e-3 * eq_default);
  EXPECT_GT(given, 1.1 * by_default);  // the effect is large on this blade, not round-off
}

// A `uniform:` blade with `k_A`: GJ is tuned with the tension stiffening it adds, so the rotating
// torsion frequency is still the target while GJ is lower (by about the mean T k_A^2 the mode
// sees), and the tuned section carries k_A^2.
TEST(TensionTorsion, UniformBladeIsTunedWithItsRadius) {
  auto tuned = [](const std::string& extra) {
    const std::string text = "rota: 1\nunits: SI\nrotor: {blades: 4, radius: 5.0, rpm: 300, root_offset: 0.25}\n"
                             "blade:\n  elements: 10\n  uniform: {flap_per_rev: 1.12, lag_per_rev: 0.73, "
                             "torsion_per_rev: 4.0, mass_per_length: 10" + extra + "}\n";
    const input::Case c = input::parse_case(text, "uniform.yaml");
    return input::structural_case(c, input::required_blade(c));
  };
  const beam::StructuralCase plain = tuned(""), with = tuned(", k_A: 0.125");  // k_A = k_m (0.025 R)
  const beam::BeamSection &sp = plain.blade.stations.front().section, &sw = with.blade.stations.front().section;
  EXPECT_NEAR(sw.trapeze_radius2, 0.125 * 0.125, 1e-10 * 0.125 * 0.125);  // stored as given
  EXPECT_LT(sp.trapeze_radius2, 1e-2 * sw.trapeze_radius2);  // the default's is tiny (artificial EA)
  const double gj_plain = sp.stiffness(3, 3), gj_with = sw.stiffness(3, 3);
  // the root tension m Omega^2 (R^2 - e^2) / 2 times k_A^2 bounds the GJ it replaces
  const double Om = 300 * M_PI / 30, T_root = 10 * Om * Om * (25.0 - 0.0625) / 2;
  std::printf("GJ tuned: %.2f without k_A, %.2f with k_A = 0.125 m (root T k_A^2 = %.2f)\n", gj_plain, gj_with,
              T_root * 0.125 * 0.125);
  EXPECT_LT(gj_with, gj_plain);
  EXPECT_GT(gj_with, gj_plain - T_root * 0.125 * 0.125);
  for (const beam::StructuralCase* c : {&plain, &with}) {
    structure::ModesOptions o;
    o.count = 12;
    const structure::ModesResult r = structure::solve_modes(beam::BladeModel(*c), o);
    bool found = false;
    for (const structure::Mode& m : r.modes)
      if (m.label == "1T") {
        EXPECT_NEAR(m.frequency_per_rev, 4.0, 1e-4);
        found = true;
      }
    EXPECT_TRUE(found);
  }
}
