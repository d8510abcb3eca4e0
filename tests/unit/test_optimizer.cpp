// The optimizer layer (src/rota/optimize) on problems whose optimum is known: every algorithm on
// a constrained Rosenbrock function and on a convex QP with active bounds and an active linear
// constraint, then the behaviour around them: failed analyses, an infeasible start, the best
// design kept, interrupts and the exact resume by replay, the linear-program solver.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "rota/optimize/best_design.hpp"
#include "rota/optimize/evaluation_log.hpp"
#include "rota/optimize/linear_program.hpp"
#include "rota/optimize/optimizer.hpp"

using namespace rota::optimize;

namespace {

// ---- Rosenbrock's function constrained to a disk ---------------------------------------------
// min (1 - x)^2 + 100 (y - x^2)^2  subject to  x^2 + y^2 <= 1.5,  -1.5 <= x, y <= 1.5.
// The function's only stationary point is its minimum (1, 1), outside the disk (1 + 1 > 1.5), so
// the constrained minimum lies on the circle. Minimizing f(r cos t, r sin t), r = sqrt(1.5), over t
// (a scan of 2e6 points of the circle, then Newton on df/dt = 0 in 40-digit arithmetic, mpmath)
// gives three local minima along the circle, at (0.9072, 0.8228) f = 0.0086, (-0.9049, 0.8253)
// f = 3.63 and (0.0069, -1.2247) f = 151; only the first satisfies the KKT conditions with a
// non-negative multiplier (at the others -grad f points into the disk), so it is the unique
// constrained optimum:
//   x* = 0.90723396051108914, y* = 0.82275545631455009, f* = 0.0086156506599084396,
//   multiplier 0.0386509487899144 (grad f = -lambda grad g, the same from both components).
constexpr double kRosenX = 0.90723396051108914, kRosenY = 0.82275545631455009;
constexpr double kRosenF = 0.0086156506599084396;

// fail_above: the analysis fails (ok = false) at designs with x > fail_above
Problem rosenbrock_disk(double x0, double y0, double fail_above = std::numeric_limits<double>::infinity(),
                        int* calls = nullptr) {
  Problem p;
  p.lower = Eigen::Vector2d(-1.5, -1.5);
  p.upper = Eigen::Vector2d(1.5, 1.5);
  p.initial = Eigen::Vector2d(x0, y0);
  p.constraint_count = 1;
  p.evaluate = [fail_above, calls](const Eigen::VectorXd& v, bool need_gradient) {
    if (calls) ++*calls;
    Evaluation e;
    const double x = v(0), y = v(1);
    if (x > fail_above) {
      e.ok = false;
      e.failure = "no trim";
      return e;
    }
    e.objective = (1 - x) * (1 - x) + 100 * (y - x * x) * (y - x * x);
    e.constraints = Eigen::VectorXd::Constant(1, x * x + y * y - 1.5);
    if (need_gradient) {
      e.has_gradient = true;
      e.objective_gradient = Eigen::Vector2d(-2 * (1 - x) - 400 * x * (y - x * x), 200 * (y - x * x));
      e.constraint_jacobian.resize(1, 2);
      e.constraint_jacobian << 2 * x, 2 * y;
    }
    return e;
  };
  return p;
}

// ---- A convex QP with two active bounds and an active linear constraint -----------------------
// min (x1 - 3)^2 + (x2 - 1)^2 + (x3 + 1)^2  subject to  x1 + x2 <= 2.5,  0 <= x1, x2, x3 <= 2.
// Strictly convex, so the KKT point is the unique optimum. The free minimum (3, 1, -1) breaks
// x3 >= 0 (alone in its term: x3* = 0) and x1 + x2 <= 2.5; its projection on the line,
// (2.25, 0.25), breaks x1 <= 2, so x1* = 2 and x2* = 2.5 - 2 = 0.5 (below its free value 1, the
// constraint active). Check: grad f = (-2, -1, 2); grad f + lambda (1, 1, 0) + mu_u e1 - mu_l e3 = 0
// gives lambda = 1, mu_u = 1, mu_l = 2, all positive (strict complementarity). f* = 1 + 0.25 + 1.
const Eigen::Vector3d kQpOptimum(2.0, 0.5, 0.0);
constexpr double kQpF = 2.25;

Problem convex_qp() {
  Problem p;
  p.lower = Eigen::Vector3d::Zero();
  p.upper = Eigen::Vector3d::Constant(2.0);
  p.initial = Eigen::Vector3d(0.5, 0.5, 1.0);
  p.constraint_count = 1;
  p.evaluate = [](const Eigen::VectorXd& x, bool need_gradient) {
    Evaluation e;
    const Eigen::Vector3d d = x - Eigen::Vector3d(3, 1, -1);
    e.objective = d.squaredNorm();
    e.constraints = Eigen::VectorXd::Constant(1, x(0) + x(1) - 2.5);
    if (need_gradient) {
      e.has_gradient = true;
      e.objective_gradient = 2 * d;
      e.constraint_jacobian = Eigen::RowVector3d(1, 1, 0);
    }
    return e;
  };
  return p;
}

// Per algorithm: the accuracy asserted on x, with the options below. Each is 50 to 1000 times the
// error these runs show (slsqp, mma ~4e-9; cobyla ~7e-7; move-limits ~2e-6) and far above
// round-off, so that the tests catch a wrong optimum, not the last digits of a convergent one:
// slsqp's quasi-Newton steps converge superlinearly; mma's conservative separable models converge
// linearly in the curved valley; cobyla's linear interpolation models and move-limits' linear
// programs resolve the optimum only to the size of their last trust region / move limit (here
// 1e-4 of a 0.1 floor: 1e-5).
double accuracy(const std::string& algorithm) {
  if (algorithm == "slsqp") return 1e-6;
  if (algorithm == "mma") return 1e-5;
  return 1e-4;
}

// Tight stopping tests, and budgets large enough for the first-order methods in the valley of
// the Rosenbrock function (mma ~660 evaluations, move-limits ~1560 subproblems from (0, 0)).
Options tight(const std::string& algorithm) {
  Options o;
  o.algorithm = algorithm;
  o.max_iterations = 3000;
  o.tolerance = 1e-8;
  o.move_floor = 0.1;  // the variables are of order 1 and start at 0
  return o;
}

// Consistency of the counts and of the history with the result: the result is exactly the best
// feasible design evaluated (every evaluated design is in the history, except move-limits'
// initial design, which is not a trial).
void expect_consistent(const Result& r, const Options& o, const Problem& p) {
  const int n = int(p.initial.size());
  EXPECT_EQ(int(r.history.size()), r.iterations);
  EXPECT_GE(r.iterations, 1);
  EXPECT_LE(r.iterations, o.algorithm == "cobyla" ? o.max_iterations * (n + 1) : o.max_iterations);
  // move-limits evaluates the initial design before its first subproblem; NLopt may evaluate a
  // point a second time for the gradient
  EXPECT_GE(r.evaluations, r.iterations);
  int previous = 0;
  double best_feasible = std::numeric_limits<double>::infinity();
  const Evaluation initial = p.evaluate(p.initial, false);
  if (initial.ok && max_constraint(initial) <= o.constraint_tolerance) best_feasible = initial.objective;
  for (std::size_t k = 0; k < r.history.size(); ++k) {
    const Iteration& it = r.history[k];
    EXPECT_EQ(it.iteration, int(k) + 1);
    EXPECT_GE(it.evaluations, previous);
    EXPECT_LE(it.evaluations, r.evaluations);
    previous = it.evaluations;
    EXPECT_EQ(it.failed_trial, std::isnan(it.objective));
    if (!it.failed_trial && it.max_constraint <= o.constraint_tolerance)
      best_feasible = std::min(best_feasible, it.objective);
  }
  if (r.at_optimum.ok && max_constraint(r.at_optimum) <= o.constraint_tolerance) {
    EXPECT_EQ(r.at_optimum.objective, best_feasible);
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

class OptimizerAlgorithm : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(OptimizerAlgorithm, RosenbrockDisk) {
  const Options o = tight(GetParam());
  const Problem p = rosenbrock_disk(0, 0);
  const Result r = minimize(p, o);
  ASSERT_EQ(r.x.size(), 2);
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.x(0), kRosenX, accuracy(GetParam())) << r.reason;
  EXPECT_NEAR(r.x(1), kRosenY, accuracy(GetParam())) << r.reason;
  // f is stationary along the circle: its error is the multiplier (0.039) times the violation
  // (<= 1e-6) plus a term quadratic in the error of x, far below this
  EXPECT_NEAR(r.at_optimum.objective, kRosenF, 10 * accuracy(GetParam()) * kRosenF);
  EXPECT_LE(r.at_optimum.constraints(0), o.constraint_tolerance);
  expect_consistent(r, o, p);
  EXPECT_TRUE(r.reason == "objective change below tolerance" || r.reason == "step below tolerance" ||
              r.reason == "converged" || r.reason.rfind("move limit below", 0) == 0 ||
              r.reason.rfind("the linear subproblem has no descent step", 0) == 0)
      << r.reason;
  // NLopt's first evaluation is the initial design, f(0, 0) = 1; move-limits' first entry is its
  // first trial, within the move limit (the floor 0.1 at x = 0)
  if (GetParam() != "move-limits") {
    EXPECT_TRUE(r.history.front().x == p.initial);
    EXPECT_EQ(r.history.front().objective, 1.0);
  } else {
    EXPECT_LE(r.history.front().step, 0.1 * (1 + 1e-12));
  }
}

TEST_P(OptimizerAlgorithm, ConvexQpWithActiveBoundsAndConstraint) {
  Options o = tight(GetParam());
  o.max_iterations = 500;
  const Problem p = convex_qp();
  const Result r = minimize(p, o);
  EXPECT_TRUE(r.converged) << r.reason;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.x(i), kQpOptimum(i), accuracy(GetParam())) << i << " " << r.reason;
  EXPECT_NEAR(r.at_optimum.objective, kQpF, 10 * accuracy(GetParam()));
  EXPECT_LE(r.at_optimum.constraints(0), o.constraint_tolerance);
  // the bounds hold exactly: NLopt and the move limits never leave them
  EXPECT_LE(r.x.maxCoeff(), 2.0);
  EXPECT_GE(r.x.minCoeff(), 0.0);
  expect_consistent(r, o, p);
}

TEST_P(OptimizerAlgorithm, IterationLimitIsNotConvergence) {
  Options o = tight(GetParam());
  o.max_iterations = 3;
  const Problem p = rosenbrock_disk(0, 0);
  const Result r = minimize(p, o);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.reason, "iteration limit reached");
  EXPECT_EQ(r.iterations, GetParam() == "cobyla" ? 9 : 3);  // cobyla: 3 * (n + 1) evaluations
  expect_consistent(r, o, p);
}

