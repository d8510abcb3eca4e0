// The aerodynamic loads of one section (quasi-steady Greenberg strip theory, docs/theory-hover.md §1)
// against a hand calculation for a prescribed motion, and the assembled aerodynamic tangents of a
// swept, drooped, pretwisted blade against central differences of the residual.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rota/beam/aero_point.hpp"
#include "rota/beam/blade_model.hpp"
#include "../beam_support.hpp"

using namespace rota;
using namespace rota::beam;

namespace {

aero::AeroInput airfoil_input() {
  aero::AeroInput a;
  a.enabled = true;
  a.air_density = 1.2;
  a.airfoil.semichord = 0.2;
  a.airfoil.lift_slope = 5.7;
  a.airfoil.drag_coefficient = 0.012;
  a.airfoil.moment_coefficient = -0.02;
  a.airfoil.ac_offset = 0.03;
  return a;
}

}  // namespace

// A point of an untwisted straight blade at r = 3 with elastic twist phi (and its rates) and a
// plunge rate and acceleration, in hover inflow. By hand, with e_eta' = (0, cos phi, sin phi),
// e_zeta' = (0, -sin phi, cos phi) and the relative velocity U = (0, Omega r, w_dot + lambda Omega R):
//   U_eta = Omega r cos phi + (w_dot + v_i) sin phi, U_zeta = -Omega r sin phi + (w_dot + v_i) cos phi,
//   theta_dot = phi_dot, U_zeta_dot = -phi_dot U_eta + w_ddot cos phi - phi_dot (w_dot + v_i) ... (below),
// then Greenberg's lift and moment with C(k) = 1.
TEST(Airloads, SectionLoadsMatchHandCalculation) {
  const aero::AeroInput a = airfoil_input();
  const double Om = 30.0, R = 5.0, lam = 0.06, r = 3.0;
  const double phi = 0.12, phid = 0.8, phidd = -5.0, wd = 1.5, wdd = 20.0;
  PointData p;
  p.x = 0.4;
  p.origin = {r - 0.4, 0.0, 0.0};
  p.omega = {0.0, 0.0, Om};
  AirAtPoint air;
  air.velocity = {0.0, 0.0, -lam * Om * R};
  Locals<double> k{}, kd{}, kdd{};
  k[kLp] = phi;
  kd[kLp] = phid;
  kdd[kLp] = phidd;
  kd[kLw] = wd;
  kdd[kLw] = wdd;
  const PointAirloads<double> out = point_airloads(k, kd, kdd, p, air, a);

  const double vz = wd + lam * Om * R, c = std::cos(phi), s = std::sin(phi);
  const double Ue = Om * r * c + vz * s, Uz = -Om * r * s + vz * c;
  // d/dt of e_zeta' . U: e_zeta'_dot = phi_dot (0, -cos, -sin); U_dot = (0, 0, w_ddot) (Omega x (0,0,w_dot) = 0)
  const double Uzd = phid * (-c * Om * r - s * vz) + c * wdd;
  EXPECT_NEAR(out.flow.U_eta, Ue, 1e-12 * Ue);
  EXPECT_NEAR(out.flow.U_zeta, Uz, 1e-12 * std::abs(Ue));
  EXPECT_NEAR(out.flow.U_zeta_dot, Uzd, 1e-11 * std::abs(Uzd));
  EXPECT_NEAR(out.flow.theta_dot, phid, 1e-14);
  EXPECT_NEAR(out.flow.theta_ddot, phidd, 1e-12);

  const double rho = a.air_density, b = a.airfoil.semichord, al = a.airfoil.lift_slope, xa = a.airfoil.ac_offset;
  const double ah = (xa - b / 2) / b;  // Theodorsen: elastic axis a_h b aft of mid-chord
  const double Lc = rho * al * b * Ue * (-Uz + (b - xa) * phid);
  const double hdd = -Uzd - Ue * phid;  // plunge acceleration, positive down
  const double Lnc = M_PI * rho * b * b * (hdd + Ue * phid - b * ah * phidd) * (al / (2 * M_PI));
  const double UR2 = Ue * Ue + Uz * Uz;
  const double Mnc = (al / 2) * rho * b * b * (b * ah * hdd - Ue * b * (0.5 - ah) * phid - b * b * (0.125 + ah * ah) * phidd);
  const double M = 2 * rho * b * b * UR2 * a.airfoil.moment_coefficient + xa * Lc + Mnc;
  const double D = rho * b * a.airfoil.drag_coefficient * UR2;
  EXPECT_NEAR(out.loads.lift_circulatory, Lc, 1e-12 * std::abs(Lc));
  EXPECT_NEAR(out.loads.lift, Lc + Lnc, 1e-12 * std::abs(Lc));
  EXPECT_NEAR(out.loads.moment, M, 1e-12 * std::abs(Lc) * b);
  EXPECT_NEAR(out.loads.drag, D, 1e-12 * D);
  // forces: lift normal to the relative wind, drag along it (blade frame components)
  const double UR = std::sqrt(UR2), L = Lc + Lnc;
  const double p_eta = L * (-Uz / UR) - D * (Ue / UR), p_zeta = L * (Ue / UR) + D * (-Uz / UR);
  EXPECT_NEAR(out.force[0], 0.0, 1e-12 * std::abs(L));
  EXPECT_NEAR(out.force[1], p_eta * c - p_zeta * s, 1e-12 * std::abs(L));
  EXPECT_NEAR(out.force[2], p_eta * s + p_zeta * c, 1e-12 * std::abs(L));
  // generalized forces: minus the work through w and the twist
  const Locals<double> f = aero_point_forces(k, kd, kdd, p, air, a);
  EXPECT_NEAR(f[kLw], -out.force[2], 1e-12 * std::abs(L));
  EXPECT_NEAR(f[kLp], -M, 1e-12 * std::abs(L) * b);
}

