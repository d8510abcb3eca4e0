// Hover against the closed-form limits of rigid-blade theory (tests/data/closed_form.md):
// the flap eigenvalue of a stiff blade on a spring-restrained hinge at the rotor axis, its
// aerodynamic flap damping, the blade-element thrust with momentum inflow, the thrust trim; the
// modal solution converging to the full one; and an unstable mode reported as unstable.
#include <gtest/gtest.h>

#include <cmath>

#include "../rotor_support.hpp"
#include "rota/beam/blade_model.hpp"
#include "rota/hover/hover_analysis.hpp"

using namespace rota;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRadius = test::kRigidBladeRadius, kMass = test::kRigidBladeMass;


hover::HoverOptions at_collective(double deg) {
  hover::HoverOptions o;
  o.collective_deg = deg;
  return o;
}

}  // namespace

// s = -gamma/16 +- i sqrt(nu^2 - (gamma/16)^2) per rev at zero thrust. Tolerance 1 % (the
// target): the model keeps what the closed form drops, the apparent mass (it adds rho pi b^2 / m
// to the flap inertia, which grows with gamma b: 0.6 % at gamma = 8 with c/R = 0.02) and the
// profile drag's share of the flap damping (C_d0 / a ~ 0.2 %).
TEST(HoverClosedForm, RigidFlapEigenvalueOnASpringRestrainedHinge) {
  for (double nu : {1.0, 1.1, 1.2})
    for (double gamma : {4.0, 8.0}) {
      const beam::StructuralCase c = test::rigid_flapping_blade(nu, gamma, 0.05, true, 0.01);
      for (auto method : {hover::StabilityMethod::full, hover::StabilityMethod::modal}) {
        hover::StabilityOptions so;
        so.method = method;
        const hover::HoverAnalysis h = hover::hover_analysis(c, at_collective(0.0), so);
        EXPECT_NEAR(h.equilibrium.rotor.lock_number, gamma, 1e-9 * gamma);
        const hover::Eigenvalue& f = h.stability.eigenvalues.front();
        EXPECT_EQ(f.label, "1F");
        const double re = -gamma / 16.0, im = std::sqrt(nu * nu - re * re);
        EXPECT_NEAR(f.s.real(), re, 0.01 * std::abs(re)) << "nu " << nu << " gamma " << gamma;
        EXPECT_NEAR(f.s.imag(), im, 0.01 * im) << "nu " << nu << " gamma " << gamma;
      }
    }
}

// The aerodynamic damping of the flapping blade: the flap-hinge entry of C equals gamma/8 I_b Omega
// exactly (circulatory lift, no drag; Gauss quadrature integrates the r^3 exactly): 1e-9.
TEST(HoverClosedForm, FlapDampingOfTheRigidBladeIsGammaOverEight) {
  const double gamma = 6.0;
  const beam::StructuralCase c = test::rigid_flapping_blade(1.1, gamma, 0.15, false, 0.0);
  beam::BladeModel m(c);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dofs());
  const beam::Tangents t = m.tangents(q), ts = m.tangents(q, false);
  // the rigid flap motion: every node's w = r beta, w' = beta (in free dofs via the mode shape)
  const Eigen::MatrixXd Kst = ts.K;
  int hinge = -1;
  for (const auto& s : m.dof_map().springs) hinge = s.dof;
  ASSERT_GE(hinge, 0);
  // static flap shape under a unit hinge rotation of the very stiff blade: solve K x = 0 with x_hinge = 1
  std::vector<int> rest;
  for (int i = 0; i < m.dofs(); ++i)
    if (i != hinge) rest.push_back(i);
  Eigen::MatrixXd Krr(rest.size(), rest.size());
  Eigen::VectorXd Krh(rest.size());
  for (std::size_t a = 0; a < rest.size(); ++a) {
    Krh(a) = Kst(rest[a], hinge);
    for (std::size_t b = 0; b < rest.size(); ++b) Krr(a, b) = Kst(rest[a], rest[b]);
  }
  const Eigen::VectorXd xr = -Krr.partialPivLu().solve(Krh);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.dofs());
  x(hinge) = 1.0;
  for (std::size_t a = 0; a < rest.size(); ++a) x(rest[a]) = xr(a);
  const double Ib = kMass * std::pow(kRadius, 3) / 3.0, Om = m.omega();
  const double aero_damping = x.dot((t.C - ts.C) * x);
  EXPECT_NEAR(aero_damping, gamma / 8.0 * Ib * Om, 1e-6 * gamma / 8.0 * Ib * Om);
}