// The analysis fails for x > 1 (no trim, say): the first steps (SLSQP's from the identity
// Hessian, MMA's and COBYLA's first trial, a move limit of 1 from x = 0.5) land there. The
// optimum, x* = 0.907, is outside that region, and every algorithm still reaches it.
TEST_P(OptimizerAlgorithm, FailedTrialsAreNotFatal) {
  Options o = tight(GetParam());
  o.move_floor = 1.0;
  const Problem p = rosenbrock_disk(0.5, 0.25, 1.0);
  const Result r = minimize(p, o);
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_NEAR(r.x(0), kRosenX, accuracy(GetParam()));
  EXPECT_NEAR(r.x(1), kRosenY, accuracy(GetParam()));
  int failed = 0;
  for (const Iteration& it : r.history) {
    if (!it.failed_trial) continue;
    ++failed;
    EXPECT_GT(it.x(0), 1.0);
    EXPECT_FALSE(it.accepted);
    EXPECT_TRUE(std::isnan(it.objective));
    EXPECT_NE(it.note.find("no trim"), std::string::npos) << it.note;
  }
  EXPECT_GE(failed, 1);
  EXPECT_TRUE(r.at_optimum.ok);
  expect_consistent(r, o, p);
}

// (1.2, 1) is outside the disk (1.44 + 1 > 1.5): the run must end on the feasible optimum.
TEST_P(OptimizerAlgorithm, InfeasibleStartEndsFeasible) {
  const Options o = tight(GetParam());
  const Problem p = rosenbrock_disk(1.2, 1.0);
  ASSERT_GT(p.evaluate(p.initial, false).constraints(0), 0.9);
  const Result r = minimize(p, o);
  EXPECT_TRUE(r.converged) << r.reason;
  EXPECT_LE(r.at_optimum.constraints(0), o.constraint_tolerance);
  EXPECT_NEAR(r.x(0), kRosenX, accuracy(GetParam()));
  EXPECT_NEAR(r.x(1), kRosenY, accuracy(GetParam()));
  expect_consistent(r, o, p);
}

