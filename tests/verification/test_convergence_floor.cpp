// Convergence decisions that know the round-off floor (src/rota/numerics/convergence.hpp): the
// decision itself; the same problem in units scaled by 1e6 converges the same way (the floor and
// the tolerance are relative to the problem's own scale); a tolerance below the floor is met at
// the floor and said so; a case that does not converge still throws, with a short summary.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "../beam_support.hpp"
#include "rota/core/error.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/hover/hover_equilibrium.hpp"
#include "rota/numerics/convergence.hpp"
#include "rota/structure/static_equilibrium.hpp"

using namespace rota;
using numerics::Convergence;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// A preconed, pretwisted blade with a swept tip under a tip load (flap and lag deflections of a
// few % R: geometrically nonlinear), every stiffness, mass, load and the air density times `scale`:
// the same problem in other units (deflections and frequencies unchanged).
beam::StructuralCase scaled_blade(double scale, bool aero) {
  beam::StructuralCase c = test::swept_test_blade(2.0);
  beam::EngineeringProperties ep;
  ep.EA = 2e7 * scale, ep.GJ = 4e3 * scale, ep.EI_flap = 3e3 * scale, ep.EI_lag = 9e4 * scale;
  ep.mass = 2.0 * scale, ep.k_m1 = 0.01, ep.k_m2 = 0.03;
  c.blade.stations = {{0.15, beam::from_engineering(ep), "s"}};
  c.loads.tip_force = Eigen::Vector3d(0.0, 30.0, 60.0) * scale;
  if (aero) {
    c.loads.tip_force.setZero();
    c.aero.enabled = true;
    c.aero.airfoil.semichord = 0.06;
    c.aero.air_density = 1.225 * scale;
  }
  return c;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// The soft-in-plane hingeless blade of the forward-flight tests (8 elements), scaled as above.
beam::StructuralCase scaled_soft_inplane(double scale) {
  beam::EngineeringProperties ep;
  ep.EA = 1e8 * scale, ep.GJ = 44809.3 * scale, ep.EI_flap = 74267.6 * scale, ep.EI_lag = 225086.0 * scale;
  ep.mass = 6.46 * scale, ep.k_m1 = 0.0, ep.k_m2 = 0.12275;
  beam::StructuralCase c = test::uniform_blade(beam::from_engineering(ep), 0.0, 4.91, 8, 425);
  c.rotor.blades = 4;
  const double R = 4.91, Ib = 6.46 * std::pow(R, 3) / 3.0;
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.5 * 0.07 * M_PI * R / 4.0;
  c.aero.airfoil.drag_coefficient = 0.01;
  c.aero.air_density = scale * 5.5 * Ib / (c.aero.airfoil.lift_slope * 2.0 * c.aero.airfoil.semichord * std::pow(R, 4));
  return c;
}

flight::FlightCondition propulsive(double mu) {
  flight::FlightCondition fc;
  fc.advance_ratio = mu;
  fc.helicopter.weight_coefficient = 0.005;
  fc.helicopter.flat_plate_area_ratio = 0.01;
  return fc;
}

flight::ForwardFlightOptions small_basis() {
  flight::ForwardFlightOptions o;
  o.basis.modes = 6;
  o.harmonics = 4;
  return o;
}

}  // namespace