// Reverse flow: lift and moment vanish, the drag still opposes the blade's motion relative to the air.
TEST(Airloads, ReverseFlowKeepsOnlyTheDragAgainstTheMotion) {
  aero::AeroInput a = airfoil_input();
  aero::SectionFlow<double> f{-40.0, 3.0, 0.0, 0.5, 0.0};
  const aero::SectionLoads<double> L = aero::section_loads(f, a.airfoil, a.air_density, true, aero::ReverseFlow::pointwise);
  EXPECT_TRUE(L.reversed);
  EXPECT_EQ(L.lift, 0.0);
  EXPECT_EQ(L.moment, 0.0);
  const double UR = std::hypot(-40.0, 3.0);
  EXPECT_NEAR(L.p_eta, -L.drag * (-40.0) / UR, 1e-12 * L.drag);
  EXPECT_NEAR(L.p_zeta, -L.drag * 3.0 / UR, 1e-12 * L.drag);
  // the a-priori circle: reversed only when the caller says the point is inside it
  f.U_eta = 40.0;
  f.reversed = true;
  EXPECT_TRUE(aero::section_loads(f, a.airfoil, a.air_density, true, aero::ReverseFlow::circle).reversed);
  EXPECT_FALSE(aero::section_loads(f, a.airfoil, a.air_density, true, aero::ReverseFlow::pointwise).reversed);
}

// K, C, M of the blade with its airloads (automatic differentiation) against central differences
// of the residual in q, q_dot and q_ddot, on a random deformed and moving state of a swept,
// drooped, pretwisted, preconed blade in forward-flight air (advance ratio and linear inflow, so
// that every air term is exercised). K: step 1e-6 on states of size 0.02, truncation ~h^2 |R'''|,
// round-off ~1e-16 |R| / h ~ 1e-8 of the largest entry. M: the residual is linear in the
// accelerations, so any step is exact and a unit step keeps the round-off (1e-16 |R|) negligible.
// C: quadratic and square-root terms in the rates; step 1e-3 of rates ~100: truncation ~1e-10.
// Tolerance 1e-6 for all three.
TEST(Airloads, AerodynamicTangentsMatchCentralDifferences) {
  StructuralCase c = test::swept_test_blade(2.0);
  c.aero = airfoil_input();
  c.aero.airfoil.semichord = 0.06;
  BladeModel model(c);
  aero::Inflow in;
  in.advance_ratio = 0.25, in.inflow_ratio = 0.05, in.kx = 0.4, in.ky = -0.5, in.azimuth = 2.1;
  model.set_inflow(in);
  const int n = model.dofs();
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q(i) = u(gen);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const Tangents t = model.tangents(q);
  const Tangents ts = model.tangents(q, false);
  const double h = 1e-6, hd = 1e-3, hdd = 1.0;
  Eigen::MatrixXd K(n, n), C(n, n), M(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(j) = 1.0;
    K.col(j) = (model.residual(q + h * e, z, z) - model.residual(q - h * e, z, z)) / (2 * h);
    C.col(j) = (model.residual(q, hd * e, z) - model.residual(q, -hd * e, z)) / (2 * hd);
    M.col(j) = (model.residual(q, z, hdd * e) - model.residual(q, z, -hdd * e)) / (2 * hdd);
  }
  auto rel = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
  };
  EXPECT_LT(rel(t.K, K), 1e-6);
  EXPECT_LT(rel(t.C, C), 1e-6);
  EXPECT_LT(rel(t.M, M), 1e-6);
  // the airloads are really in there: aerodynamic damping is a visible part of C
  EXPECT_GT((t.C - ts.C).cwiseAbs().maxCoeff(), 1e-3 * t.C.cwiseAbs().maxCoeff());
  // and the hub force gradient (used by the thrust trim) matches differences of the resultant
  const AirloadResultant a = model.airload_resultant(q, true);
  for (int j = 0; j < n; j += 3) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(j) = h;
    const Eigen::Vector3d d = (model.airload_resultant(q + e).force - model.airload_resultant(q - e).force) / (2 * h);
    EXPECT_NEAR(a.force_gradient(2, j), d(2), 1e-6 * a.force_gradient.cwiseAbs().maxCoeff());
    EXPECT_NEAR(a.force_gradient(1, j), d(1), 1e-6 * a.force_gradient.cwiseAbs().maxCoeff());
  }
}
