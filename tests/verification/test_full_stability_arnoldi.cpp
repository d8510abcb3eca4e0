// The full-system hover stability by shift-invert Arnoldi against the dense solve of every
// eigenvalue: the same lowest eigenvalues, labels and eigenvectors, none missing below the limit
// returned; a hinged blade without root offset (K singular: a zero lag eigenvalue at the natural
// shift); and the dense fallback when the iteration does not converge.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "../beam_support.hpp"
#include "../example_blades.hpp"
#include "rota/hover/hover_analysis.hpp"

using namespace rota;
using hover::EigenSolver;
using hover::StabilityOptions;
using hover::StabilityResult;

namespace {

// Agreement of the eigenvalues: 1e-8 |s| + 1e-7 per rev. Both solutions converge far below it:
// the Arnoldi iteration to 1e-12 of 1 / (s - sigma) (found within ~1e-10 |s| of the dense
// eigenvalues); the dense low eigenvalues to ~1e-9 |s| (the full and modal solutions agree to
// that), and near zero to an absolute ~eps times the first-order matrix's norm (1e-9 per rev on
// the hinged blade, whose norm ~1e7 per rev^2 the stiff axial and shear modes set), hence the
// floor. A wrong mode, shift or scaling differs by orders more.
constexpr double kEigenvalueTolerance = 1e-8, kEigenvalueFloor = 1e-7;
// 1 - MAC of the eigenvectors grows as the square of their difference: 1e-6 is a difference of
// 1e-3, far above both solutions' (1 - MAC ~1e-15 here).
constexpr double kMacTolerance = 1e-6;

const beam::StructuralCase& composite_case() {
  static const beam::StructuralCase c = test::example_composite_blade("composite_blade_single_cell.yaml", 10, 20.0);
  return c;
}

hover::HoverOptions at_collective(double deg) {
  hover::HoverOptions o;
  o.collective_deg = deg;
  return o;
}

StabilityOptions solved_by(EigenSolver solver, StabilityOptions so = {}) {
  so.solver = solver;
  return so;
}

double mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  return std::norm(a.dot(b)) / (a.squaredNorm() * b.squaredNorm());
}

std::size_t count_below(const StabilityResult& r, double modulus) {
  std::size_t k = 0;
  for (const auto& e : r.eigenvalues) k += std::abs(e.s) <= modulus;
  return k;
}

// The default limit from the dense eigenvalues: 1.25 |s| of the 6th mode, a complex pair or two
// real eigenvalues each.
double default_limit(const StabilityResult& dense) {
  int halves = 0;
  for (const auto& e : dense.eigenvalues)
    if ((halves += e.s.imag() > 0 ? 2 : 1) >= 12) return 1.25 * std::abs(e.s);
  return 0.0;
}

// The Arnoldi eigenvalues are the dense solution's lowest ones, every one of them up to the
// largest returned (a complete prefix by |s|), with the same labels and shapes.
void expect_prefix_of_dense(const StabilityResult& arnoldi, const StabilityResult& dense) {
  SCOPED_TRACE(arnoldi.fallback);
  ASSERT_EQ(arnoldi.solver, "arnoldi") << arnoldi.fallback;
  EXPECT_TRUE(arnoldi.fallback.empty());
  EXPECT_EQ(dense.solver, "dense");
  ASSERT_FALSE(arnoldi.eigenvalues.empty());
  ASSERT_LT(arnoldi.eigenvalues.size(), dense.eigenvalues.size());
  const double limit = std::abs(arnoldi.eigenvalues.back().s);
  EXPECT_LT(limit, arnoldi.complete_below);
  // the dense eigenvalues up to the limit, to the agreement's tolerance at the boundary
  EXPECT_EQ(count_below(dense, limit * (1 + kEigenvalueTolerance)), arnoldi.eigenvalues.size());
  for (std::size_t i = 0; i < arnoldi.eigenvalues.size() && i < dense.eigenvalues.size(); ++i) {
    const auto &a = arnoldi.eigenvalues[i], &d = dense.eigenvalues[i];
    EXPECT_LE(std::abs(a.s - d.s), kEigenvalueTolerance * std::abs(d.s) + kEigenvalueFloor)
        << i << ": " << a.s << " against " << d.s;
    EXPECT_EQ(a.label, d.label) << i;
    EXPECT_GT(mac(a.shape, d.shape), 1.0 - kMacTolerance) << i << " " << d.label;
    EXPECT_NEAR(a.participation.flap, d.participation.flap, 1e-6) << i;
    EXPECT_NEAR(a.participation.torsion, d.participation.torsion, 1e-6) << i;
  }
}

// A hinged blade (flap and lag hinges at the rotor axis, no springs, a lag damper) at zero
// collective and inflow without profile drag: no airload holds the blade in lag, so K has the
// zero eigenvalue of the rigid lag rotation about the axis, and the damper gives a real one.
beam::StructuralCase hinged_blade_without_offset() {
  beam::EngineeringProperties ep;
  ep.mass = 10.0, ep.EA = 5e8, ep.GJ = 2.0e4, ep.EI_flap = 3.0e4, ep.EI_lag = 2.0e5, ep.k_m1 = 0.01, ep.k_m2 = 0.05;
  beam::StructuralCase c = test::uniform_blade(beam::from_engineering(ep), 0.0, 5.0, 12, 300);
  c.rotor.blades = 4;
  const double Om = c.rotor.omega(), Ib = ep.mass * std::pow(5.0, 3) / 3.0;
  c.blade.root.flap_hinge = beam::HingeInput{0.0, 0.0};
  c.blade.root.lag_hinge = beam::HingeInput{0.0, 0.2 * Ib * Om};  // about -0.2 per rev
  c.aero.enabled = true;
  c.aero.airfoil.semichord = 0.15;
  c.aero.airfoil.drag_coefficient = 0.0;
  c.aero.air_density = 1.225;
  return c;
}