// An interrupt after 3 iterations, its log saved as JSON text, a resumed run from that log: the
// resumed run retraces the interrupted one without calling the analysis, then continues, and
// ends bit for bit where an uninterrupted run ends, with fewer calls of the analysis.
TEST_P(OptimizerAlgorithm, InterruptAndResumeByReplay) {
  Options o = tight(GetParam());
  o.max_iterations = 200;  // the path need not reach the optimum: it must be the same one

  int full_calls = 0;
  const Result full = minimize(rosenbrock_disk(0.5, 0.25, 1.0, &full_calls), o);

  int first_calls = 0;
  EvaluationLog first_log;
  Options stop3 = o;
  stop3.on_iteration = [](const Iteration& it) { return it.iteration < 3; };
  const Result interrupted = minimize(first_log.wrap(rosenbrock_disk(0.5, 0.25, 1.0, &first_calls)), stop3);
  EXPECT_EQ(interrupted.reason, "interrupted");
  EXPECT_FALSE(interrupted.converged);
  EXPECT_EQ(interrupted.iterations, 3);
  EXPECT_EQ(first_log.computed(), first_calls);
  const std::string saved = evaluation_log_to_json(first_log.entries()).dump();

  int resumed_calls = 0;
  EvaluationLog resumed_log(evaluation_log_from_json(nlohmann::json::parse(saved)));
  const Result resumed = minimize(resumed_log.wrap(rosenbrock_disk(0.5, 0.25, 1.0, &resumed_calls)), o);
  EXPECT_TRUE(resumed_log.replay_finished());
  EXPECT_EQ(resumed_log.replayed(), first_calls);
  EXPECT_EQ(resumed_log.computed(), resumed_calls);
  ASSERT_EQ(resumed.x.size(), full.x.size());
  for (int i = 0; i < full.x.size(); ++i) EXPECT_EQ(resumed.x(i), full.x(i)) << i;  // bitwise the same
  EXPECT_EQ(resumed.at_optimum.objective, full.at_optimum.objective);
  EXPECT_EQ(resumed.reason, full.reason);
  EXPECT_EQ(resumed.iterations, full.iterations);
  EXPECT_EQ(resumed.evaluations, full.evaluations);
  EXPECT_LT(resumed_calls, full_calls);
  EXPECT_EQ(resumed_calls + first_calls, full_calls);
}

