// Floquet stability in forward flight (docs/theory-forward-flight.md §8) against what is known exactly: at mu = 0 the
// system has constant coefficients and the exponents are the modal eigenvalues; the Liouville
// identity (sum of the exponents = period average of trace A, tests/data/closed_form.md) for an
// elastic blade at mu = 0.3; the rigid flapping blade's real part -gamma/16 at any advance ratio;
// the RK4 monodromy converging at fourth order in the steps per revolution.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

#include "../rotor_support.hpp"
#include "rota/core/error.hpp"
#include "rota/flight/floquet.hpp"
#include "rota/numerics/dense_eigen.hpp"
#include "rota/structure/static_equilibrium.hpp"

using namespace rota;

namespace {

constexpr double kDeg = M_PI / 180.0;

flight::Controls forward_flight_controls() {
  flight::Controls u;
  u.collective = 8.0 * kDeg, u.cyclic_cos = 1.5 * kDeg, u.cyclic_sin = -4.0 * kDeg;
  u.shaft_angle = -3.0 * kDeg, u.inflow = 0.03;
  return u;
}

// The first-order matrix of the modal system at one azimuth, from its K, C, M.
Eigen::MatrixXd first_order(flight::ModalBlade& b, const flight::Controls& u, double mu, double psi,
                            const flight::FourierSeries& y) {
  const flight::ModalEvaluation ev = b.evaluate(u, mu, psi, y.value(psi), y.rate(psi), y.acceleration(psi), true);
  const int m = b.modes();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  A.topRightCorner(m, m).setIdentity();
  A.bottomLeftCorner(m, m) = -ev.M.lu().solve(ev.K);
  A.bottomRightCorner(m, m) = -ev.M.lu().solve(ev.C);
  return A;
}

// mu = 0, a constant collective and a constant response (not an equilibrium): the elastic blade
// on 6 modes, linearized to a constant-coefficient system.
struct HoverLinearization {
  flight::ModalBlade blade = test::modes_only_blade(test::elastic_blade(), 6);
  flight::Controls u;
  flight::FourierSeries y{6, 2};
  HoverLinearization() {
    u.collective = 6.0 * kDeg, u.inflow = 0.04;
    y.coefficients.col(0) << 0.02, -0.01, 0.005, 0.001, -0.002, 0.0005;
  }
};

}  // namespace