// The decision: below the tolerance is converged at once; above it but within the floor band only
// once the residual stops falling (or the loop says it can fall no further); above both, never.
TEST(ConvergenceTest, AcceptsBelowTheToleranceOrAtTheFloorOnceStalled) {
  const double floor = numerics::roundoff_floor(1.0);
  EXPECT_DOUBLE_EQ(floor, numerics::kFloorSafety * kEps);
  {
    numerics::ConvergenceTest t;
    EXPECT_FALSE(t.check({1e-3, floor, 1e-9}, 0));
    EXPECT_TRUE(t.check({1e-10, floor, 1e-9}, 1));
    EXPECT_EQ(t.result().accepted_by, Convergence::AcceptedBy::tolerance);
    EXPECT_EQ(t.result().iterations, 1);
    EXPECT_DOUBLE_EQ(t.result().residual, 1e-10);
  }
  {
    numerics::ConvergenceTest t;  // a tolerance under the floor
    EXPECT_FALSE(t.check({1e-3, floor, 1e-18}, 0));
    EXPECT_FALSE(t.check({2.0 * floor, floor, 1e-18}, 1));  // fell a lot: may fall further
    EXPECT_TRUE(t.check({1.5 * floor, floor, 1e-18}, 2));   // stopped falling, within the band
    EXPECT_EQ(t.result().accepted_by, Convergence::AcceptedBy::floor);
    EXPECT_DOUBLE_EQ(t.result().floor, floor);
  }
  {
    numerics::ConvergenceTest t;  // the loop knows it stalled
    EXPECT_TRUE(t.check({3.0 * floor, floor, 1e-18}, 0, true));
    EXPECT_EQ(t.result().accepted_by, Convergence::AcceptedBy::floor);
  }
  {
    numerics::ConvergenceTest t;  // stalled well above the floor: not converged
    EXPECT_FALSE(t.check({1e-6, floor, 1e-9}, 0));
    EXPECT_FALSE(t.check({0.9e-6, floor, 1e-9}, 1, true));
    EXPECT_FALSE(t.at_floor());
    const std::string s = t.summary();
    EXPECT_NE(s.find("first 1.00e-06, best 9.00e-07, last 9.00e-07 after 1 iterations"), std::string::npos) << s;
  }
  {
    numerics::ConvergenceTest t;  // several parts: each within its tolerance or its floor
    EXPECT_FALSE(t.check(std::vector<numerics::ResidualPart>{{1e-10, floor, 1e-9}, {1e-3, 1e-16, 1e-12}}, 0));
    EXPECT_DOUBLE_EQ(t.result().residual, 1e-3);  // the governing part is reported
    EXPECT_TRUE(t.check(std::vector<numerics::ResidualPart>{{1e-10, floor, 1e-9}, {2e-16, 1e-16, 1e-18}}, 1, true));
    EXPECT_EQ(t.result().accepted_by, Convergence::AcceptedBy::floor);
    EXPECT_DOUBLE_EQ(t.result().tolerance, 1e-18);
  }
}

// The static equilibrium of the same blade in units scaled by 1e6: the same iterations, the same
// acceptance and the same deflections (to 1e-8), the residual relative to the force scale alike.
TEST(ConvergenceFloor, StaticEquilibriumInScaledUnitsConvergesTheSameWay) {
  const structure::StaticResult a = structure::solve_static(beam::BladeModel(scaled_blade(1.0, false)));
  const structure::StaticResult b = structure::solve_static(beam::BladeModel(scaled_blade(1e6, false)));
  EXPECT_GT(std::abs(a.tip.u3), 0.005);  // a nonlinear problem: a few Newton iterations
  EXPECT_GE(a.iterations, 3);
  EXPECT_EQ(a.convergence.accepted_by, b.convergence.accepted_by);
  EXPECT_NEAR(a.iterations, b.iterations, 1);
  EXPECT_EQ(a.convergence.iterations, a.iterations);
  EXPECT_LT(relative(b.tip.u3, a.tip.u3), 1e-8);
  EXPECT_LT(relative(b.tip.u2, a.tip.u2), 1e-8);
  EXPECT_LT(relative(b.tip.twist, a.tip.twist), 1e-8);
  EXPECT_NEAR(b.convergence.floor, a.convergence.floor, 0.01 * a.convergence.floor);
  EXPECT_LE(a.convergence.residual, a.convergence.tolerance);
  EXPECT_DOUBLE_EQ(a.convergence.tolerance, 1e-9);
}

// Hover trimmed to a thrust, same scaling (the air density with the mass: the Lock number and
// the coefficients unchanged).
TEST(ConvergenceFloor, HoverInScaledUnitsConvergesTheSameWay) {
  hover::HoverOptions o;
  o.ct_over_sigma = 0.06;
  const hover::HoverResult a = hover::solve_hover(scaled_blade(1.0, true), o);
  const hover::HoverResult b = hover::solve_hover(scaled_blade(1e6, true), o);
  EXPECT_EQ(a.convergence.accepted_by, b.convergence.accepted_by);
  EXPECT_NEAR(a.coupled_iterations, b.coupled_iterations, 1);
  EXPECT_LT(relative(b.collective_deg, a.collective_deg), 1e-8);
  EXPECT_LT(relative(b.inflow, a.inflow), 1e-8);
  EXPECT_LT(relative(b.equilibrium.tip.u3, a.equilibrium.tip.u3), 1e-8);
  EXPECT_NEAR(b.ct_over_sigma, 0.06, 1e-10);
}

