#include "rota/optimize/evaluator.hpp"

#include <cmath>
#include <stdexcept>

namespace rota::optimize {

Evaluation Evaluator::operator()(const Eigen::VectorXd& x, bool need_gradient) {
  ++count_;
  Evaluation e = problem_.evaluate(x, need_gradient);
  check(x, need_gradient, e);
  best_.offer(x, e);
  last_ = e;
  return e;
}

void Evaluator::check(const Eigen::VectorXd& x, bool need_gradient, Evaluation& e) const {
  if (!e.ok) {
    if (e.failure.empty()) e.failure = "the analysis failed";
    return;
  }
  const auto n = x.size(), m = Eigen::Index(problem_.constraint_count);
  if (e.constraints.size() != m)
    throw std::invalid_argument("optimization problem: evaluate returned " + std::to_string(e.constraints.size()) +
                                " constraints, expected " + std::to_string(m));
  if (need_gradient && !e.has_gradient)
    throw std::invalid_argument("optimization problem: the algorithm needs gradients and evaluate gave none");
  if (e.has_gradient && (e.objective_gradient.size() != n || e.constraint_jacobian.rows() != m ||
                         e.constraint_jacobian.cols() != n))
    throw std::invalid_argument("optimization problem: evaluate returned a gradient of the wrong size");
  const bool finite = std::isfinite(e.objective) && e.constraints.allFinite() &&
                      (!e.has_gradient || (e.objective_gradient.allFinite() && e.constraint_jacobian.allFinite()));
  if (!finite) {
    e.ok = false;
    e.failure = "the analysis returned non-finite values";
  }
}

void set_optimum(Result& result, const Evaluator& evaluator, const Problem& problem) {
  const BestDesign& best = evaluator.best();
  if (best.empty()) {
    result.x = problem.initial;
    result.at_optimum = evaluator.last();
  } else {
    result.x = best.x();
    result.at_optimum = best.evaluation();
  }
  if (result.converged && !best.feasible()) {
    result.converged = false;
    result.reason += "; no feasible design found";
  }
}

}  // namespace rota::optimize
