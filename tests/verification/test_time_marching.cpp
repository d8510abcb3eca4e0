// Time marching of the nonlinear modal equations to the periodic response (an independent check of
// the harmonic balance): in hover it settles on the constant modal equilibrium; at mu = 0.3 the
// last revolution repeats, the fitted series satisfies the equations, the hub loads of the
// root-load samples hold only p N_b / rev; and the decay of the transient between revolutions is
// the Floquet monodromy of the periodic response it reaches (the two modules check each other).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../rotor_support.hpp"
#include "rota/core/error.hpp"
#include "rota/flight/floquet.hpp"
#include "rota/flight/time_marching.hpp"
#include "rota/structure/static_equilibrium.hpp"

using namespace rota;

namespace {

constexpr double kDeg = M_PI / 180.0;

double inf_norm(const Eigen::VectorXd& x) { return x.cwiseAbs().maxCoeff(); }

}  // namespace

// Hover (mu = 0), 8 deg collective, from y = 0: the response settles on the constant equilibrium.
// 4 modes with 5 % structural damping (the lightly damped lag mode would otherwise need hundreds
// of revolutions to decay to 1e-9). Checks: the modal equations vanish along the last revolution
// (|f| <= 1e-7 of the load |f(0)| at rest: the periodicity tolerance 1e-9 times the ~10-100
// amplification of a lightly damped transient between x and f), the harmonics vanish (1e-7 of
// the mean), and the mean is the modal equilibrium found by Newton on f(y, 0, 0) = 0 (1e-7).
TEST(TimeMarching, HoverReachesTheConstantModalEquilibrium) {
  flight::ModalBlade blade = test::modes_only_blade(test::elastic_blade(), 4, 0.05);
  flight::Controls u;
  u.collective = 8.0 * kDeg, u.inflow = 0.05;
  flight::TimeMarchingOptions o;
  o.tolerance = 1e-9;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  const flight::TimeMarchingResult r = flight::march_to_periodic(blade, u, 0.0, zero, o);
  std::printf("hover: %d revolutions, %d steps/rev, %d evaluations (%d with M), periodicity %.2e\n", r.revolutions,
              r.steps_per_rev, r.evaluations, r.mass_updates, r.periodicity_error);
  EXPECT_LE(r.periodicity_error, o.tolerance);

  const double load = inf_norm(blade.evaluate(u, 0.0, 0.0, zero, zero, zero, false).f);
  for (int i = 0; i < 12; ++i) {
    const double psi = 2.0 * M_PI * i / 12.0;
    const Eigen::VectorXd f =
        blade.evaluate(u, 0.0, psi, r.response.value(psi), r.response.rate(psi), r.response.acceleration(psi), false).f;
    EXPECT_LT(inf_norm(f), 1e-7 * load) << "psi " << psi;
  }
  const Eigen::VectorXd mean = r.response.coefficients.col(0);
  EXPECT_LT(r.response.coefficients.rightCols(r.response.coefficients.cols() - 1).cwiseAbs().maxCoeff(),
            1e-7 * inf_norm(mean));
  Eigen::VectorXd y = zero;  // Newton on the static modal equations
  for (int it = 0; it < 20; ++it) {
    const flight::ModalEvaluation ev = blade.evaluate(u, 0.0, 0.0, y, zero, zero, true);
    y -= ev.K.lu().solve(ev.f);
  }
  EXPECT_LT(inf_norm(mean - y), 1e-7 * inf_norm(y));
}