// mu = 0, constant collective and a constant response (not an equilibrium: a linearization about
// any state is a constant-coefficient system in hover): A(psi) = A, for 6 elastic modes whose
// frequencies reach ~9 /rev (1T). Checks:
//  - RK4 on a constant A is its step polynomial: Phi = P(hA)^N, P(z) = 1 + z + z^2/2 + z^3/6 +
//    z^4/24, so every exponent must be (N / 2 pi) ln P(h lambda) of an eigenvalue lambda of A
//    (computed here from evaluate()'s K, C, M) to round-off: 1e-10 (the eigenvalues of the
//    12 x 12 Phi carry ~1e-14 |Phi|, amplified by N / 2 pi ~ 50). Everything but the integrator's
//    truncation is thus exact, and the difference from lambda is that truncation:
//    |s - lambda| <= |lambda| (h |lambda|)^4 / 100 (the leading term is 1/120; with h |lambda|
//    <= 0.2, 1.3e-5 |lambda| at the fastest mode, 1e-10 at the slowest; 1e-8 everywhere needs
//    4096 steps, 8192 evaluations, 14 s: not run here);
//  - the frequency ambiguity is resolved: Im s within that bound of Im lambda up to 9 /rev (a
//    wrong integer is an error of 1 /rev), shifts up to 8 needed;
//  - the averaged system is A itself, and the labels are those of the dominant basis coordinate,
//    each basis label once.
TEST(FloquetConstantCoefficients, HoverExponentsAreTheModalEigenvalues) {
  HoverLinearization h;
  flight::ModalBlade& blade = h.blade;
  const flight::Controls& u = h.u;
  const flight::FourierSeries& y = h.y;
  const Eigen::MatrixXd A = first_order(blade, u, 0.0, 0.0, y);
  const numerics::NonsymmetricEigen exact = numerics::nonsymmetric_eigen(A);

  for (int steps : {0}) {
    flight::FloquetOptions o;
    o.steps_per_rev = steps;
    const flight::FloquetResult r = flight::floquet_stability(blade, u, 0.0, y, o);
    const int N = r.steps_per_rev;
    const double h = 2.0 * M_PI / N;
    EXPECT_LT((r.averaged_system - A).cwiseAbs().maxCoeff(), 1e-12 * A.cwiseAbs().maxCoeff());
    ASSERT_EQ(r.exponents.size(), 6u);  // six complex pairs: every mode oscillates in hover
    for (const flight::FloquetExponent& e : r.exponents) {
      // the eigenvalue of A this exponent belongs to: the closest one
      std::complex<double> lambda = exact.values(0);
      for (int k = 0; k < exact.values.size(); ++k)
        if (std::abs(exact.values(k) - e.s) < std::abs(lambda - e.s)) lambda = exact.values(k);
      const std::complex<double> z = h * lambda;
      const std::complex<double> P = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
      const std::complex<double> rk4 = double(N) * std::log(P) / (2.0 * M_PI);
      // the RK4 exponent has the same frequency branch as lambda (h |lambda| << 1)
      EXPECT_NEAR(std::abs(e.s - rk4), 0.0, 1e-10) << e.label << " " << N;
      EXPECT_LT(std::abs(e.s - lambda), std::abs(lambda) * std::pow(h * std::abs(lambda), 4) / 100.0) << e.label;
      EXPECT_GE(e.s.imag(), 0.0);
      Eigen::Index dominant;
      e.vector.head(6).cwiseAbs().maxCoeff(&dominant);
      EXPECT_EQ(e.label, blade.basis().labels[dominant]);
    }
    std::vector<std::string> named, basis = blade.basis().labels;
    for (const flight::FloquetExponent& e : r.exponents) named.push_back(e.label);
    std::sort(named.begin(), named.end()), std::sort(basis.begin(), basis.end());
    EXPECT_EQ(named, basis);
    // the highest modes of the basis oscillate at several per rev: the shift was really needed
    int largest = 0;
    for (const auto& e : r.exponents) largest = std::max(largest, std::abs(e.shift));
    EXPECT_GE(largest, 3);
  }
}

// Liouville: prod Lambda = exp(int_0^2pi trace A), i.e. sum of the exponents = mean trace A.
// Elastic blade, 5 modes, mu = 0.3, cyclic pitch, about y = 0 (the identity holds about any
// periodic state). The mean trace is the trapezoidal rule on 2N samples (spectrally accurate), so
// the difference is RK4's: Re of (N / 2 pi) ln P(h lambda) - lambda, for a lightly damped mode
// ~ omega theta^5 / 144 with theta = h omega <= 0.2 (automatic steps): 1.4e-5 per rev at the
// fastest mode (6.4 /rev), the others far less. Held to 3e-5 absolute (the mean trace is ~ -1.1
// per rev, aerodynamic damping), and the defect must fall as h^5 (x 32 per halving; >= 16 asked).
TEST(FloquetIdentity, SumOfExponentsIsTheMeanTraceAtMu03) {
  const beam::StructuralCase c = test::elastic_blade();
  flight::ModalBlade blade = test::modes_only_blade(c, 5);
  const flight::Controls u = forward_flight_controls();
  const flight::FourierSeries y(5, 0);
  const flight::FloquetResult r = flight::floquet_stability(blade, u, 0.3, y);
  std::printf("steps %d  sum of exponents %.12f  mean trace %.12f  difference %.3e\n", r.steps_per_rev,
              r.exponent_sum, r.mean_trace, r.exponent_sum - r.mean_trace);
  EXPECT_LT(r.mean_trace, 0.0);
  EXPECT_NEAR(r.exponent_sum, r.mean_trace, 3e-5);
  flight::FloquetOptions coarse;
  coarse.steps_per_rev = r.steps_per_rev / 2;
  coarse.liouville = flight::LiouvilleCheck::report;  // the RK4 defect itself is studied
  const flight::FloquetResult rc = flight::floquet_stability(blade, u, 0.3, y, coarse);
  std::printf("steps %d: difference %.3e\n", rc.steps_per_rev, rc.exponent_sum - rc.mean_trace);
  EXPECT_GT(std::abs(rc.exponent_sum - rc.mean_trace), 16.0 * std::abs(r.exponent_sum - r.mean_trace));
  EXPECT_TRUE(r.stable());
  for (const auto& e : r.exponents) std::printf("  %-3s s = %+.6f %+.6fi  shift %d\n", e.label.c_str(), e.s.real(), e.s.imag(), e.shift);
}

