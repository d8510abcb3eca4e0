// Forward flight (docs/theory-forward-flight.md §5) against its closed-form limits: the hub loads of identical
// blades hold only p N_b / rev harmonics, the harmonic-balance Jacobian is exact, the trimmed
// thrust of a stiff untwisted blade on a central flap hinge is the blade-element thrust of its
// trimmed controls and inflow, and mu -> 0 gives the hover equilibrium of `rota hover`.
#include <gtest/gtest.h>

#include <cmath>

#include "../beam_support.hpp"
#include "rota/core/error.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/flight/rigid_trim.hpp"
#include "rota/flight/trim_equations.hpp"
#include "rota/hover/hover_analysis.hpp"

using namespace rota;

namespace {

constexpr double kDeg = M_PI / 180.0;

// The UCLA-type soft-in-plane hingeless blade of examples/hover/uniform_soft_inplane_baseline.yaml
// (1L 0.73, 1F 1.12, 1T 5.0 /rev; Lock number 5.5, solidity 0.07), straight tip, 8 elements.
beam::StructuralCase soft_inplane_blade() {
  beam::EngineeringProperties ep;
  ep.EA = 1e8, ep.GJ = 44809.3, ep.EI_flap = 74267.6, ep.EI_lag = 225086.0, ep.mass = 6.46, ep.k_m1 = 0.0,
  ep.k_m2 = 0.12275;
  beam::StructuralCase c = test::uniform_blade(beam::from_engineering(ep), 0.0, 4.91, 8, 425);
  c.rotor.blades = 4;
  const double Om = c.rotor.omega(), R = 4.91;
  const double Ib = ep.mass * std::pow(R, 3) / 3.0;
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.5 * 0.07 * M_PI * R / 4.0;
  c.aero.airfoil.drag_coefficient = 0.01;
  c.aero.air_density = 5.5 * Ib / (c.aero.airfoil.lift_slope * 2.0 * c.aero.airfoil.semichord * std::pow(R, 4));
  (void)Om;
  return c;
}

flight::FlightCondition propulsive(double mu) {
  flight::FlightCondition fc;
  fc.advance_ratio = mu;
  fc.helicopter.weight_coefficient = 0.005;
  fc.helicopter.flat_plate_area_ratio = 0.01;
  return fc;
}

flight::ForwardFlightOptions small_basis(int modes = 6, int harmonics = 5) {
  flight::ForwardFlightOptions o;
  o.basis.modes = modes;
  o.harmonics = harmonics;
  return o;
}

}  // namespace

// Identical blades: in the fixed frame only harmonics p N_b survive (tests/data/closed_form.md);
// the others cancel across the blades to round-off (1e-12 of the N_b/rev amplitude). The trim is
// met: mean vertical force = weight, the hub moments about the c.g. (at the hub) vanish.
TEST(ForwardFlight, HubLoadsOfIdenticalBladesHoldOnlyBladePassageHarmonics) {
  const flight::ForwardFlightResult r =
      flight::solve_forward_flight(soft_inplane_blade(), propulsive(0.3), small_basis());
  const int nb = 4;
  double scale = 0.0;
  for (int k = 0; k < 6; ++k) scale = std::max(scale, r.hub.harmonic(nb).amplitude()(k) / (k < 3 ? r.force_scale : r.moment_scale));
  EXPECT_GT(scale, 1e-5);
  for (const flight::HubLoadHarmonic& h : r.hub.harmonics) {
    if (h.harmonic % nb == 0) continue;
    for (int k = 0; k < 6; ++k)
      EXPECT_LT(h.amplitude()(k) / (k < 3 ? r.force_scale : r.moment_scale), 1e-12 * scale) << h.harmonic << " " << k;
  }
  // the helicopter rolled by phi to balance the rotor's lateral force: C_T = C_W cos a cos phi + C_D sin a
  const double a = r.controls.shaft_angle, cy = r.hub.mean(1) / (r.thrust_coefficient > 0 ? r.hub.mean(2) / r.thrust_coefficient : 1.0);
  const double phi = std::asin(-cy / (0.005 * std::cos(a)));
  EXPECT_GT(std::abs(phi), 1e-3);  // the soft-in-plane rotor's lateral force tilts it by a fraction of a degree
  EXPECT_LT(std::abs(phi), 0.05);
  EXPECT_NEAR(r.thrust_coefficient,
              0.005 * std::cos(a) * std::cos(phi) + flight::drag_coefficient(propulsive(0.3), a) * std::sin(a), 1e-9);
  EXPECT_LT(std::abs(r.hub.mean(3)), 1e-8 * r.moment_scale);
  EXPECT_LT(std::abs(r.hub.mean(4)), 1e-8 * r.moment_scale);
  // a forward flight trim of the literature's sense: forward shaft tilt, forward cyclic (theta_1s < 0)
  EXPECT_GT(r.controls.shaft_angle, 0.0);
  EXPECT_LT(r.controls.cyclic_sin, 0.0);
  EXPECT_LE(r.iterations, 8);  // Newton with exact blade Jacobian: quadratic convergence
}