INSTANTIATE_TEST_SUITE_P(Optimizer, OptimizerAlgorithm, ::testing::ValuesIn(algorithm_names()), test_name);

TEST(OptimizerFactory, KnowsItsAlgorithmsAndRejectsOthers) {
  EXPECT_EQ(algorithm_names(), (std::vector<std::string>{"slsqp", "mma", "cobyla", "move-limits"}));
  for (const auto& name : algorithm_names()) EXPECT_NE(make_optimizer(name), nullptr);
  EXPECT_THROW(make_optimizer("simplex"), std::invalid_argument);
  Options o;
  o.algorithm = "SLSQP";  // names are exact
  EXPECT_THROW(minimize(convex_qp(), o), std::invalid_argument);
}

TEST(OptimizerProblem, InconsistentProblemsAreRejected) {
  Options o;
  Problem p = convex_qp();
  p.initial(0) = 2.5;  // outside its bound
  for (const auto& name : algorithm_names()) EXPECT_THROW(make_optimizer(name)->minimize(p, o), std::invalid_argument);
  p = convex_qp();
  p.scale = Eigen::Vector3d(1, 0, 1);
  EXPECT_THROW(minimize(p, o), std::invalid_argument);
  p = convex_qp();
  p.constraint_count = 2;  // evaluate returns one
  EXPECT_THROW(minimize(p, o), std::invalid_argument);
}

