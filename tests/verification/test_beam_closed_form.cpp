// Closed-form limits of the blade structural model (tests/data/closed_form.md):
// non-rotating uniform cantilever in flap, lag and torsion with the element convergence rate,
// rigid-blade hinge frequencies, the straight-blade limit of the swept tip, and rigid rotation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rota/beam/blade_element.hpp"
#include "rota/beam/blade_model.hpp"
#include "rota/structure/fan_diagram.hpp"
#include "rota/structure/free_vibration.hpp"

using namespace rota;
using namespace rota::beam;

namespace {

constexpr double kBetaL[4] = {1.8751040687, 4.6940911330, 7.8547574382, 10.9955407349};

// Uniform blade of unit length, mass and flap stiffness; rotary inertia and shear flexibility
// made negligible (radius of gyration 1e-4, shear stiffness 100 EA) so that the Euler-Bernoulli
// closed form applies; EI_lag = 4 separates the lag modes.
StructuralCase uniform_case(int elements, double rpm, double k_m = 1e-4) {
  EngineeringProperties p;
  p.EA = 1e6;
  p.EI_flap = 1.0;
  p.EI_lag = 4.0;
  p.GJ = 0.5;
  p.mass = 1.0;
  p.k_m1 = k_m;
  p.k_m2 = k_m;
  StructuralCase c;
  c.rotor.radius = 1.0;
  c.rotor.root_offset = 0.0;
  c.rotor.rpm = rpm;
  c.blade.elements = elements;
  c.blade.stations = {{0.0, from_engineering(p), "uniform"}};
  return c;
}

std::vector<double> omegas(const std::vector<structure::Mode>& modes, char family) {
  std::vector<double> w;
  for (const auto& m : modes)
    if (m.label.back() == family) w.push_back(2 * M_PI * m.frequency_hz);
  return w;
}

std::vector<structure::Mode> modes_of(const StructuralCase& c, int count) {
  structure::ModesOptions o;
  o.count = count;
  return structure::solve_modes(BladeModel(c), o).modes;
}

}  // namespace

// omega_n = (beta_n L)^2 sqrt(EI / m L^4). Tolerance 0.1 % (the target) with 20 elements; the
// measured error is about 1e-6 (the remaining rotary inertia and shear, ~1e-7, and the mesh).
TEST(BeamClosedForm, NonRotatingCantileverFlapAndLagWithinPointOnePercent) {
  const auto modes = modes_of(uniform_case(20, 0.0), 14);
  const auto flap = omegas(modes, 'F'), lag = omegas(modes, 'L');
  ASSERT_GE(flap.size(), 4u);
  ASSERT_GE(lag.size(), 4u);
  for (int n = 0; n < 4; ++n) {
    const double wf = kBetaL[n] * kBetaL[n], wl = wf * 2.0;  // sqrt(EI_lag / EI_flap) = 2
    EXPECT_NEAR(flap[n] / wf, 1.0, 1e-3) << "flap mode " << n + 1;
    EXPECT_NEAR(lag[n] / wl, 1.0, 1e-3) << "lag mode " << n + 1;
  }
}

// omega_n = (2n - 1) pi / (2L) sqrt(GJ / I_p), I_p = m (k_m1^2 + k_m2^2).
TEST(BeamClosedForm, NonRotatingCantileverTorsionWithinPointOnePercent) {
  const double k = 0.05;
  const auto modes = modes_of(uniform_case(20, 0.0, k), 20);
  const auto tors = omegas(modes, 'T');
  ASSERT_GE(tors.size(), 2u);
  const double Ip = 2 * k * k;
  for (int n = 0; n < 2; ++n) EXPECT_NEAR(tors[n] / ((2 * n + 1) * M_PI / 2 * std::sqrt(0.5 / Ip)), 1.0, 1e-3);
}

// Hermite cubic bending and quadratic torsion elements: frequency error O(h^4). The 4th flap
// mode's error must fall at least as h^3.5 between 16 and 32 elements (asymptotic range; the
// rates 2.7 -> 3.9 -> 4.0 from 4 elements up are tabulated in docs/theory-beam.md).
TEST(BeamClosedForm, ElementConvergenceRateIsFourthOrder) {
  const double exact = kBetaL[3] * kBetaL[3];
  std::vector<double> err;
  for (int n : {4, 8, 16, 32}) err.push_back(std::abs(omegas(modes_of(uniform_case(n, 0.0), 10), 'F')[3] / exact - 1));
  for (int i = 0; i + 1 < int(err.size()); ++i) std::printf("4F error %.3e -> %.3e: rate %.2f\n", err[i], err[i + 1], std::log2(err[i] / err[i + 1]));
  EXPECT_GT(std::log2(err[2] / err[3]), 3.5) << "errors " << err[2] << " -> " << err[3];
  EXPECT_LT(err[3], err[2]);
}