// mu = 0.3, trimmed-like controls held fixed, 5 modes, 5 % structural damping, from y = 0:
//  - the last revolution repeats to the tolerance;
//  - the series fitted to the last revolution satisfies the modal equations along it, better as
//    harmonics are added: the response holds harmonics up to the fastest mode and beyond (the
//    lift switched off in reverse flow is a kink along psi: a slowly decaying spectrum, 1e-4 at
//    the 10th harmonic here), and f weighs them by n^2 through y''. Printed, the residual must
//    fall by 10 from 10 to 40 harmonics and stay below 2e-3 of the load at 40 (then limited
//    by the RK4 and spectral-differentiation error of the samples);
//  - the root-load samples are those of the fitted response, to the same order;
//  - the hub loads of the 4 blades hold only the 4/rev, 8/rev harmonics: the others cancel to
//    round-off (1e-10 of the mean thrust), while the 4/rev is well above it.
TEST(TimeMarching, ForwardFlightResponseIsPeriodicWithNbPerRevHubLoads) {
  const beam::StructuralCase c = test::elastic_blade();
  flight::ModalBlade blade = test::modes_only_blade(c, 5, 0.05);
  flight::Controls u;
  u.collective = 8.0 * kDeg, u.cyclic_cos = 1.5 * kDeg, u.cyclic_sin = -4.0 * kDeg;
  u.shaft_angle = -3.0 * kDeg, u.inflow = 0.03;
  flight::TimeMarchingOptions o;
  o.harmonics = 10;
  o.load_samples = 24;
  const flight::TimeMarchingResult r = flight::march_to_periodic(blade, u, 0.3, Eigen::VectorXd::Zero(5), o);
  std::printf("mu 0.3: %d revolutions, %d steps/rev, %d evaluations (%d with M), periodicity %.2e\n", r.revolutions,
              r.steps_per_rev, r.evaluations, r.mass_updates, r.periodicity_error);
  EXPECT_LE(r.periodicity_error, o.tolerance);
  ASSERT_EQ(r.root.size(), 24u);
  ASSERT_EQ(int(r.samples.size()), r.steps_per_rev);

  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(5);
  const double load = inf_norm(blade.evaluate(u, 0.3, 0.0, zero, zero, zero, false).f);
  double root_scale = 0.0;
  for (const auto& L : r.root) root_scale = std::max(root_scale, L.cwiseAbs().maxCoeff());
  std::vector<double> residual;
  for (int harmonics : {10, 20, 40}) {
    const flight::FourierSeries y = flight::FourierSeries::fit(r.samples, harmonics);
    double f_max = 0.0, root_max = 0.0;
    for (int i = 0; i < 24; ++i) {
      const double psi = 2.0 * M_PI * i / 24.0;
      const flight::ModalEvaluation ev = blade.evaluate(u, 0.3, psi, y.value(psi), y.rate(psi), y.acceleration(psi), false);
      f_max = std::max(f_max, inf_norm(ev.f));
      root_max = std::max(root_max, (ev.root - r.root[i]).cwiseAbs().maxCoeff());
    }
    std::printf("  %2d harmonics: max |f| / load %.2e, max root-load difference / max root load %.2e\n", harmonics,
                f_max / load, root_max / root_scale);
    residual.push_back(f_max / load);
    if (harmonics == 40) {
      EXPECT_LT(root_max, 2e-5 * root_scale);
    }
  }
  EXPECT_LT(residual.back(), 0.1 * residual.front());
  EXPECT_LT(residual.back(), 2e-3);
  const flight::HubLoads hub = flight::hub_loads(r.root, 4, 11);
  const double thrust = std::abs(hub.mean(2));
  EXPECT_GT(thrust, 0.0);
  for (int n = 1; n <= 11; ++n) {
    const double a = hub.harmonic(n).amplitude().maxCoeff();
    if (n % 4 != 0) {
      EXPECT_LT(a, 1e-10 * thrust) << n << "/rev";
    }
  }
  EXPECT_GT(hub.harmonic(4).amplitude().maxCoeff(), 1e-6 * thrust);
  std::printf("mean Fz %.2f N, 4/rev |F| %.3e N\n", hub.mean(2), hub.harmonic(4).amplitude().head(3).maxCoeff());
}