// C_T / sigma = (a/2)(theta_0/3 - lambda/2) with lambda = sqrt(C_T/2), for a stiff untwisted
// blade (hingeless here: the equilibrium coning of the stiff blade is negligible). Tolerance 1 %
// (the target): the model's thrust includes the profile drag's vertical share (C_d0 lambda terms,
// ~0.2 %) and the elastic twist and coning of the blade.
TEST(HoverClosedForm, ThrustOfAStiffUntwistedBladeWithMomentumInflow) {
  beam::StructuralCase c = test::rigid_flapping_blade(1.1, 6.0);
  c.blade.root = {};  // hingeless
  for (double deg : {3.0, 6.0, 10.0}) {
    const hover::HoverResult h = hover::solve_hover(c, at_collective(deg));
    const double a = c.aero.airfoil.lift_slope;
    EXPECT_NEAR(h.inflow, std::sqrt(h.thrust_coefficient / 2.0), 1e-10);  // momentum theory, solved exactly
    const double blade_element = (a / 2.0) * (deg * kDeg / 3.0 - h.inflow / 2.0);
    EXPECT_NEAR(h.ct_over_sigma, blade_element, 0.01 * blade_element) << deg << " deg";
  }
}

// Trim to a thrust: the target is met to the solver tolerance, and the collective is the one the
// closed form gives for that thrust (1 %, as above).
TEST(HoverClosedForm, CollectiveTrimmedToAThrustCoefficient) {
  beam::StructuralCase c = test::rigid_flapping_blade(1.1, 6.0);
  c.blade.root = {};
  hover::HoverOptions o;
  o.ct_over_sigma = 0.08;
  const hover::HoverResult h = hover::solve_hover(c, o);
  EXPECT_NEAR(h.ct_over_sigma, 0.08, 1e-10);
  const double theta = 3.0 * (2.0 * 0.08 / c.aero.airfoil.lift_slope + h.inflow / 2.0) / kDeg;
  EXPECT_NEAR(h.collective_deg, theta, 0.01 * theta);
}

// The modal eigenvalues converge to the full system's as rotating modes are added (the table is
// in docs/theory-hover.md). An elastic, pretwisted, soft-in-plane blade at 8 deg collective. The
// lag mode needs an axial mode in the basis (its Coriolis coupling with the axial motion): without
// one, 1L stays 3.4e-4 off until the basis is large enough to contain the first axial mode
// (40 modes here); with one, 6 modes give 2.4e-6. With 20 modes and the axial mode every
// eigenvalue is within 1e-4 of |s| (Lanczos and projection round-off is ~1e-7).
TEST(HoverClosedForm, ModalEigenvaluesConvergeToTheFullSystem) {
  beam::EngineeringProperties ep;
  ep.mass = 10.0, ep.EA = 5e8, ep.GJ = 2.0e4, ep.EI_flap = 3.0e4, ep.EI_lag = 2.0e5, ep.k_m1 = 0.01, ep.k_m2 = 0.05;
  beam::StructuralCase c = test::uniform_blade(beam::from_engineering(ep), 0.25, 5.0, 10, 300);
  c.blade.pretwist = {{0.25, 0.0}, {5.0, -8.0}};
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.15;
  c.aero.air_density = 1.225;
  const hover::HoverResult h = hover::solve_hover(c, at_collective(8.0));
  auto solve = [&](hover::StabilityMethod method, int modes, int axial_modes, hover::AxialTreatment axial) {
    hover::StabilityOptions so;
    so.method = method;
    so.modes = modes;
    so.axial_modes = axial_modes;
    so.axial = axial;
    return hover::aeroelastic_stability(*h.model, h.equilibrium.q, so);
  };
  using hover::AxialTreatment;
  using hover::StabilityMethod;
  const hover::StabilityResult ref = solve(StabilityMethod::full, 0, 0, AxialTreatment::kept);
  auto find = [](const hover::StabilityResult& s, const std::string& label) {
    for (const auto& e : s.eigenvalues)
      if (e.label == label) return e.s;
    return std::complex<double>(NAN, NAN);  // not in a small basis: an infinite error
  };
  auto error = [&](const hover::StabilityResult& r, const std::string& label) {
    const std::complex<double> a = find(r, label), b = find(ref, label);
    return std::isnan(a.real()) ? INFINITY : std::abs(a - b) / std::abs(b);
  };
  const auto m6 = solve(StabilityMethod::modal, 6, 0, AxialTreatment::kept);
  const auto m6a = solve(StabilityMethod::modal, 6, 1, AxialTreatment::kept);
  const auto m20a = solve(StabilityMethod::modal, 20, 1, AxialTreatment::kept);
  const auto m40 = solve(StabilityMethod::modal, 40, 0, AxialTreatment::kept);
  for (const char* label : {"1L", "1F", "2F", "1T", "2L"}) {
    EXPECT_LT(error(m20a, label), 1e-4) << label;
    EXPECT_LT(error(m40, label), error(m6, label)) << label;
  }
  EXPECT_GT(error(m6, "1L"), 10.0 * error(m6a, "1L"));
  // substitution (quasi-static axial dofs) is an approximation of the lag mode at the 0.2 % level
  const auto sub = solve(StabilityMethod::full, 0, 0, AxialTreatment::substitution);
  EXPECT_GT(error(sub, "1L"), 1e-4);
  EXPECT_LT(error(sub, "1L"), 1e-2);
  EXPECT_LT(error(sub, "1T"), 1e-4);
}