// A step count too small for RK4 gives wrong exponents, and the Liouville identity shows it: the
// check refines the steps until it passes (the exponents then agree with the automatic rule's to
// the RK4 error), or refuses. Same blade as above: the automatic rule asks ~200 steps; 24 steps
// put h |s| = 1.7 on the fastest mode, 1 step makes RK4 unstable.
TEST(FloquetLiouvilleCheck, TooFewStepsAreRefinedOrRefused) {
  const beam::StructuralCase c = test::elastic_blade();
  flight::ModalBlade blade = test::modes_only_blade(c, 5);
  const flight::Controls u = forward_flight_controls();
  const flight::FourierSeries y(5, 0);
  const flight::FloquetResult automatic = flight::floquet_stability(blade, u, 0.3, y);
  EXPECT_TRUE(automatic.liouville_passed);
  EXPECT_EQ(automatic.requested_steps_per_rev, 0);
  EXPECT_LT(automatic.liouville_error, 1e-2 * automatic.liouville_tolerance);
  for (int steps : {24, 1}) {
    flight::FloquetOptions o;
    o.steps_per_rev = steps;
    o.liouville = flight::LiouvilleCheck::report;
    const flight::FloquetResult bad = flight::floquet_stability(blade, u, 0.3, y, o);
    std::printf("%4d steps: sum %.6f, mean trace %.6f, error %.2e, allowed %.2e\n", steps, bad.exponent_sum,
                bad.mean_trace, bad.liouville_error, bad.liouville_tolerance);
    EXPECT_FALSE(bad.liouville_passed) << steps;

    o.liouville = flight::LiouvilleCheck::refine;
    const flight::FloquetResult refined = flight::floquet_stability(blade, u, 0.3, y, o);
    EXPECT_TRUE(refined.liouville_passed);
    EXPECT_EQ(refined.requested_steps_per_rev, steps);
    EXPECT_GT(refined.steps_per_rev, steps);
    std::printf("  refined to %d steps: error %.2e\n", refined.steps_per_rev, refined.liouville_error);
    EXPECT_EQ(refined.steps_per_rev % steps, 0);
    ASSERT_EQ(refined.exponents.size(), automatic.exponents.size());
    // the coarsest passing grid: within the RK4 error of the automatic one, (h |s|)^4 / 120 of
    // |s| on the fastest mode at h |s| <= 1 (refined grid at least 1/8 of the automatic one)
    for (const flight::FloquetExponent& a : automatic.exponents) {
      const auto same = std::find_if(refined.exponents.begin(), refined.exponents.end(),
                                     [&](const flight::FloquetExponent& r) { return r.label == a.label; });
      ASSERT_NE(same, refined.exponents.end()) << a.label;
      EXPECT_LT(std::abs(same->s - a.s), 0.02 * std::abs(a.s) + 1e-3) << steps << " " << a.label;
    }
    EXPECT_EQ(refined.stable(), automatic.stable());

    o.liouville = flight::LiouvilleCheck::refuse;
    try {
      flight::floquet_stability(blade, u, 0.3, y, o);
      ADD_FAILURE() << steps << " steps: no error";
    } catch (const ConvergenceError& e) {
      EXPECT_NE(std::string(e.what()).find("Liouville check"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("solution.floquet_steps"), std::string::npos) << e.what();
    }
  }
}

// The rigid flapping blade, the flap mode alone: beta'' + (gamma/8)(1 + 4/3 mu sin psi) beta' + ...
// = 0 has the multiplier product exp(-2 pi gamma / 8), so a complex pair has Re s = -gamma/16 at
// every mu (closed_form.md). The model differs from the classical equation in three ways that
// the 2 % (target) tolerance covers, each quantified here:
//  - reverse flow: the model carries no lift where U_eta < 0 (r < -mu sin psi on the retreating
//    side), where the classical linear lift, extended there, is a NEGATIVE damping. Without it
//    the mean damping coefficient is (gamma/8)(1 + mu^4/16) (the integral of
//    (gamma/2) r^2 (r + mu sin psi) over the forward-flow span r > max(0, -mu sin psi)), so
//    Re s = -(gamma/16)(1 + mu^4/16): -0.81 % at mu = 0.6, 0.16 % at 0.4, 0.01 % at 0.2;
//  - apparent mass (M = 1 + 0.6 % at gamma = 8 here) lowers |Re s| by its share;
//  - profile drag adds damping (C_d0 / a ~ 0.2 % in hover, growing slowly with mu).
// The last two are the hover offset (-0.18 % at gamma 4, -0.51 % at 8). So two checks: Re s
// within 2 % of -gamma/16, and Re s / (-(gamma/16)(1 + mu^4/16)) equal to its hover value to
// 3e-4 (the drag's growth with mu: 1.2e-4 at mu = 0.6). And the RK4 check Re s = mean_trace / 2
// (Liouville for one mode) to 2 |s| (h |s|)^4 / 120 (2e-6 at the 64 steps the rule takes).
// At nu = 1.2, gamma = 8 the flap frequency falls with mu from 1.09 /rev and locks in at 1 /rev
// between mu = 0.4 and 0.5 (real multipliers: the classical equation does the same, at
// mu ~ 0.45; the periodic stiffness (gamma/8)(4/3 mu cos psi + mu^2 sin 2 psi) drives it):
// there the two real exponents have Im = 1 and their MEAN real part obeys the same checks.
TEST(FloquetClosedForm, RigidFlapRealPartIsMinusGammaOver16InForwardFlight) {
  for (double nu : {1.0, 1.2})
    for (double gamma : {4.0, 8.0}) {
      const beam::StructuralCase c = test::rigid_flapping_blade(nu, gamma, 0.05);
      flight::ModalBlade blade = test::modes_only_blade(c, 1);
      ASSERT_EQ(blade.basis().labels.front(), "1F");
      double hover_ratio = NAN;
      for (double mu : {0.0, 0.2, 0.4, 0.6}) {
        const flight::FloquetResult r = flight::floquet_stability(blade, {}, mu, flight::FourierSeries(1, 0));
        ASSERT_GE(r.exponents.size(), 1u);
        ASSERT_LE(r.exponents.size(), 2u);
        double re = r.exponents.front().s.real();
        if (r.exponents.size() == 2) {
          re = 0.5 * (r.exponents[0].s.real() + r.exponents[1].s.real());
          EXPECT_TRUE(nu == 1.2 && gamma == 8.0 && mu > 0.4) << "lock-in where not expected: nu " << nu << " gamma "
                                                              << gamma << " mu " << mu;
          for (const auto& e : r.exponents) EXPECT_NEAR(e.s.imag(), 1.0, 1e-12);
        }
        const flight::FloquetExponent& e = r.exponents.front();
        const double classical = -gamma / 16.0, forward_flow = classical * (1.0 + std::pow(mu, 4) / 16.0);
        if (mu == 0.0) hover_ratio = re / forward_flow;
        std::printf("nu %.1f gamma %.0f mu %.1f: Re s %.6f  -gamma/16 %.6f (%+.3f %%)  reverse-flow formula %.6f "
                    "(%+.3f %%)  Im s %.5f%s\n",
                    nu, gamma, mu, re, classical, 100.0 * (re / classical - 1.0), forward_flow,
                    100.0 * (re / forward_flow - 1.0), e.s.imag(), r.exponents.size() == 2 ? " (real pair)" : "");
        EXPECT_EQ(e.label, "1F");
        EXPECT_NEAR(re, classical, 0.02 * std::abs(classical)) << "nu " << nu << " gamma " << gamma << " mu " << mu;
        EXPECT_NEAR(re / forward_flow, hover_ratio, 3e-4) << "nu " << nu << " gamma " << gamma << " mu " << mu;
        const double h = 2.0 * M_PI / r.steps_per_rev, rk4 = 2.0 * std::abs(e.s) * std::pow(h * std::abs(e.s), 4) / 120.0;
        EXPECT_NEAR(re, 0.5 * r.mean_trace, rk4);
        if (mu == 0.0) {
          EXPECT_NEAR(e.s.imag(), std::sqrt(nu * nu - classical * classical), 0.01 * nu);
        }
      }
    }
}

// The monodromy converges at fourth order in the RK4 steps: the 5-mode elastic blade at mu = 0.3
// about a small 1/rev response, the error of Phi and of the exponents against 1024 steps. Then
// the sampled coefficients (coefficient_samples S: the blade linearized at S azimuths, A
// interpolated in between) against the direct reference at the same 1024 steps: spectral in S
// but for the reverse-flow kink. Both tables are printed (and in the report).
TEST(FloquetConvergence, MonodromyConvergesWithStepsPerRev) {
  const beam::StructuralCase c = test::elastic_blade();
  flight::ModalBlade blade = test::modes_only_blade(c, 5);
  const flight::Controls u = forward_flight_controls();
  flight::FourierSeries y(5, 1);
  y.coefficients(0, 0) = 0.02, y.coefficients(0, 1) = 0.004, y.coefficients(1, 2) = -0.003;
  auto run = [&](int steps, int samples) {
    flight::FloquetOptions o;
    o.steps_per_rev = steps;
    o.coefficient_samples = samples;
    o.liouville = flight::LiouvilleCheck::report;  // a convergence study of the monodromy itself
    return flight::floquet_stability(blade, u, 0.3, y, o);
  };
  auto exponent_error = [](const flight::FloquetResult& a, const flight::FloquetResult& b) {
    double ds = 0.0;
    for (std::size_t i = 0; i < a.exponents.size(); ++i) ds = std::max(ds, std::abs(a.exponents[i].s - b.exponents[i].s));
    return ds;
  };
  const flight::FloquetResult ref = run(1024, 0);
  std::printf("automatic steps per rev: %d\n", flight::automatic_steps_per_rev(first_order(blade, u, 0.3, 0.0, y)));
  std::printf("%6s %12s %12s %8s\n", "steps", "|dPhi|/|Phi|", "max|ds|", "ratio");
  double previous = NAN;
  std::vector<double> errors;
  for (int steps : {32, 64, 128, 256, 512}) {
    const flight::FloquetResult r = run(steps, 0);
    const double e = (r.monodromy - ref.monodromy).norm() / ref.monodromy.norm();
    std::printf("%6d %12.3e %12.3e %8.2f\n", steps, e, exponent_error(r, ref), previous / e);
    errors.push_back(e);
    previous = e;
  }
  // from 64 steps on, each halving of h cuts the error by ~16 (12 allows for the higher terms);
  // at 512 the error is 16/15 of the 512-step truncation, (2 pi 6.4)(h 6.4)^4 / 120 ~ 1.3e-5
  for (std::size_t i = 2; i < errors.size(); ++i) EXPECT_GT(errors[i - 1] / errors[i], 12.0) << i;
  EXPECT_LT(errors.back(), 3e-5);
  std::printf("%8s %12s %12s\n", "samples", "|dPhi|/|Phi|", "max|ds|");
  for (int S : {12, 24, 36, 48, 72}) {
    const flight::FloquetResult r = run(1024, S);
    std::printf("%8d %12.3e %12.3e\n", S, (r.monodromy - ref.monodromy).norm() / ref.monodromy.norm(),
                exponent_error(r, ref));
  }
}

// Non-finite input never returns exponents.
TEST(FloquetErrors, NonFiniteResponseThrows) {
  flight::ModalBlade blade = test::modes_only_blade(test::rigid_flapping_blade(1.1, 6.0, 0.05), 1);
  flight::FourierSeries y(1, 0);
  y.coefficients(0, 0) = NAN;
  EXPECT_THROW(flight::floquet_stability(blade, {}, 0.3, y), ConvergenceError);
  EXPECT_THROW(flight::floquet_stability(blade, {}, 0.3, flight::FourierSeries(2, 0)), std::invalid_argument);
}

// The commutator-free Magnus integrator (FloquetOptions::integrator) against what is known:
//  - on a constant A (mu = 0, as in the first test) it is exact: every exponent is an eigenvalue
//    of A to the round-off of the 12 x 12 eigenproblems and exponentials (1e-9 |lambda|), at 64
//    steps per rev, where RK4 would carry (h |lambda|)^4 / 120 ~ 1e-3 on the 9 /rev mode;
//  - at mu = 0.3 (periodic A) its exponents converge at fourth order in the steps (error x 16 per
//    halving, 12 asked; against itself at 512 steps), agree with RK4 at 1024 steps (the same
//    sampled A, so only the integrators differ) within RK4's own error, and its automatic steps
//    are within 1e-8 per rev of the converged value;
//  - its step check (halving) is recorded: step_change below what it allows.
TEST(FloquetMagnus, ExactOnConstantCoefficientsAndFourthOrderInForwardFlight) {
  const beam::StructuralCase c = test::elastic_blade();
  {
    HoverLinearization h;
    flight::ModalBlade& blade = h.blade;
    const flight::Controls& u = h.u;
    const flight::FourierSeries& y = h.y;
    const numerics::NonsymmetricEigen exact = numerics::nonsymmetric_eigen(first_order(blade, u, 0.0, 0.0, y));
    flight::FloquetOptions o;
    o.integrator = flight::MonodromyIntegrator::magnus;
    o.steps_per_rev = 64;
    const flight::FloquetResult r = flight::floquet_stability(blade, u, 0.0, y, o);
    EXPECT_EQ(r.integrator, "magnus");
    ASSERT_EQ(r.exponents.size(), 6u);
    for (const flight::FloquetExponent& e : r.exponents) {
      double d = std::numeric_limits<double>::infinity();
      for (int k = 0; k < exact.values.size(); ++k) d = std::min(d, std::abs(exact.values(k) - e.s));
      EXPECT_LT(d, 1e-9 * std::abs(e.s)) << e.label;
    }
  }
  flight::ModalBlade blade = test::modes_only_blade(c, 5);
  const flight::Controls u = forward_flight_controls();
  flight::FourierSeries y(5, 1);
  y.coefficients(0, 0) = 0.02, y.coefficients(0, 1) = 0.004, y.coefficients(1, 2) = -0.003;
  auto run = [&](flight::MonodromyIntegrator integrator, int steps) {
    flight::FloquetOptions o;
    o.integrator = integrator;
    o.steps_per_rev = steps;
    o.coefficient_samples = 24;
    o.liouville = flight::LiouvilleCheck::report;
    return flight::floquet_stability(blade, u, 0.3, y, o);
  };
  auto error = [](const flight::FloquetResult& a, const flight::FloquetResult& b) {
    double ds = 0.0;
    for (const auto& e : a.exponents) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& f : b.exponents) d = std::min(d, std::abs(e.s - f.s));
      ds = std::max(ds, d);
    }
    return ds;
  };
  const flight::FloquetResult rk4 = run(flight::MonodromyIntegrator::rk4, 1024);
  const flight::FloquetResult ref = run(flight::MonodromyIntegrator::magnus, 512);
  std::vector<double> errors;
  for (int steps : {4, 8, 16}) {
    errors.push_back(error(run(flight::MonodromyIntegrator::magnus, steps), ref));
    std::printf("Magnus %3d steps: max |ds| %.3e against Magnus at 512\n", steps, errors.back());
  }
  for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_GT(errors[i - 1] / errors[i], 12.0) << i;
  // RK4 at 1024 steps carries ~1.3e-7 on the fastest mode (6.4 /rev; FloquetConvergence above)
  std::printf("RK4 at 1024 against Magnus at 512: %.3e\n", error(rk4, ref));
  EXPECT_LT(error(rk4, ref), 5e-7);
  flight::FloquetOptions automatic;
  automatic.integrator = flight::MonodromyIntegrator::magnus;
  automatic.coefficient_samples = 24;
  const flight::FloquetResult m = flight::floquet_stability(blade, u, 0.3, y, automatic);
  EXPECT_EQ(m.steps_per_rev, flight::kMagnusMinSteps);
  EXPECT_LT(error(m, ref), 1e-8);
  EXPECT_TRUE(m.liouville_passed);
  EXPECT_LE(m.step_change, flight::kMagnusStepRelative * 0.5 + flight::kMagnusStepAbsolute);
}
