// SLSQP, MMA and COBYLA from NLopt behind the Optimizer interface.
//
// NLopt calls the objective and the constraints separately at the same point; one analysis gives
// both, so the last evaluation is cached by the bits of z and reused (a second analysis there only
// when a gradient is asked for that the first did not compute). NLopt exposes no major iterations:
// an iteration here is one objective call, with its history entry and its on_iteration call.
#include <nlopt.hpp>

#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "rota/optimize/algorithms.hpp"
#include "rota/optimize/evaluator.hpp"
#include "rota/optimize/scaling.hpp"

namespace rota::optimize {

namespace {

// The steepness of the quadratic penalty reported at a failed design, per (scaled unit)^2 of
// distance from the last successful design and per unit of (1 + |value there|): far above the
// curvature of a well-scaled problem, so that SLSQP's line search (which cuts its step by up to 10
// per trial), MMA's conservativeness test and COBYLA's trust region all back away from the point.
constexpr double kFailurePenalty = 1e3;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same_bits(const Eigen::VectorXd& a, const double* b) {
  return std::memcmp(a.data(), b, sizeof(double) * std::size_t(a.size())) == 0;
}

// The state of one minimize() call, shared by the C callbacks.
struct Run {
  Run(const Problem& p, const Options& o) : problem(p), options(o), scaling(p), evaluate(p, o.constraint_tolerance) {}

  const Problem& problem;
  const Options& options;
  const Scaling scaling;
  Evaluator evaluate;
  nlopt::opt* opt = nullptr;

  Eigen::VectorXd cache_z, cache_x;  // the last evaluation and where
  Evaluation cache;
  bool cached = false;
  Eigen::VectorXd good_z;            // the last successful evaluation and where
  Evaluation good;
  bool have_good = false;

  Eigen::VectorXd previous_z;
  std::vector<Iteration> history;
  bool interrupted = false, initial_failed = false;
  std::exception_ptr error;  // thrown in a callback, rethrown after NLopt returns

  const Evaluation& at(const double* z, bool need_gradient) {
    const auto n = scaling.origin.size();
    if (cached && same_bits(cache_z, z) && (cache.has_gradient || !need_gradient || !cache.ok)) return cache;
    cache_z = Eigen::Map<const Eigen::VectorXd>(z, n);
    cache_x = scaling.to_user(cache_z);
    cache = evaluate(cache_x, need_gradient);
    cached = true;
    if (cache.ok) {
      good = cache;
      good_z = cache_z;
      have_good = true;
    }
    return cache;
  }

  // The squared scaled distance of z from the last good design.
  double distance2(const double* z) const {
    return (Eigen::Map<const Eigen::VectorXd>(z, good_z.size()) - good_z).squaredNorm();
  }

  // Stop NLopt because the first design failed: there is nothing to fall back on.
  void stop_initial_failure() {
    initial_failed = true;
    opt->force_stop();
  }

