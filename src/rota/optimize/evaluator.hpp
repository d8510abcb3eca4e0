#pragma once
// Every call of Problem::evaluate goes through an Evaluator: it counts the calls, checks what
// comes back (sizes; an ok evaluation with non-finite values is turned into a failed one, no
// algorithm can use it) and offers each design to the best-design record.
#include <Eigen/Dense>

#include "rota/optimize/best_design.hpp"
#include "rota/optimize/problem.hpp"

namespace rota::optimize {

class Evaluator {
 public:
  Evaluator(const Problem& problem, double constraint_tolerance)
      : problem_(problem), best_(constraint_tolerance) {}
  // std::invalid_argument when an ok evaluation has the wrong sizes, or lacks the gradient asked for.
  Evaluation operator()(const Eigen::VectorXd& x, bool need_gradient);
  int count() const { return count_; }
  const BestDesign& best() const { return best_; }
  const Evaluation& last() const { return last_; }

 private:
  void check(const Eigen::VectorXd& x, bool need_gradient, Evaluation& e) const;
  const Problem& problem_;
  BestDesign best_;
  Evaluation last_;
  int count_ = 0;
};

// Sets result.x and result.at_optimum to the best design (the initial design and its failed
// evaluation when no evaluation succeeded), and withdraws `converged` when it is infeasible: a
// convergence test met away from the feasible region is not an optimum.
void set_optimum(Result& result, const Evaluator& evaluator, const Problem& problem);

}  // namespace rota::optimize
