// Sequential linear programming with move limits, the scheme of the early rotor-blade structural
// optimizations: at the current design, linearize the objective and the constraints, solve the
// linear program
//     min  grad f . d   subject to   g + J d <= 0,   bounds,   |d_i| <= limit_i,
//     limit_i = factor * max(move_limit * |x_i|, move_floor),
// exactly (linear_program.hpp), and take d when it lowers the merit function
//     f + penalty * max(0, max_i g_i);
// otherwise halve `factor` and solve again. When the linearized constraints cannot all be met
// within the limits (an infeasible start, a large violation), the step minimizes the largest
// linearized violation instead, and among such steps the linearized objective. The step is taken
// in z = (x - initial) / scale.
//
// The penalty is the exact-penalty weight of this max-violation merit: it must exceed the sum of
// the constraints' Lagrange multipliers, which the linear program gives; it is kept at
// kPenaltyFactor times the largest such sum seen, and at least kPenaltyFloor * (1 + |f(initial)|)
// per unit of g (a violation of normalized constraints weighs against the objective's own size
// even where the multipliers are still zero, e.g. at an unconstrained minimum outside the
// feasible region); it is never lowered, so that the merit compared between designs is one
// function for the whole run.
//
// Halving alone would shrink the limits for good after every rejection, and a design following a
// curved valley would stop short of the optimum: a step that reaches its move limit and whose
// merit reduction is at least kExpandRatio of the linear model's doubles `factor` again, up to 1
// (the limits given by the options stay the largest). The run stops when `factor` falls below
// move_limit_min: no improving step within a small fraction of the limits, a local optimum of the
// merit to the resolution of the limits.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "rota/optimize/algorithms.hpp"
#include "rota/optimize/evaluator.hpp"
#include "rota/optimize/linear_program.hpp"
#include "rota/optimize/scaling.hpp"

