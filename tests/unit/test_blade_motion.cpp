// The blade in forward flight: the control pitch as a motion of the blade frame, the residual at
// a moving state with its exact directional derivatives, and the root loads by force summation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rota/beam/aero_point.hpp"
#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_model.hpp"
#include "../beam_support.hpp"

using namespace rota;
using namespace rota::beam;

namespace {

StructuralCase swept_case() {
  StructuralCase c = test::swept_test_blade(2.5);
  c.aero.enabled = true;
  c.aero.air_density = 1.2;
  c.aero.airfoil.semichord = 0.06;
  c.aero.airfoil.lift_slope = 5.7;
  c.aero.airfoil.drag_coefficient = 0.012;
  c.aero.airfoil.moment_coefficient = -0.02;
  c.aero.airfoil.ac_offset = 0.01;
  return c;
}


Eigen::Matrix<double, 6, 1> stacked(const RootLoads& r) {
  Eigen::Matrix<double, 6, 1> v;
  v << r.force, r.moment;
  return v;
}

}  // namespace

// Pitch set through the frame motion at the collective and zero rates is the blade the mesh
// built: same residual to round-off.
TEST(BladeMotion, PitchAtTheCollectiveReproducesTheBuiltBlade) {
  const StructuralCase c = swept_case();
  BladeModel a(c), b(c);
  StructuralCase c0 = c;
  c0.rotor.collective_deg = 0.0;
  BladeModel d(c0);
  d.set_pitch({c.rotor.collective_deg * M_PI / 180.0, 0.0, 0.0});
  aero::Inflow in;
  in.advance_ratio = 0.3, in.inflow_ratio = 0.04, in.azimuth = 1.3;
  a.set_inflow(in), d.set_inflow(in);
  const int n = a.dofs();
  const Eigen::VectorXd q = test::random_state(n, 0.02, 1), qd = test::random_state(n, 1.0, 2), qdd = test::random_state(n, 30.0, 3);
  const Eigen::VectorXd ra = a.residual(q, qd, qdd), rd = d.residual(q, qd, qdd);
  EXPECT_LT((ra - rd).cwiseAbs().maxCoeff(), 1e-11 * ra.cwiseAbs().maxCoeff());
  // and the templated evaluation gives the same residual as the element code
  const MotionEvaluation ev = a.evaluate_motion(q, qd, qdd);
  EXPECT_LT((ev.residual - ra).cwiseAbs().maxCoeff(), 1e-11 * ra.cwiseAbs().maxCoeff());
}

// The directional derivatives at a moving state of a pitching, preconed, swept blade in forward
// flight against central differences (the rates of the state enter the airloads nonlinearly).
TEST(BladeMotion, DirectionalDerivativesMatchCentralDifferences) {
  BladeModel m(swept_case());
  aero::Inflow in;
  in.advance_ratio = 0.35, in.inflow_ratio = 0.05, in.azimuth = 2.4;
  m.set_inflow(in);
  m.set_pitch({0.12, 3.0, -250.0});
  const int n = m.dofs();
  const Eigen::VectorXd q = test::random_state(n, 0.02, 4), qd = test::random_state(n, 1.0, 5), qdd = test::random_state(n, 30.0, 6);
  const int nd = 11;  // more than one chunk of directions
  Eigen::MatrixXd dq(n, nd), dqd(n, nd), dqdd(n, nd);
  for (int j = 0; j < nd; ++j) {
    dq.col(j) = test::random_state(n, 1.0, 10 + j);
    dqd.col(j) = test::random_state(n, 1.0, 40 + j) * (j % 3 == 1);
    dqdd.col(j) = test::random_state(n, 1.0, 70 + j) * (j % 3 == 2);
  }
  const MotionEvaluation ev = m.evaluate_motion(q, qd, qdd, dq, dqd, dqdd);
  for (int j = 0; j < nd; ++j) {
    const double h = 1e-6;
    const Eigen::VectorXd a = q + h * dq.col(j), b = q - h * dq.col(j);
    const Eigen::VectorXd ad = qd + h * dqd.col(j), bd = qd - h * dqd.col(j);
    const Eigen::VectorXd add = qdd + h * dqdd.col(j), bdd = qdd - h * dqdd.col(j);
    const Eigen::VectorXd fd = (m.residual(a, ad, add) - m.residual(b, bd, bdd)) / (2 * h);
    EXPECT_LT((ev.d_residual.col(j) - fd).cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff()) << j;
    const Eigen::Matrix<double, 6, 1> rd = (stacked(m.root_loads(a, ad, add)) - stacked(m.root_loads(b, bd, bdd))) / (2 * h);
    EXPECT_LT((ev.d_root.col(j) - rd).cwiseAbs().maxCoeff(), 1e-6 * rd.cwiseAbs().maxCoeff()) << j;
  }
}