hover::HoverOptions unloaded() {
  hover::HoverOptions o = at_collective(0.0);
  o.inflow = hover::InflowModel::prescribed;
  o.prescribed_inflow = 0.0;
  return o;
}

}  // namespace

// The benchmark blade (156 dofs, axial kept): the default returns every eigenvalue up to 1.25 |s|
// of the 6th mode, and the automatic choice is Arnoldi at this size.
TEST(FullStabilityArnoldi, LowestEigenvaluesOfTheCompositeBladeAsTheDenseSolve) {
  const auto dense = hover::hover_analysis(composite_case(), at_collective(8.0), solved_by(EigenSolver::dense));
  const auto arnoldi = hover::hover_analysis(composite_case(), at_collective(8.0), solved_by(EigenSolver::arnoldi));
  ASSERT_GT(dense.stability.basis, hover::kArnoldiDofs);
  expect_prefix_of_dense(arnoldi.stability, dense.stability);
  EXPECT_EQ(arnoldi.stability.shift, 0.0);  // K is regular: the shift at the origin
  EXPECT_EQ(arnoldi.stability.eigenvalues.size(), count_below(dense.stability, default_limit(dense.stability)));
  EXPECT_GE(arnoldi.stability.eigenvalues.size(), 6u);
  EXPECT_EQ(arnoldi.stability.stable(), dense.stability.stable());

  const auto automatic = hover::hover_analysis(composite_case(), at_collective(8.0), StabilityOptions{});
  EXPECT_EQ(automatic.stability.solver, "arnoldi");
  EXPECT_EQ(automatic.stability.eigenvalues.size(), arnoldi.stability.eigenvalues.size());
}

// A count and a frequency limit, on the axial dofs condensed (the reduced pencil is not symmetric).
TEST(FullStabilityArnoldi, CountAndFrequencyLimitsWithTheAxialDofsSubstituted) {
  StabilityOptions so;
  so.axial = hover::AxialTreatment::substitution;
  const auto dense = hover::hover_analysis(composite_case(), at_collective(8.0), solved_by(EigenSolver::dense, so));
  so.eigenvalues = 30;
  const auto count = hover::hover_analysis(composite_case(), at_collective(8.0), solved_by(EigenSolver::arnoldi, so));
  expect_prefix_of_dense(count.stability, dense.stability);
  EXPECT_GE(count.stability.eigenvalues.size(), 30u);
  so.eigenvalues = 0;
  so.max_frequency = 40.0;  // per rev
  const auto band = hover::hover_analysis(composite_case(), at_collective(8.0), solved_by(EigenSolver::arnoldi, so));
  expect_prefix_of_dense(band.stability, dense.stability);
  EXPECT_EQ(band.stability.eigenvalues.size(), count_below(dense.stability, 40.0));
  EXPECT_GT(band.stability.eigenvalues.size(), 12u);
}

// K singular at the natural shift sigma = 0: the solve moves to a shift clear of the eigenvalues,
// and the zero eigenvalue is among those returned.
TEST(FullStabilityArnoldi, HingedBladeWithoutRootOffsetHasAZeroLagEigenvalue) {
  const beam::StructuralCase c = hinged_blade_without_offset();
  const auto dense = hover::hover_analysis(c, unloaded(), solved_by(EigenSolver::dense));
  const auto arnoldi = hover::hover_analysis(c, unloaded(), solved_by(EigenSolver::arnoldi));
  ASSERT_GT(dense.stability.basis, hover::kArnoldiDofs);
  expect_prefix_of_dense(arnoldi.stability, dense.stability);
  EXPECT_GT(arnoldi.stability.shift, 0.0);
  const auto& low = arnoldi.stability.eigenvalues.front();
  EXPECT_LT(std::abs(low.s), 1e-8);  // the shift 0.1 away: found to the solves' round-off
  EXPECT_EQ(low.label, "1L");
  EXPECT_EQ(arnoldi.stability.eigenvalues[1].s.imag(), 0.0);  // the damper's real root
  EXPECT_NEAR(arnoldi.stability.eigenvalues[1].s.real(), -0.2, 0.05);
  EXPECT_EQ(arnoldi.stability.eigenvalues.size(), count_below(dense.stability, default_limit(dense.stability)));
}

// No convergence (no restart allowed): every eigenvalue by the dense solve, said so in the result.
TEST(FullStabilityArnoldi, FallsBackToTheDenseSolveWhenArnoldiDoesNotConverge) {
  const auto dense = hover::hover_analysis(composite_case(), at_collective(8.0), solved_by(EigenSolver::dense));
  StabilityOptions so = solved_by(EigenSolver::arnoldi);
  so.arnoldi_restarts = 0;
  const auto fallback = hover::hover_analysis(composite_case(), at_collective(8.0), so);
  EXPECT_EQ(fallback.stability.solver, "dense");
  EXPECT_NE(fallback.stability.fallback.find("did not converge"), std::string::npos) << fallback.stability.fallback;
  EXPECT_TRUE(std::isinf(fallback.stability.complete_below));
  ASSERT_EQ(fallback.stability.eigenvalues.size(), dense.stability.eigenvalues.size());
  for (std::size_t i = 0; i < dense.stability.eigenvalues.size(); ++i) {
    EXPECT_EQ(fallback.stability.eigenvalues[i].s, dense.stability.eigenvalues[i].s);
    EXPECT_EQ(fallback.stability.eigenvalues[i].label, dense.stability.eigenvalues[i].label);
  }
}
