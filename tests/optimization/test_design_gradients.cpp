// The design evaluation's gradients (docs/theory-optimization.md) against central differences of
// complete re-analyses: the objective (J1, J2 and weighted hub loads), the followed frequencies,
// and the Floquet and hover stability envelopes, with respect to the ply angles, tip sweep and
// tip anhedral of the two-cell composite blade, at a design away from the symmetric baseline (at
// zero ply angle and a straight tip several derivatives vanish by symmetry).
#include <gtest/gtest.h>

#include <cmath>

#include "optimization_support.hpp"

using namespace rota;

namespace {

// The re-analyses' step: large enough that their convergence (1e-9 of the loads) is far below
// the change, small enough that the O(h^2) truncation is below 1e-4 of the derivative
// (the functions vary on the scale of degrees).
constexpr double kStepDeg = 0.05;

std::string design_case(const std::string& objective, const std::string& extra_constraint = "") {
  std::string text = test::read_text(test::optimization_case("o1_j1.yaml"));
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    if (pos == std::string::npos) throw std::logic_error("test text lacks: " + from);
    text.replace(pos, from.size(), to);
  };
  replace("hub_loads: J1", "hub_loads: " + objective);
  if (!extra_constraint.empty())
    replace("    - {floquet: {max_real_per_rev: -0.005}}", "    - {floquet: {max_real_per_rev: -0.005}}\n" + extra_constraint);
  return text;
}

// Each derivative of the evaluation at x against the central difference of two complete
// re-analyses, relative to the largest derivative of that function (so that one that vanishes
// is checked against its function's scale).
void expect_gradients(const optimize::DesignEvaluator& ev, const Eigen::VectorXd& x, double tolerance) {
  const optimize::DesignReport r = ev.evaluate(x, true);
  ASSERT_TRUE(r.ok) << r.failure;
  const int n = int(x.size()), m = int(r.constraints.size());
  Eigen::VectorXd fd_obj(n);
  Eigen::MatrixXd fd_con(m, n);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp(i) += kStepDeg, xm(i) -= kStepDeg;
    const optimize::DesignReport rp = ev.evaluate(xp, false), rm = ev.evaluate(xm, false);
    ASSERT_TRUE(rp.ok && rm.ok) << rp.failure << rm.failure;
    fd_obj(i) = (rp.objective - rm.objective) / (2 * kStepDeg);
    for (int k = 0; k < m; ++k) fd_con(k, i) = (rp.constraints[k].g - rm.constraints[k].g) / (2 * kStepDeg);
  }
  const double so = fd_obj.cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(r.objective_gradient(i), fd_obj(i), tolerance * so) << "objective, variable " << i;
  for (int k = 0; k < m; ++k) {
    const double sc = fd_con.row(k).cwiseAbs().maxCoeff();
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(r.constraint_jacobian(k, i), fd_con(k, i), tolerance * sc)
          << r.constraints[k].name << ", variable " << i;
  }
}

Eigen::VectorXd off_baseline() {
  Eigen::VectorXd x(4);
  x << 10.0, -5.0, 12.0, 4.0;  // lambda_h, lambda_v, sweep, anhedral [deg]
  return x;
}

}  // namespace

// A multi-point J2 (two advance ratios, weighted) with the hover stability envelope, on the
// swept-tip blade of the command-line tests, by its tip sweep and anhedral.
TEST(DesignGradients, MultiPointJ2AndHoverStabilityMatchReanalyses) {
  std::string text = test::read_text(std::string(ROTA_TEST_DATA) + "/optimization/swept_tip_blade.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    if (pos == std::string::npos) throw std::logic_error("test text lacks: " + from);
    text.replace(pos, from.size(), to);
  };
  replace("objective: {hub_loads: J1}",
          "objective:\n    hub_loads: J2\n    conditions:\n      - {flight: {advance_ratio: 0.3}, weight: 1.0}\n"
          "      - {flight: {advance_ratio: 0.2}, weight: 0.5}");
  replace("    - {floquet: {max_real_per_rev: -0.005}}",
          "    - {floquet: {max_real_per_rev: -0.005}}\n    - {hover_stability: {ct_over_sigma: 0.07, max_real_per_rev: -0.005}}");
  const auto ev = test::design_evaluator(text, "swept_tip_blade.yaml", 2);
  ASSERT_EQ(ev->constraint_count(), 4);  // 1T window, Floquet at each condition, hover
  Eigen::VectorXd x(2);
  x << 12.0, 4.0;
  expect_gradients(*ev, x, 1e-3);
}

// A weighted hub-load objective (shears and the pitching moment) at the same design.
TEST(DesignGradients, WeightedHubLoadsMatchReanalyses) {
  std::string text = test::read_text(std::string(ROTA_TEST_DATA) + "/optimization/swept_tip_blade.yaml");
  const std::string from = "objective: {hub_loads: J1}";
  text.replace(text.find(from), from.size(), "objective: {hub_loads: {weights: {Fx: 1, Fy: 1, Fz: 2, My: 4}}}");
  const auto ev = test::design_evaluator(text, "swept_tip_blade.yaml", 2);
  Eigen::VectorXd x(2);
  x << 12.0, 4.0;
  expect_gradients(*ev, x, 1e-3);
}

// J1, the frequencies and the Floquet envelope.
TEST(DesignGradients, J1FrequenciesAndFloquetMatchReanalyses) {
  const auto ev = test::design_evaluator(design_case("J1"), "o1_j1.yaml", 2);
  expect_gradients(*ev, off_baseline(), 1e-3);
}