// An exception thrown by the analysis is not a failed trial: it leaves minimize unchanged, also
// from inside NLopt's callbacks.
TEST(OptimizerProblem, AnalysisExceptionsPropagate) {
  Problem p = convex_qp();
  int calls = 0;
  auto inner = p.evaluate;
  p.evaluate = [&](const Eigen::VectorXd& x, bool g) {
    if (++calls == 2) throw std::runtime_error("disk full");
    return inner(x, g);
  };
  for (const auto& name : algorithm_names()) {
    calls = 0;
    Options o;
    o.algorithm = name;
    try {
      minimize(p, o);
      ADD_FAILURE() << name << ": no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "disk full") << name;
    }
  }
}

TEST(OptimizerProblem, FailureAtTheInitialDesignIsReported) {
  for (const auto& name : algorithm_names()) {
    Options o;
    o.algorithm = name;
    const Result r = minimize(rosenbrock_disk(0.5, 0.25, 0.0), o);  // fails everywhere x > 0
    EXPECT_FALSE(r.converged) << name;
    EXPECT_EQ(r.reason, "the analysis failed at the initial design: no trim") << name;
    EXPECT_FALSE(r.at_optimum.ok);
    EXPECT_EQ(r.x, rosenbrock_disk(0.5, 0.25).initial);
  }
}

// Scaling is a change of variables: SLSQP on the QP written in other units (x = 10 u for the
// first variable) finds the same optimum when told the scale.
TEST(OptimizerProblem, ScaledVariables) {
  Problem p = convex_qp();
  p.lower(0) = 0;
  p.upper(0) = 20;
  p.initial(0) = 5;
  p.scale = Eigen::Vector3d(10, 1, 1);
  auto inner = convex_qp().evaluate;
  p.evaluate = [inner](const Eigen::VectorXd& u, bool g) {
    Eigen::VectorXd x = u;
    x(0) /= 10;
    Evaluation e = inner(x, g);
    if (g) {
      e.objective_gradient(0) /= 10;
      e.constraint_jacobian(0, 0) /= 10;
    }
    return e;
  };
  for (const std::string name : {"slsqp", "move-limits"}) {
    Options o = tight(name);
    o.move_floor = 0.5;
    const Result r = minimize(p, o);
    EXPECT_TRUE(r.converged) << name << ": " << r.reason;
    EXPECT_NEAR(r.x(0), 20.0, 1e-5) << name;
    EXPECT_NEAR(r.x(1), 0.5, 1e-6) << name;
    EXPECT_NEAR(r.x(2), 0.0, 1e-6) << name;
  }
}

// The best design is the feasible one with the lowest objective, else the least infeasible one.
TEST(OptimizerBestDesign, FeasibleFirstThenObjectiveElseViolation) {
  auto eval = [](double f, double g) {
    Evaluation e;
    e.objective = f;
    e.constraints = Eigen::VectorXd::Constant(1, g);
    return e;
  };
  auto at = [](double v) { return Eigen::VectorXd::Constant(1, v); };
  BestDesign best(1e-6);
  EXPECT_TRUE(best.empty());
  best.offer(at(1), eval(5.0, 0.3));   // infeasible
  best.offer(at(2), eval(9.0, 0.1));   // less infeasible: better although costlier
  EXPECT_EQ(best.x()(0), 2);
  EXPECT_FALSE(best.feasible());
  best.offer(at(3), eval(20.0, 5e-7));  // feasible within the tolerance
  EXPECT_EQ(best.x()(0), 3);
  EXPECT_TRUE(best.feasible());
  best.offer(at(4), eval(1.0, 0.01));   // lower objective but infeasible: ignored
  Evaluation failed;
  failed.ok = false;
  best.offer(at(5), failed);            // failed: ignored
  EXPECT_EQ(best.x()(0), 3);
  best.offer(at(6), eval(19.0, -1.0));  // feasible and lower
  best.offer(at(7), eval(19.0, -2.0));  // a tie keeps the earlier one
  EXPECT_EQ(best.x()(0), 6);
  EXPECT_EQ(best.evaluation().objective, 19.0);
}