// A stiff uniform blade on a flap (or lag) hinge at offset e with spring k: rigid-blade
// frequencies nu_flap^2 = 1 + 3e / (2(1-e)) + k / (I_b Omega^2), nu_lag^2 = 3e / (2(1-e)) + k /
// (I_b Omega^2), I_b = m (R - e)^3 / 3 (R = 1). The elastic blade is 1e4 times stiffer than the
// centrifugal stiffness, so the elastic correction is ~1e-4; tolerance 0.2 %.
TEST(BeamClosedForm, HingedRigidBladeFrequencies) {
  const double e = 0.1, rpm = 60.0, Om = 2 * M_PI;
  EngineeringProperties p;
  p.EA = 1e8;
  p.EI_flap = p.EI_lag = 1e4 * Om * Om;
  p.GJ = 1e4;
  p.mass = 1.0;
  p.k_m1 = p.k_m2 = 1e-3;
  const double Ib = std::pow(1 - e, 3) / 3, spring = 0.5 * Ib * Om * Om;
  for (bool flap : {true, false}) {
    StructuralCase c;
    c.rotor.radius = 1.0;
    c.rotor.root_offset = e;
    c.rotor.rpm = rpm;
    c.blade.elements = 6;
    c.blade.stations = {{e, from_engineering(p), "stiff"}};
    if (flap)
      c.blade.root.flap_hinge = HingeInput{spring, 0.0};
    else
      c.blade.root.lag_hinge = HingeInput{spring, 0.0};
    const auto modes = modes_of(c, 4);
    const double nu2 = (flap ? 1.0 : 0.0) + 1.5 * e / (1 - e) + 0.5;
    EXPECT_NEAR(modes[0].frequency_per_rev / std::sqrt(nu2), 1.0, 2e-3) << (flap ? "flap" : "lag");
    EXPECT_EQ(modes[0].label, flap ? "1F" : "1L");
  }
}

// A swept tip with zero sweep and anhedral is an ordinary element: the blade with a 1-element
// "tip" of length L/11 equals the straight blade of 11 elements to round-off (the junction map
// is the identity there), for the static equilibrium and the rotating frequencies.
TEST(BeamInvariance, ZeroSweepTipEqualsStraightBlade) {
  StructuralCase straight = uniform_case(11, 120.0, 0.02);
  straight.blade.pretwist = {{0.0, 5.0}, {1.0, -10.0}};
  straight.rotor.precone_deg = 2.0;
  straight.rotor.collective_deg = 6.0;
  straight.loads.tip_force = {0.0, 0.3, 1.0};
  StructuralCase tipped = straight;
  tipped.blade.elements = 10;
  tipped.blade.tip = {1.0 / 11.0, 0.0, 0.0, 1};
  const auto a = structure::solve_modes(BladeModel(straight), {8, true});
  const auto b = structure::solve_modes(BladeModel(tipped), {8, true});
  EXPECT_NEAR(a.equilibrium.tip.u3, b.equilibrium.tip.u3, 1e-12 * std::abs(a.equilibrium.tip.u3));
  EXPECT_NEAR(a.equilibrium.tip.twist, b.equilibrium.tip.twist, 1e-11 * std::abs(a.equilibrium.tip.twist) + 1e-14);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(a.modes[i].frequency_hz / b.modes[i].frequency_hz, 1.0, 1e-10);
}

// One long tip element and a refined tip converge to the same frequencies: at 30 deg sweep the
// 1-, 2-, 4- and 8-element tips differ from the 16-element tip by decreasing amounts (down to the
// equilibrium's accuracy), and the
// single tip element of the report is within 1 % for the first six modes.
TEST(BeamInvariance, RefinedSweptTipConverges) {
  auto freqs = [](int tip_elements) {
    StructuralCase c = uniform_case(10, 120.0, 0.02);
    c.blade.tip = {0.12, 30.0, 0.0, tip_elements};
    const auto modes = structure::solve_modes(BladeModel(c), {6, true}).modes;
    std::vector<double> f;
    for (const auto& m : modes) f.push_back(m.frequency_hz);
    return f;
  };
  const auto ref = freqs(16);
  double previous = 1e9;
  for (int n : {1, 2, 4, 8}) {
    const auto f = freqs(n);
    double worst = 0.0;
    for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(f[i] / ref[i] - 1));
    // decreasing until the differences reach ~1e-7, the accuracy of the equilibrium the modes are
    // taken about (its residual is converged to 1e-9 of the load)
    EXPECT_LT(worst, n == 1 ? 1e-2 : std::max(previous, 1e-6)) << n << " tip elements";
    previous = worst;
  }
}