// Forward flight (trim and response by harmonic balance), same scaling: the equations of
// mass-normalized modes scale with the square root of the mass, and their residual is relative to
// the forcing. (The axial dofs as coordinates of their own are unit vectors, whose equations scale
// with the mass itself: with them the scaled problem is another weighting of the same equations,
// so the basis here is the modes alone.)
TEST(ConvergenceFloor, ForwardFlightInScaledUnitsConvergesTheSameWay) {
  flight::ForwardFlightOptions o = small_basis();
  o.basis.axial_dofs = false;
  const flight::ForwardFlightResult a = flight::solve_forward_flight(scaled_soft_inplane(1.0), propulsive(0.3), o);
  const flight::ForwardFlightResult b = flight::solve_forward_flight(scaled_soft_inplane(1e6), propulsive(0.3), o);
  EXPECT_EQ(a.convergence.accepted_by, b.convergence.accepted_by);
  EXPECT_NEAR(a.iterations, b.iterations, 1);
  EXPECT_LT(relative(b.controls.collective, a.controls.collective), 1e-8);
  EXPECT_LT(relative(b.controls.cyclic_sin, a.controls.cyclic_sin), 1e-8);
  EXPECT_LT(relative(b.flap_1c, a.flap_1c), 1e-8);
  EXPECT_NEAR(b.convergence.floor, a.convergence.floor, 0.01 * a.convergence.floor);
}

// A tolerance no arithmetic can meet: the equilibrium is accepted at the floor and says so.
TEST(ConvergenceFloor, StaticToleranceBelowTheFloorIsMetAtTheFloor) {
  structure::StaticOptions o;
  o.tolerance = 1e-18;
  const structure::StaticResult r = structure::solve_static(beam::BladeModel(scaled_blade(1.0, false)), o);
  EXPECT_EQ(r.convergence.accepted_by, Convergence::AcceptedBy::floor);
  EXPECT_DOUBLE_EQ(r.convergence.tolerance, 1e-18);
  EXPECT_GT(r.convergence.floor, 1e-18);
  EXPECT_LE(r.convergence.residual, numerics::kFloorBand * r.convergence.floor);
  // the same solution as at the default tolerance
  const structure::StaticResult d = structure::solve_static(beam::BladeModel(scaled_blade(1.0, false)));
  EXPECT_LT(relative(r.tip.u3, d.tip.u3), 1e-8);
}

TEST(ConvergenceFloor, HoverToleranceBelowTheFloorIsMetAtTheFloor) {
  hover::HoverOptions o;
  o.collective_deg = 8.0;
  o.tolerance = 1e-18;
  const hover::HoverResult r = hover::solve_hover(scaled_blade(1.0, true), o);
  EXPECT_EQ(r.convergence.accepted_by, Convergence::AcceptedBy::floor);
  EXPECT_LE(r.convergence.residual, numerics::kFloorBand * r.convergence.floor);
}

// The forward-flight trim asked for 1e-18 (as the sensitivities' re-solves ask for 1e-12 on a
// processor whose floor is above it): met at the floor, not reported as a failure.
TEST(ConvergenceFloor, ForwardFlightToleranceBelowTheFloorIsMetAtTheFloor) {
  flight::ForwardFlightOptions o = small_basis();
  o.tolerance = 1e-18;
  o.continuation = false;
  const flight::ForwardFlightResult r = flight::solve_forward_flight(scaled_soft_inplane(1.0), propulsive(0.3), o);
  EXPECT_EQ(r.convergence.accepted_by, Convergence::AcceptedBy::floor);
  EXPECT_GT(r.convergence.floor, 1e-18);
  EXPECT_LE(r.convergence.residual, numerics::kFloorBand * r.convergence.floor);
  EXPECT_LT(r.iterations, o.max_iterations);
}

// A nonlinear equilibrium allowed one Newton iteration per load step and no load stepping does
// not converge: ConvergenceError with first, best and last residual, not the whole history.
TEST(ConvergenceFloor, NonConvergenceThrowsWithAShortSummary) {
  structure::StaticOptions o;
  o.max_iterations = 1;
  o.max_load_steps = 1;
  try {
    structure::solve_static(beam::BladeModel(scaled_blade(1.0, false)), o);
    FAIL() << "converged in one Newton iteration";
  } catch (const ConvergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("first "), std::string::npos) << m;
    EXPECT_NE(m.find("best "), std::string::npos) << m;
    EXPECT_NE(m.find("last "), std::string::npos) << m;
    EXPECT_NE(m.find("after 1 iterations"), std::string::npos) << m;
    EXPECT_NE(m.find("allow more Newton iterations"), std::string::npos) << m;
    EXPECT_LT(m.size(), 500u) << m;
  }
  flight::ForwardFlightOptions f = small_basis();
  f.max_iterations = 1;
  f.continuation = false;
  try {
    flight::solve_forward_flight(scaled_soft_inplane(1.0), propulsive(0.3), f);
    FAIL() << "trimmed in one Newton iteration";
  } catch (const ConvergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("best "), std::string::npos) << m;
    EXPECT_NE(m.find("after 1 iterations"), std::string::npos) << m;
  }
}