  void record(const Evaluation& e) {
    Iteration it;
    it.iteration = int(history.size()) + 1;
    it.x = cache_x;
    it.objective = e.ok ? e.objective : kNaN;
    it.max_constraint = e.ok ? max_constraint(e) : kNaN;
    it.step = previous_z.size() ? (cache_z - previous_z).lpNorm<Eigen::Infinity>() : 0.0;
    it.evaluations = evaluate.count();
    it.failed_trial = !e.ok;
    it.accepted = e.ok;
    if (!e.ok) it.note = "analysis failed: " + e.failure;
    previous_z = cache_z;
    history.push_back(it);
    if (options.on_iteration && !options.on_iteration(history.back())) {
      interrupted = true;
      opt->force_stop();
    }
  }
};

double objective(unsigned n, const double* z, double* grad, void* data) {
  Run& run = *static_cast<Run*>(data);
  try {
    const Evaluation& e = run.at(z, grad != nullptr);
    double value = HUGE_VAL;
    if (e.ok) {
      value = e.objective;
      if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = run.scaling.gradient(e.objective_gradient);
    } else if (run.have_good) {
      const double p = kFailurePenalty * (1 + std::abs(run.good.objective));
      value = run.good.objective + p * run.distance2(z);
      if (grad) {
        Eigen::Map<Eigen::VectorXd> g(grad, n);
        g = 2 * p * (Eigen::Map<const Eigen::VectorXd>(z, n) - run.good_z);
        if (run.good.has_gradient) g += run.scaling.gradient(run.good.objective_gradient);
      }
    } else {
      run.record(e);
      run.stop_initial_failure();
      return HUGE_VAL;
    }
    run.record(e);
    return value;
  } catch (...) {
    run.error = std::current_exception();
    run.opt->force_stop();
    return HUGE_VAL;
  }
}

void constraints(unsigned m, double* result, unsigned n, const double* z, double* grad, void* data) {
  Run& run = *static_cast<Run*>(data);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  try {
    const Evaluation& e = run.at(z, grad != nullptr);
    Eigen::Map<Eigen::VectorXd> g(result, m);
    if (e.ok) {
      g = e.constraints;
      if (grad) Eigen::Map<RowMajor>(grad, m, n) = run.scaling.jacobian(e.constraint_jacobian);
    } else if (run.have_good) {
      // the same penalty on every constraint: the failed point looks infeasible as well as costly
      const Eigen::VectorXd p = kFailurePenalty * (1 + run.good.constraints.array().abs());
      g = run.good.constraints + p * run.distance2(z);
      if (grad) {
        Eigen::Map<RowMajor> J(grad, m, n);
        const Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(z, n) - run.good_z;
        J = 2 * p * d.transpose();
        if (run.good.has_gradient) J += run.scaling.jacobian(run.good.constraint_jacobian);
      }
    } else {
      run.stop_initial_failure();
      Eigen::Map<Eigen::VectorXd>(result, m).setConstant(HUGE_VAL);
    }
  } catch (...) {
    run.error = std::current_exception();
    run.opt->force_stop();
    Eigen::Map<Eigen::VectorXd>(result, m).setConstant(HUGE_VAL);
  }
}

// NLopt's stopping code as a reason and a convergence flag.
void describe(nlopt::result code, const Run& run, const std::string& message, Result& r) {
  r.converged = false;
  switch (code) {
    case nlopt::SUCCESS: r.converged = true; r.reason = "converged"; break;
    case nlopt::STOPVAL_REACHED: r.converged = true; r.reason = "objective reached the stop value"; break;
    case nlopt::FTOL_REACHED: r.converged = true; r.reason = "objective change below tolerance"; break;
    case nlopt::XTOL_REACHED: r.converged = true; r.reason = "step below tolerance"; break;
    case nlopt::MAXEVAL_REACHED: r.reason = "iteration limit reached"; break;
    case nlopt::MAXTIME_REACHED: r.reason = "time limit reached"; break;
    case nlopt::ROUNDOFF_LIMITED: r.reason = "stopped by round-off (no further progress possible)"; break;
    case nlopt::FORCED_STOP:
      if (run.initial_failed)
        r.reason = "the analysis failed at the initial design: " + run.evaluate.last().failure;
      else if (run.interrupted)
        r.reason = "interrupted";
      else
        r.reason = "stopped";
      break;
    case nlopt::INVALID_ARGS: r.reason = "NLopt rejected the problem: " + message; break;
    default: r.reason = "NLopt failure" + (message.empty() ? std::string() : ": " + message); break;
  }
}

class NloptOptimizer final : public Optimizer {
 public:
  NloptOptimizer(nlopt::algorithm algorithm, bool uses_gradient)
      : algorithm_(algorithm), uses_gradient_(uses_gradient) {}

  Result minimize(const Problem& problem, const Options& options) const override {
    validate(problem, options);
    Run run(problem, options);
    const unsigned n = unsigned(problem.initial.size()), m = unsigned(problem.constraint_count);
    auto to_std = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };

    nlopt::opt opt(algorithm_, n);
    run.opt = &opt;
    opt.set_lower_bounds(to_std(run.scaling.lower));
    opt.set_upper_bounds(to_std(run.scaling.upper));
    opt.set_min_objective(objective, &run);
    if (m > 0) opt.add_inequality_mconstraint(constraints, &run, std::vector<double>(m, options.constraint_tolerance));
    // z is a shift from the initial design in units of `scale`: an absolute tolerance on z is the
    // change of x relative to its scale (NLopt's xtol_rel, relative to |z|, means nothing near z = 0).
    opt.set_ftol_rel(options.tolerance);
    opt.set_xtol_abs(std::vector<double>(n, options.tolerance));
    // COBYLA spends n + 1 evaluations on its first linear model and about one per step afterwards:
    // a budget of max_iterations * (n + 1) evaluations lets it take as many model updates as
    // max_iterations suggests.
    opt.set_maxeval(uses_gradient_ ? options.max_iterations : options.max_iterations * int(n + 1));
    // NLopt's default initial step for COBYLA (a quarter of the bounded range, at most the
    // distance to a bound) is kept: in scaled variables it is a sensible trust region.

    std::vector<double> z(n, 0.0);
    double f = 0;
    nlopt::result code = nlopt::FAILURE;
    std::string message;
    try {
      code = opt.optimize(z, f);
    } catch (const nlopt::forced_stop&) {
      code = nlopt::FORCED_STOP;
    } catch (const nlopt::roundoff_limited&) {
      code = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::invalid_argument& e) {
      code = nlopt::INVALID_ARGS;
      message = e.what();
    } catch (const std::runtime_error& e) {
      code = nlopt::FAILURE;
      message = e.what();
    }
    if (run.error) std::rethrow_exception(run.error);

    Result r;
    describe(code, run, message, r);
    r.iterations = int(run.history.size());
    r.evaluations = run.evaluate.count();
    r.history = std::move(run.history);
    set_optimum(r, run.evaluate, problem);
    return r;
  }

 private:
  nlopt::algorithm algorithm_;
  bool uses_gradient_;
};

}  // namespace

std::unique_ptr<Optimizer> make_slsqp() { return std::make_unique<NloptOptimizer>(nlopt::LD_SLSQP, true); }
std::unique_ptr<Optimizer> make_mma() { return std::make_unique<NloptOptimizer>(nlopt::LD_MMA, true); }
std::unique_ptr<Optimizer> make_cobyla() { return std::make_unique<NloptOptimizer>(nlopt::LN_COBYLA, false); }

}  // namespace rota::optimize