// A rigid, untwisted blade (q = 0) pitching about its feathering axis: the d'Alembert moment
// about that axis is -int [Omega^2 sin(theta) cos(theta)(I_eta - I_zeta) + theta_ddot (I_eta + I_zeta)] dx
// (the propeller moment and the feathering inertia; I_eta = int rho eta^2, I_zeta = int rho zeta^2),
// and the force along it the centrifugal force m Omega^2 int r dx: the root offset, the pitch rate
// and the rotor spin must combine exactly so.
TEST(BladeMotion, RootLoadsOfARigidPitchingBladeAreThePropellerMoment) {
  StructuralCase c = swept_case();
  c.rotor.precone_deg = 0.0;
  c.blade.pretwist.clear();
  c.blade.tip = {};
  c.aero.enabled = false;
  EngineeringProperties ep;
  ep.EA = 2e7, ep.GJ = 4e3, ep.EI_flap = 3e3, ep.EI_lag = 9e4, ep.mass = 2.0, ep.k_m1 = 0.01, ep.k_m2 = 0.03;
  c.blade.stations = {{0.15, from_engineering(ep), "s"}};
  BladeModel m(c);
  const double th = 0.3, thd = 4.0, thdd = -300.0, W = m.omega();
  m.set_pitch({th, thd, thdd});
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.dofs());
  const RootLoads r = m.root_loads(z, z, z);
  const BeamSection& s = c.blade.stations[0].section;
  const double L = c.rotor.radius - c.rotor.root_offset;
  // I_zetazeta in the code is int rho eta^2 (about the zeta axis), I_etaeta int rho zeta^2
  const double Ieta = s.I_zetazeta, Izeta = s.I_etaeta;
  const double Mx = -L * (W * W * std::sin(th) * std::cos(th) * (Ieta - Izeta) + thdd * (Ieta + Izeta));
  EXPECT_NEAR(r.moment(0), Mx, 1e-9 * std::abs(Mx));
  const double Fx = s.mass * W * W * (c.rotor.root_offset * L + 0.5 * L * L);
  EXPECT_NEAR(r.force(0), Fx, 1e-9 * Fx);
}

// The airloads see the control pitch rate as a pitch rate of the section (NASA CR-4665 Eqs. 5.24-5.29),
// projected on the swept tip's axis by cos(sweep) cos(anhedral).
TEST(BladeMotion, AirloadsSeeThePitchRate) {
  BladeModel m(swept_case());
  m.set_pitch({0.1, 2.5, 40.0});
  for (const auto& e : m.elements()) {
    const PointData& p = e.points[0];
    Locals<double> k{}, kd{}, kdd{};
    PointData pp = p;
    aero::AeroInput a = swept_case().aero;
    const PointAirloads<double> r = point_airloads(k, kd, kdd, pp, AirAtPoint{}, a);
    const double proj = e.tip ? std::cos(20.0 * M_PI / 180.0) * std::cos(8.0 * M_PI / 180.0) : 1.0;
    EXPECT_NEAR(r.flow.theta_dot, 2.5 * proj, 1e-12);
    EXPECT_NEAR(r.flow.theta_ddot, 40.0 * proj, 1e-12);
  }
}