// The harmonic-balance residual's Jacobian and the mean hub loads' gradient against central
// differences (1e-6 relative: the differences' truncation and round-off).
TEST(ForwardFlight, HarmonicBalanceJacobianMatchesCentralDifferences) {
  beam::StructuralCase c = soft_inplane_blade();
  c.blade.elements = 4;
  const beam::BladeModel model(c);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.dofs());
  flight::ModalBlade blade(model, flight::build_modal_basis(model, q0, {4, 0, 0.01}));
  const flight::ModalBasis& basis = blade.basis();
  const flight::HarmonicBalance hb(basis.size(), 3, 16, 4);
  // modal amplitudes of a few cm; the axial dofs' of a tenth of a millimetre
  Eigen::VectorXd Y = Eigen::VectorXd::Random(hb.size()) * 0.05;
  for (int h = 0; h < 7; ++h) Y.segment(h * basis.size() + basis.mode_count, basis.size() - basis.mode_count) *= 2e-3;
  const flight::Controls u{8 * kDeg, 1 * kDeg, -4 * kDeg, 0.05, 0.04};
  const flight::HarmonicBalanceEvaluation ev = hb.evaluate(blade, u, 0.35, Y, true);
  const double h = 1e-6;
  for (int j = 0; j < hb.size(); j += 3) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(hb.size());
    e(j) = h;
    const auto p = hb.evaluate(blade, u, 0.35, Y + e, false), m = hb.evaluate(blade, u, 0.35, Y - e, false);
    const Eigen::VectorXd fd = (p.residual - m.residual) / (2 * h);
    EXPECT_LT((ev.d_residual.col(j) - fd).cwiseAbs().maxCoeff(), 1e-6 * ev.d_residual.cwiseAbs().maxCoeff()) << j;
    const flight::Load6 fl = (p.mean_hub - m.mean_hub) / (2 * h);
    EXPECT_LT((ev.d_mean_hub.col(j) - fl).cwiseAbs().maxCoeff(), 1e-6 * ev.d_mean_hub.cwiseAbs().maxCoeff()) << j;
  }
}

// A stiff untwisted blade on a central flap hinge (nu = 1.05) trimmed in the wind tunnel (shaft
// 3 deg, C_T / sigma = 0.06, zero first-harmonic flapping, so that the tip-path plane is the shaft
// plane as the formula assumes) at mu = 0.1-0.3: C_T / sigma against
// (a/2)[(theta_0/3)(1 + 3/2 mu^2) + (mu/2) theta_1s - lambda/2] at the trimmed theta_0, theta_1s and
// lambda (closed_form.md; the lateral cyclic does not enter it). Tolerance 2 % (the target).
// Reverse flow is `none`: the classical formula continues the attached-flow lift into the reverse
// region (with the pointwise rule the thrust falls short by a share of order lambda mu^2).
// What is left is the formula's linearization: the model keeps the exact angles and turns the
// lift normal to the relative wind (a factor U_T / U_R, small only where U_T ~ U_P), which costs
// 0.7 % at mu = 0.1 and 1.6 % at mu = 0.3 here, and grows with thrust and mu (2.3 % at
// C_T / sigma = 0.08, mu = 0.3; 4.9 % at mu = 0.4). A numerical integration of the same
// nonlinear strip theory over the disk reproduces the model's thrust (docs/theory-forward-flight.md).
TEST(ForwardFlight, TrimmedThrustOfAStiffHingedBladeIsTheBladeElementThrust) {
  beam::EngineeringProperties ep;
  ep.mass = 30.0, ep.EA = 1e11, ep.GJ = 1e9, ep.EI_flap = 1e10, ep.EI_lag = 1e10, ep.k_m1 = 0.02, ep.k_m2 = 0.02;
  beam::StructuralCase c = test::uniform_blade(beam::from_engineering(ep), 0.0, 5.0, 6, 300);
  const double Om = c.rotor.omega(), Ib = 30.0 * 125.0 / 3.0, nu = 1.05;
  c.blade.root.flap_hinge = beam::HingeInput{(nu * nu - 1.0) * Ib * Om * Om, 0.0};
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.15;
  c.aero.air_density = 6.0 * Ib / (c.aero.airfoil.lift_slope * 0.3 * std::pow(5.0, 4));
  c.aero.reverse_flow = aero::ReverseFlow::none;
  for (double mu : {0.1, 0.2, 0.3}) {
    flight::FlightCondition fc;
    fc.advance_ratio = mu;
    fc.trim = flight::TrimKind::wind_tunnel;
    fc.shaft_angle = 3.0 * kDeg;
    fc.ct_over_sigma = 0.06;
    const flight::ForwardFlightResult r = flight::solve_forward_flight(c, fc, small_basis(3, 4));
    const flight::Controls& u = r.controls;
    EXPECT_NEAR(r.ct_over_sigma, 0.06, 1e-9);
    EXPECT_NEAR(r.flap_1c, 0.0, 1e-9);
    EXPECT_NEAR(r.flap_1s, 0.0, 1e-9);
    const double be = flight::blade_element_ct_over_sigma(c.aero.airfoil.lift_slope, mu, u.collective, 0.0,
                                                           u.cyclic_sin, u.inflow);
    EXPECT_NEAR(r.ct_over_sigma, be, 0.02 * be) << "mu " << mu;
  }
}