namespace rota::optimize {

namespace {

constexpr double kPenaltyFactor = 2.0;
constexpr double kPenaltyFloor = 10.0;
constexpr double kExpandRatio = 0.75;
// A subproblem step below this fraction of the move limits is no step: the linearization has no
// descent direction (a first-order optimum, or a violation that cannot be reduced).
constexpr double kNoStep = 1e-9;

struct Design {
  Eigen::VectorXd z, x;
  Evaluation e;
};

struct Step {
  Eigen::VectorXd dz;
  double linear_objective = 0;  // grad f . dz
  double linear_violation = 0;  // max(0, max_i (g + J dz)_i)
  Eigen::VectorXd multipliers;  // of the linearized constraints
  bool elastic = false;         // the linearized constraints could not be met within the limits
  Eigen::VectorXd limit;        // the move limits, scaled
};

double violation(const Evaluation& e) { return std::max(0.0, max_constraint(e)); }
double merit(const Evaluation& e, double penalty) { return e.objective + penalty * violation(e); }

Step linear_step(const Design& d, const Scaling& s, const Options& o, double factor) {
  const auto n = d.z.size();
  const Evaluation& e = d.e;
  Step step;
  step.limit = factor * (o.move_limit * d.x.cwiseAbs()).cwiseMax(o.move_floor).cwiseQuotient(s.scale);
  LinearProgram lp;
  lp.c = s.gradient(e.objective_gradient);
  lp.A = s.jacobian(e.constraint_jacobian);
  lp.b = -e.constraints;
  lp.lower = (s.lower - d.z).cwiseMax(-step.limit);
  lp.upper = (s.upper - d.z).cwiseMin(step.limit);
  lp.lower = lp.lower.cwiseMin(lp.upper);  // a design on its bound, rounded an ulp beyond it
  LpSolution sol = solve_linear_program(lp);
  if (sol.status == LpSolution::Status::optimal) {
    step.dz = sol.x;
    step.multipliers = sol.multipliers;
    return step;
  }
  if (sol.status == LpSolution::Status::unbounded)
    throw std::logic_error("move-limits: unbounded linear subproblem within finite move limits");

  // phase 1: min t subject to g + J d <= t, t >= 0, within the limits (always feasible)
  step.elastic = true;
  const auto m = lp.A.rows();
  LinearProgram elastic;
  elastic.c = Eigen::VectorXd::Zero(n + 1);
  elastic.c(n) = 1;
  elastic.A.resize(m, n + 1);
  elastic.A << lp.A, -Eigen::VectorXd::Ones(m);
  elastic.b = lp.b;
  elastic.lower.resize(n + 1);
  elastic.lower << lp.lower, 0.0;
  elastic.upper.resize(n + 1);
  elastic.upper << lp.upper, std::numeric_limits<double>::infinity();
  const LpSolution least = solve_linear_program(elastic);
  if (least.status != LpSolution::Status::optimal)
    throw std::logic_error("move-limits: the least-violation subproblem has no solution");
  step.dz = least.x.head(n);
  step.multipliers = Eigen::VectorXd::Zero(m);
  // then the best objective at that violation (a margin for the round-off of t)
  const double t = least.x(n);
  LinearProgram relaxed = lp;
  relaxed.b = lp.b.array() + t + 1e-9 * (t + lp.b.lpNorm<Eigen::Infinity>());
  const LpSolution best = solve_linear_program(relaxed);
  if (best.status == LpSolution::Status::optimal) {
    step.dz = best.x;
    step.multipliers = best.multipliers;
  }
  return step;
}

// The linear model's objective change and constraint violation at the step.
void predict(Step& step, const Design& d, const Scaling& s) {
  step.linear_objective = s.gradient(d.e.objective_gradient).dot(step.dz);
  const Eigen::VectorXd g = d.e.constraints + s.jacobian(d.e.constraint_jacobian) * step.dz;
  step.linear_violation = g.size() ? std::max(0.0, g.maxCoeff()) : 0.0;
}

std::string format(const char* fmt, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

class MoveLimits final : public Optimizer {
 public:
  Result minimize(const Problem& problem, const Options& options) const override {
    validate(problem, options);
    const Scaling s(problem);
    Evaluator evaluate(problem, options.constraint_tolerance);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    Result r;
    auto finish = [&]() {
      r.iterations = int(r.history.size());
      r.evaluations = evaluate.count();
      set_optimum(r, evaluate, problem);
      return r;
    };

    Design current;
    current.z = Eigen::VectorXd::Zero(problem.initial.size());
    current.x = s.to_user(current.z);
    current.e = evaluate(current.x, true);
    if (!current.e.ok) {
      r.reason = "the analysis failed at the initial design: " + current.e.failure;
      return finish();
    }

    double factor = 1;
    double penalty = kPenaltyFloor * (1 + std::abs(current.e.objective));
    while (true) {
      if (int(r.history.size()) >= options.max_iterations) {
        r.reason = "iteration limit reached";
        break;
      }
      Step step = linear_step(current, s, options, factor);
      predict(step, current, s);
      penalty = std::max(penalty, kPenaltyFactor * step.multipliers.sum());
      const double reach = step.dz.cwiseAbs().cwiseQuotient(step.limit).maxCoeff();  // 1: at the limit
      if (reach < kNoStep) {
        r.converged = true;
        r.reason = step.elastic ? "the linearized constraint violation cannot be reduced"
                                : "the linear subproblem has no descent step (first-order optimum)";
        break;
      }

      Design trial;
      trial.z = current.z + step.dz;
      trial.x = s.to_user(trial.z);
      trial.e = evaluate(trial.x, true);

      Iteration it;
      it.iteration = int(r.history.size()) + 1;
      it.x = trial.x;
      it.objective = trial.e.ok ? trial.e.objective : nan;
      it.max_constraint = trial.e.ok ? max_constraint(trial.e) : nan;
      it.step = step.dz.lpNorm<Eigen::Infinity>();
      it.evaluations = evaluate.count();
      it.failed_trial = !trial.e.ok;
      const double merit0 = merit(current.e, penalty);
      const double predicted = -step.linear_objective + penalty * (violation(current.e) - step.linear_violation);
      it.accepted = trial.e.ok && merit(trial.e, penalty) < merit0;
      const std::string elastic = step.elastic ? " (least-violation step)" : "";
      bool small_change = false;
      if (it.accepted) {
        const double ratio = predicted > 0 ? (merit0 - merit(trial.e, penalty)) / predicted : 0.0;
        const bool expand = ratio >= kExpandRatio && reach > 1 - 1e-9 && factor < 1;
        if (expand) factor = std::min(1.0, 2 * factor);
        it.note = "accepted" + elastic +
                  format(expand ? ", move limit doubled to %.3g of its start" : ", move limit %.3g of its start", factor);
        const double f0 = current.e.objective, f1 = trial.e.objective;
        small_change = is_feasible(trial.e, options.constraint_tolerance) &&
                       std::abs(f1 - f0) <= options.tolerance * std::max(std::abs(f0), std::abs(f1));
        current = std::move(trial);
      } else {
        factor /= 2;
        it.note = (trial.e.ok ? "rejected: the merit did not decrease" : "analysis failed: " + trial.e.failure) +
                  elastic + format("; move limit halved to %.3g of its start", factor);
      }
      r.history.push_back(it);

      if (options.on_iteration && !options.on_iteration(r.history.back())) {
        r.reason = "interrupted";
        break;
      }
      if (small_change) {
        r.converged = true;
        r.reason = "objective change below tolerance";
        break;
      }
      if (factor < options.move_limit_min) {
        r.converged = true;
        r.reason = "move limit below " + format("%g", options.move_limit_min) + " of its start";
        break;
      }
    }
    return finish();
  }
};

}  // namespace

std::unique_ptr<Optimizer> make_move_limits() { return std::make_unique<MoveLimits>(); }

}  // namespace rota::optimize
