// The harmonic balance against time marching of the same modal equations at the same controls
// (the independent verification, docs/theory-forward-flight.md §6): the periodic response that marching
// settles on and the one the balance solves for directly must agree: mean thrust within 0.1 %,
// the N_b/rev hub loads within 2 % of their amplitude, the tip response within 1 % of its range.
#include <gtest/gtest.h>

#include <cmath>

#include "../beam_support.hpp"
#include "rota/flight/forward_flight.hpp"
#include "rota/flight/time_marching.hpp"

using namespace rota;

namespace {

// The soft-in-plane hingeless baseline (examples/forward_flight/soft_inplane_baseline.yaml), 6
// elements, 2 % structural damping so that the marching's transient dies in a few tens of revs.
// Marching by the generalized-alpha method (second order) at 252 steps per rev: against the
// balance, the 4/rev hub loads agree to 0.5 % (the yawing moment to 1.6 %); at 168 steps to 2.5 %
// (the marching's own error, halving with the step; the balance is converged in its harmonics:
// 6 and 12 harmonics differ by 0.8 %).
beam::StructuralCase soft_inplane_blade() {
  beam::EngineeringProperties ep;
  ep.EA = 1e8, ep.GJ = 44809.3, ep.EI_flap = 74267.6, ep.EI_lag = 225086.0, ep.mass = 6.46, ep.k_m1 = 0.0,
  ep.k_m2 = 0.12275;
  beam::StructuralCase c = test::uniform_blade(beam::from_engineering(ep), 0.0, 4.91, 6, 425);
  c.rotor.blades = 4;
  const double R = 4.91, Ib = ep.mass * std::pow(R, 3) / 3.0;
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.5 * 0.07 * M_PI * R / 4.0;
  c.aero.air_density = 5.5 * Ib / (c.aero.airfoil.lift_slope * 2.0 * c.aero.airfoil.semichord * std::pow(R, 4));
  return c;
}

}  // namespace

TEST(HarmonicBalanceVsTimeMarching, SamePeriodicResponseAtTheTrimmedControls) {
  const beam::StructuralCase c = soft_inplane_blade();
  flight::FlightCondition fc;
  fc.advance_ratio = 0.3;
  flight::ForwardFlightOptions o;
  o.basis.modes = 5;  // and the axial dofs as coordinates (the default)
  o.basis.structural_damping = 0.02;
  o.harmonics = 10;
  const flight::ForwardFlightResult hb = flight::solve_forward_flight(c, fc, o);

  flight::TimeMarchingOptions to;
  to.harmonics = o.harmonics;
  to.load_samples = hb.azimuths;
  to.tolerance = 1e-7;
  to.scheme = flight::TimeScheme::newmark;  // implicit: the axial dofs' frequencies are 100s per rev
  to.steps_per_rev = 252;
  flight::ModalBlade blade = *hb.blade;
  const flight::TimeMarchingResult tm =
      flight::march_to_periodic(blade, hb.controls, fc.advance_ratio, Eigen::VectorXd::Zero(blade.modes()), to);
  const flight::HubLoads hub = flight::hub_loads(tm.root, 4, 8);

  // the trim's mean thrust (the trim variables are those of the balance; their equations are met
  // by the marched loads to this)
  EXPECT_NEAR(hub.mean(2), hb.hub.mean(2), 1e-3 * hb.hub.mean(2));
  const flight::Load6 a_hb = hb.hub.harmonic(4).amplitude(), a_tm = hub.harmonic(4).amplitude();
  for (int k = 0; k < 6; ++k) {
    const flight::Load6 d = hb.hub.harmonic(4).cosine - hub.harmonic(4).cosine;
    const flight::Load6 e = hb.hub.harmonic(4).sine - hub.harmonic(4).sine;
    EXPECT_LT(std::hypot(d(k), e(k)), 0.02 * a_tm(k)) << "4/rev hub load " << k << ": " << a_hb(k) << " vs " << a_tm(k);
  }
  // tip response against azimuth
  for (int field = 0; field < 3; ++field) {
    double lo = 1e300, hi = -1e300, err = 0.0;
    for (const flight::TipSample& t : hb.tip) {
      const beam::NodeDeflection d = blade.model().deflections(blade.physical(tm.response.value(t.psi))).back();
      const double v_hb = field == 0 ? t.lag : field == 1 ? t.flap : t.twist;
      const double v_tm = field == 0 ? d.u2 : field == 1 ? d.u3 : d.twist;
      lo = std::min(lo, v_tm), hi = std::max(hi, v_tm);
      err = std::max(err, std::abs(v_hb - v_tm));
    }
    EXPECT_LT(err, 0.01 * (hi - lo)) << "tip field " << field;
  }
  RecordProperty("revolutions", tm.revolutions);
}