// NLopt does not necessarily stop at its best point, and an interrupt stops any algorithm wherever
// it is: the result is still the best feasible design evaluated.
TEST(OptimizerBestDesign, ResultIsTheBestFeasibleEvaluated) {
  for (const auto& name : algorithm_names()) {
    Options o = tight(name);
    o.move_floor = 1.0;
    o.on_iteration = [](const Iteration& it) { return it.iteration < 6; };
    const Result r = minimize(rosenbrock_disk(0.5, 0.25, 1.0), o);
    EXPECT_EQ(r.reason, "interrupted") << name;
    double best = std::numeric_limits<double>::infinity();
    for (const Iteration& it : r.history)
      if (!it.failed_trial && it.max_constraint <= o.constraint_tolerance) best = std::min(best, it.objective);
    const double initial = rosenbrock_disk(0.5, 0.25).evaluate(Eigen::Vector2d(0.5, 0.25), false).objective;
    EXPECT_EQ(r.at_optimum.objective, std::min(best, initial)) << name;
    EXPECT_LE(r.at_optimum.constraints(0), o.constraint_tolerance) << name;
  }
}

TEST(OptimizerEvaluationLog, JsonRoundTripIsExact) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  LoggedEvaluation a;
  a.x = Eigen::Vector3d(0.1, 1.0 / 3.0, -0.0);
  a.need_gradient = true;
  a.evaluation.objective = 4.9406564584124654e-324;  // the smallest denormal
  a.evaluation.constraints = Eigen::Vector2d(1.7976931348623157e308, -inf);
  a.evaluation.has_gradient = true;
  a.evaluation.objective_gradient = Eigen::Vector3d(nan, inf, 2.0 / 3.0);
  a.evaluation.constraint_jacobian.resize(2, 3);
  a.evaluation.constraint_jacobian << 0.7, -1e-300, 123456789.123456789, 1.0 / 7.0, 2.5e-8, -3.0;
  LoggedEvaluation b;
  b.x = Eigen::Vector3d(1, 2, 3);
  b.evaluation.ok = false;
  b.evaluation.failure = "no trim \"at\" 3";
  const std::string text = evaluation_log_to_json({a, b}).dump();
  const auto back = evaluation_log_from_json(nlohmann::json::parse(text));
  ASSERT_EQ(back.size(), 2u);
  const auto bits = [](double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return u;
  };
  for (int i = 0; i < 3; ++i) EXPECT_EQ(bits(back[0].x(i)), bits(a.x(i))) << i;
  EXPECT_TRUE(back[0].need_gradient);
  EXPECT_EQ(bits(back[0].evaluation.objective), bits(a.evaluation.objective));
  EXPECT_EQ(back[0].evaluation.constraints(0), a.evaluation.constraints(0));
  EXPECT_EQ(back[0].evaluation.constraints(1), -inf);
  EXPECT_TRUE(std::isnan(back[0].evaluation.objective_gradient(0)));
  EXPECT_EQ(back[0].evaluation.objective_gradient(1), inf);
  EXPECT_EQ(back[0].evaluation.objective_gradient(2), a.evaluation.objective_gradient(2));
  EXPECT_TRUE(back[0].evaluation.constraint_jacobian == a.evaluation.constraint_jacobian);
  EXPECT_FALSE(back[1].evaluation.ok);
  EXPECT_EQ(back[1].evaluation.failure, b.evaluation.failure);
  EXPECT_FALSE(back[1].evaluation.has_gradient);
  EXPECT_THROW(evaluation_log_from_json(nlohmann::json::parse(R"({"format": "other"})")), std::invalid_argument);
  EXPECT_THROW(evaluation_log_from_json(nlohmann::json::parse(
                   R"({"format": "rota-optimization-evaluations", "version": 1, "evaluations": [{"x": "a"}]})")),
               std::invalid_argument);
}