// mu -> 0: the trimmed forward-flight solution is the hover equilibrium at the same thrust (the
// collective within 0.02 deg and the tip flap within 0.5 %: the modal truncation of the change
// from the reference state, the rigid-trim collective, to the trimmed one), with zero cyclic.
TEST(ForwardFlight, HoverLimitReproducesTheHoverEquilibrium) {
  const beam::StructuralCase c = soft_inplane_blade();
  const flight::ForwardFlightResult r = flight::solve_forward_flight(c, propulsive(0.0), small_basis(8, 3));
  hover::HoverOptions ho;
  ho.thrust_coefficient = 0.005;
  const hover::HoverResult h = hover::solve_hover(c, ho);
  EXPECT_NEAR(r.controls.collective / kDeg, h.collective_deg, 0.02);
  EXPECT_NEAR(r.controls.inflow, h.inflow, 1e-9);
  EXPECT_NEAR(r.controls.cyclic_cos, 0.0, 1e-10);
  EXPECT_NEAR(r.controls.cyclic_sin, 0.0, 1e-10);
  EXPECT_NEAR(r.tip.front().flap, h.equilibrium.tip.u3, 0.005 * h.equilibrium.tip.u3);
  EXPECT_NEAR(r.tip.front().lag, h.equilibrium.tip.u2, 0.005 * std::abs(h.equilibrium.tip.u2));
}

// A trim that the iteration limit does not allow is reported as not converged, never returned.
TEST(ForwardFlight, NonConvergenceIsReported) {
  flight::ForwardFlightOptions o = small_basis();
  o.max_iterations = 1;
  o.continuation = false;
  EXPECT_THROW(flight::solve_forward_flight(soft_inplane_blade(), propulsive(0.3), o), ConvergenceError);
}

// Robustness at high advance ratio: at mu = 0.5 the reverse-flow circle reaches half the radius
// on the retreating side. The trim is found (no stall is modelled, so the collective only grows)
// and met to the tolerance: the vertical balance with the roll angle, the moments about the c.g.
TEST(ForwardFlight, HighAdvanceRatioWithLargeReverseFlowIsTrimmed) {
  const flight::ForwardFlightResult r3 = flight::solve_forward_flight(soft_inplane_blade(), propulsive(0.3), small_basis());
  const flight::ForwardFlightResult r5 = flight::solve_forward_flight(soft_inplane_blade(), propulsive(0.5), small_basis());
  EXPECT_LE(r5.residual_history.back(), 1e-9);
  EXPECT_LE(r5.trim_residual_history.back(), 1e-9);
  const double a = r5.controls.shaft_angle, cy = r5.hub.mean(1) / (r5.hub.mean(2) / r5.thrust_coefficient);
  EXPECT_NEAR(r5.thrust_coefficient,
              std::sqrt(std::pow(0.005 * std::cos(a), 2) - cy * cy) + flight::drag_coefficient(propulsive(0.5), a) * std::sin(a),
              1e-9);
  EXPECT_LT(std::abs(r5.hub.mean(3)), 1e-8 * r5.moment_scale);
  EXPECT_LT(std::abs(r5.hub.mean(4)), 1e-8 * r5.moment_scale);
  // more drag to overcome: more forward tilt, more collective and forward cyclic than at mu = 0.3
  EXPECT_GT(r5.controls.shaft_angle, r3.controls.shaft_angle);
  EXPECT_GT(r5.controls.collective, r3.controls.collective);
  EXPECT_LT(r5.controls.cyclic_sin, r3.controls.cyclic_sin);
}