// Shooting where the plain march cannot: the same blade without structural damping, 8 modes (the
// example examples/forward_flight/soft_inplane_baseline.yaml). Its 3L mode at 11.2/rev is damped
// by 7e-4 per rev (a multiplier of 0.995): marched, the transient stalls near 1e-5 after 200
// revolutions. Shooting from rest reaches 1e-9 in a few revolutions, each Newton step from the
// second on cutting the periodicity error a hundredfold (the Jacobian is the scheme's own
// revolution linearized: seen 1e-3 per step; a Jacobian of the exact flow instead of the
// generalized-alpha map stalls at 0.5 per step, the 3L phase error of the scheme being ~0.5 rad
// per revolution). The 4/rev hub loads agree with the balance's as in the test above.
TEST(HarmonicBalanceVsTimeMarching, ShootingReachesThePeriodicResponseOfALightlyDampedBlade) {
  beam::StructuralCase c = soft_inplane_blade();
  c.blade.elements = 10;
  flight::FlightCondition fc;
  fc.advance_ratio = 0.3;
  flight::ForwardFlightOptions o;
  o.basis.modes = 8;
  o.harmonics = 6;
  const flight::ForwardFlightResult hb = flight::solve_forward_flight(c, fc, o);

  flight::TimeMarchingOptions to;
  to.harmonics = o.harmonics;
  to.load_samples = hb.azimuths;
  to.tolerance = 1e-9;
  to.scheme = flight::TimeScheme::newmark;
  to.steps_per_rev = 252;
  ASSERT_EQ(to.solver, flight::PeriodicSolver::shooting);  // the default
  flight::ModalBlade blade = *hb.blade;
  const flight::TimeMarchingResult tm =
      flight::march_to_periodic(blade, hb.controls, fc.advance_ratio, Eigen::VectorXd::Zero(blade.modes()), to);
  std::printf("shooting: %d Newton steps, %d revolutions, periodicity by step:", tm.shooting_iterations,
              tm.revolutions);
  for (double e : tm.history) std::printf(" %.2e", e);
  std::printf("\n");
  EXPECT_LE(tm.periodicity_error, to.tolerance);
  EXPECT_LE(tm.revolutions, 8);
  ASSERT_GE(tm.history.size(), 3u);
  for (std::size_t k = 2; k < tm.history.size(); ++k) EXPECT_LT(tm.history[k], 1e-2 * tm.history[k - 1]) << k;
  const flight::HubLoads hub = flight::hub_loads(tm.root, 4, 8);
  const flight::Load6 a_tm = hub.harmonic(4).amplitude();
  for (int k = 0; k < 6; ++k) {
    const flight::Load6 d = hb.hub.harmonic(4).cosine - hub.harmonic(4).cosine;
    const flight::Load6 e = hb.hub.harmonic(4).sine - hub.harmonic(4).sine;
    EXPECT_LT(std::hypot(d(k), e(k)), 0.02 * a_tm(k)) << "4/rev hub load " << k;
  }
}
