#pragma once
// The best design seen among all successful evaluations, whatever the algorithm's own last point:
// NLopt returns where it stopped, which after an interrupt or a failed line search need not be
// the best design it evaluated.
#include <Eigen/Dense>

#include "rota/optimize/problem.hpp"

namespace rota::optimize {

class BestDesign {
 public:
  explicit BestDesign(double constraint_tolerance) : tolerance_(constraint_tolerance) {}
  // A feasible design (max g_i <= tolerance) beats an infeasible one; of two feasible ones the
  // lower objective wins, of two infeasible ones the smaller violation. Ties keep the earlier one.
  // Failed evaluations are ignored.
  void offer(const Eigen::VectorXd& x, const Evaluation& e);
  bool empty() const { return empty_; }
  bool feasible() const { return !empty_ && is_feasible(evaluation_, tolerance_); }
  const Eigen::VectorXd& x() const { return x_; }
  const Evaluation& evaluation() const { return evaluation_; }

 private:
  double tolerance_;
  bool empty_ = true;
  Eigen::VectorXd x_;
  Evaluation evaluation_;
};

}  // namespace rota::optimize