// A rigid rotation of an element changes no strain: its elastic forces vanish. Element with no
// pretwist, not rotating, its nodal values set to a finite rigid rotation about an arbitrary axis.
TEST(BeamInvariance, RigidRotationProducesNoElasticForce) {
  StructuralCase c = uniform_case(1, 0.0, 0.02);
  const BladeModel model(c);
  const BladeModel::Element& el = model.elements().front();
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.4, axis).toRotationMatrix();
  // deformed triad rows e'_i = Q e_i; Euler angles zeta -> eta -> x as in the model
  const Eigen::Matrix3d Tde = Q.transpose();  // rows are Q e_i in element components
  const double tz = std::atan2(Tde(0, 1), Tde(0, 0)), te = -std::asin(Tde(0, 2));
  const double phi = std::atan2(Tde(1, 2), Tde(2, 2));
  (void)tz, (void)te;
  ElementVector q = ElementVector::Zero();
  const double l = el.length;
  for (int end = 0; end < 2; ++end) {
    const int b = end == 0 ? 0 : int(kNodeDofs) + int(kMidDofs);
    const Eigen::Vector3d X(end * l, 0, 0), u = Q * X - X;
    q(b + kU) = u.x();
    q(b + kUx) = Q(0, 0) - 1.0;
    q(b + kV) = u.y();
    q(b + kW) = u.z();
    q(b + kVx) = Q(1, 0) / 1.0;  // dv/dx = (Q e1)_y per unit undeformed length
    q(b + kWx) = Q(2, 0);
    q(b + kPhi) = phi;
  }
  q(int(kNodeDofs) + int(kMidPhi)) = phi;
  const ElementVector r = el.residual(q, ElementVector::Zero(), ElementVector::Zero(), {0, 0, 0}, 0.0);
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9 * 1e6 * l);  // relative to EA x unit strain
}

// The fan diagram follows each mode through a crossing by its shape: with EI_lag = 4 EI_flap the
// first flap frequency starts below the first lag one and, stiffened by rotation, overtakes it
// (omega_F^2 ~ 12.36 + 1.19 Omega^2, omega_L^2 ~ 49.4 + 0.19 Omega^2). The branch that starts as
// 1F must end on the flap mode of the last speed, not on the lower lag mode.
TEST(BeamFanDiagram, BranchesFollowTheModeShapesThroughACrossing) {
  const StructuralCase c = uniform_case(10, 0.0, 0.02);
  std::vector<double> rpm;
  for (double r = 0; r <= 90.0; r += 10.0) rpm.push_back(r);  // Omega up to 9.4 rad/s
  const structure::FanResult fan = structure::fan_diagram(c, rpm, 4);
  StructuralCase last = c;
  last.rotor.rpm = rpm.back();
  const auto modes = modes_of(last, 6);
  double f1F = 0, f1L = 0;
  for (const auto& m : modes) {
    if (m.label == "1F") f1F = m.frequency_hz;
    if (m.label == "1L") f1L = m.frequency_hz;
  }
  ASSERT_GT(f1F, f1L);  // crossed
  for (const auto& b : fan.branches) {
    if (b.label == "1F") {
      EXPECT_NEAR(b.frequency_hz.back() / f1F, 1.0, 1e-9);
    }
    if (b.label == "1L") {
      EXPECT_NEAR(b.frequency_hz.back() / f1L, 1.0, 1e-9);
    }
    EXPECT_GT(*std::min_element(b.mac.begin(), b.mac.end()), 0.9) << b.label;
    // untwisted, flap and lag do not couple: each branch keeps its character
    EXPECT_EQ(b.changed_from(), -1) << b.label;
    EXPECT_EQ(b.mode_label.back(), b.label);
  }
}

// With pretwist the flap and lag bending couple, and where their frequencies meet they veer
// instead of crossing: the branch followed from 1F (by shape, step by step through the mixed
// modes) ends on the lower, lag-like mode, and the fan says so: its mode labels change from 1F to
// 1L where the modes exchange character (and the other branch's from 1L to 1F), never back.
TEST(BeamFanDiagram, AVeeringIsReportedAsAChangeOfCharacter) {
  StructuralCase c = uniform_case(10, 0.0, 0.02);
  c.blade.pretwist = {{0.0, 0.0}, {1.0, -30.0}};
  std::vector<double> rpm;
  for (double r = 0; r <= 90.0; r += 5.0) rpm.push_back(r);
  const structure::FanResult fan = structure::fan_diagram(c, rpm, 4);
  const structure::FanBranch *flap = nullptr, *lag = nullptr;
  for (const auto& b : fan.branches) {
    if (b.label == "1F") flap = &b;
    if (b.label == "1L") lag = &b;
  }
  ASSERT_TRUE(flap && lag);
  EXPECT_EQ(flap->mode_label.back(), "1L");
  EXPECT_EQ(lag->mode_label.back(), "1F");
  const int k = flap->changed_from();
  ASSERT_GT(k, 0);
  EXPECT_EQ(lag->changed_from(), k);
  // the frequencies do not cross: the branch that started lower stays lower
  for (std::size_t i = 0; i < rpm.size(); ++i) EXPECT_LT(flap->frequency_hz[i], lag->frequency_hz[i]) << rpm[i];
}