// A log replayed into another problem (here another initial design) is an error, not a silent
// mix of two runs.
TEST(OptimizerEvaluationLog, MismatchIsAnError) {
  EvaluationLog log;
  Options o = tight("slsqp");
  o.on_iteration = [](const Iteration& it) { return it.iteration < 3; };
  minimize(log.wrap(rosenbrock_disk(0.5, 0.25)), o);
  EvaluationLog other(log.entries());
  o.on_iteration = nullptr;
  try {
    minimize(other.wrap(rosenbrock_disk(0.5, 0.3)), o);
    ADD_FAILURE() << "no exception";
  } catch (const CheckpointMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("the checkpoint does not belong to this case/options"), std::string::npos)
        << e.what();
  }
}

// ---- the linear-program solver of move-limits ---------------------------------------------------
// The simplex method ends on a vertex after a few pivots: its results carry a few roundings of
// O(1) numbers, hence the 1e-10 (a million times the round-off).

// max x + y s.t. x + 2y <= 4, 3x + y <= 6, x, y >= 0: the two rows meet at (1.6, 1.2); the
// multipliers solve (1, 1) = mu1 (1, 2) + mu2 (3, 1): mu = (0.4, 0.2).
TEST(OptimizerLinearProgram, VertexAndMultipliers) {
  LinearProgram lp;
  lp.c = Eigen::Vector2d(-1, -1);
  lp.A.resize(2, 2);
  lp.A << 1, 2, 3, 1;
  lp.b = Eigen::Vector2d(4, 6);
  lp.lower = Eigen::Vector2d::Zero();
  lp.upper = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  const LpSolution s = solve_linear_program(lp);
  ASSERT_EQ(s.status, LpSolution::Status::optimal);
  EXPECT_NEAR(s.x(0), 1.6, 1e-10);
  EXPECT_NEAR(s.x(1), 1.2, 1e-10);
  EXPECT_NEAR(s.objective, -2.8, 1e-10);
  EXPECT_NEAR(s.multipliers(0), 0.4, 1e-10);
  EXPECT_NEAR(s.multipliers(1), 0.2, 1e-10);
}

// A row violated at the lower bounds needs phase 1: min x + 2y s.t. x + y >= 2 in [0, 3]^2, the
// optimum (2, 0) with multiplier 1; then an infeasible and an unbounded problem.
TEST(OptimizerLinearProgram, PhaseOneInfeasibleUnbounded) {
  LinearProgram lp;
  lp.c = Eigen::Vector2d(1, 2);
  lp.A = Eigen::RowVector2d(-1, -1);
  lp.b = Eigen::VectorXd::Constant(1, -2);
  lp.lower = Eigen::Vector2d(0, 0);
  lp.upper = Eigen::Vector2d(3, 3);
  LpSolution s = solve_linear_program(lp);
  ASSERT_EQ(s.status, LpSolution::Status::optimal);
  EXPECT_NEAR(s.x(0), 2, 1e-10);
  EXPECT_NEAR(s.x(1), 0, 1e-10);
  EXPECT_NEAR(s.multipliers(0), 1, 1e-10);

  lp.upper = Eigen::Vector2d(0.5, 1.0);  // x + y <= 1.5 < 2
  EXPECT_EQ(solve_linear_program(lp).status, LpSolution::Status::infeasible);

  lp.c = Eigen::Vector2d(-1, 0);
  lp.upper = Eigen::Vector2d(std::numeric_limits<double>::infinity(), 1.0);
  EXPECT_EQ(solve_linear_program(lp).status, LpSolution::Status::unbounded);
}

// Degenerate: three rows through the optimal vertex (1, 0) of min -x - 0.5 y, one redundant;
// Bland's rule must not cycle.
TEST(OptimizerLinearProgram, Degenerate) {
  LinearProgram lp;
  lp.c = Eigen::Vector2d(-1, -0.5);
  lp.A.resize(3, 2);
  lp.A << 1, 1, 2, 2, 1, 0;
  lp.b = Eigen::Vector3d(1, 2, 1);
  lp.lower = Eigen::Vector2d(0, 0);
  lp.upper = Eigen::Vector2d(1, 1);
  const LpSolution s = solve_linear_program(lp);
  ASSERT_EQ(s.status, LpSolution::Status::optimal);
  EXPECT_NEAR(s.x(0), 1, 1e-10);
  EXPECT_NEAR(s.x(1), 0, 1e-10);
  EXPECT_NEAR(s.objective, -1, 1e-10);
}