// The two modules check each other: near the periodic response the revolution-to-revolution
// change d_r = x_{r+1} - x_r obeys d_{r+1} = Phi d_r with Phi the Floquet monodromy about that
// response (the rigid flapping blade at mu = 0.3 with collective and cyclic pitch: a mildly
// nonlinear 1-mode system; |Lambda| = exp(-2 pi gamma/16) = 0.21 per rev at gamma = 4). The same
// RK4 steps in both. Tolerance 1e-4 of |d_{r+1}| (seen: 1e-6 to 3e-5): the quadratic terms of the
// nonlinear map are ~|d_r| / |x| <= 1e-4 relative where checked, the Fourier fit of the response
// (12 harmonics) and the two RK4 discretizations (of the nonlinear and of the variational
// equation) differ at (h omega)^4 ~ 1e-6, and the smallest d lose digits to round-off.
// NB: with the modes alone as basis (axial_dofs = false) a flap rotation stretches the blade
// (the linear mode has no foreshortening) and EA = 1e11 turns beta ~ 0.05 into a huge spurious
// tension: the linearized flap frequency about this response is 4.07 /rev, not ~1.07. Both
// modules see the same equations, so the check stands; the physics wants the axial dofs.
TEST(TimeMarching, TransientDecaysByTheFloquetMonodromy) {
  flight::ModalBlade blade = test::modes_only_blade(test::rigid_flapping_blade(1.1, 4.0, 0.05), 1, 0.0);
  flight::Controls u;
  u.collective = 6.0 * kDeg, u.cyclic_cos = 1.0 * kDeg, u.cyclic_sin = -3.0 * kDeg, u.inflow = 0.02;
  flight::TimeMarchingOptions o;
  o.solver = flight::PeriodicSolver::march;  // the transient is what is checked
  o.steps_per_rev = 96;
  o.harmonics = 12;
  o.tolerance = 1e-11;
  const flight::TimeMarchingResult r = flight::march_to_periodic(blade, u, 0.3, Eigen::VectorXd::Zero(1), o);
  flight::FloquetOptions fo;
  fo.steps_per_rev = r.steps_per_rev;
  fo.liouville = flight::LiouvilleCheck::report;  // the same RK4 grid as the march, whatever the check
  const flight::FloquetResult f = flight::floquet_stability(blade, u, 0.3, r.response, fo);
  std::printf("flap: %d revolutions, Floquet s = %.6f%+.6fi, |Lambda| = %.5f\n", r.revolutions, f.exponents[0].s.real(),
              f.exponents[0].s.imag(), std::abs(f.exponents[0].multiplier));
  int checked = 0;
  const double x_size = inf_norm(r.starts.back());
  for (std::size_t k = 0; k + 2 < r.starts.size(); ++k) {
    const Eigen::VectorXd d0 = r.starts[k + 1] - r.starts[k], d1 = r.starts[k + 2] - r.starts[k + 1];
    if (inf_norm(d0) > 1e-4 * x_size || inf_norm(d1) < 1e-9 * x_size) continue;  // linear, above round-off
    const double e = inf_norm(d1 - f.monodromy * d0) / inf_norm(d1);
    std::printf("  rev %zu: |d| %.2e, |d' - Phi d| / |d'| = %.2e\n", k, inf_norm(d0), e);
    EXPECT_LT(e, 1e-4) << "revolution " << k;
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

// Not periodic within the revolutions allowed: an error with the first, best and last periodicity
// error, never a result.
TEST(TimeMarching, NotConvergedThrowsWithASummary) {
  flight::ModalBlade blade = test::modes_only_blade(test::rigid_flapping_blade(1.1, 4.0, 0.05), 1, 0.0);
  flight::Controls u;
  u.collective = 6.0 * kDeg;
  flight::TimeMarchingOptions o;
  o.solver = flight::PeriodicSolver::march;
  o.max_revolutions = 2;
  try {
    flight::march_to_periodic(blade, u, 0.3, Eigen::VectorXd::Zero(1), o);
    FAIL() << "no error";
  } catch (const ConvergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("periodicity error residual first"), std::string::npos) << m;
    EXPECT_NE(m.find("after 2 iterations"), std::string::npos) << m;
  }
  o.load_samples = 6;  // not a multiple of the 4 blades
  EXPECT_THROW(flight::march_to_periodic(blade, u, 0.3, Eigen::VectorXd::Zero(1), o), std::invalid_argument);
}

// Shooting and the plain march solve the same periodicity condition of the same discrete map:
// the rigid flapping blade above (RK4, 96 steps per rev) to 1e-11 both ways. Their periodic
// responses agree to 1e-9 of the response (the tolerance amplified by 1 / (1 - |Lambda|) = 1.3 of
// the flap mode, with margin), shooting in a few revolutions where the march needs the transient
// to decay. A shooting run stopped early reports its summary, never a result.
TEST(TimeMarching, ShootingFindsThePlainMarchsPeriodicResponse) {
  flight::ModalBlade blade = test::modes_only_blade(test::rigid_flapping_blade(1.1, 4.0, 0.05), 1, 0.0);
  flight::Controls u;
  u.collective = 6.0 * kDeg, u.cyclic_cos = 1.0 * kDeg, u.cyclic_sin = -3.0 * kDeg, u.inflow = 0.02;
  flight::TimeMarchingOptions o;
  o.steps_per_rev = 96;
  o.harmonics = 12;
  o.tolerance = 1e-11;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  const flight::TimeMarchingResult shot = flight::march_to_periodic(blade, u, 0.3, zero, o);
  o.solver = flight::PeriodicSolver::march;
  const flight::TimeMarchingResult marched = flight::march_to_periodic(blade, u, 0.3, zero, o);
  std::printf("shooting: %d Newton steps, %d revolutions; march: %d revolutions\n", shot.shooting_iterations,
              shot.revolutions, marched.revolutions);
  EXPECT_LE(shot.periodicity_error, 1e-11);
  EXPECT_LE(shot.revolutions, 6);
  EXPECT_LT(shot.revolutions, marched.revolutions / 2);
  const double scale = marched.response.coefficients.cwiseAbs().maxCoeff();
  EXPECT_LT((shot.response.coefficients - marched.response.coefficients).cwiseAbs().maxCoeff(), 1e-9 * scale);
  double root_scale = 0.0;
  for (const flight::Load6& l : marched.root) root_scale = std::max(root_scale, l.cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i < shot.root.size(); ++i)
    EXPECT_LT((shot.root[i] - marched.root[i]).cwiseAbs().maxCoeff(), 1e-8 * root_scale) << i;

  o.solver = flight::PeriodicSolver::shooting;
  o.max_revolutions = 2;
  try {
    flight::march_to_periodic(blade, u, 0.3, zero, o);
    FAIL() << "no error";
  } catch (const ConvergenceError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("by shooting in 2 revolutions (periodicity error residual first"), std::string::npos) << m;
  }
}
