// The trim equations of forward flight (flight/trim_equations.hpp): the force balance by hand,
// the roll angle that balances the lateral force, and the load gradient against differences.
#include <gtest/gtest.h>

#include <cmath>

#include "rota/flight/trim_equations.hpp"

namespace {

using namespace rota;

flight::FlightCondition propulsive() {
  flight::FlightCondition fc;
  fc.advance_ratio = 0.3;
  fc.trim = flight::TrimKind::propulsive;
  fc.helicopter.weight_coefficient = 0.005;
  fc.helicopter.flat_plate_area_ratio = 0.01;
  fc.helicopter.z_cg = -0.2, fc.helicopter.x_cg = 0.01;
  fc.helicopter.z_drag = -0.1, fc.helicopter.x_drag = 0.02;
  return fc;
}

flight::TrimInputs loads(double Fx, double Fy, double Fz, double Mx, double My) {
  flight::TrimInputs in;
  in.hub_coefficients << Fx, Fy, Fz, Mx, My, 0.0;
  in.solidity = 0.07;
  return in;
}

// A helicopter rolled by phi toward the advancing side: its weight W cos a sin phi balances the
// rotor's lateral force, and the rest, W cos a cos phi, the thrust.
TEST(TrimEquations, RollAngleBalancesTheLateralForce) {
  const flight::FlightCondition fc = propulsive();
  flight::Controls u;
  u.shaft_angle = 0.06, u.inflow = 0.03;
  const double W = 0.005, D = flight::drag_coefficient(fc, u.shaft_angle), phi = 0.02;
  const double Fy = -W * std::cos(u.shaft_angle) * std::sin(phi);
  const double Fz = W * std::cos(u.shaft_angle) * std::cos(phi) + D * std::sin(u.shaft_angle);
  const flight::TrimInputs in = loads(-1e-4, Fy, Fz, 0.0, 0.0);
  EXPECT_NEAR(flight::lateral_tilt(fc, u.shaft_angle, in.hub_coefficients), phi, 1e-14);
  EXPECT_NEAR(flight::trim_residual(fc, u, in)(0), 0.0, 1e-17);
  // D = (mu / cos a)^2 f / 2, by hand
  EXPECT_NEAR(D, 0.5 * std::pow(0.3 / std::cos(0.06), 2) * 0.01, 1e-17);
  // no lateral force, no roll: the vertical balance of the level helicopter
  const flight::TrimInputs level = loads(-1e-4, 0.0, Fz, 0.0, 0.0);
  EXPECT_EQ(flight::lateral_tilt(fc, u.shaft_angle, level.hub_coefficients), 0.0);
  EXPECT_NEAR(flight::trim_residual(fc, u, level)(0), Fz - W * std::cos(0.06) - D * std::sin(0.06), 1e-17);
  // the other kinds have no roll
  flight::FlightCondition wt = fc;
  wt.trim = flight::TrimKind::wind_tunnel;
  EXPECT_EQ(flight::lateral_tilt(wt, u.shaft_angle, in.hub_coefficients), 0.0);
}

// The moments about the c.g.: pitch with the drag's arm, roll with the lateral force's.
TEST(TrimEquations, MomentsAboutTheCentreOfGravity) {
  const flight::FlightCondition fc = propulsive();
  flight::Controls u;
  u.shaft_angle = 0.05, u.inflow = 0.04;
  const flight::TrimInputs in = loads(-2e-4, 3e-5, 5e-3, 1e-6, -2e-6);
  const Eigen::VectorXd r = flight::trim_residual(fc, u, in);
  const double D = flight::drag_coefficient(fc, 0.05), c = std::cos(0.05), s = std::sin(0.05);
  EXPECT_NEAR(r(2), -2e-6 + 0.2 * -2e-4 + 0.01 * 5e-3 + (-0.1 + 0.2) * D * c + (0.02 - 0.01) * D * s, 1e-18);
  EXPECT_NEAR(r(3), 1e-6 - 0.2 * 3e-5, 1e-18);
  EXPECT_NEAR(r(4), 0.04 - 0.3 * std::tan(0.05) - 5e-3 / (2 * std::hypot(0.3, 0.04)), 1e-15);
}

// trim_residual_load_gradient is exact: against central differences in each load, every kind.
TEST(TrimEquations, LoadGradientMatchesDifferences) {
  for (flight::TrimKind kind : {flight::TrimKind::propulsive, flight::TrimKind::wind_tunnel, flight::TrimKind::controls}) {
    flight::FlightCondition fc = propulsive();
    fc.trim = kind;
    flight::Controls u;
    u.shaft_angle = 0.05, u.inflow = 0.04;
    flight::TrimInputs in = loads(-2e-4, 3e-4, 5e-3, 1e-6, -2e-6);
    in.flap_1c = 0.01, in.flap_1s = -0.02;
    const Eigen::MatrixXd G = flight::trim_residual_load_gradient(fc, u, in);
    for (int k = 0; k < 8; ++k) {
      const double h = 1e-7;
      flight::TrimInputs p = in, m = in;
      if (k < 6) p.hub_coefficients(k) += h, m.hub_coefficients(k) -= h;
      else if (k == 6) p.flap_1c += h, m.flap_1c -= h;
      else p.flap_1s += h, m.flap_1s -= h;
      const Eigen::VectorXd d = (flight::trim_residual(fc, u, p) - flight::trim_residual(fc, u, m)) / (2 * h);
      for (int i = 0; i < d.size(); ++i) EXPECT_NEAR(G(i, k), d(i), 1e-7) << "kind " << int(kind) << " row " << i << " load " << k;
    }
  }
}

}  // namespace