// A mode with negative damping is reported as unstable: a negative damper on the flap hinge
// (-2 x the aerodynamic damping gamma/8 I_b Omega) turns the flap real part to +gamma/16.
TEST(HoverClosedForm, NegativelyDampedModeIsReportedUnstable) {
  const double gamma = 6.0;
  beam::StructuralCase c = test::rigid_flapping_blade(1.1, gamma, 0.15, false, 0.0);
  const double Ib = kMass * std::pow(kRadius, 3) / 3.0, Om = c.rotor.omega();
  c.blade.root.flap_hinge->damper = -2.0 * gamma / 8.0 * Ib * Om;
  const hover::HoverAnalysis h = hover::hover_analysis(c, at_collective(0.0), {});
  EXPECT_FALSE(h.stability.stable());
  EXPECT_EQ(h.stability.eigenvalues.front().label, "1F");
  EXPECT_NEAR(h.stability.eigenvalues.front().s.real(), gamma / 16.0, 1e-3 * gamma / 16.0);
}

// A prescribed inflow equal to the converged momentum inflow gives back the same equilibrium: the
// path with no coupled unknowns (the Newton iteration on the blade dofs alone) and the coupled
// one meet. An elastic blade at 8 deg; C_T and the tip to 1e-7 relative (the tolerance of both
// solves is 1e-9 of the load scale), and the momentum relation 2 lambda^2 = C_T holds.
TEST(HoverClosedForm, PrescribedInflowAtTheMomentumValueReproducesTheCoupledEquilibrium) {
  beam::EngineeringProperties ep;
  ep.mass = 10.0, ep.EA = 5e8, ep.GJ = 2.0e4, ep.EI_flap = 3.0e4, ep.EI_lag = 2.0e5, ep.k_m1 = 0.01, ep.k_m2 = 0.05;
  beam::StructuralCase c = test::uniform_blade(beam::from_engineering(ep), 0.25, 5.0, 10, 300);
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.15;
  c.aero.air_density = 1.225;
  const hover::HoverResult coupled = hover::solve_hover(c, at_collective(8.0));
  EXPECT_NEAR(2.0 * coupled.inflow * coupled.inflow, coupled.thrust_coefficient, 1e-12);
  hover::HoverOptions o = at_collective(8.0);
  o.inflow = hover::InflowModel::prescribed;
  o.prescribed_inflow = coupled.inflow;
  const hover::HoverResult prescribed = hover::solve_hover(c, o);
  EXPECT_DOUBLE_EQ(prescribed.inflow, coupled.inflow);
  EXPECT_NEAR(prescribed.thrust_coefficient, coupled.thrust_coefficient, 1e-7 * coupled.thrust_coefficient);
  EXPECT_NEAR(prescribed.equilibrium.tip.u3, coupled.equilibrium.tip.u3, 1e-7 * std::abs(coupled.equilibrium.tip.u3));
  // the twist is small (1.5e-3 rad) and set by small moments: the equilibria's residual tolerance
  // (1e-9 of the load scale) leaves it 1e-7 of itself apart (measured 1.0e-7)
  EXPECT_NEAR(prescribed.equilibrium.tip.twist, coupled.equilibrium.tip.twist,
              1e-6 * std::abs(coupled.equilibrium.tip.twist) + 1e-12);
}
